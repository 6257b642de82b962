#pragma once
// The command line of `flexarm`, parsed into a command without running anything:
//   flexarm [--help | --version]
//   flexarm run SYSTEM.ssd [options]      (runUsage())
//   flexarm info FMU                      (infoUsage())
//   flexarm check FMU [options]           (checkUsage())
//   flexarm pack SYSTEM.ssd [-o OUT.ssp]  (packUsage())
//   flexarm sweep SYSTEM.ssd [options]    (sweepUsage()); flexarm sweep --merge OUT SHARD...
// Options take their value as the next argument or after '=' (--stop 3, --stop=3); "--" ends the
// options. Unknown options, missing or extra arguments and bad numbers throw
// flexarm::Error(InvalidArgument) with one line that says what is wrong and where to look.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "tools/master/run.hpp"

namespace flexarm::master {

struct HelpCommand {
  std::string text;
};

struct VersionCommand {};

struct RunCommand {
  RunOptions options;
  bool verbose = false;
  bool quiet = false;
};

struct InfoCommand {
  std::filesystem::path fmu;
};

// `flexarm check`: the options as given; tools/check/check_fmu.hpp says what they mean (the
// master's library does not depend on the checker's).
struct CheckCommand {
  std::filesystem::path fmu;
  std::optional<std::filesystem::path> schemaFolder;
  std::optional<std::filesystem::path> fmi3SchemaFolder;
  std::optional<std::filesystem::path> referenceFile;
  std::optional<std::filesystem::path> inputFile;
  std::optional<std::filesystem::path> optionsFile;
  std::optional<double> tolerance;           // band half-width as a fraction of the reference's range
  std::optional<double> maxOutsideFraction;  // a variable fails with this fraction of samples outside
  std::optional<double> timeoutSeconds;      // a call into the FMU that does not return for this long hangs
  std::optional<double> probeTimeoutSeconds; // the same for a call-sequence probe
  std::optional<double> budgetSeconds;       // the whole check
  bool strict = false;                       // --strict: warnings count as errors
};

// `flexarm pack`: an .ssd and what it references written as one .ssp (pack.hpp).
struct PackCommand {
  std::filesystem::path system;
  std::optional<std::filesystem::path> output;  // default: <.ssd stem>.ssp in this folder
};

// `flexarm sweep`: the options as given; tools/sweep/ interprets them (the master's library does
// not depend on the studies built on it).
struct SweepCommand {
  RunOptions run;                      // the system and the options of `flexarm run`
  std::vector<std::string> vary;       // "C.V=start:step:stop" or "C.V=v1,v2,..."
  std::vector<std::string> samples;    // "C.V=uniform(a,b)", "normal(m,s)", "lognormal(m,s)"
  std::optional<long> cases;           // --cases N: Monte Carlo draws
  std::optional<std::uint64_t> seed;   // --seed S
  std::optional<std::filesystem::path> casesFile;
  std::vector<std::string> metrics;    // "NAME=EXPR"
  bool noSimulation = false;
  std::optional<std::filesystem::path> output;          // the study's CSV
  std::optional<std::filesystem::path> perCaseResults;  // a folder for each case's time series
  std::optional<int> jobs;             // -j N
  bool isolate = false;                // workers are processes
  std::optional<double> caseTimeout;   // seconds, with --isolate
  bool resume = false;
  std::optional<std::pair<long, long>> shard;  // --shard i/N: slice i (0 <= i < N) of N
  std::optional<std::filesystem::path> mergeOutput;  // --merge OUT SHARD...
  std::vector<std::filesystem::path> mergeShards;
  bool verbose = false;
  bool quiet = false;
};

using Command = std::variant<HelpCommand, VersionCommand, RunCommand, InfoCommand, CheckCommand,
                             SweepCommand, PackCommand>;

// `arguments` without the program name.
Command parseCommandLine(const std::vector<std::string>& arguments);

const std::string& mainUsage();
const std::string& runUsage();
const std::string& infoUsage();
const std::string& checkUsage();
const std::string& sweepUsage();
const std::string& packUsage();

}  // namespace flexarm::master
