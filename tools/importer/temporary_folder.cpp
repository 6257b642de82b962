#include "tools/importer/temporary_folder.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "common/error.hpp"

namespace flexarm::importer {
namespace {

std::filesystem::path temporaryBase() {
#if defined(_WIN32)
  // GetTempPathW: %TMP%, %TEMP%, %USERPROFILE% or the Windows folder, in that order.
  std::error_code error;
  std::filesystem::path base = std::filesystem::temp_directory_path(error);
  if (error) {
    throw Error(ErrorCode::Io, "no temporary folder: " + error.message());
  }
  return base;
#else
  // getenv is read-only here and TMPDIR is not changed by the program, so reading it from
  // several threads is safe.
  if (const char* tmpdir = std::getenv("TMPDIR"); tmpdir != nullptr && *tmpdir != '\0') {
    std::error_code error;
    if (std::filesystem::is_directory(tmpdir, error)) {
      return tmpdir;
    }
  }
  return "/tmp";
#endif
}

#if defined(_WIN32)
// Windows has no mkdtemp: create_directory fails on a name that exists, so a random name that
// is created is ours. The folder inherits the ACL of the user's temporary folder, which only
// that user (and administrators) can read.
std::filesystem::path createUniqueFolder(const std::filesystem::path& base, std::string_view prefix) {
  constexpr std::string_view kLetters = "abcdefghijklmnopqrstuvwxyz0123456789";
  std::random_device entropy;
  std::uniform_int_distribution<std::size_t> pick(0, kLetters.size() - 1);
  for (int attempt = 0; attempt < 100; ++attempt) {
    std::string name(prefix);
    for (int i = 0; i < 6; ++i) name += kLetters[pick(entropy)];
    std::error_code error;
    if (std::filesystem::create_directory(base / name, error)) {
      return base / name;
    }
    if (error) {
      throw Error(ErrorCode::Io, "cannot create a temporary folder in '" + base.string() + "': " + error.message());
    }
  }
  throw Error(ErrorCode::Io, "cannot create a temporary folder in '" + base.string() + "': 100 names taken");
}
#endif

}  // namespace

std::string withoutFolderPrefix(std::string message, const std::filesystem::path& folder) {
  // Windows paths join with '\\' but libraries and entry names write '/': remove both.
  for (const char separator : {'/', static_cast<char>(std::filesystem::path::preferred_separator)}) {
    const std::string prefix = folder.string() + separator;
    for (std::size_t at = message.find(prefix); at != std::string::npos;
         at = message.find(prefix, at)) {
      message.erase(at, prefix.size());
    }
  }
  return message;
}

TemporaryFolder::TemporaryFolder(std::string_view prefix) {
  if (prefix.find('/') != std::string_view::npos) {
    throw Error(ErrorCode::InvalidArgument,
                "temporary folder prefix '" + std::string(prefix) + "' must not contain '/'");
  }
#if defined(_WIN32)
  if (prefix.find('\\') != std::string_view::npos) {
    throw Error(ErrorCode::InvalidArgument,
                "temporary folder prefix '" + std::string(prefix) + "' must not contain '\\'");
  }
  path_ = createUniqueFolder(temporaryBase(), prefix);
#else
  const std::string pattern = (temporaryBase() / (std::string(prefix) + "XXXXXX")).string();
  std::vector<char> buffer(pattern.begin(), pattern.end());
  buffer.push_back('\0');
  // mkdtemp creates the folder with mode 0700, so other users can neither read the unpacked FMU
  // nor plant files in it.
  if (::mkdtemp(buffer.data()) == nullptr) {
    const int code = errno;
    throw Error(ErrorCode::Io,
                "cannot create a temporary folder from '" + pattern + "': " + std::strerror(code));
  }
  path_ = buffer.data();
#endif
}

TemporaryFolder::~TemporaryFolder() { removeNow(); }

TemporaryFolder::TemporaryFolder(TemporaryFolder&& other) noexcept
    : path_(std::exchange(other.path_, {})) {}

TemporaryFolder& TemporaryFolder::operator=(TemporaryFolder&& other) noexcept {
  if (this != &other) {
    removeNow();
    path_ = std::exchange(other.path_, {});
  }
  return *this;
}

void TemporaryFolder::removeNow() noexcept {
  if (path_.empty()) {
    return;
  }
  // remove_all does not follow symbolic links, so a link planted inside cannot make it delete
  // anything outside. Failure is ignored: a destructor must not throw.
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored);
  path_.clear();
}

}  // namespace flexarm::importer
