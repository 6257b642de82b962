#include "fmu/fmi3_call_state.hpp"

namespace flexarm::fmu {
namespace {

constexpr std::uint16_t bit(Fmi3State s) { return static_cast<std::uint16_t>(s); }

constexpr std::uint16_t kInstantiated = bit(Fmi3State::Instantiated);
constexpr std::uint16_t kConfiguration = bit(Fmi3State::ConfigurationMode) | bit(Fmi3State::ReconfigurationMode);
constexpr std::uint16_t kInit = bit(Fmi3State::InitializationMode);
constexpr std::uint16_t kEvent = bit(Fmi3State::EventMode);
constexpr std::uint16_t kStep = bit(Fmi3State::StepMode);
constexpr std::uint16_t kIntermediate = bit(Fmi3State::IntermediateUpdateMode);
constexpr std::uint16_t kTerminated = bit(Fmi3State::Terminated);
constexpr std::uint16_t kError = bit(Fmi3State::Error);

// Super state FMU State Settable (2.3.1): every state but Intermediate Update Mode.
constexpr std::uint16_t kSettable = kInstantiated | kConfiguration | kInit | kEvent | kStep | kTerminated | kError;
// Super state Initialized (2.3.4): Event, Step (and Intermediate Update) Mode.
constexpr std::uint16_t kInitialized = kEvent | kStep;

std::uint16_t mask(Fmi3Call call) {
  switch (call) {
    case Fmi3Call::InstantiateCoSimulation: return 0;
    case Fmi3Call::FreeInstance: return kSettable;
    case Fmi3Call::SetDebugLogging: return kSettable | kIntermediate;
    case Fmi3Call::EnterInitializationMode: return kInstantiated;
    case Fmi3Call::ExitInitializationMode: return kInit;
    case Fmi3Call::EnterEventMode: return kStep;
    case Fmi3Call::Terminate: return kInitialized;
    case Fmi3Call::Reset: return kSettable;
    // Instantiated: "Get variable start values" (2.3.2); Error: for debugging only.
    case Fmi3Call::GetFloat32: case Fmi3Call::GetFloat64: case Fmi3Call::GetInt8: case Fmi3Call::GetUInt8:
    case Fmi3Call::GetInt16: case Fmi3Call::GetUInt16: case Fmi3Call::GetInt32: case Fmi3Call::GetUInt32:
    case Fmi3Call::GetInt64: case Fmi3Call::GetUInt64: case Fmi3Call::GetBoolean: case Fmi3Call::GetString:
    case Fmi3Call::GetBinary:
      return kInstantiated | kInit | kEvent | kStep | kTerminated | kError;
    // Which variable may be set in which of these states is the instance's per-variable rule.
    case Fmi3Call::SetFloat32: case Fmi3Call::SetFloat64: case Fmi3Call::SetInt8: case Fmi3Call::SetUInt8:
    case Fmi3Call::SetInt16: case Fmi3Call::SetUInt16: case Fmi3Call::SetInt32: case Fmi3Call::SetUInt32:
    case Fmi3Call::SetInt64: case Fmi3Call::SetUInt64: case Fmi3Call::SetBoolean: case Fmi3Call::SetString:
    case Fmi3Call::SetBinary:
      return kInstantiated | kConfiguration | kInit | kEvent | kStep;
    case Fmi3Call::GetClock: return kEvent;
    case Fmi3Call::SetClock: return kEvent;
    case Fmi3Call::GetNumberOfVariableDependencies:
    case Fmi3Call::GetVariableDependencies: return kInit | kEvent | kStep | kTerminated;
    // A state is taken from a consistent instance only; restoring one is the way out of Error.
    case Fmi3Call::GetFMUState: return kInstantiated | kInit | kEvent | kStep | kTerminated;
    case Fmi3Call::SetFMUState:
    case Fmi3Call::FreeFMUState:
    case Fmi3Call::SerializedFMUStateSize:
    case Fmi3Call::SerializeFMUState:
    case Fmi3Call::DeserializeFMUState: return kSettable;
    case Fmi3Call::GetDirectionalDerivative:
    case Fmi3Call::GetAdjointDerivative: return kInit | kEvent | kStep | kTerminated;
    case Fmi3Call::EnterConfigurationMode: return kInstantiated | kEvent | kStep;
    case Fmi3Call::ExitConfigurationMode: return kConfiguration;
    case Fmi3Call::GetIntervalDecimal:
    case Fmi3Call::GetIntervalFraction:
    case Fmi3Call::GetShiftDecimal:
    case Fmi3Call::GetShiftFraction: return kInit | kEvent;
    case Fmi3Call::SetIntervalDecimal:
    case Fmi3Call::SetIntervalFraction:
    case Fmi3Call::SetShiftDecimal:
    case Fmi3Call::SetShiftFraction: return kInit | kEvent;
    case Fmi3Call::EvaluateDiscreteStates:
    case Fmi3Call::UpdateDiscreteStates:
    case Fmi3Call::EnterStepMode: return kEvent;
    case Fmi3Call::GetOutputDerivatives: return kStep | kTerminated;
    case Fmi3Call::DoStep: return kStep;
  }
  return 0;
}

}  // namespace

bool isAllowed(Fmi3Call call, Fmi3State state) { return (mask(call) & bit(state)) != 0; }

const char* toString(Fmi3State state) {
  switch (state) {
    case Fmi3State::Instantiated: return "Instantiated";
    case Fmi3State::ConfigurationMode: return "ConfigurationMode";
    case Fmi3State::InitializationMode: return "InitializationMode";
    case Fmi3State::EventMode: return "EventMode";
    case Fmi3State::StepMode: return "StepMode";
    case Fmi3State::IntermediateUpdateMode: return "IntermediateUpdateMode";
    case Fmi3State::ReconfigurationMode: return "ReconfigurationMode";
    case Fmi3State::Terminated: return "Terminated";
    case Fmi3State::Error: return "Error";
  }
  return "Unknown";
}

const char* toString(Fmi3Call call) {
  switch (call) {
    case Fmi3Call::InstantiateCoSimulation: return "fmi3InstantiateCoSimulation";
    case Fmi3Call::FreeInstance: return "fmi3FreeInstance";
    case Fmi3Call::SetDebugLogging: return "fmi3SetDebugLogging";
    case Fmi3Call::EnterInitializationMode: return "fmi3EnterInitializationMode";
    case Fmi3Call::ExitInitializationMode: return "fmi3ExitInitializationMode";
    case Fmi3Call::EnterEventMode: return "fmi3EnterEventMode";
    case Fmi3Call::Terminate: return "fmi3Terminate";
    case Fmi3Call::Reset: return "fmi3Reset";
    case Fmi3Call::GetFloat32: return "fmi3GetFloat32";
    case Fmi3Call::GetFloat64: return "fmi3GetFloat64";
    case Fmi3Call::GetInt8: return "fmi3GetInt8";
    case Fmi3Call::GetUInt8: return "fmi3GetUInt8";
    case Fmi3Call::GetInt16: return "fmi3GetInt16";
    case Fmi3Call::GetUInt16: return "fmi3GetUInt16";
    case Fmi3Call::GetInt32: return "fmi3GetInt32";
    case Fmi3Call::GetUInt32: return "fmi3GetUInt32";
    case Fmi3Call::GetInt64: return "fmi3GetInt64";
    case Fmi3Call::GetUInt64: return "fmi3GetUInt64";
    case Fmi3Call::GetBoolean: return "fmi3GetBoolean";
    case Fmi3Call::GetString: return "fmi3GetString";
    case Fmi3Call::GetBinary: return "fmi3GetBinary";
    case Fmi3Call::SetFloat32: return "fmi3SetFloat32";
    case Fmi3Call::SetFloat64: return "fmi3SetFloat64";
    case Fmi3Call::SetInt8: return "fmi3SetInt8";
    case Fmi3Call::SetUInt8: return "fmi3SetUInt8";
    case Fmi3Call::SetInt16: return "fmi3SetInt16";
    case Fmi3Call::SetUInt16: return "fmi3SetUInt16";
    case Fmi3Call::SetInt32: return "fmi3SetInt32";
    case Fmi3Call::SetUInt32: return "fmi3SetUInt32";
    case Fmi3Call::SetInt64: return "fmi3SetInt64";
    case Fmi3Call::SetUInt64: return "fmi3SetUInt64";
    case Fmi3Call::SetBoolean: return "fmi3SetBoolean";
    case Fmi3Call::SetString: return "fmi3SetString";
    case Fmi3Call::SetBinary: return "fmi3SetBinary";
    case Fmi3Call::GetClock: return "fmi3GetClock";
    case Fmi3Call::SetClock: return "fmi3SetClock";
    case Fmi3Call::GetNumberOfVariableDependencies: return "fmi3GetNumberOfVariableDependencies";
    case Fmi3Call::GetVariableDependencies: return "fmi3GetVariableDependencies";
    case Fmi3Call::GetFMUState: return "fmi3GetFMUState";
    case Fmi3Call::SetFMUState: return "fmi3SetFMUState";
    case Fmi3Call::FreeFMUState: return "fmi3FreeFMUState";
    case Fmi3Call::SerializedFMUStateSize: return "fmi3SerializedFMUStateSize";
    case Fmi3Call::SerializeFMUState: return "fmi3SerializeFMUState";
    case Fmi3Call::DeserializeFMUState: return "fmi3DeserializeFMUState";
    case Fmi3Call::GetDirectionalDerivative: return "fmi3GetDirectionalDerivative";
    case Fmi3Call::GetAdjointDerivative: return "fmi3GetAdjointDerivative";
    case Fmi3Call::EnterConfigurationMode: return "fmi3EnterConfigurationMode";
    case Fmi3Call::ExitConfigurationMode: return "fmi3ExitConfigurationMode";
    case Fmi3Call::GetIntervalDecimal: return "fmi3GetIntervalDecimal";
    case Fmi3Call::GetIntervalFraction: return "fmi3GetIntervalFraction";
    case Fmi3Call::GetShiftDecimal: return "fmi3GetShiftDecimal";
    case Fmi3Call::GetShiftFraction: return "fmi3GetShiftFraction";
    case Fmi3Call::SetIntervalDecimal: return "fmi3SetIntervalDecimal";
    case Fmi3Call::SetIntervalFraction: return "fmi3SetIntervalFraction";
    case Fmi3Call::SetShiftDecimal: return "fmi3SetShiftDecimal";
    case Fmi3Call::SetShiftFraction: return "fmi3SetShiftFraction";
    case Fmi3Call::EvaluateDiscreteStates: return "fmi3EvaluateDiscreteStates";
    case Fmi3Call::UpdateDiscreteStates: return "fmi3UpdateDiscreteStates";
    case Fmi3Call::EnterStepMode: return "fmi3EnterStepMode";
    case Fmi3Call::GetOutputDerivatives: return "fmi3GetOutputDerivatives";
    case Fmi3Call::DoStep: return "fmi3DoStep";
  }
  return "fmi3Unknown";
}

}  // namespace flexarm::fmu
