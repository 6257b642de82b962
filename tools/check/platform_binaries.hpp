#pragma once
// The platform folders of an FMU (FMI 2.0 section 2.3: binaries/<platform>/<id><suffix>, one
// archive may carry several platforms), as `flexarm check` sees them:
//   platform-folder          a folder under binaries/ that neither FMI 2.0 nor the FMI 3.0
//                            platform tuples it refers to name (a warning: importers ignore it)
//   platform-binary-missing  a declared platform (binaries/<platform>/ has entries) without the
//                            binary of a declared interface: an importer there cannot load it
//   platform-binary-format   a binary whose header is not its folder's: an ELF, PE or Mach-O file
//                            for the folder's machine (x86-64 for linux64 and win64, AArch64 for
//                            aarch64-linux, ...)
// The binary of this program's own platform is loaded and run by the later stages; the others
// are checked here from their headers, the most a foreign binary can be checked without running it.
#include <functional>
#include <string>
#include <vector>

#include "modelDescription/model_description.hpp"
#include "tools/check/finding.hpp"
#include "tools/importer/archive.hpp"
#include "tools/importer/platform.hpp"

namespace flexarm::check {

// Every folder directly under binaries/ that holds an entry, sorted, without repeats.
std::vector<std::string> declaredPlatforms(const std::vector<importer::ArchiveEntry>& entries);

// Empty when `header` (a file's first bytes) is a binary of `platform`; else what it is instead.
std::string binaryFormatMismatch(const importer::PlatformFolder& platform, const std::string& header);

struct PlatformSummary {
  std::vector<Finding> findings;
  std::string stage;  // "platforms: aarch64-linux (ELF header checked), linux64 (this program's, ...), ..."
};

// What differs between the versions: the folder names, this program's folder, the section.
struct PlatformConvention {
  const importer::PlatformFolder* (*find)(std::string_view name);
  std::string_view hostFolder;
  const char* section;        // "2.3"
  const char* standard;       // "2.0"
  const char* knownFolders;   // the names the "platform-folder" warning lists
};
extern const PlatformConvention kFmi2Platforms;  // FMI 2.0 section 2.3 (and the tuples it refers to)
extern const PlatformConvention kFmi3Platforms;  // FMI 3.0 section 2.5.1.4.1

// The binaries of every declared platform for these model identifiers (one per interface).
PlatformSummary checkPlatformBinaries(const std::vector<std::string>& modelIdentifiers,
                                      const std::vector<importer::ArchiveEntry>& entries,
                                      const std::function<std::string(const std::string&)>& readEntry,
                                      const PlatformConvention& convention);

// readEntry(name) returns an archive entry's bytes (at least its header) or throws flexarm::Error.
PlatformSummary checkPlatformBinaries(const md::ModelDescription& description,
                                      const std::vector<importer::ArchiveEntry>& entries,
                                      const std::function<std::string(const std::string&)>& readEntry);

}  // namespace flexarm::check
