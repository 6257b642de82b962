#pragma once
// `flexarm run` as a library call: load the system (an .ssd, or an .ssp package), resolve the
// settings (command line over the .ssd over the built-in defaults), initialise, step to the stop
// time, record to CSV, report.
//
// Start values, in the order they are set: the .ssd's parameter bindings, then each --parameters
// .ssv file in the order given (its names qualified, component.variable), then each --set; a
// later value of a variable wins.
//
// Defaults: start and stop from the .ssd's DefaultExperiment, the base step and the algorithm from
// its flexarm annotation (flexarm_annotations.hpp); otherwise 0 s, 1 s, 1e-3 s and Gauss-Seidel.
// Output: every output interval (a whole number p of base steps; default every step) a row is
// written at t_k for k % p == 0, and always at the stop time.
#include <atomic>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "tools/importer/fmi2_logger.hpp"
#include "tools/master/algorithm.hpp"
#include "tools/master/master.hpp"
#include "tools/master/propagation.hpp"
#include "tools/metrics/response_metrics.hpp"

namespace flexarm::master {

struct RunOptions {
  std::filesystem::path systemFile;
  std::optional<double> startTime;
  std::optional<double> stopTime;
  std::optional<double> stepSize;
  std::optional<Algorithm> algorithm;
  std::optional<double> tolerance;
  std::vector<std::filesystem::path> parameterFiles;       // --parameters FILE.ssv, in order
  std::vector<std::string> assignments;                    // "component.variable=value"
  std::vector<std::pair<std::string, int>> stepMultiples;  // (component, m)
  std::optional<std::filesystem::path> outputFile;         // default: <.ssd stem>.csv
  std::optional<std::string> record;                       // "a.x,b.y"
  std::optional<double> outputInterval;
  bool writeOutput = true;  // false: no CSV at all (--no-output); the move's figures are still measured
  bool loopSolving = true;
};

struct RunHooks {
  importer::LogSink fmuLog;                                            // empty: FMU messages are dropped
  std::function<void(const std::string&)> info;              // the plan, for --verbose
  std::function<void(double fraction, double time)> progress;  // after every base step
  // Checked before every base step; when set the run stops there, terminates and frees.
  const std::atomic<bool>* interrupt = nullptr;
};

struct ComponentReport {
  std::string name;
  std::string modelName;
  std::filesystem::path fmuFile;
  int stepMultiple = 1;
  double stepSize = 0.0;
};

struct RunReport {
  std::string systemName;
  std::filesystem::path systemFile;
  double startTime = 0.0;
  double stopTime = 0.0;
  double stepSize = 0.0;
  double reachedTime = 0.0;  // the stop time, or where an interrupt stopped the run
  Algorithm algorithm = Algorithm::GaussSeidel;
  long steps = 0;      // base steps done
  long stepCount = 0;  // base steps planned
  double wallSeconds = 0.0;
  double setupSeconds = 0.0;  // of wallSeconds: loading the system and initialising the FMUs
  std::vector<ComponentReport> components;
  std::filesystem::path outputFile;
  long rows = 0;
  std::size_t columns = 0;  // recorded variables, without the time column
  bool interrupted = false;
  // The component that ended the simulation before the stop time (fmi2Terminated), if any.
  std::optional<std::string> endedBy;
  bool endedAfterStep = false;  // FMI 3.0 terminateSimulation: after the step, not by discarding it
  std::size_t loops = 0;  // algebraic loops in the system
  LoopStatistics loopStatistics;
  std::size_t fmuWarnings = 0;  // messages the FMUs logged with fmi2Warning
  std::optional<MoveMetrics> metrics;  // when the .ssd declares a move (org.flexarm.metrics)
};

// The master's settings for these options: the command line over the .ssd's DefaultExperiment and
// flexarm annotations over the defaults (0 s to 1 s, 1e-3 s, Gauss-Seidel); the assignments in order.
MasterSettings resolveSettings(const RunOptions& options, const LoadedSystem& system);
// The base steps between output rows: --output-interval, else the .ssd's, else 1. Throws
// flexarm::Error(InvalidArgument) when it is not a whole multiple of the step.
long outputEvery(const RunOptions& options, const LoadedSystem& system, double stepSize);

// Throws flexarm::Error with one readable line for every problem; a failed step's message ends
// with where the rows so far are ("; out.csv holds 501 rows up to t = 0.5 s").
RunReport runSystem(const RunOptions& options, const RunHooks& hooks = {});

// The master's assignments (MasterSettings::assignments) of the options: every parameter of the
// --parameters files in order, then every --set; the bindings are the system's own. Reads the
// files on every call (a study calls it once and appends each case's assignments). Throws
// flexarm::Error naming the file or the --set argument.
std::vector<Assignment> runAssignments(const RunOptions& options, const LoadedSystem& system);

}  // namespace flexarm::master
