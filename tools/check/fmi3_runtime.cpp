#include "tools/check/fmi3_runtime.hpp"

#include <algorithm>
#include <cmath>

#include "common/number_text.hpp"
#include "tools/check/fmi3_model_exchange_drive.hpp"
#include "tools/check/model_exchange_drive.hpp"
#include "tools/check/row_difference.hpp"
#include "tools/importer/shared_library.hpp"

namespace flexarm::check {
namespace fmi3_runtime {

bool hasErrorOf(const std::vector<Finding>& findings, const std::string& rule) {
  return std::any_of(findings.begin(), findings.end(),
                     [&](const Finding& f) { return f.rule == rule && f.severity == Severity::Error; });
}

std::string budgetLine(const StageContext& context) {
  return "not judged: the check's time budget of " +
         formatTime(static_cast<double>(context.options.budget.count()) / 1000.0) + " s ran out";
}

// The wrong-token instantiation, in a child.
void checkTokenRefused(const Fmi3Target& target, ChildChannel& channel) {
  const importer::SharedLibrary library(target.binary);
  const importer::Fmi3Functions f = importer::resolveFmi3Functions(library);
  Fmi3Session session(f, target, channel);
  channel.progress("fmi3InstantiateCoSimulation with a wrong instantiationToken");
  Fmi3Log log;
  fmi3Instance instance = f.instantiateCoSimulation(
      kFmi3CheckInstanceName, kWrongInstantiationToken,
      target.resourcePath.empty() ? nullptr : target.resourcePath.c_str(), fmi3False, fmi3False, fmi3False, fmi3False,
      nullptr, 0, &log, nullptr, nullptr);
  if (instance != nullptr) {
    channel.finding(inFmi3(warningFinding(
        "token-refused", "2.4.1", "fmi3InstantiateCoSimulation",
        std::string("returned an instance for the instantiationToken ") + kWrongInstantiationToken +
            ", though the description's is " + target.description.instantiationToken +
            " (a warning: the token \"may be used by the FMU to check that the XML file is compatible with the "
            "implementation\", so an FMU that does not check it is allowed, but it runs with any description)")));
    channel.progress("fmi3FreeInstance");
    f.freeInstance(instance);
  }
}

// The rows of one run of the state round trip: kept whole for the window (bounded by the plan).
using KeptRuns = std::vector<std::vector<double>>;

// Runs from k = first to `last` reading the outputs after every step; false when a call failed.
bool runWindow(Fmi3Session& session, const Fmi3Target& target, long first, long last, KeptRuns* keep,
               const std::function<void(const std::vector<double>&)>& compare) {
  std::vector<double> row;
  for (long k = first; k < last; ++k) {
    if (!session.setInputs() || !session.step(k, false)) return false;
    if (!session.readRow(target.plan.time(k + 1), target.outputs, row)) return false;
    if (keep != nullptr) keep->push_back(row);
    if (compare) compare(row);
  }
  return true;
}

// The largest relative difference of `repeat` against `first` (row_difference.hpp's measure, as
// the FMI 2.0 round trip uses); 0 when identical bit for bit; infinite for another number of rows.
double repeatDifference(const KeptRuns& first, const KeptRuns& repeat, const std::vector<VariableRef>& columns) {
  if (first.size() != repeat.size()) return INFINITY;
  RelativeDifference d(columns);
  for (const auto& row : first) d.observeFirst(row);
  for (std::size_t r = 0; r < first.size(); ++r) d.compare(first[r], repeat[r]);
  return d.identical() ? 0.0 : std::max(d.largest(), 1e-300);  // different bits, equal values: not 0
}

void judgeRepeat(ChildChannel& channel, const std::string& what, double difference) {
  if (difference == 0.0) return;
  const std::string size = std::isinf(difference) ? std::string("a different number of rows or a NaN")
                                                  : "a largest relative difference of " + shortestNumber(difference);
  if (difference <= 1e-6) {
    channel.finding(inFmi3(warningFinding(
        "state-round-trip", "2.2.7.4", what,
        "repeats the first run to within " + shortestNumber(difference) +
            " relative, not bit for bit (a warning: a variable-step solver restarted at the restored state "
            "continues within its tolerance; --strict asks for bit for bit)")));
  } else {
    channel.finding(inFmi3(errorFinding("state-round-trip", "2.2.7.4", what,
                                        "differs from the first run: " + size +
                                            "; fmi3SetFMUState must restore the state that fmi3GetFMUState saved")));
  }
}

void checkStateRoundTrip(const Fmi3Target& target, long middle, long last, ChildChannel& channel) {
  const importer::SharedLibrary library(target.binary);
  const importer::Fmi3Functions f = importer::resolveFmi3Functions(library);
  Fmi3Session session(f, target, channel);
  if (!session.instantiate(target.description.instantiationToken, false) || !session.initialise()) return;
  if (!runWindow(session, target, 0, middle, nullptr, {})) return;
  fmi3FMUState state = nullptr;
  channel.progress("fmi3GetFMUState");
  if (!session.check(f.getFMUState(session.instance(), &state), "fmi3GetFMUState")) return;
  const std::vector<VariableRef> columns = fmi3ColumnNames(target.outputs);
  KeptRuns first, again;
  if (!runWindow(session, target, middle, last, &first, {})) return;
  channel.progress("fmi3SetFMUState");
  if (!session.check(f.setFMUState(session.instance(), state), "fmi3SetFMUState")) return;
  if (!runWindow(session, target, middle, last, &again, {})) return;
  judgeRepeat(channel, "fmi3SetFMUState, run again from the saved point", repeatDifference(first, again, columns));
  if (target.description.coSimulation->canSerializeFMUState) {
    size_t size = 0;
    channel.progress("fmi3SerializedFMUStateSize");
    if (!session.check(f.serializedFMUStateSize(session.instance(), state, &size), "fmi3SerializedFMUStateSize"))
      return;
    std::vector<fmi3Byte> bytes(size);
    channel.progress("fmi3SerializeFMUState");
    if (!session.check(f.serializeFMUState(session.instance(), state, bytes.data(), bytes.size()),
                       "fmi3SerializeFMUState"))
      return;
    fmi3FMUState restored = nullptr;
    channel.progress("fmi3DeserializeFMUState");
    if (!session.check(f.deserializeFMUState(session.instance(), bytes.data(), bytes.size(), &restored),
                       "fmi3DeserializeFMUState"))
      return;
    KeptRuns serialised;
    channel.progress("fmi3SetFMUState");
    if (session.check(f.setFMUState(session.instance(), restored), "fmi3SetFMUState (deserialised)") &&
        runWindow(session, target, middle, last, &serialised, {}))
      judgeRepeat(channel, "fmi3DeserializeFMUState, run again from the saved point", repeatDifference(first, serialised, columns));
    f.freeFMUState(session.instance(), &restored);
  }
  channel.progress("fmi3FreeFMUState");
  session.check(f.freeFMUState(session.instance(), &state), "fmi3FreeFMUState");
  session.terminate();
}

enum class ProbeStart { Instantiated, InitializationMode, StepMode, Terminated };

struct Fmi3Probe {
  std::string name;
  ProbeStart start;
  bool must = false;  // the standard's words oblige the FMU to refuse (rule "stop-time")
  std::function<fmi3Status(const importer::Fmi3Functions&, fmi3Instance, const Fmi3Target&)> call;
};

const md::Fmi3Variable* fixedFloat64Parameter(const md::Fmi3ModelDescription& d) {
  for (const md::Fmi3Variable& v : d.modelVariables)
    if (v.causality == md::Fmi3Causality::Parameter && v.variability == md::Variability::Fixed &&
        v.type == md::Fmi3Type::Float64 && !v.isArray() && v.start.size() == 1)
      return &v;
  return nullptr;
}

std::vector<Fmi3Probe> probesFor(const md::Fmi3ModelDescription& d) {
  using F = importer::Fmi3Functions;
  const auto step = [](const F& f, fmi3Instance i, const Fmi3Target& t) {
    fmi3Boolean event = fmi3False, terminate = fmi3False, early = fmi3False;
    fmi3Float64 last = 0.0;
    return f.doStep(i, t.plan.startTime, t.plan.stepFrom(0), fmi3True, &event, &terminate, &early, &last);
  };
  const auto enter = [](const F& f, fmi3Instance i, const Fmi3Target& t) {
    return f.enterInitializationMode(i, fmi3False, 0.0, t.plan.startTime, fmi3False, 0.0);
  };
  std::vector<Fmi3Probe> probes{
      {"fmi3DoStep in Instantiated", ProbeStart::Instantiated, false, step},
      {"fmi3DoStep in Initialization Mode", ProbeStart::InitializationMode, false, step},
      {"fmi3ExitInitializationMode in Instantiated", ProbeStart::Instantiated, false,
       [](const F& f, fmi3Instance i, const Fmi3Target&) { return f.exitInitializationMode(i); }},
      {"fmi3EnterInitializationMode in Initialization Mode", ProbeStart::InitializationMode, false, enter},
      {"fmi3EnterInitializationMode in Step Mode", ProbeStart::StepMode, false, enter},
      {"fmi3DoStep after fmi3Terminate", ProbeStart::Terminated, false, step},
      {"fmi3DoStep past the stop time", ProbeStart::StepMode, true,
       [](const F& f, fmi3Instance i, const Fmi3Target& t) {
         // Initialised with stopTime = t_1 (below), so a step of 2h from t_0 ends past it.
         fmi3Boolean event = fmi3False, terminate = fmi3False, early = fmi3False;
         fmi3Float64 last = 0.0;
         return f.doStep(i, t.plan.startTime, 2.0 * t.plan.stepFrom(0), fmi3True, &event, &terminate, &early, &last);
       }},
  };
  if (const md::Fmi3Variable* p = fixedFloat64Parameter(d)) {
    const fmi3ValueReference vr = p->valueReference;
    const double value = std::strtod(p->start[0].c_str(), nullptr);
    probes.push_back({"fmi3SetFloat64 of the fixed parameter '" + p->name + "' in Step Mode", ProbeStart::StepMode,
                      false, [vr, value](const F& f, fmi3Instance i, const Fmi3Target&) {
                        return f.setFloat64(i, &vr, 1, &value, 1);
                      }});
  }
  return probes;
}

// One probe in a child: reach the state with allowed calls, then the forbidden one.
void runProbe(const Fmi3Target& target, const Fmi3Probe& probe, ChildChannel& channel) {
  const importer::SharedLibrary library(target.binary);
  const importer::Fmi3Functions f = importer::resolveFmi3Functions(library);
  Fmi3Session session(f, target, channel);
  if (!session.instantiate(target.description.instantiationToken)) return;
  bool reached = true;
  if (probe.start != ProbeStart::Instantiated) {
    const std::optional<double> stop = probe.must ? std::optional<double>(target.plan.time(1)) : std::nullopt;
    channel.progress("fmi3EnterInitializationMode");
    const ExperimentPlan& p = target.plan;
    reached = session.check(f.enterInitializationMode(session.instance(), fmi3False, 0.0, p.startTime, fmi3True,
                                                      stop.value_or(p.stopTime)),
                            "fmi3EnterInitializationMode");
    if (reached && probe.start != ProbeStart::InitializationMode) {
      channel.progress("fmi3ExitInitializationMode");
      reached = session.check(f.exitInitializationMode(session.instance()), "fmi3ExitInitializationMode");
    }
    if (reached && probe.start == ProbeStart::Terminated) reached = session.terminate();
  }
  if (!reached) return;
  channel.progress(probe.name);
  const fmi3Status status = probe.call(f, session.instance(), target);
  channel.note(status == fmi3Error ? "refused" : "accepted");
  if (status == fmi3Error) return;
  const std::string answer = status == fmi3OK        ? "fmi3OK"
                             : status == fmi3Warning ? "fmi3Warning"
                             : status == fmi3Discard ? "fmi3Discard"
                                                     : "fmi3Fatal";
  if (probe.must) {
    channel.finding(inFmi3(errorFinding(
        "stop-time", "2.3.3", probe.name,
        "returned " + answer + ": the FMU was initialised with stopTimeDefined and stopTime = " +
            shortestNumber(target.plan.time(1)) + ", and \"if the environment tries to compute past stopTime, the FMU "
            "has to return fmi3Error\"")));
  } else {
    channel.finding(inFmi3(warningFinding(
        "forbidden-call", "2.2.4", probe.name,
        "returned " + answer + " (a warning: the state machine of sections 2.3 and 4.2 does not allow the call, "
        "and \"when detecting ... a function call not allowed in the current state\" the FMU must return "
        "fmi3Error; detecting is not required, but a guarded FMU tells a faulty importer at once)")));
  }
  if (status == fmi3Fatal) channel.progress("after fmi3Fatal nothing more is called");
}

}  // namespace fmi3_runtime

std::vector<std::string> fmi3ProbeNames(const md::Fmi3ModelDescription& description) {
  std::vector<std::string> names;
  for (const auto& p : fmi3_runtime::probesFor(description)) names.push_back(p.name);
  return names;
}

void runFmi3CoSimulationStages(StageContext& context, const Fmi3Target& target) {
  using namespace fmi3_runtime;
  CheckReport& report = context.report;
  const ExperimentPlan& plan = target.plan;

  const ChildOutcome token = runStage(context, "token-refused", "2.4.1", "fmi3InstantiateCoSimulation (wrong token)",
                                      [&](ChildChannel& c) { checkTokenRefused(target, c); }, {}, "3.0");
  report.stages.push_back(std::string("wrong instantiationToken: fmi3InstantiateCoSimulation ") +
                          (token.outOfBudget()                                  ? budgetLine(context)
                           : token.failure                                      ? "the FMU " + *token.failure
                           : std::any_of(token.findings.begin(), token.findings.end(),
                                         [](const Finding& f) { return f.rule == "token-refused"; })
                               ? "returns an instance: not refused"
                               : "returns NULL") +
                          " (child process)");
  if (context.outOfTime("the wrong-token check")) return;

  // The two drives side by side, their outputs compared row by row.
  const std::vector<VariableRef> outputNames = fmi3ColumnNames(target.outputs);
  const std::size_t width = fmi3RowWidth(target.outputs);
  std::optional<RowDifference> difference;
  const PairOutcome pair = runChildPair(
      [&](ChildChannel& c) { runFmi3Drive(target, &target.readable, nullptr, c); },
      [&](ChildChannel& c) { runFmi3Drive(target, nullptr, &target.outputs, c); }, context.limits,
      [&](std::span<const double> master, std::span<const double> afterStep) {
        if (master.size() < width || afterStep.size() != width) return true;
        difference = firstCellDifference(master.first(width), afterStep, outputNames);
        return !difference;
      });
  context.fmuMessages += pair.first.fmuMessages + pair.second.fmuMessages;
  for (const ChildOutcome* o : {&pair.first, &pair.second}) {
    for (const Finding& f : o->findings) appendUnique(report.findings, {f});
    if (o->failure && !o->outOfBudget())
      report.findings.push_back(inFmi3(errorFinding("call-status", "4.2.1",
                                                    o == &pair.first ? "the master drive" : "the after-step drive",
                                                    "the FMU " + *o->failure + " (in " + o->lastProgress + ")")));
  }
  const auto runLine = [&](const ChildOutcome& o, const std::string& columns) {
    std::string text = std::to_string(o.rows) + " rows of " + columns;
    for (const std::string& note : o.notes) text += ", " + note;
    if (o.outOfBudget()) text += ", " + budgetLine(context);
    return text;
  };
  const std::string inputs = target.inputs.empty() ? "no inputs"
                                                   : std::to_string(target.inputs.size()) + " input(s) at their start values";
  report.stages.push_back("runtime: " + std::to_string(plan.steps) + " steps of " + formatTime(plan.stepSize) +
                          " s from " + formatTime(plan.startTime) + " to " + formatTime(plan.stopTime) + " s, " + inputs +
                          ", eventModeUsed and earlyReturnAllowed false; master drive (set the inputs of t_k, read, "
                          "step): " + runLine(pair.first, std::to_string(fmi3RowWidth(target.readable) - 1) +
                                                              " values of every readable variable") +
                          "; after-step drive (set the inputs, step, read, as FMPy and fmusim): " +
                          runLine(pair.second, std::to_string(width - 1) + " output values") +
                          " (two child processes)");
  if (pair.first.outOfBudget() || pair.second.outOfBudget()) {
    context.outOfTime("the two drives");
    return;
  }
  if (hasErrorOf(report.findings, "instantiate")) {
    report.stages.push_back("read independence, state round trip and call-sequence probes: skipped: "
                            "fmi3InstantiateCoSimulation refuses the description's instantiationToken");
    return;
  }
  const bool bothRan = !pair.first.failure && !pair.second.failure;
  if (difference || (bothRan && pair.first.rows != pair.second.rows)) {
    const std::string what = difference ? "'" + difference->variable + "' at t = " + formatTime(difference->time) +
                                              " is " + shortestNumber(difference->first) + " in the master drive and " +
                                              shortestNumber(difference->second) + " in the after-step drive"
                                        : std::to_string(pair.first.rows) + " rows against " +
                                              std::to_string(pair.second.rows);
    report.findings.push_back(inFmi3(errorFinding(
        "read-independence", "2.2.7.2", "fmi3Get{VariableType}",
        "reading every variable before each step, as flexarm's master does, changes what the FMU computes: " + what +
            "; a result that depends on when the importer reads is not the model's")));
  }
  report.stages.push_back(std::string("read independence: the outputs of both drives ") +
                          (!bothRan ? "not compared: a drive did not finish"
                           : difference || pair.first.rows != pair.second.rows ? "differ (see the findings)"
                                                                              : "are identical, bit for bit"));
  if (context.outOfTime("the two drives")) return;

  // The state round trip.
  const md::Fmi3CoSimulation& cs = *target.description.coSimulation;
  if (!cs.canGetAndSetFMUState) {
    report.stages.push_back("state round trip: skipped: canGetAndSetFMUState is false");
  } else {
    const long middle = plan.steps / 2;
    // The window's rows are held twice: at most about 32 MiB of them.
    const long rowsFit = static_cast<long>(std::max<std::size_t>(1, (std::size_t{2} << 20) / width));
    const long last = std::min(plan.steps, middle + rowsFit);
    const ChildOutcome trip = runStage(context, "state-round-trip", "2.2.7.4", "fmi3GetFMUState/fmi3SetFMUState",
                                       [&](ChildChannel& c) { checkStateRoundTrip(target, middle, last, c); }, {},
                                       "3.0");
    const bool bad = trip.failure || hasErrorOf(trip.findings, "state-round-trip") || hasErrorOf(trip.findings, "call-status");
    report.stages.push_back("state round trip: saved at t = " + formatTime(plan.time(middle)) + ", restored and run " +
                            "again to t = " + formatTime(plan.time(last)) +
                            (cs.canSerializeFMUState ? ", also through a serialised copy" : "") + ": " +
                            (trip.outOfBudget() ? budgetLine(context) : bad ? "see the findings" : "identical rows") +
                            " (child process)");
    if (context.outOfTime("the state round trip")) return;
  }

  // The forbidden-call probes.
  std::size_t refused = 0, run = 0;
  const std::vector<Fmi3Probe> probes = probesFor(target.description);
  std::vector<std::string> notRun;
  for (const Fmi3Probe& probe : probes) {
    if (context.outOfTime("the call-sequence probes")) {
      notRun.push_back(probe.name);
      continue;
    }
    const ChildOutcome o = runInChild([&](ChildChannel& c) { runProbe(target, probe, c); }, context.probeLimits);
    ++run;
    context.fmuMessages += o.fmuMessages;
    for (const Finding& f : o.findings) appendUnique(report.findings, {f});
    if (std::find(o.notes.begin(), o.notes.end(), "refused") != o.notes.end()) ++refused;
    if (o.failure && !o.outOfBudget()) {
      const bool onProbe = o.lastProgress == probe.name;
      Finding f = onProbe ? (probe.must ? errorFinding("stop-time", "2.3.3", probe.name, "the FMU " + *o.failure)
                                        : warningFinding("forbidden-call", "2.2.4", probe.name,
                                                         "the FMU " + *o.failure +
                                                             " on the forbidden call instead of returning fmi3Error"))
                          : errorFinding("call-status", "2.3", probe.name,
                                         "the FMU " + *o.failure + " in an allowed call (" + o.lastProgress + ")");
      report.findings.push_back(inFmi3(std::move(f)));
    }
  }
  std::string line = "call-sequence probes: " + std::to_string(probes.size()) +
                     " forbidden calls, each on a fresh instance in its own child process: " + std::to_string(refused) +
                     " of " + std::to_string(run) + " refused with fmi3Error";
  if (!notRun.empty()) line += "; " + std::to_string(notRun.size()) + " not run: " + budgetLine(context);
  report.stages.push_back(line);
}

void runFmi3ModelExchangeStage(StageContext& context, const Fmi3Target& target) {
  const ChildOutcome run = runStage(context, "call-status", "3.2", "the Model Exchange drive",
                                    [&](ChildChannel& c) { runFmi3ModelExchangeExperiment(target, c); }, {}, "3.0");
  std::string notes;
  for (const std::string& note : run.notes) notes += ", " + note;
  context.report.stages.push_back(
      "runtime: Model Exchange drive (fmi3InstantiateModelExchange, integrated by the checker's CVODE: BDF, relative "
      "tolerance " + formatTime(modelExchangeTolerance(target.plan)) + ", the outputs read at every communication "
      "point): " + std::to_string(run.rows) + " rows of " + std::to_string(fmi3RowWidth(target.outputs) - 1) +
      " output values" + notes + (run.outOfBudget() ? ", " + fmi3_runtime::budgetLine(context) : std::string()) +
      " (child process)");
}

}  // namespace flexarm::check
