// The command lines of `flexarm run` and `flexarm sweep`, which share the options of a run.
#include <charconv>
#include <optional>

#include "tools/master/cli_commands.hpp"

namespace flexarm::master::cli_detail {
namespace {

std::pair<std::string, int> stepMultiple(const std::string& text) {
  const std::size_t equals = text.rfind('=');
  const std::string prefix = "--step-multiple '" + text + "': ";
  if (equals == std::string::npos || equals == 0) {
    usageError(prefix + "expected component=m");
  }
  const std::string digits = text.substr(equals + 1);
  int multiple = 0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), multiple);
  if (digits.empty() || error != std::errc() || end != digits.data() + digits.size() ||
      multiple < 1) {
    usageError(prefix + "'" + digits + "' is not a whole number >= 1");
  }
  return {text.substr(0, equals), multiple};
}

// The options of a run, shared by `run` and `sweep`; false when `option` is not one of them.
bool takeRunOption(ArgumentCursor& cursor, const Option& option, RunOptions& o) {
  const std::string& name = option.name;
  const bool flag = !option.inlineValue;
  if (flag && name == "--no-loop-solving") {
    o.loopSolving = false;
  } else if (flag && name == "--no-output") {
    o.writeOutput = false;
  } else if (name == "--start") {
    o.startTime = number(name, cursor.valueOf(option));
  } else if (name == "--stop") {
    o.stopTime = number(name, cursor.valueOf(option));
  } else if (name == "--step") {
    o.stepSize = positiveNumber(name, cursor.valueOf(option));
  } else if (name == "--output-interval") {
    o.outputInterval = positiveNumber(name, cursor.valueOf(option));
  } else if (name == "--tolerance") {
    o.tolerance = positiveNumber(name, cursor.valueOf(option));
  } else if (name == "--algorithm") {
    try {
      o.algorithm = algorithmFromString(cursor.valueOf(option));
    } catch (const Error& error) {
      usageError(std::string("--algorithm: ") + error.what());
    }
  } else if (name == "--set") {
    o.assignments.push_back(cursor.valueOf(option));
  } else if (name == "--parameters") {
    o.parameterFiles.emplace_back(cursor.valueOf(option));
  } else if (name == "--step-multiple") {
    o.stepMultiples.push_back(stepMultiple(cursor.valueOf(option)));
  } else if (name == "--record") {
    o.record = cursor.valueOf(option);
  } else {
    return false;
  }
  return true;
}

}  // namespace

Command parseRun(ArgumentCursor& cursor) {
  RunCommand run;
  RunOptions& o = run.options;
  std::optional<std::filesystem::path> system;
  const bool help = !walkArguments(cursor, "system file", system, [&](const Option& option) {
    const std::string& name = option.name;
    const bool flag = !option.inlineValue;
    if (flag && (name == "--verbose" || name == "-v")) {
      run.verbose = true;
    } else if (flag && (name == "--quiet" || name == "-q")) {
      run.quiet = true;
    } else if (name == "--output" || name == "-o") {
      o.outputFile = cursor.valueOf(option);
    } else {
      return takeRunOption(cursor, option, o);
    }
    return true;
  });
  if (help) {
    return HelpCommand{runUsage()};
  }
  if (!system) {
    usageError("'flexarm run' needs a system file (see 'flexarm run --help')");
  }
  if (run.verbose && run.quiet) {
    usageError("--verbose and --quiet contradict each other");
  }
  if (!o.writeOutput && (o.outputFile || o.record)) {
    usageError("--no-output writes no file: it goes with neither --output nor --record");
  }
  o.systemFile = *system;
  return run;
}

Command parseSweep(ArgumentCursor& cursor) {
  SweepCommand sweep;
  std::optional<std::filesystem::path> system;
  std::vector<std::string> positional;
  bool optionsEnded = false;
  while (!cursor.done()) {
    const std::string& argument = cursor.take();
    if (optionsEnded || argument.empty() || argument.front() != '-' || argument == "-") {
      positional.push_back(argument);
      continue;
    }
    const Option option = splitOption(argument);
    const std::string& name = option.name;
    const bool flag = !option.inlineValue;
    if (name == "--help" || name == "-h") {
      return HelpCommand{sweepUsage()};
    } else if (name == "--") {
      optionsEnded = true;
    } else if (flag && (name == "--verbose" || name == "-v")) {
      sweep.verbose = true;
    } else if (flag && (name == "--quiet" || name == "-q")) {
      sweep.quiet = true;
    } else if (flag && name == "--no-simulation") {
      sweep.noSimulation = true;
    } else if (flag && name == "--isolate") {
      sweep.isolate = true;
    } else if (flag && name == "--resume") {
      sweep.resume = true;
    } else if (name == "--vary") {
      sweep.vary.push_back(cursor.valueOf(option));
    } else if (name == "--sample") {
      sweep.samples.push_back(cursor.valueOf(option));
    } else if (name == "--cases") {
      sweep.cases = wholeNumber<long>(name, cursor.valueOf(option), 1);
    } else if (name == "--seed") {
      sweep.seed = wholeNumber<std::uint64_t>(name, cursor.valueOf(option), 0);
    } else if (name == "--cases-file") {
      sweep.casesFile = cursor.valueOf(option);
    } else if (name == "--metric") {
      sweep.metrics.push_back(cursor.valueOf(option));
    } else if (name == "--output" || name == "-o") {
      sweep.output = cursor.valueOf(option);
    } else if (name == "--per-case-results") {
      sweep.perCaseResults = cursor.valueOf(option);
    } else if (name == "--jobs" || name == "-j") {
      sweep.jobs = wholeNumber<int>(name, cursor.valueOf(option), 1);
    } else if (name.size() > 2 && name.compare(0, 2, "-j") == 0 && name[2] >= '0' && name[2] <= '9') {
      sweep.jobs = wholeNumber<int>("-j", name.substr(2), 1);  // -j4, as make takes it
    } else if (name == "--case-timeout") {
      sweep.caseTimeout = positiveNumber(name, cursor.valueOf(option));
    } else if (name == "--shard") {
      const std::string text = cursor.valueOf(option);
      const std::size_t slash = text.find('/');
      if (slash == std::string::npos) usageError("--shard '" + text + "': expected i/N, 0 <= i < N");
      const long n = wholeNumber<long>("--shard", text.substr(slash + 1), 1);
      const long i = wholeNumber<long>("--shard", text.substr(0, slash), 0);
      if (i >= n) usageError("--shard '" + text + "': the slice i must be below N (0 <= i < N)");
      sweep.shard = std::pair{i, n};
    } else if (name == "--merge") {
      sweep.mergeOutput = cursor.valueOf(option);
    } else if (!takeRunOption(cursor, option, sweep.run)) {
      cursor.unknown(argument);
    }
  }
  if (sweep.verbose && sweep.quiet) usageError("--verbose and --quiet contradict each other");
  if (sweep.mergeOutput) {
    if (positional.empty()) usageError("--merge OUT.csv needs the shard files to merge (see 'flexarm sweep --help')");
    for (const std::string& p : positional) sweep.mergeShards.emplace_back(p);
    return sweep;
  }
  if (positional.empty()) usageError("'flexarm sweep' needs a system file (see 'flexarm sweep --help')");
  if (positional.size() > 1)
    usageError("'flexarm sweep' takes one system file; '" + positional[1] + "' is one too many (see 'flexarm sweep --help')");
  if (!sweep.samples.empty() && !sweep.cases)
    usageError("--sample needs --cases N (the number of Monte Carlo draws)");
  if (sweep.cases && sweep.samples.empty()) usageError("--cases N goes with --sample");
  if (sweep.caseTimeout && !sweep.isolate) usageError("--case-timeout goes with --isolate (threads cannot be stopped)");
  if (sweep.run.outputFile) usageError("in a sweep, -o names the study's CSV (--per-case-results DIR keeps each case's)");
  sweep.run.systemFile = positional.front();
  return sweep;
}

}  // namespace flexarm::master::cli_detail
