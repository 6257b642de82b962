#include "tools/check/model_exchange_drive.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "tools/check/fmi2_interfaces.hpp"
#include "tools/check/model_exchange_integration.hpp"
#include "tools/importer/fmi2_status.hpp"
#include "tools/importer/shared_library.hpp"

namespace flexarm::check {
namespace {

constexpr int kMaxEventIterations = 1000;  // fmi2NewDiscreteStates calls at one instant

// The FMI 2.0 calls of the integration loop (model_exchange_integration.hpp).
class Fmi2ModelExchangeCalls final : public ModelExchangeCalls {
 public:
  Fmi2ModelExchangeCalls(const Fmi2ModelExchangeFunctions& me, FmuSession& session, ChildChannel& channel,
                         const RuntimeTarget& target)
      : me_(me), session_(session), channel_(channel),
        states_(target.description.modelStructure.derivatives.size()),
        indicators_(target.description.numberOfEventIndicators.value_or(0)),
        hasInputs_(!target.inputs.bindings.empty()) {}

  std::size_t states() const override { return states_; }
  std::size_t indicators() const override { return indicators_; }

  bool setPoint(double t, const double* x) override {
    channel_.progress("fmi2SetTime", t);
    if (!session_.checked(me_.setTime(component(), t), [&] { return "fmi2SetTime(" + formatTime(t) + ")"; }, "3.2.1"))
      return false;
    if (states_ > 0) {
      channel_.progress("fmi2SetContinuousStates", t);
      if (!session_.checked(me_.setContinuousStates(component(), x, states_),
                            [&] { return "fmi2SetContinuousStates at t = " + formatTime(t); }, "3.2.1"))
        return false;
    }
    return !hasInputs_ || session_.setInputs(t, true);
  }

  int derivatives(double t, double* dx) override {
    channel_.progress("fmi2GetDerivatives", t);
    const fmi2Status status = me_.getDerivatives(component(), dx, states_);
    if (status == fmi2Discard) return 1;
    return session_.checked(status, [&] { return "fmi2GetDerivatives at t = " + formatTime(t); }, "3.2.2") ? 0 : -1;
  }

  bool eventIndicators(double t, double* out) override {
    channel_.progress("fmi2GetEventIndicators", t);
    return session_.checked(me_.getEventIndicators(component(), out, indicators_),
                            [&] { return "fmi2GetEventIndicators at t = " + formatTime(t); }, "3.2.2");
  }

  bool continuousStates(double t, double* x) override {
    channel_.progress("fmi2GetContinuousStates", t);
    return session_.checked(me_.getContinuousStates(component(), x, states_),
                            [&] { return "fmi2GetContinuousStates at t = " + formatTime(t); }, "3.2.2");
  }

  bool nominals(double* nominal) override {
    channel_.progress("fmi2GetNominalsOfContinuousStates");
    return me_.getNominalsOfContinuousStates(component(), nominal, states_) == fmi2OK;
  }

  StepEnd completedIntegratorStep(double t) override {
    fmi2Boolean enterEventMode = fmi2False, terminate = fmi2False;
    channel_.progress("fmi2CompletedIntegratorStep", t);
    if (!session_.checked(me_.completedIntegratorStep(component(), fmi2True, &enterEventMode, &terminate),
                          [&] { return "fmi2CompletedIntegratorStep at t = " + formatTime(t); }, "3.2.2"))
      return StepEnd::Stop;
    if (terminate != fmi2False) {
      channel_.finding(infoFinding("model-exchange-drive", "3.2.2", "fmi2CompletedIntegratorStep at t = " + formatTime(t),
                                   "terminateSimulation = true: the FMU ended the simulation, which the standard "
                                   "provides for"));
      return StepEnd::Stop;
    }
    return enterEventMode != fmi2False ? StepEnd::EnterEventMode : StepEnd::Continue;
  }

  EventEnd event(double t, ModelExchangeEvent& result) override {
    channel_.progress("fmi2EnterEventMode", t);
    if (!session_.check(me_.enterEventMode(component()), "fmi2EnterEventMode at t = " + formatTime(t), "3.2.2") ||
        (hasInputs_ && !session_.setInputs(t)))
      return EventEnd::Failed;
    return iterate(t, result);
  }

  // The event iteration of section 3.2.4 at time t, then Continuous-Time Mode.
  EventEnd iterate(double t, ModelExchangeEvent& result) {
    fmi2EventInfo info{};
    info.newDiscreteStatesNeeded = fmi2True;
    result = ModelExchangeEvent{};
    int iterations = 0;
    while (info.newDiscreteStatesNeeded != fmi2False) {
      if (++iterations > kMaxEventIterations) {
        cannotJudge(t, "the event iteration asked for new discrete states " + std::to_string(kMaxEventIterations) +
                           " times without end");
        return EventEnd::Failed;
      }
      channel_.progress("fmi2NewDiscreteStates", t);
      if (!session_.check(me_.newDiscreteStates(component(), &info), "fmi2NewDiscreteStates at t = " + formatTime(t),
                          "3.2.2"))
        return EventEnd::Failed;
      result.valuesChanged = result.valuesChanged || info.valuesOfContinuousStatesChanged != fmi2False;
      result.nominalsChanged = result.nominalsChanged || info.nominalsOfContinuousStatesChanged != fmi2False;
      if (info.terminateSimulation != fmi2False) {
        channel_.finding(infoFinding("model-exchange-drive", "3.2.2", "fmi2NewDiscreteStates at t = " + formatTime(t),
                                     "terminateSimulation = true: the FMU ended the simulation, which the standard "
                                     "provides for" + lastMessageSuffix(session_.callbacks().log())));
        return EventEnd::Terminated;
      }
    }
    result.nextEventTimeDefined = info.nextEventTimeDefined != fmi2False;
    result.nextEventTime = info.nextEventTime;
    channel_.progress("fmi2EnterContinuousTimeMode", t);
    if (!session_.check(me_.enterContinuousTimeMode(component()), "fmi2EnterContinuousTimeMode at t = " + formatTime(t),
                        "3.2.2"))
      return EventEnd::Failed;
    return EventEnd::Continue;
  }

  bool readRow(double t) override {
    if (!session_.readRow(t, row_)) return false;
    channel_.row(row_);
    return true;
  }

  // The checker could not go on; the FMU broke nothing.
  void cannotJudge(double t, const std::string& why) override {
    channel_.finding(infoFinding("model-exchange-drive", "3.2.4", "t = " + formatTime(t),
                                 "the Model Exchange drive stopped here: " + why +
                                     " (the checker could not go on; this says nothing against the FMU)"));
  }

 private:
  fmi2Component component() const { return session_.component(); }
  const Fmi2ModelExchangeFunctions& me_;
  FmuSession& session_;
  ChildChannel& channel_;
  std::size_t states_, indicators_;
  bool hasInputs_;
  std::vector<double> row_;
};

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
  Fmi2ModelExchangeCalls calls(me, session, channel, target);
  EventCounts counts;
  if (session.instantiate(kModelExchangeInstanceName, true, fmi2ModelExchange) && session.initialise()) {
    ModelExchangeEvent first;
    if (calls.iterate(target.plan.startTime, first) == EventEnd::Continue &&
        integrateModelExchange(calls, target.plan, modelExchangeTolerance(target.plan), first, counts) &&
        !session.fatal())
      session.terminate();
  }
  session.freeInstance();
  channel.note(std::to_string(counts.state) + " state events, " + std::to_string(counts.time) + " time events, " +
               std::to_string(counts.step) + " step events");
  reportLogging(callbacks.log(), target.description, channel);
}

}  // namespace flexarm::check
