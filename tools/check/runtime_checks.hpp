#pragma once
// The runtime checks that run the FMU, each meant to be run inside its own child process:
//   checkGuidRefused   fmi2Instantiate with a GUID that is not the description's must return NULL
//                      (FMI 2.0 section 2.1.5: the FMU checks that the GUID matches), for the
//                      interface given (co-simulation or Model Exchange);
//   runDefaultExperiment  the whole calling sequence over the experiment (fmu_session.hpp) in the
//                      master drive (set the inputs of t_k, read, step), with debug logging on,
//                      reporting every recorded row and how the FMU logged; only calls the
//                      standard allows (the forbidden ones are the probes', call_sequence_probes.hpp);
//   runAfterStepExperiment  the same experiment in the after-step drive (read after
//                      initialisation and after every step only, as FMPy and fmusim do),
//                      reporting every row.
// Every instance gets its name through an InstanceNameBuffer (fmu_session.hpp), so every child
// checks that the FMU logs under the name it was given.
#include "tools/check/fmi2_interfaces.hpp"
#include "tools/check/fmu_session.hpp"

namespace flexarm::check {

inline constexpr const char* kWrongGuid = "{00000000-0000-0000-0000-0000flexarm0}";
inline constexpr const char* kAfterStepInstanceName = "flexarm-check-after-step";
inline constexpr const char* kGuidInstanceName = "flexarm-check-guid";

void checkGuidRefused(const RuntimeTarget& target, ChildChannel& channel, fmi2Type type = fmi2CoSimulation);
void runDefaultExperiment(const RuntimeTarget& target, ChildChannel& channel);
void runAfterStepExperiment(const RuntimeTarget& target, ChildChannel& channel);

}  // namespace flexarm::check
