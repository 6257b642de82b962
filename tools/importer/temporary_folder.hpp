#pragma once
// A private temporary folder that exists exactly as long as its owner: created with mkdtemp (so
// mode 0700 and a name nobody else can have chosen; on Windows a random name in the user's
// temporary folder, created only if new) and removed recursively on destruction, also
// while an exception unwinds the stack. The importer unpacks every FMU into one of these.
#include <filesystem>
#include <string>
#include <string_view>

namespace flexarm::importer {

// `message` with every "<folder>/" removed, so that paths inside the folder read as relative to
// it: a temporary folder's name means nothing to a user.
std::string withoutFolderPrefix(std::string message, const std::filesystem::path& folder);

class TemporaryFolder {
 public:
  // Creates "<base>/<prefix>XXXXXX", where base is $TMPDIR when it names a folder, else /tmp
  // (Windows: GetTempPathW). Throws flexarm::Error(Io) naming the template when that fails.
  explicit TemporaryFolder(std::string_view prefix = "flexarm-");
  ~TemporaryFolder();

  TemporaryFolder(TemporaryFolder&& other) noexcept;
  TemporaryFolder& operator=(TemporaryFolder&& other) noexcept;
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;

  const std::filesystem::path& path() const noexcept { return path_; }

 private:
  void removeNow() noexcept;

  std::filesystem::path path_;  // empty once moved from
};

}  // namespace flexarm::importer
