#pragma once
// Reading FMU archives (zip files, FMI 2.0 section 2.4) with libzip, defensively: the master
// unpacks files it did not build, so every entry name is checked before anything is written, no
// symbolic link or special file is created, and the bytes actually produced by inflating are
// counted against the entry's declared size and a total limit (a zip bomb declares small sizes and
// inflates to gigabytes).
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace flexarm::importer {

inline constexpr std::uint64_t kDefaultMaxExtractedBytes = std::uint64_t{1} << 30;  // 1 GiB
inline constexpr std::uint64_t kDefaultMaxArchiveEntries = 100000;

struct ExtractionLimits {
  std::uint64_t maxTotalBytes = kDefaultMaxExtractedBytes;  // sum over all entries, as inflated
  std::uint64_t maxEntries = kDefaultMaxArchiveEntries;
};

enum class ArchiveEntryKind { File, Directory, SymbolicLink, Special };

struct ArchiveEntry {
  std::string name;                 // as stored in the archive (libzip decodes it to UTF-8)
  ArchiveEntryKind kind = ArchiveEntryKind::File;
  std::uint64_t declaredSize = 0;   // uncompressed size claimed by the central directory
  std::uint64_t compressedSize = 0;
  bool encrypted = false;
  std::uint32_t crc = 0;            // CRC-32 of the uncompressed data, from the central directory
};

// True when `entry` repeats an earlier entry of `entries` (before index `position`) exactly: the
// same name, kind, size and CRC-32. Such a copy adds nothing (the Reference FMUs 3.0's Roberts.fmu
// carries one), so extraction skips it; a repeated name with other contents stays an error.
bool isIdenticalRepeat(const std::vector<ArchiveEntry>& entries, std::size_t position);

// Every entry of the archive, unsafe ones included, for a checker to judge. Throws
// flexarm::Error(Io) for a missing file and flexarm::Error(Parse) for a file that is not a zip,
// is truncated, or has more than maxEntries entries.
std::vector<ArchiveEntry> listEntries(const std::filesystem::path& archive,
                                      std::uint64_t maxEntries = kDefaultMaxArchiveEntries);

// Extracts every entry into the existing folder `destination`. All names, kinds and declared sizes
// are checked before the first byte is written; inflated bytes are counted while writing. Throws
// flexarm::Error(Parse) naming the archive and the entry for an unsafe name, a symbolic link or
// special file, an encrypted entry, an entry that inflates beyond its declared size, more than
// limits.maxTotalBytes in total or more than limits.maxEntries entries, and for read errors;
// flexarm::Error(Io) when a file cannot be written. Files are created exclusively (never
// overwritten, never through a link). After an error the folder may hold part of the archive:
// extract into a TemporaryFolder so that it is removed either way.
void extractArchive(const std::filesystem::path& archive, const std::filesystem::path& destination,
                    const ExtractionLimits& limits = {});

}  // namespace flexarm::importer
