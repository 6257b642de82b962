/* Misbehaving variants of the Dahlquist test FMU (tests/data/dahlquist/dahlquist.c), one broken
   rule each, for the runtime checks of `flexarm check`. The Dahlquist code is compiled in with
   FMI2_FUNCTION_PREFIX dahlquist_ (so its functions stay hidden), and this file exports the real
   fmi2* functions, forwarding to it except where a ROGUE_* macro makes a function misbehave:
     ROGUE_KEEPS_NAME_POINTER     keeps the caller's instanceName pointer and logs under it later
     ROGUE_NULL_CATEGORY          logs a message with category NULL when initialisation ends
     ROGUE_ACCEPTS_ANY_GUID       instantiates whatever GUID it is given
     ROGUE_FORGETS_STATE          fmi2SetFMUstate restores everything but x (the integrated state)
     ROGUE_CRASHES_ON_EARLY_STEP  fmi2DoStep before initialisation raises SIGSEGV
     ROGUE_HANGS_ON_EARLY_EXIT    fmi2ExitInitializationMode without Enter never returns
     ROGUE_DISCARDS_AFTER_ONE_SECOND  fmi2DoStep from t >= 1 s returns fmi2Discard
     ROGUE_LOGS_UNDER_MODEL_IDENTIFIER  logs under its modelIdentifier "dahlquist" rather than the
                                  instanceName it was given (a message when initialisation begins)
     ROGUE_COMPUTES_ON_READ       the step obeys the tunable parameter hold as it was when x was
                                  last read with fmi2GetReal, not as fmi2SetBoolean last set it:
                                  a result that depends on when the importer reads
   Unlike the original, every variant refuses fmi2GetXXX before fmi2EnterInitializationMode (FMI 2.0
   section 4.2.4), so that a variant without a ROGUE_* macro passes the check. */
#define FMI2_FUNCTION_PREFIX dahlquist_
#include "dahlquist.c"

#include <signal.h>
#include <unistd.h>

#undef fmi2GetTypesPlatform
#undef fmi2GetVersion
#undef fmi2SetDebugLogging
#undef fmi2Instantiate
#undef fmi2FreeInstance
#undef fmi2SetupExperiment
#undef fmi2EnterInitializationMode
#undef fmi2ExitInitializationMode
#undef fmi2Terminate
#undef fmi2Reset
#undef fmi2GetReal
#undef fmi2GetInteger
#undef fmi2GetBoolean
#undef fmi2GetString
#undef fmi2SetReal
#undef fmi2SetInteger
#undef fmi2SetBoolean
#undef fmi2SetString
#undef fmi2GetFMUstate
#undef fmi2SetFMUstate
#undef fmi2FreeFMUstate
#undef fmi2SerializedFMUstateSize
#undef fmi2SerializeFMUstate
#undef fmi2DeSerializeFMUstate
#undef fmi2GetDirectionalDerivative
#undef fmi2SetRealInputDerivatives
#undef fmi2GetRealOutputDerivatives
#undef fmi2DoStep
#undef fmi2CancelStep
#undef fmi2GetStatus
#undef fmi2GetRealStatus
#undef fmi2GetIntegerStatus
#undef fmi2GetBooleanStatus
#undef fmi2GetStringStatus

#define ROGUE_EXPORT __attribute__((visibility("default")))

#ifdef ROGUE_KEEPS_NAME_POINTER
static const char* keptName = NULL;
#endif

#ifdef ROGUE_COMPUTES_ON_READ
/* The hold the next step obeys, latched by fmi2GetReal (one instance per checking process). */
static int holdAtLastRead = 0;
#endif

static int beforeInitialization(fmi2Component c) {
  return c != NULL && ((Instance*)c)->state.phase == kInstantiated;
}

ROGUE_EXPORT const char* fmi2GetTypesPlatform(void) { return dahlquist_fmi2GetTypesPlatform(); }
ROGUE_EXPORT const char* fmi2GetVersion(void) { return dahlquist_fmi2GetVersion(); }

ROGUE_EXPORT fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean loggingOn, size_t n,
                                           const fmi2String categories[]) {
  return dahlquist_fmi2SetDebugLogging(c, loggingOn, n, categories);
}

ROGUE_EXPORT fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                                           fmi2String fmuResourceLocation, const fmi2CallbackFunctions* functions,
                                           fmi2Boolean visible, fmi2Boolean loggingOn) {
#ifdef ROGUE_ACCEPTS_ANY_GUID
  (void)fmuGUID;
  fmuGUID = DAHLQUIST_GUID;
#endif
#ifdef ROGUE_KEEPS_NAME_POINTER
  keptName = instanceName;
#endif
  return dahlquist_fmi2Instantiate(instanceName, fmuType, fmuGUID, fmuResourceLocation, functions, visible,
                                   loggingOn);
}

ROGUE_EXPORT void fmi2FreeInstance(fmi2Component c) { dahlquist_fmi2FreeInstance(c); }

ROGUE_EXPORT fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean toleranceDefined, fmi2Real tolerance,
                                            fmi2Real startTime, fmi2Boolean stopTimeDefined, fmi2Real stopTime) {
  return dahlquist_fmi2SetupExperiment(c, toleranceDefined, tolerance, startTime, stopTimeDefined, stopTime);
}

ROGUE_EXPORT fmi2Status fmi2EnterInitializationMode(fmi2Component c) {
#ifdef ROGUE_LOGS_UNDER_MODEL_IDENTIFIER
  if (c != NULL) {
    const Instance* instance = (const Instance*)c;
    instance->callbacks->logger(instance->callbacks->componentEnvironment, "dahlquist", fmi2OK, "logEvents", "%s",
                                "entering initialization mode");
  }
#endif
#ifdef ROGUE_KEEPS_NAME_POINTER
  if (c != NULL) {
    const Instance* instance = (const Instance*)c;
    instance->callbacks->logger(instance->callbacks->componentEnvironment, keptName, fmi2OK, "logEvents", "%s",
                                "entering initialization mode");
  }
#endif
  return dahlquist_fmi2EnterInitializationMode(c);
}

ROGUE_EXPORT fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
#ifdef ROGUE_HANGS_ON_EARLY_EXIT
  if (beforeInitialization(c)) {
    for (;;) pause();
  }
#endif
  {
    const fmi2Status status = dahlquist_fmi2ExitInitializationMode(c);
#ifdef ROGUE_NULL_CATEGORY
    if (c != NULL) {
      const Instance* instance = (const Instance*)c;
      instance->callbacks->logger(instance->callbacks->componentEnvironment, instance->name, fmi2OK, NULL, "%s",
                                  "initialized");
    }
#endif
    return status;
  }
}

ROGUE_EXPORT fmi2Status fmi2Terminate(fmi2Component c) { return dahlquist_fmi2Terminate(c); }
ROGUE_EXPORT fmi2Status fmi2Reset(fmi2Component c) { return dahlquist_fmi2Reset(c); }

ROGUE_EXPORT fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Real v[]) {
  if (beforeInitialization(c)) return failCall((Instance*)c, "fmi2GetReal: not allowed before initialization");
#ifdef ROGUE_COMPUTES_ON_READ
  if (c != NULL) holdAtLastRead = ((Instance*)c)->state.hold;
#endif
  return dahlquist_fmi2GetReal(c, vr, n, v);
}
ROGUE_EXPORT fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Integer v[]) {
  if (beforeInitialization(c)) return failCall((Instance*)c, "fmi2GetInteger: not allowed before initialization");
  return dahlquist_fmi2GetInteger(c, vr, n, v);
}
ROGUE_EXPORT fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Boolean v[]) {
  if (beforeInitialization(c)) return failCall((Instance*)c, "fmi2GetBoolean: not allowed before initialization");
  return dahlquist_fmi2GetBoolean(c, vr, n, v);
}
ROGUE_EXPORT fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2String v[]) {
  if (beforeInitialization(c)) return failCall((Instance*)c, "fmi2GetString: not allowed before initialization");
  return dahlquist_fmi2GetString(c, vr, n, v);
}
ROGUE_EXPORT fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Real v[]) {
  return dahlquist_fmi2SetReal(c, vr, n, v);
}
ROGUE_EXPORT fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                       const fmi2Integer v[]) {
  return dahlquist_fmi2SetInteger(c, vr, n, v);
}
ROGUE_EXPORT fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                       const fmi2Boolean v[]) {
  return dahlquist_fmi2SetBoolean(c, vr, n, v);
}
ROGUE_EXPORT fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2String v[]) {
  return dahlquist_fmi2SetString(c, vr, n, v);
}

ROGUE_EXPORT fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate* s) { return dahlquist_fmi2GetFMUstate(c, s); }
ROGUE_EXPORT fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate s) {
#ifdef ROGUE_FORGETS_STATE
  if (c != NULL && s != NULL) {
    Instance* instance = (Instance*)c;
    const double x = instance->state.x;
    const fmi2Status status = dahlquist_fmi2SetFMUstate(c, s);
    instance->state.x = x;
    return status;
  }
  return fmi2Error;
#else
  return dahlquist_fmi2SetFMUstate(c, s);
#endif
}
ROGUE_EXPORT fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate* s) { return dahlquist_fmi2FreeFMUstate(c, s); }
ROGUE_EXPORT fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate s, size_t* size) {
  return dahlquist_fmi2SerializedFMUstateSize(c, s, size);
}
ROGUE_EXPORT fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate s, fmi2Byte bytes[], size_t size) {
  return dahlquist_fmi2SerializeFMUstate(c, s, bytes, size);
}
ROGUE_EXPORT fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte bytes[], size_t size,
                                                fmi2FMUstate* s) {
  return dahlquist_fmi2DeSerializeFMUstate(c, bytes, size, s);
}
ROGUE_EXPORT fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference u[], size_t nu,
                                                     const fmi2ValueReference k[], size_t nk, const fmi2Real dk[],
                                                     fmi2Real du[]) {
  return dahlquist_fmi2GetDirectionalDerivative(c, u, nu, k, nk, dk, du);
}
ROGUE_EXPORT fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                                    const fmi2Integer order[], const fmi2Real v[]) {
  return dahlquist_fmi2SetRealInputDerivatives(c, vr, n, order, v);
}
ROGUE_EXPORT fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                                     const fmi2Integer order[], fmi2Real v[]) {
  return dahlquist_fmi2GetRealOutputDerivatives(c, vr, n, order, v);
}

ROGUE_EXPORT fmi2Status fmi2DoStep(fmi2Component c, fmi2Real t, fmi2Real h, fmi2Boolean noSetFMUStatePriorToCurrentPoint) {
#ifdef ROGUE_CRASHES_ON_EARLY_STEP
  if (c != NULL && ((Instance*)c)->state.phase != kStepComplete) raise(SIGSEGV);
#endif
#ifdef ROGUE_DISCARDS_AFTER_ONE_SECOND
  if (c != NULL && ((Instance*)c)->state.phase == kStepComplete && t >= 1.0) {
    Instance* instance = (Instance*)c;
    instance->callbacks->logger(instance->callbacks->componentEnvironment, instance->name, fmi2Discard,
                                "logStatusDiscard", "%s", "fmi2DoStep: the rogue FMU discards every step from 1 s");
    return fmi2Discard;
  }
#endif
#ifdef ROGUE_COMPUTES_ON_READ
  if (c != NULL) {
    Instance* instance = (Instance*)c;
    const int hold = instance->state.hold;
    fmi2Status status;
    instance->state.hold = holdAtLastRead;
    status = dahlquist_fmi2DoStep(c, t, h, noSetFMUStatePriorToCurrentPoint);
    instance->state.hold = hold;
    return status;
  }
#endif
  return dahlquist_fmi2DoStep(c, t, h, noSetFMUStatePriorToCurrentPoint);
}
ROGUE_EXPORT fmi2Status fmi2CancelStep(fmi2Component c) { return dahlquist_fmi2CancelStep(c); }
ROGUE_EXPORT fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind s, fmi2Status* v) {
  return dahlquist_fmi2GetStatus(c, s, v);
}
ROGUE_EXPORT fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind s, fmi2Real* v) {
  return dahlquist_fmi2GetRealStatus(c, s, v);
}
ROGUE_EXPORT fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind s, fmi2Integer* v) {
  return dahlquist_fmi2GetIntegerStatus(c, s, v);
}
ROGUE_EXPORT fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s, fmi2Boolean* v) {
  return dahlquist_fmi2GetBooleanStatus(c, s, v);
}
ROGUE_EXPORT fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind s, fmi2String* v) {
  return dahlquist_fmi2GetStringStatus(c, s, v);
}
