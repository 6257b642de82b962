#include "tools/importer/archive.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#if defined(_WIN32)
#include <io.h>
#else
#include <unistd.h>
#endif

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <system_error>
#include <utility>

#include "common/error.hpp"
#include "common/path_text.hpp"
#include "tools/importer/archive_entry_name.hpp"
#include "tools/importer/unix_file_mode.hpp"
#include "tools/importer/zip_handles.hpp"

namespace flexarm::importer {
namespace {

constexpr std::size_t kCopyChunkBytes = 64 * 1024;

[[noreturn]] void fail(ErrorCode code, const std::filesystem::path& archive,
                       const std::string& what) {
  throw Error(code, "archive '" + archive.string() + "': " + what);
}

[[noreturn]] void failEntry(ErrorCode code, const std::filesystem::path& archive,
                            const std::string& entry, const std::string& what) {
  fail(code, archive, "entry '" + entry + "' " + what);
}

// A zip file starts with a local file header "PK\3\4"; one that does but has no readable central
// directory was cut short (or damaged), which deserves a different message from "not a zip".
bool startsWithLocalFileHeader(const std::filesystem::path& path) {
  std::ifstream stream(path, std::ios::binary);
  std::array<char, 4> magic{};
  stream.read(magic.data(), magic.size());
  return stream.gcount() == 4 && magic == std::array<char, 4>{'P', 'K', '\x03', '\x04'};
}

zip::Archive openArchive(const std::filesystem::path& path) {
  std::error_code statusError;
  const auto status = std::filesystem::status(path, statusError);
  if (!std::filesystem::exists(status)) {
    fail(ErrorCode::Io, path, "no such file");
  }
  if (!std::filesystem::is_regular_file(status)) {
    fail(ErrorCode::Io, path, "is not a regular file");
  }
  int code = ZIP_ER_OK;
  zip::Archive archive(zip_open(utf8Path(path).c_str(), ZIP_RDONLY, &code));
  if (archive) {
    return archive;
  }
  zip::ErrorRecord record(code);
  switch (code) {
    case ZIP_ER_NOZIP:
      if (startsWithLocalFileHeader(path)) {
        fail(ErrorCode::Parse, path,
             "is truncated or damaged: it starts like a zip file but has no end of central "
             "directory record");
      }
      fail(ErrorCode::Parse, path, "is not a zip archive (FMUs and SSP packages are zip files)");
    case ZIP_ER_INCONS:
      fail(ErrorCode::Parse, path, std::string("is truncated or damaged: ") + record.message());
    case ZIP_ER_NOENT:
    case ZIP_ER_OPEN:
    case ZIP_ER_READ:
      fail(ErrorCode::Io, path, std::string("cannot be read: ") + record.message());
    default:
      fail(ErrorCode::Parse, path, std::string("cannot be opened as a zip: ") + record.message());
  }
}

std::uint64_t entryCount(zip_t* archive, const std::filesystem::path& path,
                         std::uint64_t maxEntries) {
  const zip_int64_t count = zip_get_num_entries(archive, 0);
  if (count < 0) {
    fail(ErrorCode::Parse, path, "cannot count its entries");
  }
  const auto entries = static_cast<std::uint64_t>(count);
  if (entries > maxEntries) {
    fail(ErrorCode::Parse, path,
         "has " + std::to_string(entries) + " entries; at most " + std::to_string(maxEntries) +
             " are allowed");
  }
  return entries;
}

ArchiveEntryKind entryKind(zip_t* archive, zip_uint64_t index, const std::string& name) {
  zip_uint8_t opsys = 0;
  zip_uint32_t attributes = 0;
  if (zip_file_get_external_attributes(archive, index, 0, &opsys, &attributes) == 0 &&
      opsys == ZIP_OPSYS_UNIX) {
    // Unix zip tools store st_mode in the upper 16 bits of the external attributes.
    const std::uint32_t type = (attributes >> 16) & unix_mode::kTypeMask;
    if (type == unix_mode::kSymbolicLink) {
      return ArchiveEntryKind::SymbolicLink;
    }
    if (type == unix_mode::kDirectory) {
      return ArchiveEntryKind::Directory;
    }
    if (type != 0 && type != unix_mode::kRegularFile) {
      return ArchiveEntryKind::Special;
    }
  }
  return !name.empty() && name.back() == '/' ? ArchiveEntryKind::Directory
                                             : ArchiveEntryKind::File;
}

bool hasExecutableBit(zip_t* archive, zip_uint64_t index) {
  zip_uint8_t opsys = 0;
  zip_uint32_t attributes = 0;
  return zip_file_get_external_attributes(archive, index, 0, &opsys, &attributes) == 0 &&
         opsys == ZIP_OPSYS_UNIX && ((attributes >> 16) & unix_mode::kAnyExecute) != 0;
}

ArchiveEntry describeEntry(zip_t* archive, zip_uint64_t index, const std::filesystem::path& path) {
  zip_stat_t stat;
  zip_stat_init(&stat);
  if (zip_stat_index(archive, index, 0, &stat) != 0 || (stat.valid & ZIP_STAT_NAME) == 0 ||
      stat.name == nullptr) {
    fail(ErrorCode::Parse, path,
         "entry number " + std::to_string(index) + " cannot be read: " + zip_strerror(archive));
  }
  ArchiveEntry entry;
  entry.name = stat.name;
  entry.kind = entryKind(archive, index, entry.name);
  entry.declaredSize = (stat.valid & ZIP_STAT_SIZE) != 0 ? stat.size : 0;
  entry.compressedSize = (stat.valid & ZIP_STAT_COMP_SIZE) != 0 ? stat.comp_size : 0;
  entry.encrypted =
      (stat.valid & ZIP_STAT_ENCRYPTION_METHOD) != 0 && stat.encryption_method != ZIP_EM_NONE;
  entry.crc = (stat.valid & ZIP_STAT_CRC) != 0 ? stat.crc : 0;
  return entry;
}

// The checks that need no writing: run over every entry before extraction starts, so that a bad
// archive leaves nothing behind that a careless caller might use.
void checkBeforeExtraction(const std::filesystem::path& path,
                           const std::vector<ArchiveEntry>& entries,
                           const ExtractionLimits& limits) {
  std::uint64_t declaredTotal = 0;
  for (const ArchiveEntry& entry : entries) {
    requireSafeEntryName(path.string(), entry.name);
    switch (entry.kind) {
      case ArchiveEntryKind::SymbolicLink:
        failEntry(ErrorCode::Parse, path, entry.name,
                  "is a symbolic link; only regular files and folders are allowed");
      case ArchiveEntryKind::Special:
        failEntry(ErrorCode::Parse, path, entry.name,
                  "is a special file (device, pipe or socket); only regular files and folders "
                  "are allowed");
      case ArchiveEntryKind::File:
      case ArchiveEntryKind::Directory:
        break;
    }
    if (entry.encrypted) {
      failEntry(ErrorCode::Parse, path, entry.name, "is encrypted; FMU archives are not");
    }
    if (entry.kind == ArchiveEntryKind::File) {
      // declaredTotal never exceeds the limit here, so the subtraction cannot wrap.
      if (entry.declaredSize > limits.maxTotalBytes - declaredTotal) {
        fail(ErrorCode::Parse, path,
             "declares more than the limit of " + std::to_string(limits.maxTotalBytes) +
                 " uncompressed bytes (reached at entry '" + entry.name + "')");
      }
      declaredTotal += entry.declaredSize;
    }
  }
}

// True when `inner` lies at or below `outer`; both must be absolute and normalised.
bool isWithin(const std::filesystem::path& inner, const std::filesystem::path& outer) {
  return std::mismatch(outer.begin(), outer.end(), inner.begin(), inner.end()).first ==
         outer.end();
}

#if defined(_WIN32)
// _O_EXCL: never overwrite. Windows creates no links while unpacking (link entries are refused),
// so there is nothing to follow; the executable bit has no meaning there.
int createNewFile(const std::filesystem::path& target, bool) {
  return ::_wopen(target.c_str(), _O_WRONLY | _O_CREAT | _O_EXCL | _O_BINARY | _O_NOINHERIT,
                  _S_IREAD | _S_IWRITE);
}
int closeFile(int fd) { return ::_close(fd); }
long long writeSome(int fd, const char* data, std::size_t size) {
  return ::_write(fd, data, static_cast<unsigned>(std::min<std::size_t>(size, 1U << 30)));
}
#else
// O_EXCL: never overwrite (a duplicated entry is an error, not a silent replacement);
// O_NOFOLLOW: never write through a link.
int createNewFile(const std::filesystem::path& target, bool executable) {
  return ::open(target.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC,
                executable ? 0700 : 0600);
}
int closeFile(int fd) { return ::close(fd); }
long long writeSome(int fd, const char* data, std::size_t size) { return ::write(fd, data, size); }
#endif

// An owned file descriptor.
class FileDescriptor {
 public:
  explicit FileDescriptor(int fd) noexcept : fd_(fd) {}
  ~FileDescriptor() {
    if (fd_ >= 0) {
      closeFile(fd_);
    }
  }
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;

  int get() const noexcept { return fd_; }
  // Closes now and reports the result: on some file systems a write error only shows up here.
  int close() noexcept { return closeFile(std::exchange(fd_, -1)); }

 private:
  int fd_;
};

void writeAll(int fd, const char* data, std::size_t size, const std::filesystem::path& path,
              const std::string& entry) {
  while (size > 0) {
    const long long written = writeSome(fd, data, size);
    if (written < 0) {
      if (errno == EINTR) {
        continue;
      }
      const int code = errno;
      failEntry(ErrorCode::Io, path, entry, std::string("cannot be written: ") + std::strerror(code));
    }
    data += written;
    size -= static_cast<std::size_t>(written);
  }
}

class Extractor {
 public:
  Extractor(const std::filesystem::path& archivePath, zip_t* archive,
            const std::filesystem::path& destination, const ExtractionLimits& limits)
      : archivePath_(archivePath), archive_(archive), destination_(destination), limits_(limits) {}

  void extract(zip_uint64_t index, const ArchiveEntry& entry) {
    const std::filesystem::path target = destination_ / entry.name;
    if (entry.kind == ArchiveEntryKind::Directory) {
      createFolder(target, entry.name);
      return;
    }
    createFolder(target.parent_path(), entry.name);
    writeFile(index, entry, target);
  }

 private:
  // Creates the folder and confirms that, with any links resolved, it is still inside the
  // destination: the names are checked already, but the destination may be a folder the caller
  // did not create fresh.
  void createFolder(const std::filesystem::path& folder, const std::string& entry) {
    std::error_code error;
    std::filesystem::create_directories(folder, error);
    if (error) {
      failEntry(ErrorCode::Io, archivePath_, entry,
                "cannot create folder '" + folder.string() + "': " + error.message());
    }
    const std::filesystem::path resolved = std::filesystem::canonical(folder, error);
    if (error || !isWithin(resolved, destination_)) {
      failEntry(ErrorCode::Parse, archivePath_, entry,
                "resolves outside the extraction folder '" + destination_.string() + "'");
    }
  }

  void writeFile(zip_uint64_t index, const ArchiveEntry& entry,
                 const std::filesystem::path& target) {
    FileDescriptor file(createNewFile(target, hasExecutableBit(archive_, index)));
    if (file.get() < 0) {
      const int code = errno;
      failEntry(ErrorCode::Io, archivePath_, entry.name,
                code == EEXIST ? std::string("appears twice or collides with another entry")
                               : std::string("cannot be created: ") + std::strerror(code));
    }
    zip::Entry stream(zip_fopen_index(archive_, index, 0));
    if (!stream) {
      failEntry(ErrorCode::Parse, archivePath_, entry.name,
                std::string("cannot be opened: ") + zip_strerror(archive_));
    }
    std::array<char, kCopyChunkBytes> buffer{};
    std::uint64_t entryBytes = 0;
    for (;;) {
      const zip_int64_t count = zip_fread(stream.get(), buffer.data(), buffer.size());
      if (count < 0) {
        failEntry(ErrorCode::Parse, archivePath_, entry.name,
                  std::string("cannot be read: ") + zip_file_strerror(stream.get()));
      }
      if (count == 0) {
        break;
      }
      const auto bytes = static_cast<std::uint64_t>(count);
      // Count what inflating really produced: the declared size is only a claim.
      entryBytes += bytes;
      totalBytes_ += bytes;
      if (entryBytes > entry.declaredSize) {
        failEntry(ErrorCode::Parse, archivePath_, entry.name,
                  "inflates to more than its declared " + std::to_string(entry.declaredSize) +
                      " bytes; refusing a possible zip bomb");
      }
      if (totalBytes_ > limits_.maxTotalBytes) {
        failEntry(ErrorCode::Parse, archivePath_, entry.name,
                  "takes the extracted total beyond the limit of " +
                      std::to_string(limits_.maxTotalBytes) + " bytes");
      }
      writeAll(file.get(), buffer.data(), static_cast<std::size_t>(bytes), archivePath_,
               entry.name);
    }
    if (entryBytes != entry.declaredSize) {
      failEntry(ErrorCode::Parse, archivePath_, entry.name,
                "ends after " + std::to_string(entryBytes) + " of its declared " +
                    std::to_string(entry.declaredSize) + " bytes");
    }
    if (file.close() != 0) {
      const int code = errno;
      failEntry(ErrorCode::Io, archivePath_, entry.name,
                std::string("cannot be written: ") + std::strerror(code));
    }
  }

  const std::filesystem::path& archivePath_;
  zip_t* archive_;
  const std::filesystem::path& destination_;
  const ExtractionLimits& limits_;
  std::uint64_t totalBytes_ = 0;
};

}  // namespace

std::vector<ArchiveEntry> listEntries(const std::filesystem::path& archive,
                                      std::uint64_t maxEntries) {
  const zip::Archive handle = openArchive(archive);
  const std::uint64_t count = entryCount(handle.get(), archive, maxEntries);
  std::vector<ArchiveEntry> entries;
  entries.reserve(static_cast<std::size_t>(count));
  for (zip_uint64_t index = 0; index < count; ++index) {
    entries.push_back(describeEntry(handle.get(), index, archive));
  }
  return entries;
}

void extractArchive(const std::filesystem::path& archive, const std::filesystem::path& destination,
                    const ExtractionLimits& limits) {
  std::error_code error;
  const std::filesystem::path root = std::filesystem::canonical(destination, error);
  if (error || !std::filesystem::is_directory(root)) {
    throw Error(ErrorCode::Io, "extraction folder '" + destination.string() +
                                   "' does not exist or is not a folder");
  }
  const zip::Archive handle = openArchive(archive);
  const std::uint64_t count = entryCount(handle.get(), archive, limits.maxEntries);
  std::vector<ArchiveEntry> entries;
  entries.reserve(static_cast<std::size_t>(count));
  for (zip_uint64_t index = 0; index < count; ++index) {
    entries.push_back(describeEntry(handle.get(), index, archive));
  }
  checkBeforeExtraction(archive, entries, limits);

  Extractor extractor(archive, handle.get(), root, limits);
  for (zip_uint64_t index = 0; index < count; ++index) {
    if (isIdenticalRepeat(entries, static_cast<std::size_t>(index))) continue;
    extractor.extract(index, entries[static_cast<std::size_t>(index)]);
  }
}

bool isIdenticalRepeat(const std::vector<ArchiveEntry>& entries, std::size_t position) {
  const ArchiveEntry& e = entries[position];
  for (std::size_t i = 0; i < position; ++i) {
    const ArchiveEntry& earlier = entries[i];
    if (earlier.name == e.name && earlier.kind == e.kind && earlier.declaredSize == e.declaredSize &&
        earlier.crc == e.crc)
      return true;
  }
  return false;
}

}  // namespace flexarm::importer
