#pragma once
// The Model Exchange drive for FMI 3.0 FMUs, the counterpart of model_exchange_drive.hpp (FMI 3.0
// section 3.2, the state machine of Model Exchange), with the checker's CVODE (BDF, dense, the
// experiment's relative tolerance or kDefaultTolerance, absolute tolerances from the nominals),
// in a child process: fmi3InstantiateModelExchange, fmi3EnterInitializationMode, the inputs,
// fmi3ExitInitializationMode (into Event Mode), the event iteration (fmi3UpdateDiscreteStates
// until discreteStatesNeedUpdate is false), fmi3EnterContinuousTimeMode, fmi3GetContinuousStates;
// then from one communication point to the next CVODE sets the time and states and gets the
// derivatives and the event indicators; fmi3CompletedIntegratorStep after every step; at a state,
// time or step event fmi3EnterEventMode, the event iteration, fmi3EnterContinuousTimeMode, the
// states again when they changed, and CVODE restarts there; the outputs are read at every
// communication point. The state and indicator counts are those of ModelStructure
// (ContinuousStateDerivative, EventIndicator, 2.4.8). A failing call is an error "call-status";
// when CVODE or an event iteration cannot go on, an info "model-exchange-drive" (the checker
// could not judge); terminateSimulation ends the run with an info, as the standard provides for.
#include "tools/check/fmi3_session.hpp"

namespace flexarm::check {

// Reports the outputs at every communication point (time first) and a note
// "N state events, M time events, K step events".
void runFmi3ModelExchangeExperiment(const Fmi3Target& target, ChildChannel& channel);

}  // namespace flexarm::check
