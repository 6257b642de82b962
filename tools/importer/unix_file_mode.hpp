#pragma once
// The Unix st_mode bits a zip's external attributes carry in their upper 16 bits when the entry
// was made on Unix (ZIP_OPSYS_UNIX). They are the zip format's values, not the host's: spelled out
// here so that Windows, whose <sys/stat.h> has no symbolic links, reads them alike.
#include <cstdint>

namespace flexarm::importer::unix_mode {

inline constexpr std::uint32_t kTypeMask = 0170000;
inline constexpr std::uint32_t kSymbolicLink = 0120000;
inline constexpr std::uint32_t kRegularFile = 0100000;
inline constexpr std::uint32_t kDirectory = 0040000;
inline constexpr std::uint32_t kAnyExecute = 0111;

}  // namespace flexarm::importer::unix_mode
