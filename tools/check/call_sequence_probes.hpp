#pragma once
// Call-sequence probing: calls that the co-simulation state machine forbids (FMI 2.0 section
// 4.2.4, the table of the functions allowed in each state; the same masks as the FMU SDK's and the
// Reference FMUs'). The table binds the importer: it must not make these calls. It does not
// oblige the FMU to refuse them, so a probe the FMU does not answer with fmi2Error is a warning
// "forbidden-call" (robustness beyond the standard: a guarded FMU tells a faulty master at once).
// Each probe runs on a fresh instance in its own child process (isolation.hpp), with a short time
// limit of its own (CheckOptions::probeTimeout), so a crash or a hang is one finding of that probe
// alone and a hanging FMU costs the check that limit per probe; when the check's time budget runs
// out the remaining probes are not run, and the stage says which:
//   fmi2DoStep before initialisation          fmi2DoStep in initialisation mode
//   fmi2GetReal in Instantiated               fmi2ExitInitializationMode without Enter
//   fmi2EnterInitializationMode twice         fmi2Terminate before initialisation
//   fmi2SetupExperiment after initialisation  fmi2ExitInitializationMode after initialisation
//   setting a fixed parameter after initialisation (when the FMU has one)
//   setting an output after initialisation (when the FMU has one)
//   fmi2DoStep after fmi2Terminate            fmi2EnterInitializationMode after fmi2Terminate
// fmi2OK, fmi2Warning or fmi2Discard, fmi2Fatal, a crash and a hang on the forbidden call itself
// are all warnings "forbidden-call" whose message says what happened and why it is only a warning;
// a crash or hang in one of the allowed calls that lead to the probe is an error "call-status".
#include <functional>
#include <string>
#include <vector>

#include "tools/check/fmu_session.hpp"
#include "tools/check/isolation.hpp"

namespace flexarm::check {

enum class ProbeState { Instantiated, SetUp, InitializationMode, Initialised, Terminated };

struct Probe {
  std::string name;  // "fmi2DoStep before fmi2EnterInitializationMode"
  ProbeState state = ProbeState::Instantiated;
  std::function<fmi2Status(const importer::Fmi2Functions&, fmi2Component, const RuntimeTarget&)> call;
};

// The probes that apply to this FMU.
std::vector<Probe> forbiddenCallProbes(const md::ModelDescription& description);

struct ProbeResults {
  std::vector<Finding> findings;  // none when every probe was refused with fmi2Error
  std::size_t run = 0;            // probes run (all, unless the budget ran out)
  std::size_t refused = 0;        // answered with fmi2Error
  std::size_t fmuMessages = 0;    // messages the FMU logged in the probes
  std::vector<std::string> notRun;  // the probes the time budget left out
};

// Runs every probe in a child of its own.
ProbeResults runProbes(const RuntimeTarget& target, const std::vector<Probe>& probes, const ChildLimits& limits);

}  // namespace flexarm::check
