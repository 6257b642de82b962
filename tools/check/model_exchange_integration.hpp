#pragma once
// The integration loop of the checker's Model Exchange drives, FMI 2.0's (model_exchange_drive.hpp)
// and FMI 3.0's (fmi3_model_exchange_drive.hpp), which differ only in the calls they make:
// CVODE (BDF, a dense linear solver, absolute tolerances from the states' nominals) from one
// communication point to the next, the right-hand side setting time and states and getting the
// derivatives, the root function getting the event indicators; after every integrator step the
// completed-step call; at a state event (a root), a time event (nextEventTime) or a step event the
// FMU's event handling, the states again when they changed, the tolerances again when the
// nominals did, and CVODE restarts there; a row at every communication point. When CVODE cannot
// go on, or events pile up at one instant, the drive says so through cannotJudge (an info: the
// checker could not judge; the FMU broke nothing).
#include <cstddef>
#include <string>

#include "tools/check/experiment.hpp"

namespace flexarm::check {

// What an event iteration reported (FMI 2.0 fmi2EventInfo, FMI 3.0 fmi3UpdateDiscreteStates).
struct ModelExchangeEvent {
  bool valuesChanged = false;
  bool nominalsChanged = false;
  bool nextEventTimeDefined = false;
  double nextEventTime = 0.0;
};

enum class EventEnd { Continue, Terminated, Failed };
enum class StepEnd { Continue, EnterEventMode, Stop };

// One version's calls. Every call that fails has made its finding when it returns false.
class ModelExchangeCalls {
 public:
  virtual ~ModelExchangeCalls() = default;
  virtual std::size_t states() const = 0;      // CVODE integrates max(states, 1) (a dummy x' = 0 for none)
  virtual std::size_t indicators() const = 0;
  virtual bool setPoint(double t, const double* x) = 0;  // time, states (and continuous inputs)
  // 0 done, 1 recoverable (the FMU discarded: CVODE tries a smaller step), -1 failed.
  virtual int derivatives(double t, double* dx) = 0;
  virtual bool eventIndicators(double t, double* out) = 0;
  virtual bool continuousStates(double t, double* x) = 0;
  virtual bool nominals(double* nominal) = 0;  // false: every nominal is taken as 1
  virtual StepEnd completedIntegratorStep(double t) = 0;  // Stop: terminated (its info made) or failed
  // Event Mode, the inputs, the event iteration and Continuous-Time Mode at t.
  virtual EventEnd event(double t, ModelExchangeEvent& result) = 0;
  virtual bool readRow(double t) = 0;  // reads the recorded variables and sends the row
  virtual void cannotJudge(double t, const std::string& why) = 0;
};

struct EventCounts {
  long state = 0, time = 0, step = 0;
};

// From plan.startTime (after the first event iteration, whose result is `first`) to the stop
// time; adds to `counts` as it goes (so that they stand when it stops early). False when it
// stopped early (a failed call, a termination, or cannotJudge).
bool integrateModelExchange(ModelExchangeCalls& calls, const ExperimentPlan& plan, double relativeTolerance,
                            ModelExchangeEvent first, EventCounts& counts);

}  // namespace flexarm::check
