#include "tools/master/run.hpp"

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>

#include "common/error.hpp"
#include "tools/master/assignment.hpp"
#include "tools/master/component_order.hpp"
#include "tools/master/csv_writer.hpp"
#include "tools/master/loaded_system.hpp"
#include "tools/master/master.hpp"
#include "tools/master/recorder.hpp"
#include "tools/ssp/ssv_reader.hpp"
#include "common/number_text.hpp"

namespace flexarm::master {

MasterSettings resolveSettings(const RunOptions& options, const LoadedSystem& system) {
  MasterSettings settings;
  const auto& experiment = system.structure.defaultExperiment;
  settings.startTime =
      options.startTime.value_or(experiment ? experiment->startTime.value_or(0.0) : 0.0);
  settings.stopTime =
      options.stopTime.value_or(experiment ? experiment->stopTime.value_or(1.0) : 1.0);
  settings.stepSize = options.stepSize.value_or(system.annotations.stepSize.value_or(1e-3));
  settings.algorithm =
      options.algorithm.value_or(system.annotations.algorithm.value_or(Algorithm::GaussSeidel));
  settings.tolerance = options.tolerance;
  settings.stepMultiples = options.stepMultiples;
  settings.loopSolving = options.loopSolving;
  settings.assignments = runAssignments(options, system);
  return settings;
}

// A row every output interval: --output-interval, else the .ssd's annotation, else every step.
long outputEvery(const RunOptions& options, const LoadedSystem& system, double stepSize) {
  const std::optional<double> chosen =
      options.outputInterval ? options.outputInterval : system.annotations.outputInterval;
  if (!chosen) {
    return 1;
  }
  const double interval = *chosen;
  const double multiple = std::round(interval / stepSize);
  if (!std::isfinite(interval) || multiple < 1.0 ||
      std::abs(multiple * stepSize - interval) > 1e-9 * interval) {
    throw Error(ErrorCode::InvalidArgument, std::string(options.outputInterval ? "--output-interval " : "the output interval ") + secondsText(interval) +
                                                " is not a whole multiple of the base step " +
                                                secondsText(stepSize));
  }
  return static_cast<long>(multiple);
}

namespace {

void describePlan(const Master& master, const Recorder& recorder, const CsvWriter* csv,
                  long every, const RunHooks& hooks) {
  if (!hooks.info) {
    return;
  }
  const LoadedSystem& system = master.system();
  const MasterSettings& settings = master.settings();
  hooks.info("system '" + system.structure.systemName + "' from " + system.file.string() + ": " + std::to_string(system.components.size()) +
             " components, " + std::to_string(system.links.size()) + " connections");
  for (std::size_t c = 0; c < system.components.size(); ++c) {
    const SystemComponent& component = system.components[c];
    hooks.info("  component " + component.name + ": " + component.description().modelName +
               " from " + component.package->fmuFile().string() + ", step " +
               secondsText(master.stepMultiples()[c] * settings.stepSize) + " (multiple " +
               std::to_string(master.stepMultiples()[c]) + ")");
  }
  for (const ssp::Connection& connection : system.systemConnections) {
    hooks.info("  not run (a connector of the system itself): " + toString(connection));
  }
  hooks.info("time: " + secondsText(settings.startTime) + " to " + secondsText(settings.stopTime) +
             ", base step " + secondsText(settings.stepSize) + ", " +
             std::to_string(master.stepCount()) + " steps");
  hooks.info("propagation order: " + master.portGraph().describeOrder());
  hooks.info(master.portGraph().hasLoops()
                 ? "algebraic loops are solved by fixed-point iteration at every point"
                 : "algebraic loops: none");
  if (settings.algorithm == Algorithm::GaussSeidel) {
    hooks.info("algorithm gauss-seidel, component order: " +
               describeComponentOrder(system, master.gaussSeidelOrder()));
  } else {
    hooks.info("algorithm jacobi: every due component steps with the inputs of t_k");
  }
  if (csv == nullptr) {
    hooks.info("no output file (--no-output)");
    return;
  }
  hooks.info("recording " + std::to_string(recorder.variables().size()) + " variables to " +
             csv->file().string() + " every " + std::to_string(every) + " steps");
}

importer::LogSink countingSink(importer::LogSink inner, std::shared_ptr<std::size_t> warnings) {
  return [inner = std::move(inner), warnings = std::move(warnings)](const importer::LogMessage& message) {
    if (message.status == fmi2Warning) {
      ++*warnings;
    }
    if (inner) {
      inner(message);
    }
  };
}

}  // namespace

std::vector<Assignment> runAssignments(const RunOptions& options, const LoadedSystem& system) {
  std::vector<Assignment> assignments;
  for (const std::filesystem::path& file : options.parameterFiles) {
    for (const ssp::ParameterValue& parameter : ssp::readParameterSetFile(file).values) {
      assignments.push_back(parameterAssignment(system, parameter, file));
    }
  }
  for (const std::string& text : options.assignments) {
    assignments.push_back(parseAssignment(system, text));
  }
  return assignments;
}

RunReport runSystem(const RunOptions& options, const RunHooks& hooks) {
  const auto wallStart = std::chrono::steady_clock::now();
  const LoadedSystem system = loadSystem(options.systemFile);
  MasterSettings settings = resolveSettings(options, system);
  const auto warnings = std::make_shared<std::size_t>(0);
  settings.fmuLog = countingSink(hooks.fmuLog, warnings);
  Master master(system, std::move(settings));
  const long every = outputEvery(options, system, master.settings().stepSize);
  const Recorder recorder(system, options.record ? parseRecordList(system, *options.record)
                                                 : defaultRecordedVariables(system));
  std::filesystem::path outputFile =
      options.writeOutput ? options.outputFile.value_or(std::filesystem::path(options.systemFile.stem().string() + ".csv"))
                          : std::filesystem::path();
  std::optional<CsvWriter> csv;
  if (options.writeOutput) csv.emplace(outputFile, recorder.columnNames());
  describePlan(master, recorder, csv ? &*csv : nullptr, every, hooks);

  RunReport report;
  report.systemName = system.structure.systemName;
  report.systemFile = options.systemFile;
  report.startTime = master.settings().startTime;
  report.stopTime = master.settings().stopTime;
  report.stepSize = master.settings().stepSize;
  report.algorithm = master.settings().algorithm;
  report.stepCount = master.stepCount();
  report.outputFile = outputFile;
  report.columns = recorder.variables().size();
  for (const PropagationGroup& group : master.portGraph().groups()) {
    report.loops += group.isLoop ? 1 : 0;
  }
  for (std::size_t c = 0; c < system.components.size(); ++c) {
    const SystemComponent& component = system.components[c];
    report.components.push_back({component.name, component.description().modelName,
                                 component.package->fmuFile(), master.stepMultiples()[c],
                                 master.stepMultiples()[c] * report.stepSize});
  }

  // The move's series, sampled at every base step, when the system declares one (one batched
  // read per component, into reused storage).
  std::optional<Recorder> moveRecorder;
  std::vector<Value> moveValues;
  ResponseSeries series;
  if (system.annotations.move) {
    const MoveAnnotation& m = *system.annotations.move;
    moveRecorder.emplace(system, std::vector<VariableRef>{system.resolve(m.hubAngle), system.resolve(m.endPoint),
                                                          system.resolve(m.torque)});
    const std::size_t expected = static_cast<std::size_t>(master.stepCount()) + 1;
    for (auto* v : {&series.time, &series.hubAngle, &series.endPoint, &series.torque}) v->reserve(expected);
  }
  auto sampleMove = [&](double t) {
    if (!moveRecorder) return;
    moveRecorder->read(master, moveValues);
    const auto real = [](const Value& v) { return std::holds_alternative<double>(v) ? std::get<double>(v) : 0.0; };
    series.time.push_back(t);
    series.hubAngle.push_back(real(moveValues[0]));
    series.endPoint.push_back(real(moveValues[1]));
    series.torque.push_back(real(moveValues[2]));
  };
  master.initialize();
  report.setupSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
  double lastRowTime = master.currentTime();
  std::vector<Value> row;  // reused for every row
  if (csv) {
    recorder.read(master, row);
    csv->writeRow(lastRowTime, row);
  }
  sampleMove(lastRowTime);
  try {
    while (!master.finished()) {
      if (hooks.interrupt != nullptr && hooks.interrupt->load()) {
        report.interrupted = true;
        break;
      }
      master.advance();
      if (master.endedBy()) {
        // Ended at t_k, where the last step started: its row closes the file.
        if (csv && lastRowTime != master.currentTime()) {
          lastRowTime = master.currentTime();
          recorder.read(master, row);
          csv->writeRow(lastRowTime, row);
        }
        break;
      }
      const long k = master.currentStep();
      sampleMove(master.currentTime());  // every base step: the figures do not depend on the rows
      if (k % every == 0 || master.finished()) {
        lastRowTime = master.currentTime();
        if (csv) {
          recorder.read(master, row);
          csv->writeRow(lastRowTime, row);
        }
      }
      if (hooks.progress) {
        hooks.progress(static_cast<double>(k) / static_cast<double>(master.stepCount()),
                       master.currentTime());
      }
    }
  } catch (const StepFailure& failure) {
    if (!csv) throw Error(failure.code(), failure.what());
    csv->flush();
    throw Error(failure.code(), std::string(failure.what()) + "; " + csv->file().string() +
                                    " holds " + std::to_string(csv->rows()) + " rows up to t = " +
                                    secondsText(lastRowTime));
  }
  if (csv) csv->flush();
  master.terminate();
  report.steps = master.currentStep();
  report.reachedTime = master.currentTime();
  if (master.endedBy()) {
    report.endedBy = master.endedBy()->component;
    report.endedAfterStep = master.endedBy()->afterStep;
  }
  report.rows = csv ? csv->rows() : 0;
  report.loopStatistics = master.loopStatistics();
  report.fmuWarnings = *warnings;
  if (moveRecorder && !report.interrupted) {
    const MoveAnnotation& m = *system.annotations.move;
    report.metrics = measureMove(series, {m.startAngle, m.targetAngle, m.moveStart, m.settlingBand, m.vibrationFrom});
  }
  report.wallSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
  return report;
}

}  // namespace flexarm::master
