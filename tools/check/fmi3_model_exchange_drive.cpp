#include "tools/check/fmi3_model_exchange_drive.hpp"

#include <vector>

#include "common/number_text.hpp"
#include "tools/check/finding.hpp"
#include "tools/check/model_exchange_drive.hpp"
#include "tools/check/model_exchange_integration.hpp"
#include "tools/importer/shared_library.hpp"

namespace flexarm::check {
namespace fmi3_me_drive {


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

constexpr int kMaxEventIterations = 1000;  // fmi3UpdateDiscreteStates calls at one instant

std::string at(const char* call, double t) { return std::string(call) + " at t = " + shortestNumber(t); }

// The scalar count of a ModelStructure list: an array state (StateSpace's x[3]) counts each element.
std::size_t elementsOf(const md::Fmi3ModelDescription& d, const std::vector<md::Fmi3Unknown>& unknowns) {
  std::size_t count = 0;
  for (const md::Fmi3Unknown& u : unknowns) {
    const md::Fmi3Variable* v = d.findVariable(u.valueReference);
    count += v == nullptr ? 1 : fmi3ElementCount(d, *v).value_or(1);
  }
  return count;
}


// The FMI 3.0 calls of the integration loop (model_exchange_integration.hpp).
class Fmi3ModelExchangeCalls final : public ModelExchangeCalls {
 public:
  Fmi3ModelExchangeCalls(const importer::Fmi3Functions& f, const ModelExchangeFunctions& me, Fmi3Session& session,
                         ChildChannel& channel, const Fmi3Target& target)
      : f_(f), me_(me), session_(session), channel_(channel), target_(target),
        states_(elementsOf(target.description, target.description.modelStructure.continuousStateDerivatives)),
        indicators_(elementsOf(target.description, target.description.modelStructure.eventIndicators)) {}

  std::size_t states() const override { return states_; }
  std::size_t indicators() const override { return indicators_; }

  bool setPoint(double t, const double* x) override {
    channel_.progress("fmi3SetTime", t);
    if (!session_.checked(me_.setTime(instance(), t), [&] { return at("fmi3SetTime", t); })) return false;
    if (states_ == 0) return true;
    channel_.progress("fmi3SetContinuousStates", t);
    return session_.checked(me_.setContinuousStates(instance(), x, states_),
                            [&] { return at("fmi3SetContinuousStates", t); });
  }

  int derivatives(double t, double* dx) override {
    channel_.progress("fmi3GetContinuousStateDerivatives", t);
    const fmi3Status status = me_.getDerivatives(instance(), dx, states_);
    if (status == fmi3Discard) return 1;
    return session_.checked(status, [&] { return at("fmi3GetContinuousStateDerivatives", t); }) ? 0 : -1;
  }

  bool eventIndicators(double t, double* out) override {
    channel_.progress("fmi3GetEventIndicators", t);
    return session_.checked(me_.getEventIndicators(instance(), out, indicators_),
                            [&] { return at("fmi3GetEventIndicators", t); });
  }

  bool continuousStates(double t, double* x) override {
    channel_.progress("fmi3GetContinuousStates", t);
    return session_.checked(me_.getContinuousStates(instance(), x, states_),
                            [&] { return at("fmi3GetContinuousStates", t); });
  }

  bool nominals(double* nominal) override {
    channel_.progress("fmi3GetNominalsOfContinuousStates");
    return me_.getNominals(instance(), nominal, states_) == fmi3OK;
  }

  StepEnd completedIntegratorStep(double t) override {
    fmi3Boolean enterEventMode = fmi3False, terminate = fmi3False;
    channel_.progress("fmi3CompletedIntegratorStep", t);
    if (!session_.checked(me_.completedIntegratorStep(instance(), fmi3True, &enterEventMode, &terminate),
                          [&] { return at("fmi3CompletedIntegratorStep", t); }))
      return StepEnd::Stop;
    if (terminate) {
      terminated(at("fmi3CompletedIntegratorStep", t));
      return StepEnd::Stop;
    }
    return enterEventMode ? StepEnd::EnterEventMode : StepEnd::Continue;
  }

  EventEnd event(double t, ModelExchangeEvent& result) override {
    channel_.progress("fmi3EnterEventMode", t);
    if (!session_.checked(f_.enterEventMode(instance()), [&] { return at("fmi3EnterEventMode", t); }))
      return EventEnd::Failed;
    return iterate(t, result);
  }

  // The event iteration in Event Mode at time t (section 3.2), then Continuous-Time Mode.
  EventEnd iterate(double t, ModelExchangeEvent& result) {
    result = ModelExchangeEvent{};
    fmi3Boolean needUpdate = fmi3True;
    int iterations = 0;
    while (needUpdate) {
      if (++iterations > kMaxEventIterations) {
        cannotJudge(t, "the event iteration asked for an update " + std::to_string(kMaxEventIterations) +
                           " times without end");
        return EventEnd::Failed;
      }
      fmi3Boolean terminate = fmi3False, nominals = fmi3False, values = fmi3False, defined = fmi3False;
      fmi3Float64 next = 0.0;
      channel_.progress("fmi3UpdateDiscreteStates", t);
      if (!session_.check(f_.updateDiscreteStates(instance(), &needUpdate, &terminate, &nominals, &values, &defined,
                                                  &next),
                          at("fmi3UpdateDiscreteStates", t)))
        return EventEnd::Failed;
      result.valuesChanged = result.valuesChanged || values;
      result.nominalsChanged = result.nominalsChanged || nominals;
      result.nextEventTimeDefined = defined;
      result.nextEventTime = next;
      if (terminate) {
        terminated(at("fmi3UpdateDiscreteStates", t));
        return EventEnd::Terminated;
      }
    }
    channel_.progress("fmi3EnterContinuousTimeMode", t);
    if (!session_.checked(me_.enterContinuousTimeMode(instance()),
                          [&] { return at("fmi3EnterContinuousTimeMode", t); }))
      return EventEnd::Failed;
    return EventEnd::Continue;
  }

  bool readRow(double t) override {
    if (!session_.readRow(t, target_.outputs, row_)) return false;
    channel_.row(row_);
    return true;
  }

  void cannotJudge(double t, const std::string& why) override {
    channel_.finding(inFmi3(infoFinding("model-exchange-drive", "3.2", "t = " + shortestNumber(t),
                                        "the Model Exchange drive stopped here: " + why +
                                            " (the checker could not go on; this says nothing against the FMU)")));
  }

 private:
  fmi3Instance instance() const { return session_.instance(); }
  void terminated(const std::string& where) {
    channel_.finding(inFmi3(infoFinding("model-exchange-drive", "3.2", where,
                                        "terminateSimulation = true: the FMU ended the simulation, which the "
                                        "standard provides for")));
  }
  const importer::Fmi3Functions& f_;
  const ModelExchangeFunctions& me_;
  Fmi3Session& session_;
  ChildChannel& channel_;
  const Fmi3Target& target_;
  std::size_t states_, indicators_;
  std::vector<double> row_;
};

}  // namespace fmi3_me_drive

void runFmi3ModelExchangeExperiment(const Fmi3Target& target, ChildChannel& channel) {
  using namespace fmi3_me_drive;
  channel.progress("dlopen");
  const importer::SharedLibrary library(target.binary);
  const importer::Fmi3Functions f = importer::resolveFmi3Functions(library);
  ModelExchangeFunctions me;
  Fmi3Session session(f, target, channel);
  Fmi3ModelExchangeCalls calls(f, me, session, channel, target);
  if (!resolve(library, me)) {
    calls.cannotJudge(target.plan.startTime, "the binary lacks a Model Exchange function");
    return;
  }
  EventCounts counts;
  if (session.instantiateModelExchange(me.instantiate, target.description.instantiationToken) &&
      session.initialise()) {
    ModelExchangeEvent first;
    if (calls.iterate(target.plan.startTime, first) == EventEnd::Continue &&
        integrateModelExchange(calls, target.plan, modelExchangeTolerance(target.plan), first, counts) &&
        !session.fatal())
      session.terminate();
  }
  session.freeInstance();
  channel.note(std::to_string(counts.state) + " state events, " + std::to_string(counts.time) + " time events, " +
               std::to_string(counts.step) + " step events");
  channel.fmuMessages(session.log().messages);
}

}  // namespace flexarm::check
