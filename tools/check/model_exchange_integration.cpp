#include "tools/check/model_exchange_integration.hpp"

#include <cvode/cvode.h>
#include <cvode/cvode_ls.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <vector>

#include "common/number_text.hpp"
#include "model/sundials_handles.hpp"

namespace flexarm::check {
namespace me_integration {

namespace sundials = model::sundials;

constexpr long kMaxStepsPerInterval = 100000;  // CVODE steps between two communication points
constexpr int kMaxEventsAtOneTime = 100;       // events without time moving on

// What CVODE's callbacks need, and what they saw go wrong.
struct Callbacks {
  ModelExchangeCalls* calls = nullptr;
  bool fmuFailed = false;     // a call failed (its finding is made)
  std::string solverMessage;  // CVODE's own text of its last error
};

int rightHandSide(realtype t, N_Vector y, N_Vector yDot, void* data) {
  auto& c = *static_cast<Callbacks*>(data);
  double* derivative = N_VGetArrayPointer(yDot);
  if (c.calls->states() == 0) {
    derivative[0] = 0.0;
    return 0;
  }
  if (!c.calls->setPoint(t, N_VGetArrayPointer(y))) {
    c.fmuFailed = true;
    return -1;
  }
  const int result = c.calls->derivatives(t, derivative);
  if (result < 0) c.fmuFailed = true;
  return result;
}

int eventIndicators(realtype t, N_Vector y, realtype* out, void* data) {
  auto& c = *static_cast<Callbacks*>(data);
  if (!c.calls->setPoint(t, N_VGetArrayPointer(y)) || !c.calls->eventIndicators(t, out)) {
    c.fmuFailed = true;
    return -1;
  }
  return 0;
}

void keepSolverMessage(int, const char* module, const char* function, char* message, void* data) {
  static_cast<Callbacks*>(data)->solverMessage = std::string(module) + "/" + function + ": " + message;
}

std::string flagName(int flag) {
  char* name = CVodeGetReturnFlagName(flag);  // malloc'd by CVODE
  std::string text = name != nullptr ? name : "flag " + std::to_string(flag);
  std::free(name);
  return text;
}

// Absolute tolerances: the relative one times each state's nominal (1 where the FMU gives none).
void absoluteTolerances(ModelExchangeCalls& calls, double relative, N_Vector tolerances) {
  double* a = N_VGetArrayPointer(tolerances);
  const std::size_t n = std::max<std::size_t>(calls.states(), 1);
  std::vector<double> nominal(n, 1.0);
  if (calls.states() > 0 && !calls.nominals(nominal.data())) std::fill(nominal.begin(), nominal.end(), 1.0);
  for (std::size_t i = 0; i < n; ++i) {
    const double v = std::abs(nominal[i]);
    a[i] = relative * (std::isfinite(v) && v > 0.0 ? v : 1.0);
  }
}

}  // namespace me_integration

bool integrateModelExchange(ModelExchangeCalls& calls, const ExperimentPlan& plan, double relative,
                            ModelExchangeEvent event, EventCounts& counts) {
  using namespace me_integration;
  double time = plan.startTime;
  const auto n = static_cast<sunindextype>(std::max<std::size_t>(calls.states(), 1));
  sundials::Context context;
  {
    SUNContext raw = nullptr;
    if (SUNContext_Create(nullptr, &raw) != 0 || raw == nullptr) {
      calls.cannotJudge(time, "SUNContext_Create failed");
      return false;
    }
    context.reset(raw);
  }
  sundials::Vector y(N_VNew_Serial(n, context.get()));
  sundials::Vector tolerances(N_VNew_Serial(n, context.get()));
  sundials::Matrix matrix(SUNDenseMatrix(n, n, context.get()));
  if (!y || !tolerances || !matrix) {
    calls.cannotJudge(time, "CVODE's vectors could not be made");
    return false;
  }
  sundials::LinearSolver solver(SUNLinSol_Dense(y.get(), matrix.get(), context.get()));
  sundials::CvodeMemory cvode(CVodeCreate(CV_BDF, context.get()));
  if (!solver || !cvode) {
    calls.cannotJudge(time, "CVODE could not be made");
    return false;
  }
  double* x = N_VGetArrayPointer(y.get());
  x[0] = 0.0;
  const auto readStates = [&] { return calls.states() == 0 || calls.continuousStates(time, x); };
  if (!readStates()) return false;
  absoluteTolerances(calls, relative, tolerances.get());
  Callbacks callbacks;
  callbacks.calls = &calls;
  void* mem = cvode.get();
  const auto setUp = [&](int flag, const char* function) {
    if (flag >= 0) return true;
    calls.cannotJudge(time, std::string(function) + " failed with " + flagName(flag));
    return false;
  };
  if (!setUp(CVodeSetErrHandlerFn(mem, keepSolverMessage, &callbacks), "CVodeSetErrHandlerFn") ||
      !setUp(CVodeInit(mem, rightHandSide, time, y.get()), "CVodeInit") ||
      !setUp(CVodeSetUserData(mem, &callbacks), "CVodeSetUserData") ||
      !setUp(CVodeSVtolerances(mem, relative, tolerances.get()), "CVodeSVtolerances") ||
      !setUp(CVodeSetLinearSolver(mem, solver.get(), matrix.get()), "CVodeSetLinearSolver") ||
      (calls.indicators() > 0 &&
       !setUp(CVodeRootInit(mem, static_cast<int>(calls.indicators()), eventIndicators), "CVodeRootInit")))
    return false;

  if (!calls.readRow(time)) return false;
  int eventsHere = 0;
  double lastEventTime = NAN;
  for (long k = 1; k <= plan.steps; ++k) {
    const double output = plan.time(k);
    long steps = 0;
    while (time < output) {
      const bool timeEventDue = event.nextEventTimeDefined && event.nextEventTime <= output;
      const double stop = timeEventDue ? std::max(event.nextEventTime, time) : output;
      int flag = CV_TSTOP_RETURN;
      double reached = time;
      if (stop > time) {
        if (!setUp(CVodeSetStopTime(mem, stop), "CVodeSetStopTime")) return false;
        flag = CVode(mem, stop, y.get(), &reached, CV_ONE_STEP);
        if (flag < 0) {
          if (!callbacks.fmuFailed)
            calls.cannotJudge(time, "CVODE failed with " + flagName(flag) +
                                        (callbacks.solverMessage.empty() ? std::string()
                                                                         : " (" + callbacks.solverMessage + ")"));
          return false;
        }
        if (++steps > kMaxStepsPerInterval) {
          calls.cannotJudge(reached, "CVODE took " + std::to_string(kMaxStepsPerInterval) +
                                         " steps without reaching t = " + shortestNumber(output));
          return false;
        }
      }
      time = reached;
      if (!calls.setPoint(time, x)) return false;
      const StepEnd completed = calls.completedIntegratorStep(time);
      if (completed == StepEnd::Stop) return false;
      const bool stateEvent = flag == CV_ROOT_RETURN;
      const bool timeEvent = timeEventDue && flag == CV_TSTOP_RETURN;
      const bool stepEvent = completed == StepEnd::EnterEventMode;
      if (!(stateEvent || timeEvent || stepEvent)) continue;
      counts.state += stateEvent;
      counts.time += timeEvent && !stateEvent;
      counts.step += stepEvent && !stateEvent && !timeEvent;
      eventsHere = time == lastEventTime ? eventsHere + 1 : 1;
      lastEventTime = time;
      if (eventsHere > kMaxEventsAtOneTime) {
        calls.cannotJudge(time, std::to_string(kMaxEventsAtOneTime) + " events without time moving on");
        return false;
      }
      if (calls.event(time, event) != EventEnd::Continue) return false;
      if (event.valuesChanged && !readStates()) return false;
      if (event.nominalsChanged) {
        absoluteTolerances(calls, relative, tolerances.get());
        if (!setUp(CVodeSVtolerances(mem, relative, tolerances.get()), "CVodeSVtolerances")) return false;
      }
      if (!setUp(CVodeReInit(mem, time, y.get()), "CVodeReInit")) return false;
    }
    if (!calls.readRow(output)) return false;
  }
  return true;
}

}  // namespace flexarm::check
