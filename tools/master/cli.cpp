#include "tools/master/cli.hpp"

#include <optional>

#include "tools/master/cli_commands.hpp"

namespace flexarm::master {
namespace cli_detail {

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
    } else if (name == "--fmi3-schema") {
      check.fmi3SchemaFolder = cursor.valueOf(option);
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

}  // namespace cli_detail

using namespace cli_detail;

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

}  // namespace flexarm::master
