#include "tools/check/fmi3_model_exchange_drive.hpp"

#include <cvode/cvode.h>
#include <cvode/cvode_ls.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "common/number_text.hpp"
#include "model/sundials_handles.hpp"
#include "tools/check/finding.hpp"
#include "tools/check/model_exchange_drive.hpp"
#include "tools/importer/shared_library.hpp"

namespace flexarm::check {
namespace fmi3_me_drive {

namespace sundials = model::sundials;

constexpr int kMaxEventIterations = 1000;      // fmi3UpdateDiscreteStates calls at one instant
constexpr long kMaxStepsPerInterval = 100000;  // CVODE steps between two communication points
constexpr int kMaxEventsAtOneTime = 100;       // events without time moving on

// The functions of section 3.2 the drive calls beside the common ones.
struct ModelExchangeFunctions {
  fmi3InstantiateModelExchangeTYPE* instantiate = nullptr;
  fmi3EnterContinuousTimeModeTYPE* enterContinuousTimeMode = nullptr;
  fmi3CompletedIntegratorStepTYPE* completedIntegratorStep = nullptr;
  fmi3SetTimeTYPE* setTime = nullptr;
  fmi3SetContinuousStatesTYPE* setContinuousStates = nullptr;
  fmi3GetContinuousStateDerivativesTYPE* getDerivatives = nullptr;
  fmi3GetEventIndicatorsTYPE* getEventIndicators = nullptr;
  fmi3GetContinuousStatesTYPE* getContinuousStates = nullptr;
  fmi3GetNominalsOfContinuousStatesTYPE* getNominals = nullptr;
};

bool resolve(const importer::SharedLibrary& library, ModelExchangeFunctions& me) {
  return importer::resolveSymbol(library, "fmi3InstantiateModelExchange", me.instantiate) &&
         importer::resolveSymbol(library, "fmi3EnterContinuousTimeMode", me.enterContinuousTimeMode) &&
         importer::resolveSymbol(library, "fmi3CompletedIntegratorStep", me.completedIntegratorStep) &&
         importer::resolveSymbol(library, "fmi3SetTime", me.setTime) &&
         importer::resolveSymbol(library, "fmi3SetContinuousStates", me.setContinuousStates) &&
         importer::resolveSymbol(library, "fmi3GetContinuousStateDerivatives", me.getDerivatives) &&
         importer::resolveSymbol(library, "fmi3GetEventIndicators", me.getEventIndicators) &&
         importer::resolveSymbol(library, "fmi3GetContinuousStates", me.getContinuousStates) &&
         importer::resolveSymbol(library, "fmi3GetNominalsOfContinuousStates", me.getNominals);
}

struct Drive {
  const importer::Fmi3Functions* f = nullptr;
  const ModelExchangeFunctions* me = nullptr;
  Fmi3Session* session = nullptr;
  ChildChannel* channel = nullptr;
  std::size_t states = 0;  // CVODE integrates max(states, 1) (a dummy x' = 0 for none)
  std::size_t indicators = 0;
  bool fmuFailed = false;
  std::string solverMessage;
};

std::string at(const char* call, double t) { return std::string(call) + " at t = " + shortestNumber(t); }

bool setPoint(Drive& d, double t, const double* x) {
  d.channel->progress("fmi3SetTime", t);
  if (!d.session->check(d.me->setTime(d.session->instance(), t), at("fmi3SetTime", t))) return false;
  if (d.states == 0) return true;
  d.channel->progress("fmi3SetContinuousStates", t);
  return d.session->check(d.me->setContinuousStates(d.session->instance(), x, d.states),
                          at("fmi3SetContinuousStates", t));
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
  d.channel->progress("fmi3GetContinuousStateDerivatives", t);
  const fmi3Status status = d.me->getDerivatives(d.session->instance(), derivative, d.states);
  if (status == fmi3Discard) return 1;  // recoverable: CVODE tries a smaller step
  if (!d.session->check(status, at("fmi3GetContinuousStateDerivatives", t))) {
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
  d.channel->progress("fmi3GetEventIndicators", t);
  if (!d.session->check(d.me->getEventIndicators(d.session->instance(), out, d.indicators),
                        at("fmi3GetEventIndicators", t))) {
    d.fmuFailed = true;
    return -1;
  }
  return 0;
}

void keepSolverMessage(int, const char* module, const char* function, char* message, void* data) {
  static_cast<Drive*>(data)->solverMessage = std::string(module) + "/" + function + ": " + message;
}

void cannotJudge(ChildChannel& channel, double t, const std::string& why) {
  channel.finding(inFmi3(infoFinding("model-exchange-drive", "3.2", "t = " + shortestNumber(t),
                                     "the Model Exchange drive stopped here: " + why +
                                         " (the checker could not go on; this says nothing against the FMU)")));
}

struct DiscreteStates {
  bool valuesChanged = false, nominalsChanged = false, nextEventTimeDefined = false;
  double nextEventTime = 0.0;
};

enum class EventEnd { Continue, Terminated, Failed };

// The event iteration in Event Mode at time t (section 3.2), then Continuous-Time Mode.
EventEnd eventIteration(Drive& d, double t, DiscreteStates& result) {
  result = DiscreteStates{};
  fmi3Boolean needUpdate = fmi3True;
  int iterations = 0;
  while (needUpdate) {
    if (++iterations > kMaxEventIterations) {
      cannotJudge(*d.channel, t, "the event iteration asked for an update " + std::to_string(kMaxEventIterations) +
                                     " times without end");
      return EventEnd::Failed;
    }
    fmi3Boolean terminate = fmi3False, nominals = fmi3False, values = fmi3False, defined = fmi3False;
    fmi3Float64 next = 0.0;
    d.channel->progress("fmi3UpdateDiscreteStates", t);
    if (!d.session->check(d.f->updateDiscreteStates(d.session->instance(), &needUpdate, &terminate, &nominals, &values,
                                                    &defined, &next),
                          at("fmi3UpdateDiscreteStates", t)))
      return EventEnd::Failed;
    result.valuesChanged = result.valuesChanged || values;
    result.nominalsChanged = result.nominalsChanged || nominals;
    result.nextEventTimeDefined = defined;
    result.nextEventTime = next;
    if (terminate) {
      d.channel->finding(inFmi3(infoFinding("model-exchange-drive", "3.2", at("fmi3UpdateDiscreteStates", t),
                                            "terminateSimulation = true: the FMU ended the simulation, which the "
                                            "standard provides for")));
      return EventEnd::Terminated;
    }
  }
  d.channel->progress("fmi3EnterContinuousTimeMode", t);
  if (!d.session->check(d.me->enterContinuousTimeMode(d.session->instance()), at("fmi3EnterContinuousTimeMode", t)))
    return EventEnd::Failed;
  return EventEnd::Continue;
}

void absoluteTolerances(Drive& d, double relative, N_Vector tolerances) {
  double* a = N_VGetArrayPointer(tolerances);
  const std::size_t n = std::max<std::size_t>(d.states, 1);
  std::vector<double> nominal(n, 1.0);
  if (d.states > 0) {
    d.channel->progress("fmi3GetNominalsOfContinuousStates");
    if (d.me->getNominals(d.session->instance(), nominal.data(), d.states) != fmi3OK)
      std::fill(nominal.begin(), nominal.end(), 1.0);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const double v = std::abs(nominal[i]);
    a[i] = relative * (std::isfinite(v) && v > 0.0 ? v : 1.0);
  }
}

std::string flagName(int flag) {
  char* name = CVodeGetReturnFlagName(flag);  // malloc'd by CVODE
  std::string text = name != nullptr ? name : "flag " + std::to_string(flag);
  std::free(name);
  return text;
}

// The scalar count of a ModelStructure list: an array state (StateSpace's x[3]) counts each element.
std::size_t elementsOf(const md::Fmi3ModelDescription& d, const std::vector<md::Fmi3Unknown>& unknowns) {
  std::size_t count = 0;
  for (const md::Fmi3Unknown& u : unknowns) {
    const md::Fmi3Variable* v = d.findVariable(u.valueReference);
    count += v == nullptr ? 1 : fmi3ElementCount(d, *v).value_or(1);
  }
  return count;
}

}  // namespace fmi3_me_drive

void runFmi3ModelExchangeExperiment(const Fmi3Target& target, ChildChannel& channel) {
  using namespace fmi3_me_drive;
  channel.progress("dlopen");
  const importer::SharedLibrary library(target.binary);
  const importer::Fmi3Functions f = importer::resolveFmi3Functions(library);
  ModelExchangeFunctions me;
  if (!resolve(library, me)) {
    cannotJudge(channel, target.plan.startTime, "the binary lacks a Model Exchange function");
    return;
  }
  Fmi3Session session(f, target, channel);
  Drive d;
  d.f = &f;
  d.me = &me;
  d.session = &session;
  d.channel = &channel;
  d.states = elementsOf(target.description, target.description.modelStructure.continuousStateDerivatives);
  d.indicators = elementsOf(target.description, target.description.modelStructure.eventIndicators);
  long stateEvents = 0, timeEvents = 0, stepEvents = 0;
  const auto finish = [&] {
    session.freeInstance();
    channel.note(std::to_string(stateEvents) + " state events, " + std::to_string(timeEvents) + " time events, " +
                 std::to_string(stepEvents) + " step events");
    channel.fmuMessages(session.log().messages);
  };
  if (!session.instantiateModelExchange(me.instantiate, target.description.instantiationToken)) return finish();
  ExperimentPlan plan = target.plan;
  double time = plan.startTime;
  DiscreteStates discrete;
  if (!session.initialise() || eventIteration(d, time, discrete) != EventEnd::Continue) return finish();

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
    channel.progress("fmi3GetContinuousStates", time);
    return session.check(me.getContinuousStates(session.instance(), x, d.states), at("fmi3GetContinuousStates", time));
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
  if (!session.readRow(time, target.outputs, row)) return finish();
  channel.row(row);
  int eventsHere = 0;
  double lastEventTime = NAN;
  for (long k = 1; k <= plan.steps; ++k) {
    const double output = plan.time(k);
    long steps = 0;
    while (time < output) {
      const bool timeEventDue = discrete.nextEventTimeDefined && discrete.nextEventTime <= output;
      const double stop = timeEventDue ? std::max(discrete.nextEventTime, time) : output;
      int flag = CV_TSTOP_RETURN;
      double reached = time;
      if (stop > time) {
        if (!setUp(CVodeSetStopTime(mem, stop), "CVodeSetStopTime")) return finish();
        flag = CVode(mem, stop, y.get(), &reached, CV_ONE_STEP);
        if (flag < 0) {
          if (!d.fmuFailed)
            cannotJudge(channel, time, "CVODE failed with " + flagName(flag) +
                                           (d.solverMessage.empty() ? std::string() : " (" + d.solverMessage + ")"));
          return finish();
        }
        if (++steps > kMaxStepsPerInterval) {
          cannotJudge(channel, reached, "CVODE took " + std::to_string(kMaxStepsPerInterval) +
                                            " steps without reaching t = " + shortestNumber(output));
          return finish();
        }
      }
      time = reached;
      if (!setPoint(d, time, x)) return finish();
      fmi3Boolean enterEventMode = fmi3False, terminate = fmi3False;
      channel.progress("fmi3CompletedIntegratorStep", time);
      if (!session.check(me.completedIntegratorStep(session.instance(), fmi3True, &enterEventMode, &terminate),
                         at("fmi3CompletedIntegratorStep", time)))
        return finish();
      if (terminate) {
        channel.finding(inFmi3(infoFinding("model-exchange-drive", "3.2", at("fmi3CompletedIntegratorStep", time),
                                           "terminateSimulation = true: the FMU ended the simulation, which the "
                                           "standard provides for")));
        return finish();
      }
      const bool stateEvent = flag == CV_ROOT_RETURN;
      const bool timeEvent = timeEventDue && flag == CV_TSTOP_RETURN;
      const bool stepEvent = enterEventMode;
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
      channel.progress("fmi3EnterEventMode", time);
      if (!session.check(f.enterEventMode(session.instance()), at("fmi3EnterEventMode", time))) return finish();
      if (eventIteration(d, time, discrete) != EventEnd::Continue) return finish();
      if (discrete.valuesChanged && !readStates()) return finish();
      if (discrete.nominalsChanged) {
        absoluteTolerances(d, relative, tolerances.get());
        if (!setUp(CVodeSVtolerances(mem, relative, tolerances.get()), "CVodeSVtolerances")) return finish();
      }
      if (!setUp(CVodeReInit(mem, time, y.get()), "CVodeReInit")) return finish();
    }
    if (!session.readRow(output, target.outputs, row)) return finish();
    channel.row(row);
  }
  if (!session.fatal()) session.terminate();
  finish();
}

}  // namespace flexarm::check
