#pragma once
// An owned handle to a loaded shared library. On POSIX the FMU binary is opened with dlopen
// RTLD_NOW (every undefined symbol is resolved now, so a binary needing a library the machine
// lacks fails here with a clear message, not in the middle of a run) and RTLD_LOCAL (its symbols
// do not become visible to other FMUs loaded into the same process); Windows' LoadLibraryExW does
// both by itself.
#include <filesystem>
#include <type_traits>
#include <string>

namespace flexarm::importer {

class SharedLibrary {
 public:
  // Throws flexarm::Error(Io) with the path and the loader's message when loading fails.
  explicit SharedLibrary(const std::filesystem::path& path);
  ~SharedLibrary();

  SharedLibrary(SharedLibrary&& other) noexcept;
  SharedLibrary& operator=(SharedLibrary&& other) noexcept;
  SharedLibrary(const SharedLibrary&) = delete;
  SharedLibrary& operator=(const SharedLibrary&) = delete;

  // The address of `name`, or nullptr when the library does not define it.
  void* findSymbol(const std::string& name) const;
  // The address of `name`; throws flexarm::Error(Unsupported) naming the symbol and the library
  // with the loader's message when it is missing.
  void* requireSymbol(const std::string& name) const;

  const std::filesystem::path& path() const noexcept { return path_; }

 private:
  void closeNow() noexcept;

  std::filesystem::path path_;
  void* handle_ = nullptr;  // nullptr once moved from
};

// Fills `slot` with the library's function `name`; false (and `slot` untouched) when it has none.
template <typename Slot>
bool resolveSymbol(const SharedLibrary& library, const char* name, Slot& slot) {
  void* symbol = library.findSymbol(name);
  if (symbol == nullptr) return false;
  // POSIX guarantees that a dlsym result for a function converts back to a function pointer.
  slot = reinterpret_cast<std::remove_reference_t<Slot>>(symbol);
  return true;
}

}  // namespace flexarm::importer
