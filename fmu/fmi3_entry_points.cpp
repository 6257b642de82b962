// The FMI 3.0 C ABI of every project FMU: the only file of the FMI 3.0 layer with extern "C",
// beside the FMI 2.0 one (fmi2_entry_points.cpp). Each function unwraps the instance and forwards
// to fmu::Fmi3Instance, whose methods are noexcept: no exception, abort or exit ever crosses this
// boundary. Every function of fmi3Functions.h is defined (section 2.5: "The FMU must implement all
// API functions declared in fmi3Functions.h"); those of Model Exchange, Scheduled Execution and of
// capabilities these FMUs lack answer fmi3Error with the reason logged. Exported symbols are limited
// to fmi3* by fmu/exports_fmi3.map. Compiled once and linked into every FMI 3.0 binary.
#include "fmi3Functions.h"
#include "fmu/fmi3_instance.hpp"

using flexarm::fmu::Fmi3Call;
using flexarm::fmu::Fmi3Instance;

namespace flexarm::fmu {

const Fmi3Definition& thisFmi3Fmu() {
  static const Fmi3Definition definition(thisFmu());
  return definition;
}

}  // namespace flexarm::fmu

namespace {

Fmi3Instance* instance(fmi3Instance i) { return Fmi3Instance::fromHandle(i); }

}  // namespace

// One forwarding shape for every call on an instance: fmi3Error for a handle that is not ours.
#define FLEXARM_FMI3_FORWARD(handle, call)                   \
  do {                                                       \
    Fmi3Instance* i_ = instance(handle);                     \
    return i_ != nullptr ? i_->call : fmi3Error;             \
  } while (0)

extern "C" {

const char* fmi3GetVersion(void) { return fmi3Version; }

fmi3Status fmi3SetDebugLogging(fmi3Instance i, fmi3Boolean loggingOn, size_t nCategories, const fmi3String categories[]) {
  FLEXARM_FMI3_FORWARD(i, setDebugLogging(loggingOn, nCategories, categories));
}

fmi3Instance fmi3InstantiateModelExchange(fmi3String instanceName, fmi3String instantiationToken,
                                          fmi3String resourcePath, fmi3Boolean visible, fmi3Boolean loggingOn,
                                          fmi3InstanceEnvironment instanceEnvironment,
                                          fmi3LogMessageCallback logMessage) {
  (void)instanceName, (void)instantiationToken, (void)resourcePath, (void)visible, (void)loggingOn;
  return Fmi3Instance::refuseInterface("fmi3InstantiateModelExchange", instanceEnvironment, logMessage);
}

fmi3Instance fmi3InstantiateCoSimulation(fmi3String instanceName, fmi3String instantiationToken, fmi3String resourcePath,
                                         fmi3Boolean visible, fmi3Boolean loggingOn, fmi3Boolean eventModeUsed,
                                         fmi3Boolean earlyReturnAllowed,
                                         const fmi3ValueReference requiredIntermediateVariables[],
                                         size_t nRequiredIntermediateVariables,
                                         fmi3InstanceEnvironment instanceEnvironment,
                                         fmi3LogMessageCallback logMessage,
                                         fmi3IntermediateUpdateCallback intermediateUpdate) {
  flexarm::fmu::Fmi3InstantiateArguments a;
  a.instanceName = instanceName;
  a.instantiationToken = instantiationToken;
  a.resourcePath = resourcePath;
  a.visible = visible;
  a.loggingOn = loggingOn;
  a.eventModeUsed = eventModeUsed;
  a.earlyReturnAllowed = earlyReturnAllowed;
  a.requiredIntermediateVariables = requiredIntermediateVariables;
  a.nRequiredIntermediateVariables = nRequiredIntermediateVariables;
  a.instanceEnvironment = instanceEnvironment;
  a.logMessage = logMessage;
  a.intermediateUpdate = intermediateUpdate;
  try {
    return Fmi3Instance::instantiate(flexarm::fmu::thisFmi3Fmu(), a);
  } catch (...) {
    // thisFmi3Fmu() itself failed to build its description: nothing to instantiate.
    return Fmi3Instance::refuseInterface("fmi3InstantiateCoSimulation (the FMU's description could not be built)",
                                         instanceEnvironment, logMessage);
  }
}

fmi3Instance fmi3InstantiateScheduledExecution(fmi3String instanceName, fmi3String instantiationToken,
                                               fmi3String resourcePath, fmi3Boolean visible, fmi3Boolean loggingOn,
                                               fmi3InstanceEnvironment instanceEnvironment,
                                               fmi3LogMessageCallback logMessage, fmi3ClockUpdateCallback clockUpdate,
                                               fmi3LockPreemptionCallback lockPreemption,
                                               fmi3UnlockPreemptionCallback unlockPreemption) {
  (void)instanceName, (void)instantiationToken, (void)resourcePath, (void)visible, (void)loggingOn;
  (void)clockUpdate, (void)lockPreemption, (void)unlockPreemption;
  return Fmi3Instance::refuseInterface("fmi3InstantiateScheduledExecution", instanceEnvironment, logMessage);
}

void fmi3FreeInstance(fmi3Instance i) {
  Fmi3Instance* p = instance(i);  // NULL: "the function call is ignored" (section 2.3.1)
  if (p != nullptr && p->mayBeFreed()) delete p;
}

fmi3Status fmi3EnterInitializationMode(fmi3Instance i, fmi3Boolean toleranceDefined, fmi3Float64 tolerance,
                                       fmi3Float64 startTime, fmi3Boolean stopTimeDefined, fmi3Float64 stopTime) {
  FLEXARM_FMI3_FORWARD(i, enterInitializationMode(toleranceDefined, tolerance, startTime, stopTimeDefined, stopTime));
}

fmi3Status fmi3ExitInitializationMode(fmi3Instance i) { FLEXARM_FMI3_FORWARD(i, exitInitializationMode()); }
fmi3Status fmi3EnterEventMode(fmi3Instance i) { FLEXARM_FMI3_FORWARD(i, enterEventMode()); }
fmi3Status fmi3Terminate(fmi3Instance i) { FLEXARM_FMI3_FORWARD(i, terminate()); }
fmi3Status fmi3Reset(fmi3Instance i) { FLEXARM_FMI3_FORWARD(i, reset()); }

// ---- Values: the types the FMUs have, then those they have none of ----

fmi3Status fmi3GetFloat64(fmi3Instance i, const fmi3ValueReference vr[], size_t nvr, fmi3Float64 values[], size_t nValues) {
  FLEXARM_FMI3_FORWARD(i, getFloat64(vr, nvr, values, nValues));
}
fmi3Status fmi3GetInt32(fmi3Instance i, const fmi3ValueReference vr[], size_t nvr, fmi3Int32 values[], size_t nValues) {
  FLEXARM_FMI3_FORWARD(i, getInt32(vr, nvr, values, nValues));
}
fmi3Status fmi3GetInt64(fmi3Instance i, const fmi3ValueReference vr[], size_t nvr, fmi3Int64 values[], size_t nValues) {
  FLEXARM_FMI3_FORWARD(i, getInt64(vr, nvr, values, nValues));
}
fmi3Status fmi3GetBoolean(fmi3Instance i, const fmi3ValueReference vr[], size_t nvr, fmi3Boolean values[], size_t nValues) {
  FLEXARM_FMI3_FORWARD(i, getBoolean(vr, nvr, values, nValues));
}
fmi3Status fmi3GetString(fmi3Instance i, const fmi3ValueReference vr[], size_t nvr, fmi3String values[], size_t nValues) {
  FLEXARM_FMI3_FORWARD(i, getString(vr, nvr, values, nValues));
}
fmi3Status fmi3SetFloat64(fmi3Instance i, const fmi3ValueReference vr[], size_t nvr, const fmi3Float64 values[],
                          size_t nValues) {
  FLEXARM_FMI3_FORWARD(i, setFloat64(vr, nvr, values, nValues));
}
fmi3Status fmi3SetInt32(fmi3Instance i, const fmi3ValueReference vr[], size_t nvr, const fmi3Int32 values[], size_t nValues) {
  FLEXARM_FMI3_FORWARD(i, setInt32(vr, nvr, values, nValues));
}
fmi3Status fmi3SetInt64(fmi3Instance i, const fmi3ValueReference vr[], size_t nvr, const fmi3Int64 values[], size_t nValues) {
  FLEXARM_FMI3_FORWARD(i, setInt64(vr, nvr, values, nValues));
}
fmi3Status fmi3SetBoolean(fmi3Instance i, const fmi3ValueReference vr[], size_t nvr, const fmi3Boolean values[],
                          size_t nValues) {
  FLEXARM_FMI3_FORWARD(i, setBoolean(vr, nvr, values, nValues));
}
fmi3Status fmi3SetString(fmi3Instance i, const fmi3ValueReference vr[], size_t nvr, const fmi3String values[],
                         size_t nValues) {
  FLEXARM_FMI3_FORWARD(i, setString(vr, nvr, values, nValues));
}

#define FLEXARM_FMI3_ABSENT_GET(Name, Type)                                                                   \
  fmi3Status fmi3Get##Name(fmi3Instance i, const fmi3ValueReference vr[], size_t nvr, Type values[], size_t n) { \
    (void)values, (void)n;                                                                                    \
    FLEXARM_FMI3_FORWARD(i, accessAbsentType(Fmi3Call::Get##Name, vr, nvr));                                  \
  }
#define FLEXARM_FMI3_ABSENT_SET(Name, Type)                                                                         \
  fmi3Status fmi3Set##Name(fmi3Instance i, const fmi3ValueReference vr[], size_t nvr, const Type values[], size_t n) { \
    (void)values, (void)n;                                                                                          \
    FLEXARM_FMI3_FORWARD(i, accessAbsentType(Fmi3Call::Set##Name, vr, nvr));                                        \
  }
FLEXARM_FMI3_ABSENT_GET(Float32, fmi3Float32)
FLEXARM_FMI3_ABSENT_GET(Int8, fmi3Int8)
FLEXARM_FMI3_ABSENT_GET(UInt8, fmi3UInt8)
FLEXARM_FMI3_ABSENT_GET(Int16, fmi3Int16)
FLEXARM_FMI3_ABSENT_GET(UInt16, fmi3UInt16)
FLEXARM_FMI3_ABSENT_GET(UInt32, fmi3UInt32)
FLEXARM_FMI3_ABSENT_GET(UInt64, fmi3UInt64)
FLEXARM_FMI3_ABSENT_SET(Float32, fmi3Float32)
FLEXARM_FMI3_ABSENT_SET(Int8, fmi3Int8)
FLEXARM_FMI3_ABSENT_SET(UInt8, fmi3UInt8)
FLEXARM_FMI3_ABSENT_SET(Int16, fmi3Int16)
FLEXARM_FMI3_ABSENT_SET(UInt16, fmi3UInt16)
FLEXARM_FMI3_ABSENT_SET(UInt32, fmi3UInt32)
FLEXARM_FMI3_ABSENT_SET(UInt64, fmi3UInt64)

fmi3Status fmi3GetBinary(fmi3Instance i, const fmi3ValueReference vr[], size_t nvr, size_t valueSizes[],
                         fmi3Binary values[], size_t nValues) {
  (void)valueSizes, (void)values, (void)nValues;
  FLEXARM_FMI3_FORWARD(i, accessAbsentType(Fmi3Call::GetBinary, vr, nvr));
}
fmi3Status fmi3SetBinary(fmi3Instance i, const fmi3ValueReference vr[], size_t nvr, const size_t valueSizes[],
                         const fmi3Binary values[], size_t nValues) {
  (void)valueSizes, (void)values, (void)nValues;
  FLEXARM_FMI3_FORWARD(i, accessAbsentType(Fmi3Call::SetBinary, vr, nvr));
}

// ---- Clocks ----

fmi3Status fmi3GetClock(fmi3Instance i, const fmi3ValueReference vr[], size_t nvr, fmi3Clock values[]) {
  FLEXARM_FMI3_FORWARD(i, getClock(vr, nvr, values));
}
fmi3Status fmi3SetClock(fmi3Instance i, const fmi3ValueReference vr[], size_t nvr, const fmi3Clock values[]) {
  FLEXARM_FMI3_FORWARD(i, setClock(vr, nvr, values));
}
fmi3Status fmi3GetIntervalDecimal(fmi3Instance i, const fmi3ValueReference vr[], size_t nvr, fmi3Float64 intervals[],
                                  fmi3IntervalQualifier qualifiers[]) {
  FLEXARM_FMI3_FORWARD(i, getIntervalDecimal(vr, nvr, intervals, qualifiers));
}
fmi3Status fmi3GetIntervalFraction(fmi3Instance i, const fmi3ValueReference vr[], size_t nvr, fmi3UInt64 counters[],
                                   fmi3UInt64 resolutions[], fmi3IntervalQualifier qualifiers[]) {
  (void)vr, (void)nvr, (void)counters, (void)resolutions, (void)qualifiers;
  FLEXARM_FMI3_FORWARD(i, refuseClockFunction(Fmi3Call::GetIntervalFraction,
                                              "the clocks' intervals are decimal only (supportsFraction = false)"));
}
fmi3Status fmi3GetShiftDecimal(fmi3Instance i, const fmi3ValueReference vr[], size_t nvr, fmi3Float64 shifts[]) {
  FLEXARM_FMI3_FORWARD(i, getShiftDecimal(vr, nvr, shifts));
}
fmi3Status fmi3GetShiftFraction(fmi3Instance i, const fmi3ValueReference vr[], size_t nvr, fmi3UInt64 counters[],
                                fmi3UInt64 resolutions[]) {
  (void)vr, (void)nvr, (void)counters, (void)resolutions;
  FLEXARM_FMI3_FORWARD(i, refuseClockFunction(Fmi3Call::GetShiftFraction,
                                              "the clocks' shifts are decimal only (supportsFraction = false)"));
}
fmi3Status fmi3SetIntervalDecimal(fmi3Instance i, const fmi3ValueReference vr[], size_t nvr, const fmi3Float64 intervals[]) {
  FLEXARM_FMI3_FORWARD(i, setIntervalDecimal(vr, nvr, intervals));
}
fmi3Status fmi3SetIntervalFraction(fmi3Instance i, const fmi3ValueReference vr[], size_t nvr, const fmi3UInt64 counters[],
                                   const fmi3UInt64 resolutions[]) {
  (void)vr, (void)nvr, (void)counters, (void)resolutions;
  FLEXARM_FMI3_FORWARD(i, refuseClockFunction(Fmi3Call::SetIntervalFraction,
                                              "the clocks' intervals are decimal only (supportsFraction = false)"));
}
fmi3Status fmi3SetShiftDecimal(fmi3Instance i, const fmi3ValueReference vr[], size_t nvr, const fmi3Float64 shifts[]) {
  (void)vr, (void)nvr, (void)shifts;
  FLEXARM_FMI3_FORWARD(i, refuseClockFunction(Fmi3Call::SetShiftDecimal,
                                              "the clocks tick first at the start time: a fixed periodic clock's shift "
                                              "is not set by the importer (section 2.2.8.2)"));
}
fmi3Status fmi3SetShiftFraction(fmi3Instance i, const fmi3ValueReference vr[], size_t nvr, const fmi3UInt64 counters[],
                                const fmi3UInt64 resolutions[]) {
  (void)vr, (void)nvr, (void)counters, (void)resolutions;
  FLEXARM_FMI3_FORWARD(i, refuseClockFunction(Fmi3Call::SetShiftFraction,
                                              "the clocks' shifts are decimal only (supportsFraction = false)"));
}
fmi3Status fmi3EvaluateDiscreteStates(fmi3Instance i) { FLEXARM_FMI3_FORWARD(i, evaluateDiscreteStates()); }
fmi3Status fmi3UpdateDiscreteStates(fmi3Instance i, fmi3Boolean* discreteStatesNeedUpdate, fmi3Boolean* terminateSimulation,
                                    fmi3Boolean* nominalsOfContinuousStatesChanged,
                                    fmi3Boolean* valuesOfContinuousStatesChanged, fmi3Boolean* nextEventTimeDefined,
                                    fmi3Float64* nextEventTime) {
  FLEXARM_FMI3_FORWARD(i, updateDiscreteStates(discreteStatesNeedUpdate, terminateSimulation,
                                               nominalsOfContinuousStatesChanged, valuesOfContinuousStatesChanged,
                                               nextEventTimeDefined, nextEventTime));
}

// ---- Dependencies, configuration ----

fmi3Status fmi3GetNumberOfVariableDependencies(fmi3Instance i, fmi3ValueReference vr, size_t* nDependencies) {
  (void)vr, (void)nDependencies;
  FLEXARM_FMI3_FORWARD(i, refuse(Fmi3Call::GetNumberOfVariableDependencies,
                                 "not provided (providesPerElementDependencies = false): ModelStructure lists the "
                                 "dependencies of whole variables"));
}
fmi3Status fmi3GetVariableDependencies(fmi3Instance i, fmi3ValueReference dependent, size_t elementIndicesOfDependent[],
                                       fmi3ValueReference independents[], size_t elementIndicesOfIndependents[],
                                       fmi3DependencyKind dependencyKinds[], size_t nDependencies) {
  (void)dependent, (void)elementIndicesOfDependent, (void)independents, (void)elementIndicesOfIndependents;
  (void)dependencyKinds, (void)nDependencies;
  FLEXARM_FMI3_FORWARD(i, refuse(Fmi3Call::GetVariableDependencies,
                                 "not provided (providesPerElementDependencies = false): ModelStructure lists the "
                                 "dependencies of whole variables"));
}
fmi3Status fmi3EnterConfigurationMode(fmi3Instance i) {
  FLEXARM_FMI3_FORWARD(i, refuse(Fmi3Call::EnterConfigurationMode,
                                 "this FMU has no structural parameters (section 2.3.6: it must not be called then)"));
}
fmi3Status fmi3ExitConfigurationMode(fmi3Instance i) {
  FLEXARM_FMI3_FORWARD(i, refuse(Fmi3Call::ExitConfigurationMode, "this FMU has no structural parameters"));
}

// ---- FMU states ----

fmi3Status fmi3GetFMUState(fmi3Instance i, fmi3FMUState* FMUState) { FLEXARM_FMI3_FORWARD(i, getFmuState(FMUState)); }
fmi3Status fmi3SetFMUState(fmi3Instance i, fmi3FMUState FMUState) { FLEXARM_FMI3_FORWARD(i, setFmuState(FMUState)); }
fmi3Status fmi3FreeFMUState(fmi3Instance i, fmi3FMUState* FMUState) { FLEXARM_FMI3_FORWARD(i, freeFmuState(FMUState)); }
fmi3Status fmi3SerializedFMUStateSize(fmi3Instance i, fmi3FMUState FMUState, size_t* size) {
  FLEXARM_FMI3_FORWARD(i, serializedFmuStateSize(FMUState, size));
}
fmi3Status fmi3SerializeFMUState(fmi3Instance i, fmi3FMUState FMUState, fmi3Byte serializedState[], size_t size) {
  FLEXARM_FMI3_FORWARD(i, serializeFmuState(FMUState, serializedState, size));
}
fmi3Status fmi3DeserializeFMUState(fmi3Instance i, const fmi3Byte serializedState[], size_t size, fmi3FMUState* FMUState) {
  FLEXARM_FMI3_FORWARD(i, deserializeFmuState(serializedState, size, FMUState));
}

// ---- Derivatives ----

fmi3Status fmi3GetDirectionalDerivative(fmi3Instance i, const fmi3ValueReference unknowns[], size_t nUnknowns,
                                        const fmi3ValueReference knowns[], size_t nKnowns, const fmi3Float64 seed[],
                                        size_t nSeed, fmi3Float64 sensitivity[], size_t nSensitivity) {
  FLEXARM_FMI3_FORWARD(i, getDirectionalDerivative(unknowns, nUnknowns, knowns, nKnowns, seed, nSeed, sensitivity,
                                                   nSensitivity));
}
fmi3Status fmi3GetAdjointDerivative(fmi3Instance i, const fmi3ValueReference unknowns[], size_t nUnknowns,
                                    const fmi3ValueReference knowns[], size_t nKnowns, const fmi3Float64 seed[],
                                    size_t nSeed, fmi3Float64 sensitivity[], size_t nSensitivity) {
  FLEXARM_FMI3_FORWARD(i, getAdjointDerivative(unknowns, nUnknowns, knowns, nKnowns, seed, nSeed, sensitivity,
                                               nSensitivity));
}
fmi3Status fmi3GetOutputDerivatives(fmi3Instance i, const fmi3ValueReference vr[], size_t nvr, const fmi3Int32 orders[],
                                    fmi3Float64 values[], size_t nValues) {
  FLEXARM_FMI3_FORWARD(i, getOutputDerivatives(vr, nvr, orders, values, nValues));
}

// ---- Co-Simulation ----

fmi3Status fmi3EnterStepMode(fmi3Instance i) { FLEXARM_FMI3_FORWARD(i, enterStepMode()); }
fmi3Status fmi3DoStep(fmi3Instance i, fmi3Float64 currentCommunicationPoint, fmi3Float64 communicationStepSize,
                      fmi3Boolean noSetFMUStatePriorToCurrentPoint, fmi3Boolean* eventHandlingNeeded,
                      fmi3Boolean* terminateSimulation, fmi3Boolean* earlyReturn, fmi3Float64* lastSuccessfulTime) {
  FLEXARM_FMI3_FORWARD(i, doStep(currentCommunicationPoint, communicationStepSize, noSetFMUStatePriorToCurrentPoint,
                                 eventHandlingNeeded, terminateSimulation, earlyReturn, lastSuccessfulTime));
}

// ---- Model Exchange and Scheduled Execution: not this FMU's interface types ----

fmi3Status fmi3EnterContinuousTimeMode(fmi3Instance i) { FLEXARM_FMI3_FORWARD(i, refuseOtherInterface("fmi3EnterContinuousTimeMode")); }
fmi3Status fmi3CompletedIntegratorStep(fmi3Instance i, fmi3Boolean noSetFMUStatePriorToCurrentPoint,
                                       fmi3Boolean* enterEventMode, fmi3Boolean* terminateSimulation) {
  (void)noSetFMUStatePriorToCurrentPoint, (void)enterEventMode, (void)terminateSimulation;
  FLEXARM_FMI3_FORWARD(i, refuseOtherInterface("fmi3CompletedIntegratorStep"));
}
fmi3Status fmi3SetTime(fmi3Instance i, fmi3Float64 time) {
  (void)time;
  FLEXARM_FMI3_FORWARD(i, refuseOtherInterface("fmi3SetTime"));
}
fmi3Status fmi3SetContinuousStates(fmi3Instance i, const fmi3Float64 continuousStates[], size_t nContinuousStates) {
  (void)continuousStates, (void)nContinuousStates;
  FLEXARM_FMI3_FORWARD(i, refuseOtherInterface("fmi3SetContinuousStates"));
}
fmi3Status fmi3GetContinuousStateDerivatives(fmi3Instance i, fmi3Float64 derivatives[], size_t nContinuousStates) {
  (void)derivatives, (void)nContinuousStates;
  FLEXARM_FMI3_FORWARD(i, refuseOtherInterface("fmi3GetContinuousStateDerivatives"));
}
fmi3Status fmi3GetEventIndicators(fmi3Instance i, fmi3Float64 eventIndicators[], size_t nEventIndicators) {
  (void)eventIndicators, (void)nEventIndicators;
  FLEXARM_FMI3_FORWARD(i, refuseOtherInterface("fmi3GetEventIndicators"));
}
fmi3Status fmi3GetContinuousStates(fmi3Instance i, fmi3Float64 continuousStates[], size_t nContinuousStates) {
  (void)continuousStates, (void)nContinuousStates;
  FLEXARM_FMI3_FORWARD(i, refuseOtherInterface("fmi3GetContinuousStates"));
}
fmi3Status fmi3GetNominalsOfContinuousStates(fmi3Instance i, fmi3Float64 nominals[], size_t nContinuousStates) {
  (void)nominals, (void)nContinuousStates;
  FLEXARM_FMI3_FORWARD(i, refuseOtherInterface("fmi3GetNominalsOfContinuousStates"));
}
fmi3Status fmi3GetNumberOfEventIndicators(fmi3Instance i, size_t* nEventIndicators) {
  (void)nEventIndicators;
  FLEXARM_FMI3_FORWARD(i, refuseOtherInterface("fmi3GetNumberOfEventIndicators"));
}
fmi3Status fmi3GetNumberOfContinuousStates(fmi3Instance i, size_t* nContinuousStates) {
  (void)nContinuousStates;
  FLEXARM_FMI3_FORWARD(i, refuseOtherInterface("fmi3GetNumberOfContinuousStates"));
}
fmi3Status fmi3ActivateModelPartition(fmi3Instance i, fmi3ValueReference clockReference, fmi3Float64 activationTime) {
  (void)clockReference, (void)activationTime;
  FLEXARM_FMI3_FORWARD(i, refuseOtherInterface("fmi3ActivateModelPartition"));
}

}  // extern "C"
