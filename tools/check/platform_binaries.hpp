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

// readEntry(name) returns an archive entry's bytes (at least its header) or throws flexarm::Error.
PlatformSummary checkPlatformBinaries(const md::ModelDescription& description,
                                      const std::vector<importer::ArchiveEntry>& entries,
                                      const std::function<std::string(const std::string&)>& readEntry);

}  // namespace flexarm::check
