#pragma once
// The FMI 3.0 co-simulation state machine (sections 2.3 and 4.2: the allowed function calls of
// each state), as one bit mask per function, beside the FMI 2.0 one (call_state.hpp). A call
// outside its mask is refused with fmi3Error and the log line "fmi3DoStep: not allowed in state
// Instantiated"; the state does not change.
#include <cstdint>

namespace flexarm::fmu {

enum class Fmi3State : std::uint16_t {
  Instantiated = 1u << 0,
  ConfigurationMode = 1u << 1,    // never entered: the FMUs have no structural parameters
  InitializationMode = 1u << 2,
  EventMode = 1u << 3,            // only with eventModeUsed = fmi3True (FMUs with clocks)
  StepMode = 1u << 4,
  IntermediateUpdateMode = 1u << 5,  // never entered: providesIntermediateUpdate = false
  ReconfigurationMode = 1u << 6,  // never entered, like ConfigurationMode
  Terminated = 1u << 7,
  // After a failure while the instance was changing (section 2.3.1: "If any function ... returns
  // fmi3Error, the FMU enters state Terminated"): kept apart from a regular Terminated, since only
  // fmi3FreeInstance, fmi3Reset, fmi3SetFMUState and reading values for debugging are left.
  Error = 1u << 8,
};

enum class Fmi3Call {
  InstantiateCoSimulation,  // named in logs only: there is no state before it
  FreeInstance,
  SetDebugLogging,
  EnterInitializationMode,
  ExitInitializationMode,
  EnterEventMode,
  Terminate,
  Reset,
  GetFloat32, GetFloat64, GetInt8, GetUInt8, GetInt16, GetUInt16, GetInt32, GetUInt32, GetInt64, GetUInt64,
  GetBoolean, GetString, GetBinary,
  SetFloat32, SetFloat64, SetInt8, SetUInt8, SetInt16, SetUInt16, SetInt32, SetUInt32, SetInt64, SetUInt64,
  SetBoolean, SetString, SetBinary,
  GetClock, SetClock,
  GetNumberOfVariableDependencies, GetVariableDependencies,
  GetFMUState, SetFMUState, FreeFMUState, SerializedFMUStateSize, SerializeFMUState, DeserializeFMUState,
  GetDirectionalDerivative, GetAdjointDerivative,
  EnterConfigurationMode, ExitConfigurationMode,
  GetIntervalDecimal, GetIntervalFraction, GetShiftDecimal, GetShiftFraction,
  SetIntervalDecimal, SetIntervalFraction, SetShiftDecimal, SetShiftFraction,
  EvaluateDiscreteStates, UpdateDiscreteStates,
  EnterStepMode, GetOutputDerivatives, DoStep,
};

const char* toString(Fmi3State state);
const char* toString(Fmi3Call call);  // the FMI function name, e.g. "fmi3DoStep"
bool isAllowed(Fmi3Call call, Fmi3State state);

}  // namespace flexarm::fmu
