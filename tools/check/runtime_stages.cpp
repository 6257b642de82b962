#include "tools/check/runtime_stages.hpp"

#include <algorithm>
#include <cstdio>

#include "tools/check/call_sequence_probes.hpp"
#include "tools/check/model_exchange_drive.hpp"
#include "tools/check/read_independence.hpp"
#include "tools/check/runtime_checks.hpp"
#include "tools/check/state_round_trip.hpp"

namespace flexarm::check {
namespace {

using Clock = std::chrono::steady_clock;

std::string percentOf(double fraction) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.1f %%", 100.0 * fraction);
  return buffer;
}

std::string secondsText(std::chrono::milliseconds duration) {
  return formatTime(static_cast<double>(duration.count()) / 1000.0) + " s";
}

// The rules about how the FMU logs: every child sees the same misbehaviour, so the first is enough.
bool isLoggingRule(const std::string& rule) {
  return rule == "log-category" || rule == "logger-environment" || rule == "instance-name-copied" ||
         rule == "logger-instance-name";
}

void addFindings(CheckReport& report, const std::vector<Finding>& findings) {
  for (const Finding& f : findings) {
    if (isLoggingRule(f.rule) && std::any_of(report.findings.begin(), report.findings.end(),
                                             [&](const Finding& g) { return g.rule == f.rule; }))
      continue;
    appendUnique(report.findings, {f});
  }
}

bool hasRule(const std::vector<Finding>& findings, const std::string& rule, std::optional<Severity> severity = {}) {
  return std::any_of(findings.begin(), findings.end(), [&](const Finding& f) {
    return f.rule == rule && (!severity || f.severity == *severity);
  });
}

std::string budgetText(const StageContext& context) {
  return "the check's time budget of " + secondsText(context.options.budget) + " ran out";
}

// "1001 rows of 2 variables", or how the run ended early.
std::string runSummary(const ChildOutcome& run, const RuntimeTarget& target, const StageContext& context) {
  std::string text = std::to_string(run.rows) + " rows of " + std::to_string(target.recorded.size()) + " variables";
  if (run.outOfBudget()) text += " before " + budgetText(context);
  return text;
}

// The result comparison of one drive, fed row by row while the drive runs.
class DriveComparison {
 public:
  DriveComparison(const RuntimeTarget& target, const CrossCheckInputs& crossCheck, const CheckOptions& options)
      : target_(target), crossCheck_(crossCheck), options_(options) {
    if (!crossCheck.reference) return;
    std::vector<std::string> names;
    for (const VariableRef& v : target.recorded) names.push_back(v.name);
    comparison_.emplace(*crossCheck.reference, names, interpolationOf(target.recorded), options.comparison);
  }

  RowSink sink() {
    if (!comparison_) return {};
    return [this](std::span<const double> row) {
      if (row.size() == target_.recorded.size() + 1) comparison_->add(row);
    };
  }

  // The FMI cross-check comparison of the drive's rows, as findings and the drive's table.
  void conclude(StageContext& context, const ChildOutcome& run, const std::string& drive,
                std::optional<ComparisonResult>& slot) {
    if (!comparison_) return;
    CheckReport& report = context.report;
    if (run.outOfBudget()) {
      report.stages.push_back("result comparison (" + drive + "): not judged: " + budgetText(context) +
                              " before the run ended");
      return;
    }
    ComparisonResult comparison = comparison_->result();
    // validate_result(stop_time=...): a run that stopped early fails whatever its samples say.
    const bool reachedStop = comparison_->rows() > 0 && comparison_->lastTime() >= target_.plan.stopTime;
    const std::string section = std::string(kCrossCheckSection) + "9.2";
    for (const VariableComparison& v : comparison.variables) {
      if (v.passed && reachedStop) continue;
      std::string message = percentOf(v.fraction) + " of " + std::to_string(v.samples) +
                            " samples are outside the band (fails at " +
                            percentOf(options_.comparison.maxOutsideFraction) + ")";
      if (v.firstOutsideTime) message += "; the first at t = " + formatTime(*v.firstOutsideTime);
      if (!reachedStop) message = "the run did not reach the stop time; " + message;
      report.findings.push_back(errorFinding("result-comparison", section,
                                             crossCheck_.referenceName + " '" + v.name + "', " + drive, message));
    }
    if (comparison.variables.empty())
      report.findings.push_back(errorFinding("result-comparison", section, crossCheck_.referenceName + ", " + drive,
                                             "no variable of the reference was compared"));
    if (!reachedStop) comparison.passed = false;
    slot = std::move(comparison);
    report.referenceName = crossCheck_.referenceName;
  }

 private:
  const RuntimeTarget& target_;
  const CrossCheckInputs& crossCheck_;
  const CheckOptions& options_;
  std::optional<StreamingComparison> comparison_;
};

// The wrong-GUID check of one interface and its stage line, from what was seen.
void checkWrongGuid(StageContext& context, const RuntimeTarget& target, fmi2Type type, const char* typeName) {
  const ChildOutcome guid = runStage(context, "guid-refused", "2.1.5", "fmi2Instantiate with a wrong GUID",
                                     [&](ChildChannel& c) { checkGuidRefused(target, c, type); });
  std::string seen;
  if (guid.outOfBudget())
    seen = "not judged: " + budgetText(context);
  else if (guid.failure)
    seen = "the FMU " + *guid.failure + " (see the findings)";
  else if (hasRule(guid.findings, "guid-refused"))
    seen = "returns an instance: not refused";
  else
    seen = "returns NULL";
  context.report.stages.push_back(std::string("wrong GUID: fmi2Instantiate(") + typeName + ") with " + kWrongGuid +
                                  " " + seen + " (child process)");
}

// Clean: the run ended normally (or was stopped after a difference), with no error of its own.
bool clean(const ChildOutcome& o) {
  return (o.finished || o.end == ChildEnd::Stopped) && !o.failure &&
         std::none_of(o.findings.begin(), o.findings.end(), [](const Finding& f) { return f.severity == Severity::Error; });
}

// The read-independence rule (read_independence.hpp): both runs over every readable variable;
// when the FMU refuses one of those reads, or a run fails, both runs again over the recorded
// variables.
void checkReadIndependence(StageContext& context, const RuntimeTarget& target) {
  CheckReport& report = context.report;
  RuntimeTarget everything = target;
  everything.recorded = readableVariables(target.description);
  ReadComparison all(everything.recorded);
  const PairOutcome pair = runChildPair([&](ChildChannel& c) { runWithExtraReads(everything, c); },
                                        [&](ChildChannel& c) { runAfterStepExperiment(everything, c); },
                                        context.limits,
                                        [&](std::span<const double> a, std::span<const double> b) { return all(a, b); });
  context.fmuMessages += pair.first.fmuMessages + pair.second.fmuMessages;
  if (pair.first.outOfBudget() || pair.second.outOfBudget()) {
    context.outOfTime("the read-independence runs");
    report.stages.push_back("read independence: not judged: " + budgetText(context));
    return;
  }
  if (clean(pair.first) && clean(pair.second)) {
    const std::optional<Finding> finding = all.finding(pair);
    if (finding) report.findings.push_back(*finding);
    report.stages.push_back("read independence: the after-step values of all " +
                            std::to_string(everything.recorded.size()) +
                            " variables that are not Strings, with the master's reads before each step, " +
                            (finding ? "differ from" : "are identical to") +
                            " those without (two child processes, compared row by row)");
    return;
  }
  ReadComparison recorded(target.recorded);
  const PairOutcome again = runChildPair([&](ChildChannel& c) { runWithExtraReads(target, c); },
                                         [&](ChildChannel& c) { runAfterStepExperiment(target, c); }, context.limits,
                                         [&](std::span<const double> a, std::span<const double> b) {
                                           return recorded(a, b);
                                         });
  context.fmuMessages += again.first.fmuMessages + again.second.fmuMessages;
  addFindings(report, again.first.findings);
  addFindings(report, again.second.findings);
  if (again.first.outOfBudget() || again.second.outOfBudget()) {
    context.outOfTime("the read-independence runs");
    report.stages.push_back("read independence: not judged: " + budgetText(context));
    return;
  }
  if (again.first.failure)
    report.findings.push_back(errorFinding("call-status", "4.2.4", "the default experiment with extra reads",
                                           "the FMU " + *again.first.failure + " (in " + again.first.lastProgress + ")"));
  const auto ended = [](const ChildOutcome& o) { return (o.finished || o.end == ChildEnd::Stopped) && !o.failure; };
  if (!ended(again.first) || !ended(again.second)) {
    report.stages.push_back("read independence: not compared: a run did not finish");
    return;
  }
  const std::optional<Finding> finding = recorded.finding(again);
  if (finding) report.findings.push_back(*finding);
  report.stages.push_back("read independence: the FMU does not let every variable be read, so over the " +
                          std::to_string(target.recorded.size()) + " recorded variables: the after-step values " +
                          "with the master's reads before each step " + (finding ? "differ from" : "are identical to") +
                          " those without (two child processes, compared row by row)");
}

void runStateRoundTripStage(StageContext& context, const RuntimeTarget& target) {
  CheckReport& report = context.report;
  const md::CoSimulationCapabilities& cs = *target.description.coSimulation;
  if (!cs.canGetAndSetFMUstate) {
    report.stages.push_back("state round trip: skipped: canGetAndSetFMUstate is false");
    return;
  }
  const ExperimentPlan& plan = target.plan;
  const StateWindow window = stateWindow(plan, target.recorded.size());
  const ChildOutcome outcome = runStage(context, "state-round-trip", "2.1.8", "fmi2GetFMUstate/fmi2SetFMUstate",
                                        [&](ChildChannel& c) { checkStateRoundTrip(target, c); });
  const auto isState = [](const Finding& f) { return f.rule == "state-round-trip" || f.rule == "state-serialization"; };
  const bool errors = std::any_of(outcome.findings.begin(), outcome.findings.end(), [&](const Finding& f) {
    return isState(f) && f.severity == Severity::Error;
  }) || outcome.failure.has_value();
  const bool warnings = std::any_of(outcome.findings.begin(), outcome.findings.end(), [&](const Finding& f) {
    return isState(f) && f.severity == Severity::Warning;
  });
  std::string verdict = outcome.outOfBudget() ? ": not judged: " + budgetText(context)
                        : errors              ? ": see the findings"
                        : warnings            ? ": identical within " + formatTime(kStateRestoreTolerance) +
                                         " relative, not bit for bit (see the findings)"
                                              : ": identical rows";
  std::string span = "restored and run again to t = " + formatTime(plan.time(window.last)) + " (" +
                     std::to_string(window.rows) + " rows";
  if (window.last < plan.steps) span += ", as many as a window of " + std::to_string(kMaxKeptStateValues * sizeof(double) >> 20) + " MiB holds";
  report.stages.push_back("state round trip: saved at t = " + formatTime(plan.time(window.middle)) + ", " + span +
                          ")" + (cs.canSerializeFMUstate ? ", also serialised into this and a second instance" : "") +
                          verdict + " (child process)");
}

void runProbeStage(StageContext& context, const RuntimeTarget& target) {
  CheckReport& report = context.report;
  const std::vector<Probe> probes = forbiddenCallProbes(target.description);
  const ProbeResults results = runProbes(target, probes, context.probeLimits);
  context.fmuMessages += results.fmuMessages;
  addFindings(report, results.findings);
  std::string line = "call-sequence probes: " + std::to_string(probes.size()) +
                     " forbidden calls, each on a fresh instance in its own child process: " +
                     std::to_string(results.refused) + " refused with fmi2Error";
  if (!results.notRun.empty()) {
    context.outOfTime("the call-sequence probes");
    line += "; " + std::to_string(results.notRun.size()) + " not run, as " + budgetText(context) + ": ";
    for (std::size_t i = 0; i < results.notRun.size(); ++i) line += (i > 0 ? "; " : "") + results.notRun[i];
  }
  report.stages.push_back(line);
}

}  // namespace

StageContext::StageContext(CheckReport& r, const CheckOptions& o, Clock::time_point start) : report(r), options(o) {
  const Clock::time_point deadline = start + o.budget;
  limits = ChildLimits{o.timeout, deadline, o.budget};
  probeLimits = ChildLimits{o.probeTimeout, deadline, o.budget};
}

bool StageContext::outOfTime(const std::string& part) {
  if (outOfBudgetIn) return true;
  if (Clock::now() < limits.deadline) return false;
  outOfBudgetIn = part;
  return true;
}

ChildOutcome runStage(StageContext& context, const std::string& rule, const std::string& section,
                      const std::string& location, const std::function<void(ChildChannel&)>& body,
                      const RowSink& sink, const char* standard) {
  ChildOutcome outcome;
  if (context.outOfTime(location)) {
    outcome.end = ChildEnd::OutOfBudget;
    outcome.failure = "was not run: " + budgetText(context);
    return outcome;
  }
  outcome = runInChild(body, context.limits, sink);
  context.fmuMessages += outcome.fmuMessages;
  addFindings(context.report, outcome.findings);
  if (outcome.outOfBudget()) {
    context.outOfTime(location);
  } else if (outcome.failure) {
    Finding failure = errorFinding(
        rule, section, location,
        "the FMU " + *outcome.failure + (outcome.lastProgress.empty() ? std::string() : " (in " + outcome.lastProgress + ")"));
    failure.standard = standard;
    context.report.findings.push_back(std::move(failure));
  }
  return outcome;
}

void runCoSimulationStages(StageContext& context, const RuntimeTarget& target, const CrossCheckInputs& crossCheck) {
  CheckReport& report = context.report;
  const ExperimentPlan& plan = target.plan;
  checkWrongGuid(context, target, fmi2CoSimulation, "fmi2CoSimulation");
  if (context.outOfTime("the wrong-GUID check")) return;

  DriveComparison masterComparison(target, crossCheck, context.options);
  const ChildOutcome run = runStage(context, "call-status", "4.2.4", "the default experiment",
                                    [&](ChildChannel& c) { runDefaultExperiment(target, c); }, masterComparison.sink());
  const std::string inputs = target.inputs.bindings.empty()
                                 ? std::string("no inputs")
                                 : std::to_string(target.inputs.bindings.size()) + " input(s) from " +
                                       (crossCheck.inputs ? crossCheck.inputName : std::string("their start values"));
  report.stages.push_back("runtime: " + std::to_string(plan.steps) + " steps of " + formatTime(plan.stepSize) +
                          " s from " + formatTime(plan.startTime) + " to " + formatTime(plan.stopTime) + " s, " +
                          inputs + "; master drive (set the inputs of t_k, read, step): " +
                          runSummary(run, target, context) + " (child process)");
  masterComparison.conclude(context, run, "master drive", report.comparison);
  if (context.outOfTime("the master drive")) return;

  if (hasRule(run.findings, "instantiate")) {
    report.stages.push_back("after-step drive, read independence, state round trip and call-sequence probes: "
                            "skipped: fmi2Instantiate refuses the description's GUID");
    return;
  }
  DriveComparison afterStepComparison(target, crossCheck, context.options);
  const ChildOutcome afterStep =
      runStage(context, "call-status", "4.2.4", "the default experiment in the after-step drive",
               [&](ChildChannel& c) { runAfterStepExperiment(target, c); }, afterStepComparison.sink());
  report.stages.push_back("runtime: after-step drive (set the inputs of t_k, step, read after the step, as FMPy and "
                          "fmusim): " +
                          runSummary(afterStep, target, context) + " (child process)");
  afterStepComparison.conclude(context, afterStep, "after-step drive", report.afterStepComparison);
  if (context.outOfTime("the after-step drive")) return;

  checkReadIndependence(context, target);
  if (context.outOfTime("the read-independence runs")) return;
  runStateRoundTripStage(context, target);
  if (context.outOfTime("the state round trip")) return;
  runProbeStage(context, target);
}

void runModelExchangeStages(StageContext& context, const RuntimeTarget& target, const CrossCheckInputs& crossCheck) {
  CheckReport& report = context.report;
  checkWrongGuid(context, target, fmi2ModelExchange, "fmi2ModelExchange");
  if (context.outOfTime("the wrong-GUID check (Model Exchange)")) return;
  RuntimeTarget drive = target;
  drive.plan.tolerance = modelExchangeTolerance(target.plan);
  DriveComparison comparison(drive, crossCheck, context.options);
  const ChildOutcome run = runStage(context, "call-status", "3.2.4", "the Model Exchange drive",
                                    [&](ChildChannel& c) { runModelExchangeExperiment(drive, c); }, comparison.sink());
  std::string notes;
  for (const std::string& note : run.notes) notes += ", " + note;
  report.stages.push_back("runtime: Model Exchange drive (fmi2ModelExchange, integrated by the checker's CVODE: BDF, "
                          "relative tolerance " + formatTime(*drive.plan.tolerance) + ", read at every communication "
                          "point): " + runSummary(run, drive, context) + notes + " (child process)");
  comparison.conclude(context, run, "Model Exchange drive", report.modelExchangeComparison);
  report.stages.push_back("not checked for Model Exchange: the read-independence rule, the FMU-state round trip and "
                          "the call-sequence probes, which follow the co-simulation calling sequence of section "
                          "4.2.4");
}

void finishRuntime(StageContext& context, bool runtimeRan) {
  CheckReport& report = context.report;
  if (runtimeRan && context.fmuMessages == 0 && !context.outOfBudgetIn)
    report.findings.push_back(infoFinding("instance-name-copied", "2.1.5", "fmi2CallbackLogger",
                                          "not verified: the FMU logged nothing in any run, not even for a refused "
                                          "call, so the name it logs under was never seen"));
  if (context.outOfBudgetIn) {
    report.findings.push_back(infoFinding("check-budget", "", "",
                                          budgetText(context) + " during " + *context.outOfBudgetIn +
                                              "; what had not run by then is not checked (the stages say which; "
                                              "--budget S gives more time)"));
  }
}

}  // namespace flexarm::check
