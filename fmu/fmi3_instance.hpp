#pragma once
// One FMI 3.0 co-simulation instance: the FMI 3.0 C ABI over the same generic instance that serves
// FMI 2.0 (fmu/instance.hpp), and so over the same Slave, the same checks, the same state format
// and the same results bit for bit. This layer adds only what FMI 3.0 says differently:
//   - its state machine (fmi3_call_state.hpp) and its functions (instantiation arguments,
//     fmi3EnterInitializationMode with the experiment, Event and Step Mode, fmi3DoStep's results);
//   - arrays and value references unique over all types (md::exportFmi3): a value reference names
//     a whole array, whose elements are the FMI 2.0 scalars; Int64 for Enumerations, one-byte
//     Booleans, the independent variable `time`;
//   - clocks (fmu/fmi3_instance_clocks.cpp), adjoint and output derivatives, and an FMU state that
//     wraps the generic one with the FMI 3.0 layer's own part.
// Every function has one shape: check the state, check pointers and counts, run the call (on the
// generic instance), catch every exception and turn it into a status and a log line. A refusal
// (bad argument, a call the state machine forbids) returns fmi3Error and changes nothing; a failure
// while the instance was changing leaves it in Error (only free, reset, set a saved FMU state, or
// read values for debugging). A step the solver cannot finish returns fmi3Discard with the
// instance as before the call (section 2.2.4), so that it may be retried with a smaller step.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fmi3FunctionTypes.h"
#include "fmu/fmi3_call_state.hpp"
#include "fmu/fmi3_definition.hpp"
#include "fmu/fmi3_log_bridge.hpp"
#include "fmu/instance.hpp"

namespace flexarm::fmu {

struct Fmi3SavedState;

// The arguments of fmi3InstantiateCoSimulation (section 2.3.1), in its order.
struct Fmi3InstantiateArguments {
  fmi3String instanceName = nullptr;
  fmi3String instantiationToken = nullptr;
  fmi3String resourcePath = nullptr;
  fmi3Boolean visible = false;
  fmi3Boolean loggingOn = false;
  fmi3Boolean eventModeUsed = false;
  fmi3Boolean earlyReturnAllowed = false;
  const fmi3ValueReference* requiredIntermediateVariables = nullptr;
  size_t nRequiredIntermediateVariables = 0;
  fmi3InstanceEnvironment instanceEnvironment = nullptr;
  fmi3LogMessageCallback logMessage = nullptr;
  fmi3IntermediateUpdateCallback intermediateUpdate = nullptr;
};

class Fmi3Instance {
 public:
  static constexpr std::uint64_t kMarker = 0x464c58494e535433ull;  // "FLXINST3": guards against foreign pointers

  // fmi3InstantiateCoSimulation: nullptr after logging (through logMessage) when the arguments are unusable.
  static Fmi3Instance* instantiate(const Fmi3Definition& definition, const Fmi3InstantiateArguments& arguments) noexcept;
  // fmi3InstantiateModelExchange and fmi3InstantiateScheduledExecution: logs that this FMU is a
  // co-simulation FMU only and returns nullptr.
  static Fmi3Instance* refuseInterface(const char* function, fmi3InstanceEnvironment environment,
                                       fmi3LogMessageCallback logMessage) noexcept;
  // The instance behind an fmi3Instance, or nullptr when it is not one of ours.
  static Fmi3Instance* fromHandle(fmi3Instance handle) noexcept;

  ~Fmi3Instance();
  Fmi3Instance(const Fmi3Instance&) = delete;
  Fmi3Instance& operator=(const Fmi3Instance&) = delete;

  bool mayBeFreed() noexcept;

  fmi3Status setDebugLogging(fmi3Boolean loggingOn, size_t nCategories, const fmi3String categories[]) noexcept;
  fmi3Status enterInitializationMode(fmi3Boolean toleranceDefined, fmi3Float64 tolerance, fmi3Float64 startTime,
                                     fmi3Boolean stopTimeDefined, fmi3Float64 stopTime) noexcept;
  fmi3Status exitInitializationMode() noexcept;
  fmi3Status enterEventMode() noexcept;
  fmi3Status terminate() noexcept;
  fmi3Status reset() noexcept;

  fmi3Status getFloat64(const fmi3ValueReference vr[], size_t nvr, fmi3Float64 values[], size_t nValues) noexcept;
  fmi3Status getInt32(const fmi3ValueReference vr[], size_t nvr, fmi3Int32 values[], size_t nValues) noexcept;
  fmi3Status getInt64(const fmi3ValueReference vr[], size_t nvr, fmi3Int64 values[], size_t nValues) noexcept;
  fmi3Status getBoolean(const fmi3ValueReference vr[], size_t nvr, fmi3Boolean values[], size_t nValues) noexcept;
  fmi3Status getString(const fmi3ValueReference vr[], size_t nvr, fmi3String values[], size_t nValues) noexcept;
  fmi3Status setFloat64(const fmi3ValueReference vr[], size_t nvr, const fmi3Float64 values[], size_t nValues) noexcept;
  fmi3Status setInt32(const fmi3ValueReference vr[], size_t nvr, const fmi3Int32 values[], size_t nValues) noexcept;
  fmi3Status setInt64(const fmi3ValueReference vr[], size_t nvr, const fmi3Int64 values[], size_t nValues) noexcept;
  fmi3Status setBoolean(const fmi3ValueReference vr[], size_t nvr, const fmi3Boolean values[], size_t nValues) noexcept;
  fmi3Status setString(const fmi3ValueReference vr[], size_t nvr, const fmi3String values[], size_t nValues) noexcept;
  // The get and set functions of the types these FMUs have no variable of (Float32, Int8, UInt8,
  // Int16, UInt16, UInt32, UInt64, Binary): every value reference is refused, naming its variable.
  fmi3Status accessAbsentType(Fmi3Call call, const fmi3ValueReference vr[], size_t nvr) noexcept;

  fmi3Status getClock(const fmi3ValueReference vr[], size_t nvr, fmi3Clock values[]) noexcept;
  fmi3Status setClock(const fmi3ValueReference vr[], size_t nvr, const fmi3Clock values[]) noexcept;
  fmi3Status getIntervalDecimal(const fmi3ValueReference vr[], size_t nvr, fmi3Float64 intervals[],
                                fmi3IntervalQualifier qualifiers[]) noexcept;
  fmi3Status getShiftDecimal(const fmi3ValueReference vr[], size_t nvr, fmi3Float64 shifts[]) noexcept;
  fmi3Status setIntervalDecimal(const fmi3ValueReference vr[], size_t nvr, const fmi3Float64 intervals[]) noexcept;
  // The fraction variants (supportsFraction = false) and fmi3SetShiftDecimal (a fixed clock's shift
  // is the FMU's): refused.
  fmi3Status refuseClockFunction(Fmi3Call call, const char* reason) noexcept;

  // Per-element dependencies (providesPerElementDependencies = false), configuration mode (no
  // structural parameters), and the functions of Model Exchange and Scheduled Execution: refused
  // with the reason, the state unchanged.
  fmi3Status refuse(Fmi3Call call, const char* reason) noexcept;
  fmi3Status refuseOtherInterface(const char* function) noexcept;

  fmi3Status getFmuState(fmi3FMUState* state) noexcept;
  fmi3Status setFmuState(fmi3FMUState state) noexcept;
  fmi3Status freeFmuState(fmi3FMUState* state) noexcept;
  fmi3Status serializedFmuStateSize(fmi3FMUState state, size_t* size) noexcept;
  fmi3Status serializeFmuState(fmi3FMUState state, fmi3Byte bytes[], size_t size) noexcept;
  fmi3Status deserializeFmuState(const fmi3Byte bytes[], size_t size, fmi3FMUState* state) noexcept;

  fmi3Status getDirectionalDerivative(const fmi3ValueReference unknowns[], size_t nUnknowns,
                                      const fmi3ValueReference knowns[], size_t nKnowns, const fmi3Float64 seed[],
                                      size_t nSeed, fmi3Float64 sensitivity[], size_t nSensitivity) noexcept;
  fmi3Status getAdjointDerivative(const fmi3ValueReference unknowns[], size_t nUnknowns,
                                  const fmi3ValueReference knowns[], size_t nKnowns, const fmi3Float64 seed[],
                                  size_t nSeed, fmi3Float64 sensitivity[], size_t nSensitivity) noexcept;
  fmi3Status getOutputDerivatives(const fmi3ValueReference vr[], size_t nvr, const fmi3Int32 orders[],
                                  fmi3Float64 values[], size_t nValues) noexcept;

  fmi3Status evaluateDiscreteStates() noexcept;
  fmi3Status updateDiscreteStates(fmi3Boolean* discreteStatesNeedUpdate, fmi3Boolean* terminateSimulation,
                                  fmi3Boolean* nominalsOfContinuousStatesChanged,
                                  fmi3Boolean* valuesOfContinuousStatesChanged, fmi3Boolean* nextEventTimeDefined,
                                  fmi3Float64* nextEventTime) noexcept;
  fmi3Status enterStepMode() noexcept;
  fmi3Status doStep(fmi3Float64 currentCommunicationPoint, fmi3Float64 communicationStepSize,
                    fmi3Boolean noSetFMUStatePriorToCurrentPoint, fmi3Boolean* eventHandlingNeeded,
                    fmi3Boolean* terminateSimulation, fmi3Boolean* earlyReturn,
                    fmi3Float64* lastSuccessfulTime) noexcept;

  Fmi3State state() const { return state_; }

 private:
  Fmi3Instance(const Fmi3Definition& definition, const Fmi3InstantiateArguments& arguments);

  // Where the value of each position of a get or set call comes from: an element of the generic
  // instance's variables (its position in the FMI 2.0 table), or the independent variable.
  static constexpr std::size_t kTimeElement = static_cast<std::size_t>(-1);
  // A clock's ticks t_start + k * interval and what Event Mode did with them.
  struct ClockTicks {
    std::int64_t next = 0;       // the first tick not yet committed by a step
    bool activated = false;      // fmi3SetClock activated tick `next` in this Event Mode
    std::optional<double> reportedInterval;  // what fmi3GetIntervalDecimal last said
  };
  // A discrete output as the last Event Mode left it (shown in Step Mode with Event Mode used).
  struct HeldValue {
    double real = 0.0;
    std::int32_t integer = 0;
    bool boolean = false;
  };

  // The error of a refused call: nothing changed (run() logs it and returns fmi3Error).
  static Error refusal(const std::string& message) { return Error(ErrorCode::InvalidArgument, message); }
  template <class Body>
  fmi3Status run(Fmi3Call call, bool muteInnerCalls, Body&& body) noexcept;
  template <class Arguments>
  void logCall(Fmi3Call call, Arguments&& arguments);
  void logError(Fmi3Call call, const std::string& message);
  // The generic instance's status as FMI 3.0's; an error that left it in Error leaves this one there.
  fmi3Status fromInner(fmi2Status status);

  // Checks the references of a get or set call against `type` and the value count, and fills
  // elements_ (one per value) and references_ (the FMI 2.0 references of the non-time elements).
  void expand(Fmi3Call call, const fmi3ValueReference vr[], size_t nvr, md::Fmi3ExportType type, size_t nValues,
              const void* values);
  const md::Fmi3ExportVariable& variableFor(const fmi3ValueReference vr, md::Fmi3ExportType type) const;
  bool holding() const { return holding_ && state_ == Fmi3State::StepMode; }
  // The outputs of the current point computed, as a read would (the generic instance's rule).
  fmi3Status refreshOutputs();
  void holdDiscreteOutputs();
  bool heldOutputsChanged() const;
  HeldValue currentValue(std::size_t element) const;

  // Clocks (fmi3_instance_clocks.cpp).
  double clockInterval(const md::Fmi3ExportVariable& clock) const;
  std::optional<std::int64_t> dueTick(std::size_t clock) const;
  // The length of the step from t that ends at or before the next tick; whether it ends on a tick.
  struct StepPlan {
    double stepSize = 0.0;
    bool endsOnTick = false;
    bool early = false;
  };
  StepPlan planStep(double t, double h) const;
  void commitTicks();
  std::size_t clockIndex(fmi3ValueReference vr, Fmi3Call call) const;

  // FMU states (fmi3_instance_state.cpp).
  Fmi3SavedState* ownedState(fmi3FMUState state) const;
  std::vector<std::uint8_t> captureExtras() const;
  struct Extras;
  Extras parseExtras(const std::vector<std::uint8_t>& bytes) const;
  void applyExtras(const Extras& extras);
  std::vector<std::uint8_t> serialized(const Fmi3SavedState& saved);

  std::uint64_t marker_ = kMarker;
  const Fmi3Definition& definition_;
  Fmi3LogBridge bridge_;  // before inner_: the generic instance logs through it until destroyed
  std::unique_ptr<Instance> inner_;
  Fmi3State state_ = Fmi3State::Instantiated;
  bool eventModeUsed_ = false;
  bool earlyReturnAllowed_ = false;
  double startTime_ = 0.0;
  std::vector<ClockTicks> ticks_;  // per definition_.clocks()
  bool holding_ = false;
  std::vector<HeldValue> held_;    // per definition_.discreteOutputs()
  std::vector<std::unique_ptr<Fmi3SavedState>> savedStates_;
  // Reused buffers of the get and set calls (no allocation per call once they have grown).
  std::vector<std::size_t> elements_;
  std::vector<fmi2ValueReference> references_;
  std::vector<fmi2ValueReference> knownReferences_;
  std::vector<double> reals_;
  std::vector<fmi2Integer> integers_;
  std::vector<fmi2Boolean> booleans_;
};

}  // namespace flexarm::fmu
