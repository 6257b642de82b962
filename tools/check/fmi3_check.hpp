#pragma once
// `flexarm check` on an FMI 3.0 FMU (fmiVersion "3.0"), the stages of check_fmu.hpp with the FMI
// 3.0.2 rules, every finding citing an FMI 3.0 section:
//   schema       the FMI 3.0 XSD (fmi3ModelDescription.xsd: --fmi3-schema, FLEXARM_FMI3_SCHEMA_DIR,
//                the build's, the installed copy; schema_location.hpp)
//   archive      the entry rules of archive_rules.hpp (section 2.5: the same ZIP rules) and
//                "binary-present" for the host's platform tuple (binaries/x86_64-linux/<id>.so)
//   description  the XSD, the parse, the semantic rules of md::checkFmi3Rules (section 2.4, 4.4)
//   platforms    every binaries/<tuple>/ folder, its binaries' headers (platform_binaries.hpp,
//                section 2.5.1.4.1)
//   binary       for each interface's binary: it loads, exports the 75 functions of
//                fmi3Functions.h, fmi3GetVersion() is "3.0" (fmi3_binary_checks.hpp)
//   runtime      co-simulation: fmi3_runtime.hpp (two drives, read independence, state round
//                trip, forbidden calls); Model Exchange: fmi3_model_exchange_drive.hpp; Scheduled
//                Execution is checked up to its binary (a stage line says so).
#include <chrono>
#include <string>
#include <vector>

#include "tools/check/check_fmu.hpp"
#include "tools/importer/archive.hpp"

namespace flexarm::check {

// Continues checkFmu once the archive has been listed and modelDescription.xml read from it.
void checkFmi3Fmu(const std::filesystem::path& fmu, const std::string& xml,
                  const std::vector<importer::ArchiveEntry>& entries, bool safeArchive, const CheckOptions& options,
                  std::chrono::steady_clock::time_point start, CheckReport& report);

}  // namespace flexarm::check
