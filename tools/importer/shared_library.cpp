#include "tools/importer/shared_library.hpp"

#if defined(_WIN32)
#include <windows.h>
#else
#include <dlfcn.h>
#endif

#include <utility>

#include "common/error.hpp"

namespace flexarm::importer {
namespace {

#if defined(_WIN32)
// GetLastError() is per thread, so reading it right after the failing call is safe with several
// threads loading FMUs at once.
std::string lastLoaderError() {
  const DWORD code = ::GetLastError();
  char* text = nullptr;
  const DWORD length = ::FormatMessageA(
      FORMAT_MESSAGE_ALLOCATE_BUFFER | FORMAT_MESSAGE_FROM_SYSTEM | FORMAT_MESSAGE_IGNORE_INSERTS,
      nullptr, code, 0, reinterpret_cast<char*>(&text), 0, nullptr);
  std::string message = length > 0 && text != nullptr ? std::string(text, length) : "";
  ::LocalFree(text);
  while (!message.empty() && (message.back() == '\n' || message.back() == '\r' || message.back() == ' ')) {
    message.pop_back();
  }
  return (message.empty() ? std::string("Windows error") : message) + " (code " + std::to_string(code) + ")";
}

// LOAD_WITH_ALTERED_SEARCH_PATH: the DLLs an FMU binary needs are looked for beside it first
// (FMI 2.0 section 2.3 lets a binary bring its own in binaries/win64/).
void* openLibrary(const std::filesystem::path& path) {
  return reinterpret_cast<void*>(::LoadLibraryExW(path.c_str(), nullptr, LOAD_WITH_ALTERED_SEARCH_PATH));
}
void* symbolOf(void* handle, const std::string& name) {
  return reinterpret_cast<void*>(::GetProcAddress(static_cast<HMODULE>(handle), name.c_str()));
}
void closeLibrary(void* handle) { ::FreeLibrary(static_cast<HMODULE>(handle)); }
void clearLoaderError() { ::SetLastError(0); }
#else
// dlerror() keeps its message per thread in glibc, so reading it right after the failing call is
// safe with several threads loading FMUs at once.
std::string lastLoaderError() {
  const char* message = ::dlerror();
  return message != nullptr ? message : "no reason given by dlerror()";
}

void* openLibrary(const std::filesystem::path& path) { return ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL); }
void* symbolOf(void* handle, const std::string& name) { return ::dlsym(handle, name.c_str()); }
void closeLibrary(void* handle) { ::dlclose(handle); }
void clearLoaderError() { ::dlerror(); }
#endif

}  // namespace

SharedLibrary::SharedLibrary(const std::filesystem::path& path) : path_(path) {
  clearLoaderError();  // clear any stale message
  handle_ = openLibrary(path);
  if (handle_ == nullptr) {
    throw Error(ErrorCode::Io,
                "cannot load shared library '" + path.string() + "': " + lastLoaderError());
  }
}

SharedLibrary::~SharedLibrary() { closeNow(); }

SharedLibrary::SharedLibrary(SharedLibrary&& other) noexcept
    : path_(std::move(other.path_)), handle_(std::exchange(other.handle_, nullptr)) {}

SharedLibrary& SharedLibrary::operator=(SharedLibrary&& other) noexcept {
  if (this != &other) {
    closeNow();
    path_ = std::move(other.path_);
    handle_ = std::exchange(other.handle_, nullptr);
  }
  return *this;
}

void* SharedLibrary::findSymbol(const std::string& name) const {
  if (handle_ == nullptr) {
    return nullptr;
  }
  return symbolOf(handle_, name);
}

void* SharedLibrary::requireSymbol(const std::string& name) const {
  if (handle_ == nullptr) {
    throw Error(ErrorCode::InvalidState, "symbol '" + name + "' requested from a moved-from library");
  }
  clearLoaderError();
  void* symbol = symbolOf(handle_, name);
  if (symbol == nullptr) {
    throw Error(ErrorCode::Unsupported, "shared library '" + path_.string() +
                                            "' does not define '" + name + "': " + lastLoaderError());
  }
  return symbol;
}

void SharedLibrary::closeNow() noexcept {
  if (handle_ != nullptr) {
    closeLibrary(std::exchange(handle_, nullptr));
  }
}

}  // namespace flexarm::importer
