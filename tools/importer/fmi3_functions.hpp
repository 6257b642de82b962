#pragma once
// Pointers to the FMI 3.0 functions a co-simulation importer calls: the common functions of
// FMI 3.0 sections 2.2 and 2.3 that a fixed-step co-simulation master needs and the co-simulation
// functions of section 4.2. FMI 3.0 has every FMU export every function of the interface types it
// offers (a function of an unused capability returns fmi3Error), so a binary lacking one of these
// is refused. Binary access, the other clock functions, model exchange and scheduled execution are
// not resolved: the master uses none of them.
#include <string>
#include <vector>

#include "fmi3/fmi3FunctionTypes.h"
#include "tools/importer/shared_library.hpp"

namespace flexarm::importer {

struct Fmi3Functions {
  // Common functions (sections 2.2 and 2.3)
  fmi3GetVersionTYPE* getVersion = nullptr;
  fmi3SetDebugLoggingTYPE* setDebugLogging = nullptr;
  fmi3InstantiateCoSimulationTYPE* instantiateCoSimulation = nullptr;
  fmi3FreeInstanceTYPE* freeInstance = nullptr;
  fmi3EnterInitializationModeTYPE* enterInitializationMode = nullptr;
  fmi3ExitInitializationModeTYPE* exitInitializationMode = nullptr;
  fmi3EnterEventModeTYPE* enterEventMode = nullptr;
  fmi3TerminateTYPE* terminate = nullptr;
  fmi3ResetTYPE* reset = nullptr;
  fmi3GetFloat32TYPE* getFloat32 = nullptr;
  fmi3GetFloat64TYPE* getFloat64 = nullptr;
  fmi3GetInt8TYPE* getInt8 = nullptr;
  fmi3GetUInt8TYPE* getUInt8 = nullptr;
  fmi3GetInt16TYPE* getInt16 = nullptr;
  fmi3GetUInt16TYPE* getUInt16 = nullptr;
  fmi3GetInt32TYPE* getInt32 = nullptr;
  fmi3GetUInt32TYPE* getUInt32 = nullptr;
  fmi3GetInt64TYPE* getInt64 = nullptr;
  fmi3GetUInt64TYPE* getUInt64 = nullptr;
  fmi3GetBooleanTYPE* getBoolean = nullptr;
  fmi3GetStringTYPE* getString = nullptr;
  fmi3SetFloat32TYPE* setFloat32 = nullptr;
  fmi3SetFloat64TYPE* setFloat64 = nullptr;
  fmi3SetInt8TYPE* setInt8 = nullptr;
  fmi3SetUInt8TYPE* setUInt8 = nullptr;
  fmi3SetInt16TYPE* setInt16 = nullptr;
  fmi3SetUInt16TYPE* setUInt16 = nullptr;
  fmi3SetInt32TYPE* setInt32 = nullptr;
  fmi3SetUInt32TYPE* setUInt32 = nullptr;
  fmi3SetInt64TYPE* setInt64 = nullptr;
  fmi3SetUInt64TYPE* setUInt64 = nullptr;
  fmi3SetBooleanTYPE* setBoolean = nullptr;
  fmi3SetStringTYPE* setString = nullptr;
  fmi3GetFMUStateTYPE* getFMUState = nullptr;
  fmi3SetFMUStateTYPE* setFMUState = nullptr;
  fmi3FreeFMUStateTYPE* freeFMUState = nullptr;
  fmi3SerializedFMUStateSizeTYPE* serializedFMUStateSize = nullptr;
  fmi3SerializeFMUStateTYPE* serializeFMUState = nullptr;
  fmi3DeserializeFMUStateTYPE* deserializeFMUState = nullptr;
  fmi3UpdateDiscreteStatesTYPE* updateDiscreteStates = nullptr;
  // Clocks (section 2.2.8): activating time-based periodic input clocks and reading their intervals.
  fmi3SetClockTYPE* setClock = nullptr;
  fmi3GetIntervalDecimalTYPE* getIntervalDecimal = nullptr;
  // Co-simulation functions (section 4.2)
  fmi3EnterStepModeTYPE* enterStepMode = nullptr;
  fmi3DoStepTYPE* doStep = nullptr;
};

// The exported names of every function above, in declaration order.
const std::vector<std::string>& requiredFmi3FunctionNames();

// Resolves every function; throws flexarm::Error(Unsupported) naming the library and each missing
// function.
Fmi3Functions resolveFmi3Functions(const SharedLibrary& library);

}  // namespace flexarm::importer
