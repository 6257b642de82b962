#include "fmu/fmi3_instance.hpp"

#include <cstring>

#include <cctype>
#include <cmath>
#include <limits>
#include <new>
#include <type_traits>

#include "common/number_text.hpp"
#include "fmu/fmi3_instance_calls.hpp"

namespace flexarm::fmu {

namespace {

std::string yesNo(bool b) { return b ? "true" : "false"; }
std::string quoted(fmi3String text) { return text != nullptr ? std::string("\"") + text + "\"" : "NULL"; }

bool blank(const char* text) {
  for (const char* c = text; *c != '\0'; ++c)
    if (!std::isspace(static_cast<unsigned char>(*c))) return false;
  return true;
}

// A name of the Fmi3Export type as an FMI 3.0 function would say it.
const char* typeName(md::Fmi3ExportType type) { return md::toString(type).data(); }

}  // namespace

// ---- Life cycle ----------------------------------------------------------------------------------

Fmi3Instance::Fmi3Instance(const Fmi3Definition& definition, const Fmi3InstantiateArguments& a)
    : definition_(definition),
      bridge_(a.logMessage, a.instanceEnvironment),
      eventModeUsed_(a.eventModeUsed),
      earlyReturnAllowed_(a.earlyReturnAllowed),
      ticks_(definition.clocks().size()),
      held_(definition.discreteOutputs().size()) {
  fmi2CallbackFunctions callbacks{};
  callbacks.logger = Fmi3LogBridge::log;
  callbacks.componentEnvironment = &bridge_;
  // The generic instance logs its own fmi2Instantiate line; this layer logs fmi3InstantiateCoSimulation.
  const Serving serving(bridge_, toString(Fmi3Call::InstantiateCoSimulation), true);
  // Status categories start on whatever loggingOn says, as the FMI 2.0 version's and the Reference
  // FMUs' do: section 2.2.4 asks every non-OK status to give its reason through logMessage.
  inner_.reset(Instance::instantiate(definition.fmi2(), a.instanceName, fmi2CoSimulation,
                                     definition.fmi2().guid().c_str(), a.resourcePath != nullptr ? a.resourcePath : "",
                                     &callbacks, a.loggingOn ? fmi2True : fmi2False));
}

Fmi3Instance::~Fmi3Instance() {
  marker_ = 0;
  const Serving serving(bridge_, toString(Fmi3Call::FreeInstance), true);
  inner_.reset();
}

Fmi3Instance* Fmi3Instance::instantiate(const Fmi3Definition& definition, const Fmi3InstantiateArguments& a) noexcept {
  const char* function = toString(Fmi3Call::InstantiateCoSimulation);
  auto refuseInstantiation = [&](const std::string& message) -> Fmi3Instance* {
    if (a.logMessage != nullptr) {
      try {
        std::string text = std::string(function) + ": " + message;
        for (std::size_t i = text.find('#'); i != std::string::npos; i = text.find('#', i + 2)) text.insert(i, 1, '#');
        a.logMessage(a.instanceEnvironment, fmi3Error, kLogStatusError, text.c_str());
      } catch (...) {
        // Out of memory while formatting: nothing to tell.
      }
    }
    return nullptr;
  };
  try {
    if (a.instanceName == nullptr || blank(a.instanceName))
      return refuseInstantiation("instanceName is NULL or blank (section 2.3.1: it must have a character that is not white space)");
    if (a.instantiationToken == nullptr || definition.instantiationToken() != a.instantiationToken)
      return refuseInstantiation(std::string("instantiationToken mismatch: the importer passed ") +
                                 (a.instantiationToken != nullptr ? a.instantiationToken : "NULL") + ", this binary is " +
                                 definition.instantiationToken() + " (a stale modelDescription.xml?)");
    if (a.eventModeUsed && !definition.description().coSimulation.hasEventMode)
      return refuseInstantiation("eventModeUsed = fmi3True, but this FMU has no Event Mode (hasEventMode = false: "
                                 "it has no clocks); section 2.3.1 asks the FMU to refuse it");
    if (a.nRequiredIntermediateVariables > 0)
      return refuseInstantiation("requiredIntermediateVariables names " + std::to_string(a.nRequiredIntermediateVariables) +
                                 " variables, but no variable of this FMU has intermediateUpdate = true "
                                 "(providesIntermediateUpdate = false)");
    std::unique_ptr<Fmi3Instance> instance(new Fmi3Instance(definition, a));
    if (!instance->inner_) return nullptr;  // the generic instance said why, through the bridge
    instance->logCall(Fmi3Call::InstantiateCoSimulation, [&] {
      return "instanceName=" + quoted(a.instanceName) + ", instantiationToken=" + quoted(a.instantiationToken) +
             ", resourcePath=" + quoted(a.resourcePath) + ", visible=" + yesNo(a.visible) +
             ", loggingOn=" + yesNo(a.loggingOn) + ", eventModeUsed=" + yesNo(a.eventModeUsed) +
             ", earlyReturnAllowed=" + yesNo(a.earlyReturnAllowed);
    });
    return instance.release();
  } catch (const std::exception& e) {
    return refuseInstantiation(e.what());
  } catch (...) {
    return refuseInstantiation("unexpected failure");
  }
}

Fmi3Instance* Fmi3Instance::refuseInterface(const char* function, fmi3InstanceEnvironment environment,
                                            fmi3LogMessageCallback logMessage) noexcept {
  if (logMessage != nullptr) {
    try {
      const std::string text = std::string(function) +
                               ": this FMU implements Co-Simulation only (its modelDescription.xml has a "
                               "<CoSimulation> element and no other interface type)";
      logMessage(environment, fmi3Error, kLogStatusError, text.c_str());
    } catch (...) {
      // Out of memory while formatting: nothing to tell.
    }
  }
  return nullptr;
}

Fmi3Instance* Fmi3Instance::fromHandle(fmi3Instance handle) noexcept {
  auto* instance = static_cast<Fmi3Instance*>(handle);
  if (instance == nullptr || instance->marker_ != kMarker) return nullptr;
  return instance;
}

bool Fmi3Instance::mayBeFreed() noexcept {
  const Serving serving(bridge_, toString(Fmi3Call::FreeInstance));
  return inner_->mayBeFreed();
}

// ---- The shape of every call ---------------------------------------------------------------------

void Fmi3Instance::logError(Fmi3Call call, const std::string& message) {
  inner_->logger().log(fmi2Error, kLogStatusError, std::string(toString(call)) + ": " + message);
}

fmi3Status Fmi3Instance::fromInner(fmi2Status status) {
  if (status == fmi2Error && inner_->state() == CallState::Error) state_ = Fmi3State::Error;
  switch (status) {
    case fmi2OK: return fmi3OK;
    case fmi2Warning: return fmi3Warning;
    case fmi2Discard: return fmi3Discard;
    case fmi2Fatal: return fmi3Fatal;
    default: return fmi3Error;
  }
}

fmi3Status Fmi3Instance::refuse(Fmi3Call call, const char* reason) noexcept {
  return run(call, false, [&]() -> fmi3Status { throw refusal(reason); });
}

fmi3Status Fmi3Instance::refuseOtherInterface(const char* function) noexcept {
  try {
    inner_->logger().log(fmi2Error, kLogStatusError,
                         std::string(function) + ": not a Co-Simulation function (this FMU implements Co-Simulation only)");
  } catch (...) {
  }
  return fmi3Error;
}

fmi3Status Fmi3Instance::setDebugLogging(fmi3Boolean loggingOn, size_t nCategories, const fmi3String categories[]) noexcept {
  return run(Fmi3Call::SetDebugLogging, false, [&] {
    return fromInner(inner_->setDebugLogging(loggingOn ? fmi2True : fmi2False, nCategories, categories));
  });
}

fmi3Status Fmi3Instance::enterInitializationMode(fmi3Boolean toleranceDefined, fmi3Float64 tolerance,
                                                 fmi3Float64 startTime, fmi3Boolean stopTimeDefined,
                                                 fmi3Float64 stopTime) noexcept {
  return run(Fmi3Call::EnterInitializationMode, false, [&] {
    // FMI 2.0's fmi2SetupExperiment and fmi2EnterInitializationMode in one (section 2.3.2); the
    // generic instance logs the arguments with the first and refuses bad ones, changing nothing.
    const fmi3Status setup = fromInner(inner_->setupExperiment(toleranceDefined ? fmi2True : fmi2False, tolerance,
                                                               startTime, stopTimeDefined ? fmi2True : fmi2False, stopTime));
    if (setup != fmi3OK) return setup;
    const Serving quiet(bridge_, toString(Fmi3Call::EnterInitializationMode), true);
    const fmi3Status entered = fromInner(inner_->enterInitializationMode());
    if (entered != fmi3OK) return entered;
    startTime_ = startTime;
    for (ClockTicks& t : ticks_) t = ClockTicks{};
    state_ = Fmi3State::InitializationMode;
    return fmi3OK;
  });
}

fmi3Status Fmi3Instance::exitInitializationMode() noexcept {
  return run(Fmi3Call::ExitInitializationMode, false, [&] {
    const fmi3Status status = fromInner(inner_->exitInitializationMode());
    if (status != fmi3OK) return status;
    // Section 2.3.3: Event Mode with eventModeUsed, else Step Mode.
    state_ = eventModeUsed_ ? Fmi3State::EventMode : Fmi3State::StepMode;
    holding_ = false;
    return fmi3OK;
  });
}

fmi3Status Fmi3Instance::enterEventMode() noexcept {
  return run(Fmi3Call::EnterEventMode, false, [&] {
    logCall(Fmi3Call::EnterEventMode, [] { return std::string(); });
    if (!eventModeUsed_)
      throw refusal("Event Mode is not used: the instance was created with eventModeUsed = fmi3False (section 4.2.1)");
    state_ = Fmi3State::EventMode;
    holding_ = false;  // the discrete outputs show what they are now
    return fmi3OK;
  });
}

fmi3Status Fmi3Instance::enterStepMode() noexcept {
  return run(Fmi3Call::EnterStepMode, false, [&] {
    logCall(Fmi3Call::EnterStepMode, [] { return std::string(); });
    // With Event Mode the discrete outputs change only there (section 2.4.7.4, variability
    // discrete): Step Mode shows them as this Event Mode leaves them.
    const fmi3Status refreshed = refreshOutputs();
    if (refreshed != fmi3OK) return refreshed;
    holdDiscreteOutputs();
    state_ = Fmi3State::StepMode;
    return fmi3OK;
  });
}

fmi3Status Fmi3Instance::evaluateDiscreteStates() noexcept {
  return run(Fmi3Call::EvaluateDiscreteStates, false, [&] {
    // providesEvaluateDiscreteStates = false: "the function is ignored" (section 2.3.5).
    logCall(Fmi3Call::EvaluateDiscreteStates, [] { return std::string(); });
    return fmi3OK;
  });
}

fmi3Status Fmi3Instance::updateDiscreteStates(fmi3Boolean* discreteStatesNeedUpdate, fmi3Boolean* terminateSimulation,
                                              fmi3Boolean* nominalsOfContinuousStatesChanged,
                                              fmi3Boolean* valuesOfContinuousStatesChanged,
                                              fmi3Boolean* nextEventTimeDefined, fmi3Float64* nextEventTime) noexcept {
  return run(Fmi3Call::UpdateDiscreteStates, false, [&] {
    if (discreteStatesNeedUpdate == nullptr || terminateSimulation == nullptr ||
        nominalsOfContinuousStatesChanged == nullptr || valuesOfContinuousStatesChanged == nullptr ||
        nextEventTimeDefined == nullptr || nextEventTime == nullptr)
      throw refusal("an output argument pointer is NULL");
    // A sampled instant is computed when its clock is active and settles at once (no event
    // iteration of its own); the next ticks follow from the clocks' intervals, not from a time
    // event, and no continuous state is reinitialised.
    *discreteStatesNeedUpdate = false;
    *terminateSimulation = false;
    *nominalsOfContinuousStatesChanged = false;
    *valuesOfContinuousStatesChanged = false;
    *nextEventTimeDefined = false;
    *nextEventTime = 0.0;
    logCall(Fmi3Call::UpdateDiscreteStates, [] {
      return std::string("discreteStatesNeedUpdate=false, terminateSimulation=false, nextEventTimeDefined=false");
    });
    return fmi3OK;
  });
}

fmi3Status Fmi3Instance::terminate() noexcept {
  return run(Fmi3Call::Terminate, false, [&] {
    const fmi3Status status = fromInner(inner_->terminate());
    if (status != fmi3OK) return status;
    state_ = Fmi3State::Terminated;
    holding_ = false;
    return fmi3OK;
  });
}

fmi3Status Fmi3Instance::reset() noexcept {
  return run(Fmi3Call::Reset, false, [&] {
    const fmi3Status status = fromInner(inner_->reset());
    if (status != fmi3OK) return status;
    state_ = Fmi3State::Instantiated;
    startTime_ = 0.0;
    for (ClockTicks& t : ticks_) t = ClockTicks{};
    holding_ = false;
    return fmi3OK;
  });
}

// ---- Values --------------------------------------------------------------------------------------

const md::Fmi3ExportVariable& Fmi3Instance::variableFor(const fmi3ValueReference vr, md::Fmi3ExportType type) const {
  const md::Fmi3ExportVariable* v = definition_.variable(vr);
  if (v == nullptr)
    throw refusal("value reference " + std::to_string(vr) + " is not a variable of " + definition_.modelIdentifier());
  const bool enumeration = v->type == md::Fmi3ExportType::Enumeration;
  if (v->type != type)
    throw refusal("value reference " + std::to_string(vr) + " ('" + v->name + "') is " +
                  (enumeration ? "an Enumeration, read and set with fmi3GetInt64 and fmi3SetInt64 (section 2.2.7.2)"
                               : std::string("a ") + typeName(v->type) + " variable") +
                  ", not " + (type == md::Fmi3ExportType::Enumeration ? "an Int64 or Enumeration" : typeName(type)));
  return *v;
}

void Fmi3Instance::expand(Fmi3Call call, const fmi3ValueReference vr[], size_t nvr, md::Fmi3ExportType type,
                          size_t nValues, const void* values) {
  (void)call;
  if (nvr > 0 && vr == nullptr) throw refusal("valueReferences[] is NULL with nValueReferences = " + std::to_string(nvr));
  if (nValues > 0 && values == nullptr) throw refusal("values[] is NULL with nValues = " + std::to_string(nValues));
  elements_.clear();
  references_.clear();
  for (size_t i = 0; i < nvr; ++i) {
    const md::Fmi3ExportVariable& v = variableFor(vr[i], type);
    if (v.elements.empty()) {
      elements_.push_back(kTimeElement);
      continue;
    }
    for (const std::size_t e : v.elements) {
      elements_.push_back(e);
      references_.push_back(definition_.fmi2Reference(e));
    }
  }
  // Section 2.2.7.2: nValues is the number of values of all the variables together (arrays serialised).
  if (elements_.size() != nValues)
    throw refusal("nValues = " + std::to_string(nValues) + ", but the " + std::to_string(nvr) +
                  " value references hold " + std::to_string(elements_.size()) + " values");
}

fmi3Status Fmi3Instance::refreshOutputs() {
  // A read of no values: the generic instance computes the outputs of the current point when an
  // input, a parameter or the time changed since it last did, as before any read.
  const Serving quiet(bridge_, bridge_.serving(), true);
  if (state_ == Fmi3State::Instantiated) return fmi3OK;
  return fromInner(inner_->getReal(nullptr, 0, nullptr));
}

Fmi3Instance::HeldValue Fmi3Instance::currentValue(std::size_t element) const {
  HeldValue v;
  switch (definition_.fmi2().declarations()[element].type) {
    case md::VariableType::Real: v.real = inner_->slave().getReal(element); break;
    case md::VariableType::Integer:
    case md::VariableType::Enumeration: v.integer = inner_->slave().getInteger(element); break;
    case md::VariableType::Boolean: v.boolean = inner_->slave().getBoolean(element); break;
    default: break;
  }
  return v;
}

void Fmi3Instance::holdDiscreteOutputs() {
  holding_ = eventModeUsed_;
  if (!holding_) return;
  const auto& outputs = definition_.discreteOutputs();
  for (std::size_t slot = 0; slot < outputs.size(); ++slot) held_[slot] = currentValue(outputs[slot]);
}

bool Fmi3Instance::heldOutputsChanged() const {
  const auto& outputs = definition_.discreteOutputs();
  for (std::size_t slot = 0; slot < outputs.size(); ++slot) {
    const HeldValue now = currentValue(outputs[slot]);
    // Bit patterns: a held NaN that stays NaN is no change.
    if (std::memcmp(&now.real, &held_[slot].real, sizeof now.real) != 0 || now.integer != held_[slot].integer ||
        now.boolean != held_[slot].boolean)
      return true;
  }
  return false;
}

fmi3Status Fmi3Instance::getFloat64(const fmi3ValueReference vr[], size_t nvr, fmi3Float64 values[],
                                    size_t nValues) noexcept {
  return run(Fmi3Call::GetFloat64, false, [&] {
    expand(Fmi3Call::GetFloat64, vr, nvr, md::Fmi3ExportType::Float64, nValues, values);
    if (state_ == Fmi3State::Instantiated) {
      // Section 2.3.2: the start values (or those set since); nothing is computed before initialisation.
      for (std::size_t k = 0; k < elements_.size(); ++k)
        values[k] = elements_[k] == kTimeElement ? 0.0 : inner_->slave().getReal(elements_[k]);
      return fmi3OK;
    }
    reals_.resize(references_.size());
    const fmi3Status status = fromInner(inner_->getReal(references_.data(), references_.size(), reals_.data()));
    if (status != fmi3OK) return status;
    std::size_t j = 0;
    const bool hold = holding();
    for (std::size_t k = 0; k < elements_.size(); ++k) {
      const std::size_t e = elements_[k];
      if (e == kTimeElement) {
        values[k] = inner_->time();
        continue;
      }
      values[k] = reals_[j++];
      if (hold && definition_.discreteSlot(e) >= 0) values[k] = held_[static_cast<std::size_t>(definition_.discreteSlot(e))].real;
    }
    return fmi3OK;
  });
}

fmi3Status Fmi3Instance::getInt32(const fmi3ValueReference vr[], size_t nvr, fmi3Int32 values[], size_t nValues) noexcept {
  return run(Fmi3Call::GetInt32, false, [&] {
    expand(Fmi3Call::GetInt32, vr, nvr, md::Fmi3ExportType::Int32, nValues, values);
    if (state_ == Fmi3State::Instantiated) {
      for (std::size_t k = 0; k < elements_.size(); ++k) values[k] = inner_->slave().getInteger(elements_[k]);
      return fmi3OK;
    }
    static_assert(std::is_same_v<fmi3Int32, fmi2Integer>, "fmi3Int32 and fmi2Integer are both int32_t");
    const fmi3Status status = fromInner(inner_->getInteger(references_.data(), references_.size(), values));
    if (status != fmi3OK) return status;
    if (holding())
      for (std::size_t k = 0; k < elements_.size(); ++k)
        if (definition_.discreteSlot(elements_[k]) >= 0)
          values[k] = held_[static_cast<std::size_t>(definition_.discreteSlot(elements_[k]))].integer;
    return fmi3OK;
  });
}

fmi3Status Fmi3Instance::getInt64(const fmi3ValueReference vr[], size_t nvr, fmi3Int64 values[], size_t nValues) noexcept {
  return run(Fmi3Call::GetInt64, false, [&] {
    // The project's Int64 values are its Enumerations (section 2.2.7.2), stored as 32-bit integers.
    expand(Fmi3Call::GetInt64, vr, nvr, md::Fmi3ExportType::Enumeration, nValues, values);
    integers_.resize(elements_.size());
    if (state_ == Fmi3State::Instantiated) {
      for (std::size_t k = 0; k < elements_.size(); ++k) integers_[k] = inner_->slave().getInteger(elements_[k]);
    } else {
      const fmi3Status status = fromInner(inner_->getInteger(references_.data(), references_.size(), integers_.data()));
      if (status != fmi3OK) return status;
    }
    const bool hold = holding();
    for (std::size_t k = 0; k < elements_.size(); ++k) {
      const std::int32_t slot = definition_.discreteSlot(elements_[k]);
      values[k] = hold && slot >= 0 ? held_[static_cast<std::size_t>(slot)].integer : integers_[k];
    }
    return fmi3OK;
  });
}

fmi3Status Fmi3Instance::getBoolean(const fmi3ValueReference vr[], size_t nvr, fmi3Boolean values[],
                                    size_t nValues) noexcept {
  return run(Fmi3Call::GetBoolean, false, [&] {
    expand(Fmi3Call::GetBoolean, vr, nvr, md::Fmi3ExportType::Boolean, nValues, values);
    booleans_.resize(elements_.size());
    if (state_ == Fmi3State::Instantiated) {
      for (std::size_t k = 0; k < elements_.size(); ++k)
        booleans_[k] = inner_->slave().getBoolean(elements_[k]) ? fmi2True : fmi2False;
    } else {
      const fmi3Status status = fromInner(inner_->getBoolean(references_.data(), references_.size(), booleans_.data()));
      if (status != fmi3OK) return status;
    }
    const bool hold = holding();
    for (std::size_t k = 0; k < elements_.size(); ++k) {
      const std::int32_t slot = definition_.discreteSlot(elements_[k]);
      values[k] = hold && slot >= 0 ? held_[static_cast<std::size_t>(slot)].boolean : booleans_[k] != fmi2False;
    }
    return fmi3OK;
  });
}

fmi3Status Fmi3Instance::getString(const fmi3ValueReference vr[], size_t nvr, fmi3String values[], size_t nValues) noexcept {
  return run(Fmi3Call::GetString, false, [&] {
    expand(Fmi3Call::GetString, vr, nvr, md::Fmi3ExportType::String, nValues, values);
    if (state_ == Fmi3State::Instantiated) {
      // The pointers stay valid until the value changes (section 2.2.7.2).
      for (std::size_t k = 0; k < elements_.size(); ++k) values[k] = inner_->slave().getString(elements_[k]).c_str();
      return fmi3OK;
    }
    return fromInner(inner_->getString(references_.data(), references_.size(), values));
  });
}

fmi3Status Fmi3Instance::setFloat64(const fmi3ValueReference vr[], size_t nvr, const fmi3Float64 values[],
                                    size_t nValues) noexcept {
  return run(Fmi3Call::SetFloat64, false, [&] {
    expand(Fmi3Call::SetFloat64, vr, nvr, md::Fmi3ExportType::Float64, nValues, values);
    if (references_.size() != elements_.size())
      throw refusal("'time' is the independent variable: fmi3SetFloat64 may not set it (section 2.4.7.4; "
                    "fmi3EnterInitializationMode and fmi3DoStep set the time)");
    // The values are in the order of references_: the generic instance checks every one (range,
    // finiteness, whether it may be set now) before it writes any.
    return fromInner(inner_->setReal(references_.data(), references_.size(), values));
  });
}

fmi3Status Fmi3Instance::setInt32(const fmi3ValueReference vr[], size_t nvr, const fmi3Int32 values[], size_t nValues) noexcept {
  return run(Fmi3Call::SetInt32, false, [&] {
    expand(Fmi3Call::SetInt32, vr, nvr, md::Fmi3ExportType::Int32, nValues, values);
    return fromInner(inner_->setInteger(references_.data(), references_.size(), values));
  });
}

fmi3Status Fmi3Instance::setInt64(const fmi3ValueReference vr[], size_t nvr, const fmi3Int64 values[], size_t nValues) noexcept {
  return run(Fmi3Call::SetInt64, false, [&] {
    expand(Fmi3Call::SetInt64, vr, nvr, md::Fmi3ExportType::Enumeration, nValues, values);
    integers_.resize(elements_.size());
    for (std::size_t k = 0; k < elements_.size(); ++k) {
      if (values[k] < std::numeric_limits<std::int32_t>::min() || values[k] > std::numeric_limits<std::int32_t>::max()) {
        const md::VariableDeclaration& d = definition_.fmi2().declarations()[elements_[k]];
        throw refusal("variable '" + d.name + "' = " + std::to_string(values[k]) + " is out of range: allowed " +
                      (d.integerMin ? std::to_string(*d.integerMin) : "-2147483648") + " <= " + d.name + " <= " +
                      (d.integerMax ? std::to_string(*d.integerMax) : "2147483647"));
      }
      integers_[k] = static_cast<fmi2Integer>(values[k]);
    }
    return fromInner(inner_->setInteger(references_.data(), references_.size(), integers_.data()));
  });
}

fmi3Status Fmi3Instance::setBoolean(const fmi3ValueReference vr[], size_t nvr, const fmi3Boolean values[],
                                    size_t nValues) noexcept {
  return run(Fmi3Call::SetBoolean, false, [&] {
    expand(Fmi3Call::SetBoolean, vr, nvr, md::Fmi3ExportType::Boolean, nValues, values);
    booleans_.resize(elements_.size());
    for (std::size_t k = 0; k < elements_.size(); ++k) booleans_[k] = values[k] ? fmi2True : fmi2False;
    return fromInner(inner_->setBoolean(references_.data(), references_.size(), booleans_.data()));
  });
}

fmi3Status Fmi3Instance::setString(const fmi3ValueReference vr[], size_t nvr, const fmi3String values[],
                                   size_t nValues) noexcept {
  return run(Fmi3Call::SetString, false, [&] {
    expand(Fmi3Call::SetString, vr, nvr, md::Fmi3ExportType::String, nValues, values);
    return fromInner(inner_->setString(references_.data(), references_.size(), values));
  });
}

fmi3Status Fmi3Instance::accessAbsentType(Fmi3Call call, const fmi3ValueReference vr[], size_t nvr) noexcept {
  return run(call, false, [&] {
    if (nvr > 0 && vr == nullptr) throw refusal("valueReferences[] is NULL with nValueReferences = " + std::to_string(nvr));
    for (size_t i = 0; i < nvr; ++i) {
      const md::Fmi3ExportVariable* v = definition_.variable(vr[i]);
      if (v == nullptr)
        throw refusal("value reference " + std::to_string(vr[i]) + " is not a variable of " + definition_.modelIdentifier());
      throw refusal("value reference " + std::to_string(vr[i]) + " ('" + v->name + "') is a" +
                    (v->type == md::Fmi3ExportType::Int32 || v->type == md::Fmi3ExportType::Enumeration ? "n " : " ") +
                    typeName(v->type) + " variable: " + definition_.modelIdentifier() + " has no variable of the type of " +
                    toString(call));
    }
    return fmi3OK;
  });
}

// ---- Stepping ------------------------------------------------------------------------------------

fmi3Status Fmi3Instance::doStep(fmi3Float64 currentCommunicationPoint, fmi3Float64 communicationStepSize,
                                fmi3Boolean noSetFMUStatePriorToCurrentPoint, fmi3Boolean* eventHandlingNeeded,
                                fmi3Boolean* terminateSimulation, fmi3Boolean* earlyReturn,
                                fmi3Float64* lastSuccessfulTime) noexcept {
  return run(Fmi3Call::DoStep, false, [&] {
    if (eventHandlingNeeded == nullptr || terminateSimulation == nullptr || earlyReturn == nullptr ||
        lastSuccessfulTime == nullptr)
      throw refusal("an output argument pointer (eventHandlingNeeded, terminateSimulation, earlyReturn or "
                    "lastSuccessfulTime) is NULL");
    const double t = currentCommunicationPoint;
    // Without Event Mode the FMU samples at its own instants inside the step, as the FMI 2.0 version
    // does (section 4.4, hasEventMode: "to force the FMU to detect and handle events internally").
    const StepPlan plan = eventModeUsed_ ? planStep(t, communicationStepSize) : StepPlan{communicationStepSize};
    const fmi2Status status = inner_->doStep(t, plan.stepSize, noSetFMUStatePriorToCurrentPoint ? fmi2True : fmi2False);
    *terminateSimulation = false;  // a discarded step can be retried: the FMU never asks to stop
    *eventHandlingNeeded = false;
    *earlyReturn = false;
    *lastSuccessfulTime = t;
    if (status == fmi2Discard) {
      // The slave kept the state at the step's start: "the FMU is in the same state as before the call".
      inner_->resumeAfterDiscard();
      return fmi3Discard;
    }
    if (status != fmi2OK) return fromInner(status);
    *lastSuccessfulTime = inner_->time();
    if (!eventModeUsed_) return fmi3OK;
    commitTicks();
    *earlyReturn = plan.early;
    // An event at lastSuccessfulTime (section 4.2.1): a tick, or a discrete output that the step
    // changed (the rig's D/A update after its computation time), shown in the Event Mode to come.
    const fmi3Status refreshed = refreshOutputs();
    if (refreshed != fmi3OK) return refreshed;
    *eventHandlingNeeded = plan.endsOnTick || heldOutputsChanged();
    logCall(Fmi3Call::DoStep, [&] {
      return "eventHandlingNeeded=" + yesNo(*eventHandlingNeeded) + ", earlyReturn=" + yesNo(*earlyReturn) +
             ", lastSuccessfulTime=" + shortestNumber(*lastSuccessfulTime);
    });
    return fmi3OK;
  });
}

}  // namespace flexarm::fmu
