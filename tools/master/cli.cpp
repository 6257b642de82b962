#include "tools/master/cli.hpp"

#include <charconv>
#include <optional>

#include "common/error.hpp"
#include "tools/master/value.hpp"

namespace flexarm::master {
namespace {

[[noreturn]] void usageError(const std::string& message) {
  throw Error(ErrorCode::InvalidArgument, message);
}

// Splits "--name=value" into its two parts; a plain "--name" gives no value.
struct Option {
  std::string name;
  std::optional<std::string> inlineValue;
};

Option splitOption(const std::string& argument) {
  const std::size_t equals = argument.find('=');
  if (argument.rfind("--", 0) == 0 && equals != std::string::npos) {
    return {argument.substr(0, equals), argument.substr(equals + 1)};
  }
  return {argument, std::nullopt};
}

class ArgumentCursor {
 public:
  ArgumentCursor(const std::vector<std::string>& arguments, std::size_t first, std::string command)
      : arguments_(arguments), next_(first), command_(std::move(command)) {}

  bool done() const { return next_ >= arguments_.size(); }
  const std::string& take() { return arguments_[next_++]; }

  std::string valueOf(const Option& option) {
    if (option.inlineValue) {
      return *option.inlineValue;
    }
    if (done()) {
      usageError(option.name + " needs a value (see 'flexarm " + command_ + " --help')");
    }
    return take();
  }

  [[noreturn]] void unknown(const std::string& argument) const {
    usageError("unknown option '" + argument + "' for 'flexarm " + command_ + "' (see 'flexarm " +
               command_ + " --help')");
  }

  const std::string& command() const { return command_; }

 private:
  const std::vector<std::string>& arguments_;
  std::size_t next_;
  std::string command_;
};

// The argument loop of a command with one operand (`what`, as in "takes one system file"): the
// operand, "--" and --help are handled here, every other option goes to takeOption(option), which
// returns false for one it does not know. False when --help was asked for.
template <class TakeOption>
bool walkArguments(ArgumentCursor& cursor, const std::string& what,
                   std::optional<std::filesystem::path>& operand, TakeOption&& takeOption) {
  bool optionsEnded = false;
  while (!cursor.done()) {
    const std::string& argument = cursor.take();
    if (optionsEnded || argument.empty() || argument.front() != '-' || argument == "-") {
      if (operand) {
        usageError("'flexarm " + cursor.command() + "' takes one " + what + "; '" + argument +
                   "' is one too many (see 'flexarm " + cursor.command() + " --help')");
      }
      operand = argument;
      continue;
    }
    const Option option = splitOption(argument);
    if (option.name == "--help" || option.name == "-h") {
      return false;
    }
    if (option.name == "--") {
      optionsEnded = true;
    } else if (!takeOption(option)) {
      cursor.unknown(argument);
    }
  }
  return true;
}

double number(const std::string& option, const std::string& text) {
  try {
    return std::get<double>(parseValue(md::VariableType::Real, text));
  } catch (const Error& error) {
    usageError(option + ": " + error.what());
  }
}

double positiveNumber(const std::string& option, const std::string& text) {
  const double value = number(option, text);
  if (!(value > 0.0)) {
    usageError(option + ": '" + text + "' must be positive");
  }
  return value;
}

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

template <class Integer>
Integer wholeNumber(const std::string& option, const std::string& text, Integer lowest) {
  Integer value{};
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size() || value < lowest)
    usageError(option + ": '" + text + "' is not a whole number >= " + std::to_string(lowest));
  return value;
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

Command parseInfo(ArgumentCursor& cursor) {
  std::optional<std::filesystem::path> fmu;
  bool optionsEnded = false;
  while (!cursor.done()) {
    const std::string& argument = cursor.take();
    if (!optionsEnded && argument == "--") {
      optionsEnded = true;
    } else if (!optionsEnded && (argument == "--help" || argument == "-h")) {
      return HelpCommand{infoUsage()};
    } else if (!optionsEnded && !argument.empty() && argument.front() == '-') {
      cursor.unknown(argument);
    } else if (fmu) {
      usageError("'flexarm info' takes one FMU; '" + argument +
                 "' is one too many (see 'flexarm info --help')");
    } else {
      fmu = argument;
    }
  }
  if (!fmu) {
    usageError("'flexarm info' needs an FMU file (see 'flexarm info --help')");
  }
  return InfoCommand{*fmu};
}

double fraction(const std::string& option, const std::string& text) {
  const double value = number(option, text);
  if (!(value > 0.0 && value <= 1.0)) {
    usageError(option + ": '" + text + "' must be a fraction in (0, 1]");
  }
  return value;
}

Command parseCheck(ArgumentCursor& cursor) {
  CheckCommand check;
  std::optional<std::filesystem::path> fmu;
  const bool help = !walkArguments(cursor, "FMU", fmu, [&](const Option& option) {
    const std::string& name = option.name;
    if (name == "--strict") {
      if (option.inlineValue) usageError("--strict takes no value (see 'flexarm check --help')");
      check.strict = true;
    } else if (name == "--schema") {
      check.schemaFolder = cursor.valueOf(option);
    } else if (name == "--reference") {
      check.referenceFile = cursor.valueOf(option);
    } else if (name == "--input") {
      check.inputFile = cursor.valueOf(option);
    } else if (name == "--options") {
      check.optionsFile = cursor.valueOf(option);
    } else if (name == "--tolerance") {
      check.tolerance = positiveNumber(name, cursor.valueOf(option));
    } else if (name == "--max-outside") {
      check.maxOutsideFraction = fraction(name, cursor.valueOf(option));
    } else if (name == "--timeout") {
      check.timeoutSeconds = positiveNumber(name, cursor.valueOf(option));
    } else if (name == "--probe-timeout") {
      check.probeTimeoutSeconds = positiveNumber(name, cursor.valueOf(option));
    } else if (name == "--budget") {
      check.budgetSeconds = positiveNumber(name, cursor.valueOf(option));
    } else {
      return false;
    }
    return true;
  });
  if (help) {
    return HelpCommand{checkUsage()};
  }
  if (!fmu) {
    usageError("'flexarm check' needs an FMU file (see 'flexarm check --help')");
  }
  check.fmu = *fmu;
  return check;
}

Command parsePack(ArgumentCursor& cursor) {
  PackCommand pack;
  std::optional<std::filesystem::path> system;
  const bool help = !walkArguments(cursor, "system file", system, [&](const Option& option) {
    if (option.name != "--output" && option.name != "-o") {
      return false;
    }
    pack.output = cursor.valueOf(option);
    return true;
  });
  if (help) {
    return HelpCommand{packUsage()};
  }
  if (!system) {
    usageError("'flexarm pack' needs a system file (see 'flexarm pack --help')");
  }
  pack.system = *system;
  return pack;
}

}  // namespace

Command parseCommandLine(const std::vector<std::string>& arguments) {
  if (arguments.empty()) {
    usageError("missing command; try 'flexarm --help'");
  }
  const std::string& command = arguments.front();
  if (command == "--help" || command == "-h" || command == "help") {
    if (command == "help" && arguments.size() > 1) {
      if (arguments[1] == "run") {
        return HelpCommand{runUsage()};
      }
      if (arguments[1] == "info") {
        return HelpCommand{infoUsage()};
      }
      if (arguments[1] == "check") {
        return HelpCommand{checkUsage()};
      }
      if (arguments[1] == "sweep") {
        return HelpCommand{sweepUsage()};
      }
      if (arguments[1] == "pack") {
        return HelpCommand{packUsage()};
      }
      usageError("no help for unknown command '" + arguments[1] + "'; try 'flexarm --help'");
    }
    return HelpCommand{mainUsage()};
  }
  if (command == "--version") {
    return VersionCommand{};
  }
  ArgumentCursor cursor(arguments, 1, command);
  if (command == "run") {
    return parseRun(cursor);
  }
  if (command == "info") {
    return parseInfo(cursor);
  }
  if (command == "check") {
    return parseCheck(cursor);
  }
  if (command == "sweep") {
    return parseSweep(cursor);
  }
  if (command == "pack") {
    return parsePack(cursor);
  }
  if (!command.empty() && command.front() == '-') {
    usageError("unknown option '" + command + "' for 'flexarm' (see 'flexarm --help')");
  }
  usageError("unknown command '" + command +
             "'; the commands are run, sweep, report, pack, info and check (see 'flexarm --help')");
}

const std::string& mainUsage() {
  static const std::string text =
      "usage: flexarm <command> [arguments]\n"
      "  The flexarm co-simulation master: runs systems of FMI 2.0 co-simulation FMUs described\n"
      "  by SSP 1.0 system structure files (.ssd) or packages (.ssp).\n"
      "commands:\n"
      "  run SYSTEM.ssd [options]   run a system and write its results as CSV\n"
      "  sweep SYSTEM.ssd [options] run a study: many cases of a system, a CSV row per case\n"
      "  pack SYSTEM.ssd [-o F.ssp] write the system and its FMUs and .ssv files as one .ssp\n"
      "  report [--out DIR]         the model beside the seeds' figures: an HTML page of figures\n"
      "  info FMU                   describe an FMU: model, capabilities, variables\n"
      "  check FMU [options]        check an FMI 2.0 FMU against the standard\n"
      "  help [COMMAND]             this text, or the help of a command\n"
      "options:\n"
      "  --help, -h                 this text\n"
      "  --version                  the program's version and the commit it was built from\n"
      "Each command takes --help. Exit status 0 on success, 1 on error (one line on stderr),\n"
      "130 when a run is interrupted with Ctrl-C; 'check' exits with 1 when it finds an error.\n";
  return text;
}

const std::string& runUsage() {
  static const std::string text =
      "usage: flexarm run SYSTEM.ssd [options]\n"
      "       flexarm run SYSTEM.ssp [options]\n"
      "  Runs the system at fixed communication steps t_k = t0 + k h and writes a CSV with a\n"
      "  row per output interval: time, then component.variable columns (SI values). An .ssp\n"
      "  package (see 'flexarm pack') is unpacked into a temporary folder and its\n"
      "  SystemStructure.ssd run.\n"
      "options:\n"
      "  --start S                  start time (default: the .ssd's DefaultExperiment, else 0)\n"
      "  --stop S                   stop time (default: the .ssd's DefaultExperiment, else 1)\n"
      "  --step H                   base communication step (default: the .ssd's flexarm\n"
      "                             annotation, else 1e-3)\n"
      "  --algorithm A              gauss-seidel or jacobi (default: the .ssd's flexarm\n"
      "                             annotation, else gauss-seidel)\n"
      "  --parameters FILE.ssv      set the values of an SSP parameter set whose names are\n"
      "                             C.V, after the .ssd's bindings (repeatable, in order)\n"
      "  --set C.V=X                set parameter or unconnected input V of component C to X\n"
      "                             after the bindings and --parameters (repeatable)\n"
      "  --step-multiple C=M        component C steps every M base steps (repeatable)\n"
      "  --output FILE, -o FILE     the CSV file (default: SYSTEM.csv in this folder)\n"
      "  --record LIST              the variables to record, as C.V,C.V,... (default: every\n"
      "                             connected variable and every output)\n"
      "  --output-interval S        a row every S seconds, a multiple of the step (default: H)\n"
      "  --no-output                write no CSV (the summary and the move's figures remain)\n"
      "  --tolerance T              relative tolerance handed to the FMUs' solvers\n"
      "  --no-loop-solving          refuse algebraic loops instead of solving them\n"
      "  --verbose, -v              print the plan (orders, loops, steps) and the FMUs' messages\n"
      "  --quiet, -q                no progress bar, no summary\n"
      "  --help, -h                 this text\n";
  return text;
}

const std::string& infoUsage() {
  static const std::string text =
      "usage: flexarm info FMU\n"
      "  Prints what to know before importing an FMI 2.0 co-simulation FMU: model name, FMI\n"
      "  version, GUID, generation tool, capability flags, default experiment and a table of\n"
      "  its variables (name, type, causality, variability, start, unit, description).\n"
      "options:\n"
      "  --help, -h                 this text\n";
  return text;
}

const std::string& checkUsage() {
  static const std::string text =
      "usage: flexarm check FMU [options]\n"
      "  Checks any FMI 2.0 FMU (co-simulation, Model Exchange or both) against the standard and\n"
      "  prints every finding as\n"
      "  'severity [rule, FMI 2.0 section] location: message', then a summary line:\n"
      "  archive      entry names, links, modelDescription.xml, binaries/linux64/<id>.so (2.3)\n"
      "  platforms    every binaries/<platform>/ folder: a known platform (win64, linux64,\n"
      "               aarch64-linux, ...) with its <id>.dll/.so present and an ELF or PE header\n"
      "               for its machine; the host's own binary is loaded by the next stages\n"
      "  description  fmiVersion, XML schema, the semantic rules of section 2.2\n"
      "  binary       it loads and exports every function of its interfaces; version \"2.0\",\n"
      "               platform \"default\"\n"
      "  runtime      wrong GUID refused, instance name copied, the calling sequence over the\n"
      "               default experiment in two drives (the master's: set, read, step; the\n"
      "               after-step drive of FMPy and fmusim: set, step, read), reading changes\n"
      "               nothing the FMU computes, Discard through the status getters, FMU-state\n"
      "               round trip, forbidden calls (2.1, 4.2); a Model Exchange FMU is run by the\n"
      "               checker's CVODE with its events (3.2); every call into the FMU runs in a\n"
      "               child process, so a crash or a hang is a finding\n"
      "  comparison   with --reference: the FMI cross-check rule (FMPy's validate_result), for\n"
      "               every drive\n"
      "An error breaks a \"must\" of the standard; a warning is allowed by the standard but\n"
      "worth knowing (each message says why it is only a warning).\n"
      "options:\n"
      "  --schema DIR               folder with fmi2ModelDescription.xsd; without it the first\n"
      "                             of FLEXARM_FMI2_SCHEMA_DIR (environment), the build's folder,\n"
      "                             <prefix>/share/flexarm/fmi2-schema next to the program,\n"
      "                             /usr/local/share/flexarm/fmi2-schema and\n"
      "                             /usr/share/flexarm/fmi2-schema that holds it (the report's\n"
      "                             first line names it; without any, no XSD validation)\n"
      "  --strict                   warnings count as errors (exit status 1)\n"
      "  --reference REF.csv        compare the run with this <Model>_ref.csv\n"
      "  --input IN.csv             input signals (default: <Model>_in.csv next to the reference;\n"
      "                             without one, inputs keep their start values)\n"
      "  --options REF.opt          StartTime, StopTime, StepSize, RelTol of the run (default:\n"
      "                             <Model>_ref.opt next to the reference, else the\n"
      "                             DefaultExperiment)\n"
      "  --tolerance F              band half-width as a fraction of the reference's range\n"
      "                             (default 0.1)\n"
      "  --max-outside F            a variable fails with this fraction of its samples outside the\n"
      "                             band (default 0.1)\n"
      "  --timeout S                seconds a call into the FMU may take before it counts as\n"
      "                             hanging (default 60)\n"
      "  --probe-timeout S          the same for the forbidden calls of the probes (default 5)\n"
      "  --budget S                 seconds the whole check may take; what has not run by then\n"
      "                             is named and not checked (default 600)\n"
      "  --help, -h                 this text\n"
      "Exit status 0 when no finding is an error (with --strict: no error and no warning),\n"
      "1 otherwise.\n";
  return text;
}

const std::string& sweepUsage() {
  static const std::string text =
      "usage: flexarm sweep SYSTEM.ssd [options]\n"
      "       flexarm sweep --merge OUT.csv SHARD.csv...\n"
      "  Runs a study: one case of the system per set of parameter values, and writes one CSV row\n"
      "  per case (index, the case's values, its metrics, its status and, if it failed, why), in\n"
      "  case order. A failed case is a row, never the end of the study.\n"
      "cases (combined as a product):\n"
      "  --vary C.V=A:STEP:B        A, A+STEP, ..., B (repeatable; the grid is the product)\n"
      "  --vary C.V=V1,V2,...       these values\n"
      "  --sample C.V=DIST          uniform(a,b), normal(m,s) or lognormal(m,s) (repeatable)\n"
      "  --cases N --seed S         N Monte Carlo draws; a case's draw depends only on S and its index\n"
      "  --cases-file FILE.csv      one row per case, a column per C.V\n"
      "results:\n"
      "  --metric [NAME=]EXPR       final(C.V), min(C.V), max(C.V), mean(C.V,T0,T1), ptp(C.V),\n"
      "                             value(C.V) (a parameter or calculated parameter after\n"
      "                             initialisation), or a move metric of the system: rise,\n"
      "                             settling, overshoot, finalError, residualVibration, peakTorque,\n"
      "                             controlEnergy (repeatable; default: the move metrics, else\n"
      "                             the final value of every output; with --no-simulation every\n"
      "                             calculated parameter)\n"
      "  --no-simulation            instantiate, initialise and read the metrics: no steps\n"
      "  --output FILE, -o FILE     the study's CSV (default: SYSTEM_sweep.csv in this folder)\n"
      "  --per-case-results DIR     also each case's time series, DIR/case_<index>.csv\n"
      "  --resume                   continue the study in FILE: run only the cases it lacks\n"
      "workers:\n"
      "  --jobs N, -j N, -jN        N worker threads (default: the number of cores)\n"
      "  --isolate                  workers are processes: a case that crashes or hangs its worker\n"
      "                             is a failed row, and the worker is replaced (FMUs that can\n"
      "                             be instantiated only once per process always run so)\n"
      "  --case-timeout S           with --isolate: a case running longer fails\n"
      "  --shard I/N                run slice I (0 <= I < N) of the study's cases (cluster job arrays)\n"
      "  --merge OUT.csv SHARD...   join the shards of one study into the file one run writes\n"
      "and every option of 'flexarm run' but --output (see 'flexarm run --help'). Under mpirun,\n"
      "a build with FLEXARM_WITH_MPI spreads the cases over the ranks; rank 0 writes the CSV.\n";
  return text;
}

const std::string& packUsage() {
  static const std::string text =
      "usage: flexarm pack SYSTEM.ssd [-o SYSTEM.ssp]\n"
      "  Writes the system as one SSP 1.0 package (a zip): SystemStructure.ssd, the .ssd with\n"
      "  every component source rewritten to resources/<file name> and every parameter binding's\n"
      "  .ssv source likewise, then the FMUs and .ssv files under resources/ (clashing names get\n"
      "  _2, _3, ...). Everything else of the .ssd is kept. The same inputs give the same bytes.\n"
      "  'flexarm run SYSTEM.ssp' runs it.\n"
      "options:\n"
      "  --output FILE, -o FILE     the package, named *.ssp (default: SYSTEM.ssp in this\n"
      "                             folder); never one of the files it packs\n"
      "  --help, -h                 this text\n";
  return text;
}

}  // namespace flexarm::master
