#pragma once
// The runtime stages of `flexarm check` for an FMI 3.0 co-simulation FMU, each part in a child
// process of its own (isolation.hpp), within the check's time budget (runtime_stages.hpp):
//   token-refused      fmi3InstantiateCoSimulation with a wrong instantiationToken: a warning when
//                      the FMU returns an instance (section 2.4.1: the token "may be used by the FMU
//                      to check that the XML file is compatible", so refusing is not a must)
//   the two drives     the master drive (set the inputs of t_k, read every readable variable, step)
//                      and the after-step drive of FMPy and fmusim (set the inputs, step, read the
//                      outputs), side by side; the outputs of both must be identical bit for bit
//                      ("read-independence": reading never changes what the FMU computes)
//   state-round-trip   with canGetAndSetFMUState: save at the middle point (fmi3GetFMUState), run
//                      on, restore (fmi3SetFMUState) and run again; with canSerializeFMUState also
//                      through fmi3SerializeFMUState / fmi3DeserializeFMUState (section 2.2.7.4);
//                      identical rows pass, within 1e-6 relative is a warning, more an error
//   forbidden-call     calls the state machine of sections 2.3 and 4.2 does not allow, each on a
//                      fresh instance: section 2.2.4 "When detecting ... a function call not
//                      allowed in the current state ... the FMU must return fmi3Error"; detecting
//                      is not required, so another answer is a warning. One probe is a must: a
//                      step past the stopTime given to fmi3EnterInitializationMode "has to return
//                      fmi3Error" (section 2.3.3), so accepting it is an error "stop-time".
#include "tools/check/fmi3_session.hpp"
#include "tools/check/runtime_stages.hpp"

namespace flexarm::check {

inline constexpr const char* kWrongInstantiationToken = "{flexarm-check-wrong-instantiation-token}";

void runFmi3CoSimulationStages(StageContext& context, const Fmi3Target& target);

// The Model Exchange drive (fmi3_model_exchange_drive.hpp) in a child, and its stage line.
void runFmi3ModelExchangeStage(StageContext& context, const Fmi3Target& target);

// The forbidden-call probes that apply to this description (their names, for the docs and tests).
std::vector<std::string> fmi3ProbeNames(const md::Fmi3ModelDescription& description);

}  // namespace flexarm::check
