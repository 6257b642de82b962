#pragma once
// The checks of an FMI 3.0 binary itself, run in a child process: it loads (dlopen RTLD_NOW), it
// exports every function of fmi3Functions.h (FMI 3.0 section 2.5: "The FMU must implement all API
// functions declared in fmi3Functions.h, even if they are only needed for interface types or
// optional capabilities that the FMU does not support"), and fmi3GetVersion() returns "3.0"
// (section 2.2.5).
#include <filesystem>
#include <string>
#include <vector>

#include "tools/check/isolation.hpp"

namespace flexarm::check {

// The 75 functions fmi3Functions.h of FMI 3.0.2 declares, in its order.
const std::vector<std::string>& fmi3ApiFunctionNames();

// `shownPath` names the binary in findings (its path inside the archive).
void checkFmi3Binary(const std::filesystem::path& binary, const std::string& shownPath, ChildChannel& channel);

}  // namespace flexarm::check
