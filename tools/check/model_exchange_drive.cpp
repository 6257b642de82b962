#include "tools/check/model_exchange_drive.hpp"

#include <cvode/cvode.h>
#include <cvode/cvode_ls.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "model/sundials_handles.hpp"
#include "tools/check/fmi2_interfaces.hpp"
#include "tools/importer/fmi2_status.hpp"
#include "tools/importer/shared_library.hpp"

namespace flexarm::check {
namespace {

namespace sundials = model::sundials;

constexpr int kMaxEventIterations = 1000;        // fmi2NewDiscreteStates calls at one instant
constexpr long kMaxStepsPerInterval = 100000;    // CVODE steps between two communication points
constexpr int kMaxEventsAtOneTime = 100;         // events without time moving on

// What CVODE's callbacks need, and what they saw go wrong.
struct Drive {
  const importer::Fmi2Functions* f = nullptr;
  const Fmi2ModelExchangeFunctions* me = nullptr;
  FmuSession* session = nullptr;
  ChildChannel* channel = nullptr;
  std::size_t states = 0;      // the FMU's; CVODE integrates max(states, 1) (a dummy x' = 0 for none)
  std::size_t indicators = 0;
  bool hasInputs = false;
  bool fmuFailed = false;      // a call returned fmi2Error or fmi2Fatal (its finding is made)
  std::string solverMessage;   // CVODE's own text of its last error
};

fmi2Component component(const Drive& d) { return d.session->component(); }

// Time and states into the FMU, and the inputs of t; false once a call failed.
bool setPoint(Drive& d, double t, const double* x) {
  d.channel->progress("fmi2SetTime", t);
  if (!d.session->checked(d.me->setTime(component(d), t), [&] { return "fmi2SetTime(" + formatTime(t) + ")"; },
                          "3.2.1"))
    return false;
  if (d.states > 0) {
    d.channel->progress("fmi2SetContinuousStates", t);
    if (!d.session->checked(d.me->setContinuousStates(component(d), x, d.states),
                            [&] { return "fmi2SetContinuousStates at t = " + formatTime(t); }, "3.2.1"))
      return false;
  }
  return !d.hasInputs || d.session->setInputs(t, true);
}

int rightHandSide(realtype t, N_Vector y, N_Vector yDot, void* data) {
  auto& d = *static_cast<Drive*>(data);
  double* derivative = N_VGetArrayPointer(yDot);
  if (d.states == 0) {
    derivative[0] = 0.0;
    return 0;
  }
  if (!setPoint(d, t, N_VGetArrayPointer(y))) {
    d.fmuFailed = true;
    return -1;
  }
  d.channel->progress("fmi2GetDerivatives", t);
  const fmi2Status status = d.me->getDerivatives(component(d), derivative, d.states);
  if (status == fmi2Discard) return 1;  // recoverable: CVODE tries a smaller step
  if (!d.session->checked(status, [&] { return "fmi2GetDerivatives at t = " + formatTime(t); }, "3.2.2")) {
    d.fmuFailed = true;
    return -1;
  }
  return 0;
}

int eventIndicators(realtype t, N_Vector y, realtype* out, void* data) {
  auto& d = *static_cast<Drive*>(data);
  if (!setPoint(d, t, N_VGetArrayPointer(y))) {
    d.fmuFailed = true;
    return -1;
  }
  d.channel->progress("fmi2GetEventIndicators", t);
  if (!d.session->checked(d.me->getEventIndicators(component(d), out, d.indicators),
                          [&] { return "fmi2GetEventIndicators at t = " + formatTime(t); }, "3.2.2")) {
    d.fmuFailed = true;
    return -1;
  }
  return 0;
}

void keepSolverMessage(int, const char* module, const char* function, char* message, void* data) {
  static_cast<Drive*>(data)->solverMessage = std::string(module) + "/" + function + ": " + message;
}

std::string flagName(int flag) {
  char* name = CVodeGetReturnFlagName(flag);  // malloc'd by CVODE
  std::string text = name != nullptr ? name : "flag " + std::to_string(flag);
  std::free(name);
  return text;
}

// The checker could not go on; the FMU broke nothing.
void cannotJudge(ChildChannel& channel, double t, const std::string& why) {
  channel.finding(infoFinding("model-exchange-drive", "3.2.4", "t = " + formatTime(t),
                              "the Model Exchange drive stopped here: " + why +
                                  " (the checker could not go on; this says nothing against the FMU)"));
}

enum class EventEnd { Continue, Terminated, Failed };

// The event iteration of section 3.2.4 at time t, then Continuous-Time Mode.
EventEnd eventIteration(Drive& d, double t, fmi2EventInfo& info) {
  info = fmi2EventInfo{};
  info.newDiscreteStatesNeeded = fmi2True;
  int iterations = 0;
  fmi2Boolean statesChanged = fmi2False, nominalsChanged = fmi2False;
  while (info.newDiscreteStatesNeeded != fmi2False) {
    if (++iterations > kMaxEventIterations) {
      cannotJudge(*d.channel, t,
                  "the event iteration asked for new discrete states " + std::to_string(kMaxEventIterations) +
                      " times without end");
      return EventEnd::Failed;
    }
    d.channel->progress("fmi2NewDiscreteStates", t);
    if (!d.session->check(d.me->newDiscreteStates(component(d), &info),
                          "fmi2NewDiscreteStates at t = " + formatTime(t), "3.2.2"))
      return EventEnd::Failed;
    statesChanged = statesChanged || info.valuesOfContinuousStatesChanged;
    nominalsChanged = nominalsChanged || info.nominalsOfContinuousStatesChanged;
    if (info.terminateSimulation != fmi2False) {
      d.channel->finding(infoFinding("model-exchange-drive", "3.2.2", "fmi2NewDiscreteStates at t = " + formatTime(t),
                                     "terminateSimulation = true: the FMU ended the simulation, which the standard "
                                     "provides for" + lastMessageSuffix(d.session->callbacks().log())));
      return EventEnd::Terminated;
    }
  }
  info.valuesOfContinuousStatesChanged = statesChanged;
  info.nominalsOfContinuousStatesChanged = nominalsChanged;
  d.channel->progress("fmi2EnterContinuousTimeMode", t);
  if (!d.session->check(d.me->enterContinuousTimeMode(component(d)), "fmi2EnterContinuousTimeMode at t = " + formatTime(t),
                        "3.2.2"))
    return EventEnd::Failed;
  return EventEnd::Continue;
}

// Absolute tolerances: the relative one times each state's nominal (1 where the FMU gives none).
void absoluteTolerances(Drive& d, double relative, N_Vector tolerances) {
  double* a = N_VGetArrayPointer(tolerances);
  const std::size_t n = std::max<std::size_t>(d.states, 1);
  std::vector<double> nominal(n, 1.0);
  if (d.states > 0) {
    d.channel->progress("fmi2GetNominalsOfContinuousStates");
    if (d.me->getNominalsOfContinuousStates(component(d), nominal.data(), d.states) != fmi2OK)
      std::fill(nominal.begin(), nominal.end(), 1.0);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const double v = std::abs(nominal[i]);
    a[i] = relative * (std::isfinite(v) && v > 0.0 ? v : 1.0);
  }
}

}  // namespace

double modelExchangeTolerance(const ExperimentPlan& plan) {
  const double t = plan.tolerance.value_or(kDefaultTolerance);
  return std::isfinite(t) ? std::clamp(t, 1e-12, 1e-2) : kDefaultTolerance;
}

void runModelExchangeExperiment(const RuntimeTarget& target, ChildChannel& channel) {
  channel.progress("dlopen");
  const importer::SharedLibrary library(target.binary);
  const importer::Fmi2Functions f = resolveCommonFunctions(library);
  const Fmi2ModelExchangeFunctions me = resolveModelExchangeFunctions(library);
  CheckerCallbacks callbacks(kModelExchangeInstanceName);
  FmuSession session(f, target, callbacks, channel);
  Drive d;
  d.f = &f;
  d.me = &me;
  d.session = &session;
  d.channel = &channel;
  d.states = target.description.modelStructure.derivatives.size();
  d.indicators = target.description.numberOfEventIndicators.value_or(0);
  d.hasInputs = !target.inputs.bindings.empty();
  long stateEvents = 0, timeEvents = 0, stepEvents = 0;
  const auto finish = [&] {
    session.freeInstance();
    channel.note(std::to_string(stateEvents) + " state events, " + std::to_string(timeEvents) + " time events, " +
                 std::to_string(stepEvents) + " step events");
    reportLogging(callbacks.log(), target.description, channel);
  };
  if (!session.instantiate(kModelExchangeInstanceName, true, fmi2ModelExchange)) return finish();
  const ExperimentPlan& plan = target.plan;
  double time = plan.startTime;
  fmi2EventInfo info{};
  if (!session.initialise() || eventIteration(d, time, info) != EventEnd::Continue) return finish();

  const auto n = static_cast<sunindextype>(std::max<std::size_t>(d.states, 1));
  sundials::Context context;
  {
    SUNContext raw = nullptr;
    if (SUNContext_Create(nullptr, &raw) != 0 || raw == nullptr) {
      cannotJudge(channel, time, "SUNContext_Create failed");
      return finish();
    }
    context.reset(raw);
  }
  sundials::Vector y(N_VNew_Serial(n, context.get()));
  sundials::Vector tolerances(N_VNew_Serial(n, context.get()));
  sundials::Matrix matrix(SUNDenseMatrix(n, n, context.get()));
  if (!y || !tolerances || !matrix) {
    cannotJudge(channel, time, "CVODE's vectors could not be made");
    return finish();
  }
  sundials::LinearSolver solver(SUNLinSol_Dense(y.get(), matrix.get(), context.get()));
  sundials::CvodeMemory cvode(CVodeCreate(CV_BDF, context.get()));
  if (!solver || !cvode) {
    cannotJudge(channel, time, "CVODE could not be made");
    return finish();
  }
  double* x = N_VGetArrayPointer(y.get());
  x[0] = 0.0;
  const auto readStates = [&] {
    if (d.states == 0) return true;
    channel.progress("fmi2GetContinuousStates", time);
    return session.check(me.getContinuousStates(session.component(), x, d.states),
                         "fmi2GetContinuousStates at t = " + formatTime(time), "3.2.2");
  };
  if (!readStates()) return finish();
  const double relative = modelExchangeTolerance(plan);
  absoluteTolerances(d, relative, tolerances.get());
  void* mem = cvode.get();
  const auto setUp = [&](int flag, const char* function) {
    if (flag >= 0) return true;
    cannotJudge(channel, time, std::string(function) + " failed with " + flagName(flag));
    return false;
  };
  if (!setUp(CVodeSetErrHandlerFn(mem, keepSolverMessage, &d), "CVodeSetErrHandlerFn") ||
      !setUp(CVodeInit(mem, rightHandSide, time, y.get()), "CVodeInit") ||
      !setUp(CVodeSetUserData(mem, &d), "CVodeSetUserData") ||
      !setUp(CVodeSVtolerances(mem, relative, tolerances.get()), "CVodeSVtolerances") ||
      !setUp(CVodeSetLinearSolver(mem, solver.get(), matrix.get()), "CVodeSetLinearSolver") ||
      (d.indicators > 0 && !setUp(CVodeRootInit(mem, static_cast<int>(d.indicators), eventIndicators), "CVodeRootInit")))
    return finish();

  std::vector<double> row;
  if (!session.readRow(time, row)) return finish();
  channel.row(row);
  int eventsHere = 0;
  double lastEventTime = NAN;
  for (long k = 1; k <= plan.steps; ++k) {
    const double output = plan.time(k);
    long steps = 0;
    while (time < output) {
      const bool timeEventDue = info.nextEventTimeDefined != fmi2False && info.nextEventTime <= output;
      const double stop = timeEventDue ? std::max(info.nextEventTime, time) : output;
      int flag = CV_TSTOP_RETURN;
      double reached = time;
      if (stop > time) {
        if (!setUp(CVodeSetStopTime(mem, stop), "CVodeSetStopTime")) return finish();
        flag = CVode(mem, stop, y.get(), &reached, CV_ONE_STEP);
        if (flag < 0) {
          if (!d.fmuFailed)
            cannotJudge(channel, time,
                        "CVODE failed with " + flagName(flag) +
                            (d.solverMessage.empty() ? std::string() : " (" + d.solverMessage + ")"));
          return finish();
        }
        if (++steps > kMaxStepsPerInterval) {
          cannotJudge(channel, reached, "CVODE took " + std::to_string(kMaxStepsPerInterval) +
                                            " steps without reaching t = " + formatTime(output));
          return finish();
        }
      }
      time = reached;
      if (!setPoint(d, time, x)) return finish();
      fmi2Boolean enterEventMode = fmi2False, terminate = fmi2False;
      channel.progress("fmi2CompletedIntegratorStep", time);
      if (!session.checked(me.completedIntegratorStep(session.component(), fmi2True, &enterEventMode, &terminate),
                           [&] { return "fmi2CompletedIntegratorStep at t = " + formatTime(time); }, "3.2.2"))
        return finish();
      if (terminate != fmi2False) {
        channel.finding(infoFinding("model-exchange-drive", "3.2.2",
                                    "fmi2CompletedIntegratorStep at t = " + formatTime(time),
                                    "terminateSimulation = true: the FMU ended the simulation, which the standard "
                                    "provides for"));
        return finish();
      }
      const bool stateEvent = flag == CV_ROOT_RETURN;
      const bool timeEvent = timeEventDue && flag == CV_TSTOP_RETURN;
      const bool stepEvent = enterEventMode != fmi2False;
      if (!(stateEvent || timeEvent || stepEvent)) continue;
      stateEvents += stateEvent;
      timeEvents += timeEvent && !stateEvent;
      stepEvents += stepEvent && !stateEvent && !timeEvent;
      eventsHere = time == lastEventTime ? eventsHere + 1 : 1;
      lastEventTime = time;
      if (eventsHere > kMaxEventsAtOneTime) {
        cannotJudge(channel, time, std::to_string(kMaxEventsAtOneTime) + " events without time moving on");
        return finish();
      }
      channel.progress("fmi2EnterEventMode", time);
      if (!session.check(me.enterEventMode(session.component()), "fmi2EnterEventMode at t = " + formatTime(time),
                         "3.2.2") ||
          (d.hasInputs && !session.setInputs(time)))
        return finish();
      const EventEnd end = eventIteration(d, time, info);
      if (end != EventEnd::Continue) return finish();
      if (info.valuesOfContinuousStatesChanged != fmi2False && !readStates()) return finish();
      if (info.nominalsOfContinuousStatesChanged != fmi2False) {
        absoluteTolerances(d, relative, tolerances.get());
        if (!setUp(CVodeSVtolerances(mem, relative, tolerances.get()), "CVodeSVtolerances")) return finish();
      }
      if (!setUp(CVodeReInit(mem, time, y.get()), "CVodeReInit")) return finish();
    }
    if (!session.readRow(output, row)) return finish();
    channel.row(row);
  }
  if (!session.fatal()) session.terminate();
  finish();
}

}  // namespace flexarm::check
