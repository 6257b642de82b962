#pragma once
// The checks of the binary itself, run in a child process: it loads (dlopen RTLD_NOW, so every
// library it needs must be there), it exports every function its interface must have (FMI 2.0
// section 2.3: "all functions specified for Model Exchange and/or Co-Simulation are present, even
// if they are only needed for capabilities that the FMU does not support"; the lists are those of
// sections 2.1 and 4.2, and 2.1 and 3.2, fmi2_interfaces.hpp), and it was compiled with the FMI
// 2.0 headers: fmi2GetTypesPlatform() returns "default" and fmi2GetVersion() "2.0" (section 2.1.4).
#include <filesystem>
#include <optional>
#include <string>

#include "tools/check/fmi2_interfaces.hpp"
#include "tools/check/isolation.hpp"
#include "tools/importer/shared_library.hpp"

namespace flexarm::check {

// dlopen of `binary` in the child: the library, or nullopt after an error finding
// "binary-loadable" (section `section` of FMI `standard`) whose message names the binary by
// `shownPath`, its path inside the archive. For FMI 2.0 and 3.0 binaries alike.
std::optional<importer::SharedLibrary> loadBinaryInChild(const std::filesystem::path& binary,
                                                         const std::string& shownPath, const char* section,
                                                         const char* standard, ChildChannel& channel);

// `shownPath` names the binary in findings (its path inside the archive).
void checkBinary(const std::filesystem::path& binary, const std::string& shownPath, Fmi2Interface interface,
                 ChildChannel& channel);

}  // namespace flexarm::check
