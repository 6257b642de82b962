#include "tools/check/call_sequence_probes.hpp"

#include <cstdlib>

#include "tools/importer/fmi2_status.hpp"
#include "tools/importer/shared_library.hpp"

namespace flexarm::check {
namespace {

// Why a forbidden call that the FMU does not refuse is only a warning.
constexpr const char* kWhyOnlyAWarning =
    "FMI 2.0 section 4.2.4 forbids the importer to make this call; the FMU need not refuse it";

const md::ScalarVariable* firstVariable(const md::ModelDescription& d,
                                        const std::function<bool(const md::ScalarVariable&)>& wanted) {
  for (const md::ScalarVariable& v : d.modelVariables)
    if (wanted(v)) return &v;
  return nullptr;
}

// Sets v to `text` (its start value) with the setter of its type.
fmi2Status setLexical(const importer::Fmi2Functions& f, fmi2Component c, const md::ScalarVariable& v,
                      const std::string& text) {
  const fmi2ValueReference vr = v.valueReference;
  switch (v.type) {
    case md::VariableType::Real: {
      const fmi2Real value = std::strtod(text.c_str(), nullptr);
      return f.setReal(c, &vr, 1, &value);
    }
    case md::VariableType::Integer:
    case md::VariableType::Enumeration: {
      const fmi2Integer value = static_cast<fmi2Integer>(std::strtol(text.c_str(), nullptr, 10));
      return f.setInteger(c, &vr, 1, &value);
    }
    case md::VariableType::Boolean: {
      const fmi2Boolean value = text == "true" || text == "1" ? fmi2True : fmi2False;
      return f.setBoolean(c, &vr, 1, &value);
    }
    case md::VariableType::String: {
      const fmi2String value = text.c_str();
      return f.setString(c, &vr, 1, &value);
    }
  }
  return fmi2Error;
}

const char* stateName(ProbeState s) {
  switch (s) {
    case ProbeState::Instantiated: return "fmi2Instantiate";
    case ProbeState::SetUp: return "fmi2SetupExperiment";
    case ProbeState::InitializationMode: return "fmi2EnterInitializationMode";
    case ProbeState::Initialised: return "fmi2ExitInitializationMode";
    case ProbeState::Terminated: return "fmi2Terminate";
  }
  return "";
}

inline constexpr const char* kProbeInstanceName = "flexarm-check-probe";

// In the child: a fresh instance brought to the probe's state, then the forbidden call.
void runProbe(const RuntimeTarget& target, const Probe& probe, ChildChannel& channel) {
  const importer::SharedLibrary library(target.binary);
  const importer::Fmi2Functions f = importer::resolveFmi2Functions(library);
  CheckerCallbacks callbacks(kProbeInstanceName);
  FmuSession session(f, target, callbacks, channel);
  const auto finish = [&] { reportLogging(callbacks.log(), target.description, channel); };
  const ExperimentPlan& p = target.plan;
  // Debug logging on: an FMU that refuses a call usually says why, which the logging rules need.
  if (!session.instantiate(kProbeInstanceName, true)) {
    channel.finding(infoFinding("forbidden-call", "4.2.4", probe.name, "not probed: fmi2Instantiate returned NULL"));
    return finish();
  }
  fmi2Component c = session.component();
  auto prepared = [&](fmi2Status status, const char* call) {
    if (status == fmi2OK || status == fmi2Warning) return true;
    channel.finding(infoFinding("forbidden-call", "4.2.4", probe.name,
                                std::string("not probed: preparing it, ") + call + " returned " +
                                    importer::statusName(status)));
    if (status == fmi2Fatal) session.adopt(nullptr);  // no call at all after fmi2Fatal
    return false;
  };
  const int depth = static_cast<int>(probe.state);
  channel.progress("fmi2SetupExperiment");
  if (depth >= static_cast<int>(ProbeState::SetUp) &&
      !prepared(f.setupExperiment(c, fmi2False, 0.0, p.startTime, fmi2True, p.stopTime), "fmi2SetupExperiment"))
    return finish();
  channel.progress("fmi2EnterInitializationMode");
  if (depth >= static_cast<int>(ProbeState::InitializationMode) &&
      !prepared(f.enterInitializationMode(c), "fmi2EnterInitializationMode"))
    return finish();
  channel.progress("fmi2ExitInitializationMode");
  if (depth >= static_cast<int>(ProbeState::Initialised) &&
      !prepared(f.exitInitializationMode(c), "fmi2ExitInitializationMode"))
    return finish();
  channel.progress("fmi2Terminate");
  if (depth >= static_cast<int>(ProbeState::Terminated) && !prepared(f.terminate(c), "fmi2Terminate")) return finish();

  channel.progress(probe.name);
  const fmi2Status status = probe.call(f, c, target);
  channel.progress("fmi2FreeInstance after the probe");
  if (status == fmi2Error) {
    channel.finding(infoFinding("probe-refused", "4.2.4", probe.name, "refused with fmi2Error"));
  } else if (status == fmi2Fatal) {
    channel.finding(warningFinding("forbidden-call", "4.2.4", probe.name,
                                   std::string("refused with fmi2Fatal, which leaves no instance of the FMU usable; "
                                               "fmi2Error would do (") +
                                       kWhyOnlyAWarning + ")"));
    session.adopt(nullptr);  // no call at all after fmi2Fatal
  } else {
    channel.finding(warningFinding("forbidden-call", "4.2.4", probe.name,
                                   "returned " + importer::statusName(status) + " after " + stateName(probe.state) +
                                       ": the FMU does not guard this call (" + kWhyOnlyAWarning + ")"));
  }
  session.freeInstance();
  finish();
}

// What an importer that made the forbidden call by mistake would suffer.
std::string consequenceOf(ChildEnd end) {
  switch (end) {
    case ChildEnd::Hung: return "a master that made it by mistake would wait for ever";
    case ChildEnd::Exited: return "a master that made it by mistake would end with it";
    default: return "a master that made it by mistake would lose its whole process";
  }
}

}  // namespace

std::vector<Probe> forbiddenCallProbes(const md::ModelDescription& d) {
  using F = importer::Fmi2Functions;
  std::vector<Probe> probes;
  auto doStep = [](const F& f, fmi2Component c, const RuntimeTarget& t) {
    return f.doStep(c, t.plan.startTime, t.plan.stepFrom(0), fmi2True);
  };
  probes.push_back({"fmi2DoStep before fmi2EnterInitializationMode", ProbeState::SetUp, doStep});
  probes.push_back({"fmi2DoStep in initialization mode", ProbeState::InitializationMode, doStep});
  if (const md::ScalarVariable* real =
          firstVariable(d, [](const md::ScalarVariable& v) { return v.type == md::VariableType::Real; })) {
    const fmi2ValueReference vr = real->valueReference;
    probes.push_back({"fmi2GetReal('" + real->name + "') in state Instantiated", ProbeState::Instantiated,
                      [vr](const F& f, fmi2Component c, const RuntimeTarget&) {
                        fmi2Real value = 0.0;
                        return f.getReal(c, &vr, 1, &value);
                      }});
  }
  probes.push_back({"fmi2ExitInitializationMode without fmi2EnterInitializationMode", ProbeState::SetUp,
                    [](const F& f, fmi2Component c, const RuntimeTarget&) { return f.exitInitializationMode(c); }});
  probes.push_back({"fmi2EnterInitializationMode twice", ProbeState::InitializationMode,
                    [](const F& f, fmi2Component c, const RuntimeTarget&) { return f.enterInitializationMode(c); }});
  probes.push_back({"fmi2Terminate before initialization", ProbeState::SetUp,
                    [](const F& f, fmi2Component c, const RuntimeTarget&) { return f.terminate(c); }});
  probes.push_back({"fmi2SetupExperiment after initialization", ProbeState::Initialised,
                    [](const F& f, fmi2Component c, const RuntimeTarget& t) {
                      return f.setupExperiment(c, fmi2False, 0.0, t.plan.startTime, fmi2True, t.plan.stopTime);
                    }});
  probes.push_back({"fmi2ExitInitializationMode after initialization", ProbeState::Initialised,
                    [](const F& f, fmi2Component c, const RuntimeTarget&) { return f.exitInitializationMode(c); }});
  if (const md::ScalarVariable* fixed = firstVariable(d, [](const md::ScalarVariable& v) {
        return v.causality == md::Causality::Parameter && v.variability == md::Variability::Fixed && v.start;
      })) {
    const md::ScalarVariable parameter = *fixed;
    probes.push_back({"setting the fixed parameter '" + parameter.name + "' after initialization",
                      ProbeState::Initialised, [parameter](const F& f, fmi2Component c, const RuntimeTarget&) {
                        return setLexical(f, c, parameter, *parameter.start);
                      }});
  }
  if (const md::ScalarVariable* output = firstVariable(d, [](const md::ScalarVariable& v) {
        return v.causality == md::Causality::Output && v.type != md::VariableType::String;
      })) {
    const md::ScalarVariable variable = *output;
    probes.push_back({"setting the output '" + variable.name + "' after initialization", ProbeState::Initialised,
                      [variable](const F& f, fmi2Component c, const RuntimeTarget&) {
                        return setLexical(f, c, variable, "0");
                      }});
  }
  probes.push_back({"fmi2DoStep after fmi2Terminate", ProbeState::Terminated, doStep});
  probes.push_back({"fmi2EnterInitializationMode after fmi2Terminate", ProbeState::Terminated,
                    [](const F& f, fmi2Component c, const RuntimeTarget&) { return f.enterInitializationMode(c); }});
  return probes;
}

ProbeResults runProbes(const RuntimeTarget& target, const std::vector<Probe>& probes, const ChildLimits& limits) {
  ProbeResults results;
  for (std::size_t i = 0; i < probes.size(); ++i) {
    const Probe& probe = probes[i];
    if (std::chrono::steady_clock::now() >= limits.deadline) {
      for (std::size_t j = i; j < probes.size(); ++j) results.notRun.push_back(probes[j].name);
      break;
    }
    const ChildOutcome outcome =
        runInChild([&](ChildChannel& channel) { runProbe(target, probe, channel); }, limits);
    if (outcome.outOfBudget()) {
      for (std::size_t j = i; j < probes.size(); ++j) results.notRun.push_back(probes[j].name);
      break;
    }
    ++results.run;
    results.fmuMessages += outcome.fmuMessages;
    for (const Finding& f : outcome.findings) {
      if (f.rule == "probe-refused") {
        ++results.refused;
      } else {
        appendUnique(results.findings, {f});
      }
    }
    if (!outcome.failure) continue;
    if (outcome.lastProgress == probe.name) {
      // An importer never makes this call; the standard does not say what the FMU does then.
      results.findings.push_back(warningFinding(
          "forbidden-call", "4.2.4", probe.name,
          *outcome.failure + " on the call: " + consequenceOf(outcome.end) +
              " (a warning: FMI 2.0 section 4.2.4 forbids the importer to make this call, and the standard does not "
              "say what the FMU does then)"));
    } else {
      results.findings.push_back(errorFinding("call-status", "4.2.4", probe.name,
                                              "the FMU " + *outcome.failure + " in " + outcome.lastProgress +
                                                  ", a call the standard allows there, while preparing the probe"));
    }
  }
  return results;
}

}  // namespace flexarm::check
