#pragma once
// The Model Exchange drive: an FMI 2.0 Model Exchange FMU run over the experiment by the
// calling sequence of section 3.2.4 (its pseudo code), with the checker's own integrator, CVODE
// (BDF, a dense linear solver, the relative tolerance of the experiment or kDefaultTolerance,
// absolute tolerances from the states' nominals), in a child process:
//   fmi2Instantiate(fmi2ModelExchange), fmi2SetupExperiment, fmi2EnterInitializationMode, the
//   inputs of t0, fmi2ExitInitializationMode; the event iteration (fmi2NewDiscreteStates until
//   newDiscreteStatesNeeded is false), fmi2EnterContinuousTimeMode, fmi2GetContinuousStates;
//   then integrate from one communication point to the next: CVODE's right-hand side sets the
//   time, the states and the inputs and gets the derivatives, its root function gets the event
//   indicators; after every integrator step fmi2CompletedIntegratorStep; at a state event (a
//   root), a time event (nextEventTime) or a step event (enterEventMode) fmi2EnterEventMode, the
//   event iteration, fmi2EnterContinuousTimeMode, the states again when they changed, and CVODE
//   restarts there; at every communication point the recorded variables are read (time first);
//   fmi2Terminate, fmi2FreeInstance.
// Every call that returns fmi2Error or fmi2Fatal is an error "call-status" as in the
// co-simulation drives (fmu_session.hpp); fmi2Discard from the right-hand side makes CVODE try a
// smaller step. When CVODE itself cannot go on (too much work, no convergence) or an event
// iteration does not end, that is an info "model-exchange-drive": the checker could not judge,
// the FMU broke nothing. terminateSimulation = true ends the run with an info, as the standard
// provides for. A continuous-time input is set at every evaluation, the others at initialisation
// and at every event (section 3.2.3 lets a Model Exchange FMU take them only then); a change of a
// discrete input from an input file is not made an event of its own.
#include "tools/check/fmu_session.hpp"

namespace flexarm::check {

inline constexpr double kDefaultTolerance = 1e-6;
inline constexpr const char* kModelExchangeInstanceName = "flexarm-check-me";

// The relative tolerance the drive integrates with (and gives fmi2SetupExperiment).
double modelExchangeTolerance(const ExperimentPlan& plan);

// `target.binary` is the Model Exchange binary; reports every row and a note
// "N state events, M time events, K step events".
void runModelExchangeExperiment(const RuntimeTarget& target, ChildChannel& channel);

}  // namespace flexarm::check
