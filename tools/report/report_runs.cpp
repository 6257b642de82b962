#include "tools/report/report_runs.hpp"

#include "common/number_text.hpp"
#include "tools/master/loaded_system.hpp"
#include "tools/sweep/study.hpp"
#include "tools/sweep/sweep_command.hpp"

namespace flexarm::report {
namespace {

// A path as a reader would type it: relative to the working folder when it lies below it.
std::string shown(const std::filesystem::path& path) {
  std::error_code error;
  const std::filesystem::path relative = std::filesystem::relative(path, std::filesystem::current_path(), error);
  if (!error && !relative.empty() && relative.begin()->string() != "..") return relative.string();
  return path.string();
}

// Arguments with spaces, parentheses or quotes go in single quotes, as a shell needs them.
std::string quoted(const std::string& argument) {
  if (argument.find_first_of(" ()'\"*;&|<>$") == std::string::npos) return argument;
  std::string out = "'";
  for (const char c : argument) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string runOptionsText(const master::RunOptions& options) {
  std::string text;
  if (options.startTime) text += " --start " + shortestNumber(*options.startTime);
  if (options.stopTime) text += " --stop " + shortestNumber(*options.stopTime);
  if (options.stepSize) text += " --step " + shortestNumber(*options.stepSize);
  for (const std::string& a : options.assignments) text += " --set " + quoted(a);
  if (options.record) text += " --record " + quoted(*options.record);
  if (options.outputInterval) text += " --output-interval " + shortestNumber(*options.outputInterval);
  return text;
}

}  // namespace

std::string commandLine(const master::SweepCommand& sweep) {
  std::string text = "flexarm sweep " + shown(sweep.run.systemFile);
  if (sweep.noSimulation) text += " --no-simulation";
  for (const std::string& v : sweep.vary) text += " --vary " + quoted(v);
  text += runOptionsText(sweep.run);
  for (const std::string& m : sweep.metrics) text += " --metric " + quoted(m);
  if (sweep.output) text += " -o " + shown(*sweep.output);
  return text;
}

std::string commandLine(const master::RunOptions& options) {
  std::string text = "flexarm run " + shown(options.systemFile) + runOptionsText(options);
  if (options.outputFile) text += " -o " + shown(*options.outputFile);
  return text;
}

StudyResult runSweep(const ReportContext& context, master::SweepCommand sweep, const std::string& file) {
  sweep.output = context.data(file);
  sweep.jobs = context.jobs;
  sweep.quiet = true;
  const master::LoadedSystem system = master::loadSystem(sweep.run.systemFile);
  sweep::StudySpec spec = sweep::studySpecOf(sweep, system);
  sweep::StudyHooks hooks;
  hooks.workers = sweep::caseWorkers(sweep, system, spec);
  sweep::runStudy(system, spec, hooks);
  return {commandLine(sweep), readCsv(*sweep.output)};
}

RunResult runScenario(const ReportContext& context, master::RunOptions options, const std::string& file) {
  options.outputFile = context.data(file);
  RunResult result;
  result.report = master::runSystem(options);
  result.command = commandLine(options);
  result.table = readCsv(*options.outputFile);
  return result;
}

}  // namespace flexarm::report
