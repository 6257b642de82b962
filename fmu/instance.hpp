#pragma once
// One FMU instance behind the C ABI: the generic behaviour of every FMI 2.0 co-simulation function,
// written once: check the state, check pointers and counts, call the slave,
// catch every exception and turn it into a status and a log line.
//
// Statuses: a call the state machine forbids, a bad argument (NULL array, unknown value reference,
// non-finite or out-of-range value, wrong communication point) or an unsupported feature returns
// fmi2Error and changes nothing. A failure while the instance was being changed (model set-up at
// exitInitialization, a step) moves it to state Error, from which only fmi2FreeInstance,
// fmi2Reset, fmi2SetFMUstate and reading values for debugging are allowed. A step the solver could
// not finish returns fmi2Discard (state StepFailed) with the state at the step's start.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fmi2FunctionTypes.h"
#include "fmu/call_state.hpp"
#include "fmu/fmu_definition.hpp"
#include "fmu/instance_logger.hpp"

namespace flexarm::fmu {

struct SavedFmuState;

class Instance {
 public:
  static constexpr std::uint64_t kMarker = 0x464c58494e535431ull;  // "FLXINST1": guards against foreign pointers

  // fmi2Instantiate: returns nullptr after logging when the arguments are unusable.
  static Instance* instantiate(const FmuDefinition& definition, fmi2String instanceName, fmi2Type fmuType,
                               fmi2String fmuGUID, fmi2String fmuResourceLocation,
                               const fmi2CallbackFunctions* functions, fmi2Boolean loggingOn) noexcept;
  // The instance behind an fmi2Component, or nullptr when it is not one of ours.
  static Instance* fromComponent(fmi2Component component) noexcept;

  ~Instance();
  Instance(const Instance&) = delete;
  Instance& operator=(const Instance&) = delete;

  bool mayBeFreed() noexcept;

  fmi2Status setDebugLogging(fmi2Boolean loggingOn, std::size_t count, const fmi2String categories[]) noexcept;
  fmi2Status setupExperiment(fmi2Boolean toleranceDefined, fmi2Real tolerance, fmi2Real startTime,
                             fmi2Boolean stopTimeDefined, fmi2Real stopTime) noexcept;
  fmi2Status enterInitializationMode() noexcept;
  fmi2Status exitInitializationMode() noexcept;
  fmi2Status terminate() noexcept;
  fmi2Status reset() noexcept;

  fmi2Status getReal(const fmi2ValueReference vr[], std::size_t n, fmi2Real value[]) noexcept;
  fmi2Status getInteger(const fmi2ValueReference vr[], std::size_t n, fmi2Integer value[]) noexcept;
  fmi2Status getBoolean(const fmi2ValueReference vr[], std::size_t n, fmi2Boolean value[]) noexcept;
  fmi2Status getString(const fmi2ValueReference vr[], std::size_t n, fmi2String value[]) noexcept;
  fmi2Status setReal(const fmi2ValueReference vr[], std::size_t n, const fmi2Real value[]) noexcept;
  fmi2Status setInteger(const fmi2ValueReference vr[], std::size_t n, const fmi2Integer value[]) noexcept;
  fmi2Status setBoolean(const fmi2ValueReference vr[], std::size_t n, const fmi2Boolean value[]) noexcept;
  fmi2Status setString(const fmi2ValueReference vr[], std::size_t n, const fmi2String value[]) noexcept;

  fmi2Status getFmuState(fmi2FMUstate* state) noexcept;
  fmi2Status setFmuState(fmi2FMUstate state) noexcept;
  fmi2Status freeFmuState(fmi2FMUstate* state) noexcept;
  fmi2Status serializedFmuStateSize(fmi2FMUstate state, std::size_t* size) noexcept;
  fmi2Status serializeFmuState(fmi2FMUstate state, fmi2Byte bytes[], std::size_t size) noexcept;
  fmi2Status deserializeFmuState(const fmi2Byte bytes[], std::size_t size, fmi2FMUstate* state) noexcept;

  fmi2Status getDirectionalDerivative(const fmi2ValueReference unknownRefs[], std::size_t unknownCount,
                                      const fmi2ValueReference knownRefs[], std::size_t knownCount,
                                      const fmi2Real knownDeltas[], fmi2Real unknownDeltas[]) noexcept;
  fmi2Status setRealInputDerivatives(const fmi2ValueReference vr[], std::size_t n, const fmi2Integer order[],
                                     const fmi2Real value[]) noexcept;
  fmi2Status getRealOutputDerivatives(const fmi2ValueReference vr[], std::size_t n, const fmi2Integer order[],
                                      fmi2Real value[]) noexcept;

  fmi2Status doStep(fmi2Real currentCommunicationPoint, fmi2Real communicationStepSize,
                    fmi2Boolean noSetFMUStatePriorToCurrentPoint) noexcept;
  fmi2Status cancelStep() noexcept;
  fmi2Status getStatus(fmi2StatusKind kind, fmi2Status* value) noexcept;
  fmi2Status getRealStatus(fmi2StatusKind kind, fmi2Real* value) noexcept;
  fmi2Status getIntegerStatus(fmi2StatusKind kind, fmi2Integer* value) noexcept;
  fmi2Status getBooleanStatus(fmi2StatusKind kind, fmi2Boolean* value) noexcept;
  fmi2Status getStringStatus(fmi2StatusKind kind, fmi2String* value) noexcept;

  CallState state() const { return state_; }

  // For the FMI 3.0 layer, which runs its calls on an instance of this one (fmu/fmi3_instance.hpp).
  InstanceLogger& logger() { return logger_; }
  const Slave& slave() const { return *slave_; }
  double time() const { return time_; }
  // After fmi2Discard (StepFailed) the slave holds the state at the step's start: FMI 3.0 leaves
  // the instance "in the same state as before the call" (section 2.2.4, fmi3Discard), so that a
  // step may be retried, which FMI 2.0's StepFailed does not allow.
  void resumeAfterDiscard() {
    if (state_ == CallState::StepFailed) state_ = CallState::StepComplete;
  }

 private:
  Instance(const FmuDefinition& definition, std::string name, std::string resourceLocation,
           const fmi2CallbackFunctions& functions, bool loggingOn);

  // Logs the call with its arguments (category logCalls; `arguments` is nullptr for the getters,
  // which log after the read, with the values), checks the state, runs the body and turns every
  // exception into a status and a log line.
  template <class Arguments, class Body>
  fmi2Status run(Call call, Arguments&& arguments, Body&& body) noexcept;
  template <class T, class Read>
  fmi2Status getValues(Call call, md::VariableType type, const fmi2ValueReference vr[], std::size_t n, T value[],
                       Read read) noexcept;
  template <class T, class Check, class Write>
  fmi2Status setValues(Call call, md::VariableType type, const fmi2ValueReference vr[], std::size_t n,
                       const T value[], Check check, Write write) noexcept;
  void logError(Call call, const std::string& message);
  template <class Arguments>
  void logCall(Call call, Arguments&& arguments);
  std::size_t indexFor(Call call, md::VariableType type, fmi2ValueReference vr) const;
  std::string nameOf(md::VariableType type, fmi2ValueReference vr) const;
  template <class T>
  std::string namedValues(md::VariableType type, const fmi2ValueReference vr[], std::size_t n, const T value[]) const;
  std::string refsText(md::VariableType type, const fmi2ValueReference vr[], std::size_t n) const;
  void requireSettable(Call call, std::size_t index) const;
  void refreshOutputsIfNeeded();
  SavedFmuState* ownedState(fmi2FMUstate state, Call call) const;
  std::vector<std::uint8_t> captureState() const;
  void restoreState(const std::vector<std::uint8_t>& bytes);

  std::uint64_t marker_ = kMarker;
  const FmuDefinition& definition_;
  std::string resourceLocation_;
  InstanceLogger logger_;
  std::unique_ptr<Slave> slave_;
  CallState state_ = CallState::Instantiated;
  ExperimentSetup experiment_;
  double time_ = 0.0;
  double lastSuccessfulTime_ = 0.0;
  fmi2Status lastStepStatus_ = fmi2OK;
  // True when an input, a parameter or the time changed since the slave last computed its outputs
  // (refreshOutputsIfNeeded).
  bool outputsStale_ = true;
  std::vector<std::unique_ptr<SavedFmuState>> savedStates_;
};

}  // namespace flexarm::fmu
