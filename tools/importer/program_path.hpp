#pragma once
// The running program's own file (/proc/self/exe, or GetModuleFileNameW on Windows): the
// report's plotting script and the checker's installed schemas sit beside it.
#include <filesystem>
#include <optional>

namespace flexarm::importer {

// The program's path, or nothing when the system does not say.
std::optional<std::filesystem::path> runningProgramPath();

}  // namespace flexarm::importer
