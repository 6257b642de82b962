#pragma once
// The running program's own file (/proc/self/exe, or GetModuleFileNameW on Windows), and where the
// files it ships with sit relative to it: the FMUs, the scenarios, the cross-check sets and the
// report's plotting script. The install tree mirrors the build tree below one data folder, so one
// rule finds them in both and nothing is looked up through the source tree:
//
//   build tree   build/tools/flexarm         data folder build/               (build/fmus/, ...)
//   installed    <prefix>/bin/flexarm        data folder <prefix>/share/flexarm
//
// and below the data folder: fmus/<id>.fmu, scenarios/ (whose .ssd files name ../fmus/<id>.fmu),
// crosscheck/<Model>/ and tools/plot_report.py. A program is installed when the folder above its
// own holds share/flexarm (cmake --install, or the Debian package's /usr/bin and /usr/share).
#include <filesystem>
#include <optional>

namespace flexarm::importer {

// The program's path, or nothing when the system does not say.
std::optional<std::filesystem::path> runningProgramPath();

struct ProgramData {
  std::filesystem::path folder;  // holds fmus/, scenarios/, crosscheck/, tools/plot_report.py
  bool installed = false;        // an installed program: folder is <prefix>/share/flexarm
};

// The data folder of a program at `program` (its file, not its folder).
ProgramData programData(const std::filesystem::path& program);

// The data folder of the running program; when the system does not name the program, the
// folder above the current one (as if the program were in the current folder).
ProgramData runningProgramData();

}  // namespace flexarm::importer
