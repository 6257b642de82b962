// flexarm: the co-simulation master. Subcommands `run` (a system of FMI 2.0 co-simulation FMUs
// described by an SSP 1.0 .ssd, or packaged with its files as an .ssp), `pack` (an .ssd and its
// files written as one .ssp), `info` (an FMU's description) and `check` (the FMI 2.0
// compliance check of any co-simulation FMU); see tools/master/cli.hpp for the command line,
// tools/master/master.hpp for the semantics of a run and tools/check/check_fmu.hpp for the check.
//
// Output channels: results go to the CSV file, the summary and --verbose's plan to stdout, the
// progress bar (on a terminal only) to stderr; an error is exactly one line on stderr,
// "flexarm: <message>", with exit status 1; an interrupted run exits with 130. `check` prints its
// report on stdout and exits with 1 when a finding is an error.
#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <exception>
#include <iostream>
#include <string>
#include <variant>
#include <vector>

#include "common/build_version.hpp"
#include "common/error.hpp"
#include "tools/check/check_fmu.hpp"
#include "tools/check/termination_guard.hpp"
#include "tools/importer/fmu_package.hpp"
#include "tools/master/cli.hpp"
#if defined(FLEXARM_WITH_REPORT)
#include "tools/report/report_command.hpp"
#endif
#include "tools/sweep/sweep_command.hpp"
#include "tools/master/fmu_info.hpp"
#include "tools/master/interrupt.hpp"
#include "tools/master/pack.hpp"
#include "tools/master/progress_bar.hpp"
#include "tools/master/run.hpp"
#include "tools/master/run_summary.hpp"

namespace {

using namespace flexarm::master;
namespace importer = flexarm::importer;
namespace ssp = flexarm::ssp;
namespace importer = flexarm::importer;

constexpr int kExitInterrupted = 130;  // 128 + SIGINT, as shells report it

// One line, whatever the message holds (an FMU's log line may contain line breaks).
std::string oneLine(std::string text) {
  for (char& c : text) {
    if (c == '\n' || c == '\r') {
      c = ' ';
    }
  }
  return text;
}

int runCommand(const RunCommand& command) {
  const bool showProgress = !command.quiet && ProgressBar::isTerminal(stderr);
  ProgressBar progress(stderr, showProgress);
  RunHooks hooks;
  if (command.verbose) {
    hooks.fmuLog = [&progress](const importer::LogMessage& message) {
      progress.clear();
      std::fprintf(stderr, "%s\n", oneLine(importer::formatLogLine(message)).c_str());
    };
    hooks.info = [](const std::string& line) { std::printf("%s\n", line.c_str()); };
  }
  if (showProgress) {
    hooks.progress = [&progress](double fraction, double time) { progress.update(fraction, time); };
  }
  const InterruptGuard guard;
  hooks.interrupt = &InterruptGuard::flag();
  RunReport report;
  try {
    report = runSystem(command.options, hooks);
  } catch (...) {
    progress.clear();
    throw;
  }
  progress.clear();
  if (!command.quiet) {
    std::fputs(formatRunSummary(report).c_str(), stdout);
  }
  if (report.interrupted) {
    std::fflush(stdout);
    std::fprintf(stderr, "flexarm: interrupted at t = %.10g s; %s holds %ld rows\n",
                 report.reachedTime, report.outputFile.string().c_str(), report.rows);
    return kExitInterrupted;
  }
  return 0;
}

int infoCommand(const InfoCommand& command) {
  // Opening the package checks what a run would check (archive, description, binary).
  const importer::FmuPackage package(command.fmu);
  std::fputs(formatFmuInfo(package.description()).c_str(), stdout);
  return 0;
}

int packCommand(const PackCommand& command) {
  const std::filesystem::path output =
      command.output.value_or(std::filesystem::path(command.system.stem().string() + ".ssp"));
  const PackReport report = packSystem(command.system, output);
  std::printf("wrote %s: %s and %zu file(s) under resources/\n", report.output.string().c_str(),
              report.entries.front().name.c_str(), report.entries.size() - 1);
  return 0;
}

int checkCommand(const CheckCommand& command) {
  flexarm::check::CheckOptions options;
  options.schemaFolder = command.schemaFolder;
  options.fmi3SchemaFolder = command.fmi3SchemaFolder;
  options.referenceFile = command.referenceFile;
  options.inputFile = command.inputFile;
  options.optionsFile = command.optionsFile;
  options.strict = command.strict;
  if (command.tolerance) options.comparison.bandFraction = *command.tolerance;
  if (command.maxOutsideFraction) options.comparison.maxOutsideFraction = *command.maxOutsideFraction;
  const auto milliseconds = [](double seconds) {
    return std::chrono::milliseconds(static_cast<long long>(std::min(seconds, 1e9) * 1000.0));
  };
  if (command.timeoutSeconds) options.timeout = milliseconds(*command.timeoutSeconds);
  if (command.probeTimeoutSeconds) options.probeTimeout = milliseconds(*command.probeTimeoutSeconds);
  if (command.budgetSeconds) options.budget = milliseconds(*command.budgetSeconds);
  flexarm::check::CheckReport report;
  try {
    report = flexarm::check::checkFmu(command.fmu, options);
  } catch (const flexarm::check::CheckInterrupted& interrupted) {
    // Everything is cleaned up; end by the signal, as the program would have without the check's
    // guard (the shell sees 128 + its number).
    std::fflush(stdout);
    std::fprintf(stderr, "flexarm: %s\n", interrupted.what());
    std::signal(interrupted.signalNumber(), SIG_DFL);
    std::raise(interrupted.signalNumber());
    return 128 + interrupted.signalNumber();
  }
  std::fputs(flexarm::check::formatCheckReport(report).c_str(), stdout);
  return report.passed() ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const std::vector<std::string> arguments(argv + 1, argv + argc);
    // `report` parses its own options (tools/report/report_command.hpp): the master's command
    // line does not depend on the report built on it.
    if (!arguments.empty() && arguments.front() == "report") {
#if defined(FLEXARM_WITH_REPORT)
      return flexarm::report::runReportCommand({arguments.begin() + 1, arguments.end()});
#else
      throw flexarm::Error(flexarm::ErrorCode::Unsupported,
                           "report: not part of this build of the master (the win64 and ARM builds leave it out); "
                           "run `flexarm report` on Linux");
#endif
    }
    const Command command = parseCommandLine(arguments);
    if (const auto* help = std::get_if<HelpCommand>(&command)) {
      std::fputs(help->text.c_str(), stdout);
      return 0;
    }
    if (std::holds_alternative<VersionCommand>(command)) {
      std::printf("flexarm %s\n", flexarm::buildVersion());
      return 0;
    }
    if (const auto* run = std::get_if<RunCommand>(&command)) {
      return runCommand(*run);
    }
    if (const auto* check = std::get_if<CheckCommand>(&command)) {
      return checkCommand(*check);
    }
    if (const auto* pack = std::get_if<PackCommand>(&command)) {
      return packCommand(*pack);
    }
    if (const auto* sweep = std::get_if<SweepCommand>(&command)) {
      return flexarm::sweep::runSweepCommand(*sweep);
    }
    return infoCommand(std::get<InfoCommand>(command));
  } catch (const std::exception& error) {
    std::fflush(stdout);
    std::fprintf(stderr, "flexarm: %s\n", oneLine(error.what()).c_str());
    return 1;
  } catch (...) {
    std::fprintf(stderr, "flexarm: unexpected failure\n");
    return 1;
  }
}
