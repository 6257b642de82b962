/* Decay: a small FMI 2.0 FMU in plain C, written as a third-party tool would write one (only the
   FMI 2.0 headers), for the tests of `flexarm check` (tests/check). It is exponential decay
       x' = -k x,  x(t0) = 1,  so  x(t) = exp(-k (t - t0)),
   with a state event where x falls through 1/2 (at t0 + ln 2 / k) and a time event at t = 1:
     Real    0 x         output, continuous, initial exact (start 1): the state
     Real    1 der(x)    local, the derivative -k x
     Real    2 k         parameter, fixed, start 1
     Boolean 0 below     output, discrete: x < 1/2
     Integer 0 phase     output, discrete: 0 before t = 1, 1 from then on
   As co-simulation it steps exactly, x(t + h) = x(t) exp(-k h); as Model Exchange it gives the
   derivative and the event indicator x - 1/2 and asks for a time event at t = 1. Every call the
   state machine of the standard (sections 3.2.3 and 4.2.4) does not allow in the current state
   is refused with fmi2Error and a log line, unless a variant says otherwise:
     DECAY_GUID                    the GUID this binary accepts (required)
     DECAY_MODEL_EXCHANGE          export the Model Exchange functions instead of co-simulation's
     DECAY_HANGS_AFTER_TERMINATE   fmi2DoStep after fmi2Terminate never returns
     DECAY_HANGS_ON_FORBIDDEN_CALLS  every call the state machine forbids never returns
     DECAY_CRASHES_AFTER_TERMINATE fmi2DoStep after fmi2Terminate raises SIGSEGV (like every
                                   variant, the FMU logs only when it refuses a call, so nothing
                                   in the calling sequence the standard allows)
     DECAY_RESTORES_NEARLY         fmi2SetFMUstate restores x 1e-7 relative too large, as an FMU
                                   whose solver restarts at the restored state might */

#include <math.h>
#include <signal.h>
#include <string.h>
#include <unistd.h>

#include "fmi2Functions.h"

#ifndef DECAY_GUID
#error "DECAY_GUID must be defined"
#endif

#define EXPORT __attribute__((visibility("default")))

enum { kX = 0, kDerX = 1, kK = 2 };
enum { kBelow = 0 };
enum { kPhase = 0 };
enum { kNameCapacity = 128 };

typedef enum { kInstantiated, kInitializationMode, kEventMode, kContinuousTimeMode, kStepComplete, kTerminated } Phase;

/* Everything fmi2GetFMUstate saves: plain values, no pointers. */
typedef struct {
  double time;
  double x;
  double k;
  int below;
  int phase;
  int mode;
} State;

typedef struct {
  char name[kNameCapacity];
  const fmi2CallbackFunctions* callbacks;
  State state;
} Instance;

#define IN(...) inPhase(instance, (const int[]){__VA_ARGS__, -1})

static int inPhase(const Instance* instance, const int* allowed) {
  for (; *allowed >= 0; ++allowed)
    if (instance->state.mode == *allowed) return 1;
  return 0;
}

static fmi2Status refuse(Instance* instance, const char* call) {
#ifdef DECAY_HANGS_ON_FORBIDDEN_CALLS
  (void)instance;
  (void)call;
  for (;;) pause();
  return fmi2Error; /* never reached */
#else
  instance->callbacks->logger(instance->callbacks->componentEnvironment, instance->name, fmi2Error, "logStatusError",
                              "%s: not allowed in this state", call);
  return fmi2Error;
#endif
}

#define GUARD(call, ...)                              \
  Instance* instance = (Instance*)c;                  \
  if (instance == NULL) return fmi2Error;             \
  if (!IN(__VA_ARGS__)) return refuse(instance, call)

static void updateDiscrete(State* s) {
  s->below = s->x < 0.5;
  s->phase = s->time >= 1.0;
}

/* ---- common functions (section 2.1) ---- */

EXPORT const char* fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
EXPORT const char* fmi2GetVersion(void) { return fmi2Version; }

EXPORT fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean loggingOn, size_t n, const fmi2String categories[]) {
  (void)loggingOn;
  (void)n;
  (void)categories;
  return c == NULL ? fmi2Error : fmi2OK;
}

EXPORT fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                                     fmi2String fmuResourceLocation, const fmi2CallbackFunctions* functions,
                                     fmi2Boolean visible, fmi2Boolean loggingOn) {
  Instance* instance;
  (void)fmuResourceLocation;
  (void)visible;
  (void)loggingOn;
  if (functions == NULL || functions->logger == NULL || functions->allocateMemory == NULL) return NULL;
#ifdef DECAY_MODEL_EXCHANGE
  if (fmuType != fmi2ModelExchange) return NULL;
#else
  if (fmuType != fmi2CoSimulation) return NULL;
#endif
  if (instanceName == NULL || strlen(instanceName) >= kNameCapacity || fmuGUID == NULL ||
      strcmp(fmuGUID, DECAY_GUID) != 0) {
    functions->logger(functions->componentEnvironment, instanceName, fmi2Error, "logStatusError",
                      "fmi2Instantiate: wrong GUID or instance name");
    return NULL;
  }
  instance = (Instance*)functions->allocateMemory(1, sizeof(Instance));
  if (instance == NULL) return NULL;
  strcpy(instance->name, instanceName);
  instance->callbacks = functions;
  instance->state.k = 1.0;
  instance->state.x = 1.0;
  instance->state.mode = kInstantiated;
  return instance;
}

EXPORT void fmi2FreeInstance(fmi2Component c) {
  Instance* instance = (Instance*)c;
  if (instance != NULL) instance->callbacks->freeMemory(instance);
}

EXPORT fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean toleranceDefined, fmi2Real tolerance,
                                      fmi2Real startTime, fmi2Boolean stopTimeDefined, fmi2Real stopTime) {
  GUARD("fmi2SetupExperiment", kInstantiated);
  (void)toleranceDefined;
  (void)tolerance;
  (void)stopTimeDefined;
  (void)stopTime;
  instance->state.time = startTime;
  return fmi2OK;
}

EXPORT fmi2Status fmi2EnterInitializationMode(fmi2Component c) {
  GUARD("fmi2EnterInitializationMode", kInstantiated);
  instance->state.mode = kInitializationMode;
  return fmi2OK;
}

EXPORT fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
  GUARD("fmi2ExitInitializationMode", kInitializationMode);
  updateDiscrete(&instance->state);
#ifdef DECAY_MODEL_EXCHANGE
  instance->state.mode = kEventMode;
#else
  instance->state.mode = kStepComplete;
#endif
  return fmi2OK;
}

EXPORT fmi2Status fmi2Terminate(fmi2Component c) {
  GUARD("fmi2Terminate", kEventMode, kContinuousTimeMode, kStepComplete);
  instance->state.mode = kTerminated;
  return fmi2OK;
}

EXPORT fmi2Status fmi2Reset(fmi2Component c) {
  GUARD("fmi2Reset", kInstantiated, kInitializationMode, kEventMode, kContinuousTimeMode, kStepComplete, kTerminated);
  memset(&instance->state, 0, sizeof instance->state);
  instance->state.k = 1.0;
  instance->state.x = 1.0;
  instance->state.mode = kInstantiated;
  return fmi2OK;
}

/* ---- variables (section 2.1.7) ---- */

#define READABLE kInitializationMode, kEventMode, kContinuousTimeMode, kStepComplete, kTerminated

EXPORT fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Real value[]) {
  size_t i;
  GUARD("fmi2GetReal", READABLE);
  for (i = 0; i < n; ++i) {
    switch (vr[i]) {
      case kX: value[i] = instance->state.x; break;
      case kDerX: value[i] = -instance->state.k * instance->state.x; break;
      case kK: value[i] = instance->state.k; break;
      default: return refuse(instance, "fmi2GetReal of an unknown value reference");
    }
  }
  return fmi2OK;
}

EXPORT fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Integer value[]) {
  size_t i;
  GUARD("fmi2GetInteger", READABLE);
  for (i = 0; i < n; ++i) {
    if (vr[i] != kPhase) return refuse(instance, "fmi2GetInteger of an unknown value reference");
    value[i] = instance->state.phase;
  }
  return fmi2OK;
}

EXPORT fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Boolean value[]) {
  size_t i;
  GUARD("fmi2GetBoolean", READABLE);
  for (i = 0; i < n; ++i) {
    if (vr[i] != kBelow) return refuse(instance, "fmi2GetBoolean of an unknown value reference");
    value[i] = instance->state.below ? fmi2True : fmi2False;
  }
  return fmi2OK;
}

EXPORT fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2String value[]) {
  GUARD("fmi2GetString", READABLE);
  (void)vr;
  (void)value;
  return n == 0 ? fmi2OK : refuse(instance, "fmi2GetString: the FMU has no String");
}

EXPORT fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Real value[]) {
  size_t i;
  /* Only k can be set, and only before initialisation ends (it is fixed). */
  GUARD("fmi2SetReal", kInstantiated, kInitializationMode);
  for (i = 0; i < n; ++i) {
    if (vr[i] != kK) return refuse(instance, "fmi2SetReal of a variable that cannot be set");
    instance->state.k = value[i];
  }
  return fmi2OK;
}

EXPORT fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Integer value[]) {
  GUARD("fmi2SetInteger", kInstantiated, kInitializationMode);
  (void)vr;
  (void)value;
  return n == 0 ? fmi2OK : refuse(instance, "fmi2SetInteger: phase is an output");
}

EXPORT fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Boolean value[]) {
  GUARD("fmi2SetBoolean", kInstantiated, kInitializationMode);
  (void)vr;
  (void)value;
  return n == 0 ? fmi2OK : refuse(instance, "fmi2SetBoolean: below is an output");
}

EXPORT fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2String value[]) {
  GUARD("fmi2SetString", kInstantiated, kInitializationMode);
  (void)vr;
  (void)value;
  return n == 0 ? fmi2OK : refuse(instance, "fmi2SetString: the FMU has no String");
}

/* ---- FMU state (section 2.1.8) ---- */

#define ALIVE kInstantiated, kInitializationMode, kEventMode, kContinuousTimeMode, kStepComplete, kTerminated

EXPORT fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate* s) {
  State* saved;
  GUARD("fmi2GetFMUstate", ALIVE);
  saved = *s != NULL ? (State*)*s : (State*)instance->callbacks->allocateMemory(1, sizeof(State));
  if (saved == NULL) return fmi2Error;
  *saved = instance->state;
  *s = saved;
  return fmi2OK;
}

EXPORT fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate s) {
  GUARD("fmi2SetFMUstate", ALIVE);
  if (s == NULL) return fmi2Error;
  instance->state = *(const State*)s;
#ifdef DECAY_RESTORES_NEARLY
  instance->state.x *= 1.0 + 1e-7;
#endif
  return fmi2OK;
}

EXPORT fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate* s) {
  GUARD("fmi2FreeFMUstate", ALIVE);
  instance->callbacks->freeMemory(*s);
  *s = NULL;
  return fmi2OK;
}

EXPORT fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate s, size_t* size) {
  GUARD("fmi2SerializedFMUstateSize", ALIVE);
  (void)s;
  *size = sizeof(State);
  return fmi2OK;
}

EXPORT fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate s, fmi2Byte bytes[], size_t size) {
  GUARD("fmi2SerializeFMUstate", ALIVE);
  if (s == NULL || size != sizeof(State)) return fmi2Error;
  memcpy(bytes, s, sizeof(State));
  return fmi2OK;
}

EXPORT fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte bytes[], size_t size, fmi2FMUstate* s) {
  State* state;
  GUARD("fmi2DeSerializeFMUstate", ALIVE);
  if (size != sizeof(State)) return fmi2Error;
  state = (State*)instance->callbacks->allocateMemory(1, sizeof(State));
  if (state == NULL) return fmi2Error;
  memcpy(state, bytes, sizeof(State));
  *s = state;
  return fmi2OK;
}

EXPORT fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference u[], size_t nu,
                                               const fmi2ValueReference z[], size_t nz, const fmi2Real du[],
                                               fmi2Real dz[]) {
  (void)u;
  (void)nu;
  (void)z;
  (void)nz;
  (void)du;
  (void)dz;
  return c == NULL ? fmi2Error : refuse((Instance*)c, "fmi2GetDirectionalDerivative: not provided");
}

#ifdef DECAY_MODEL_EXCHANGE

/* ---- Model Exchange (section 3.2) ---- */

EXPORT fmi2Status fmi2EnterEventMode(fmi2Component c) {
  GUARD("fmi2EnterEventMode", kEventMode, kContinuousTimeMode);
  instance->state.mode = kEventMode;
  return fmi2OK;
}

EXPORT fmi2Status fmi2NewDiscreteStates(fmi2Component c, fmi2EventInfo* info) {
  GUARD("fmi2NewDiscreteStates", kEventMode);
  updateDiscrete(&instance->state);
  info->newDiscreteStatesNeeded = fmi2False;
  info->terminateSimulation = fmi2False;
  info->nominalsOfContinuousStatesChanged = fmi2False;
  info->valuesOfContinuousStatesChanged = fmi2False;
  info->nextEventTimeDefined = instance->state.time < 1.0 ? fmi2True : fmi2False;
  info->nextEventTime = 1.0;
  return fmi2OK;
}

EXPORT fmi2Status fmi2EnterContinuousTimeMode(fmi2Component c) {
  GUARD("fmi2EnterContinuousTimeMode", kEventMode);
  instance->state.mode = kContinuousTimeMode;
  return fmi2OK;
}

EXPORT fmi2Status fmi2CompletedIntegratorStep(fmi2Component c, fmi2Boolean noSetFMUStatePriorToCurrentPoint,
                                              fmi2Boolean* enterEventMode, fmi2Boolean* terminateSimulation) {
  GUARD("fmi2CompletedIntegratorStep", kContinuousTimeMode);
  (void)noSetFMUStatePriorToCurrentPoint;
  *enterEventMode = fmi2False;
  *terminateSimulation = fmi2False;
  return fmi2OK;
}

EXPORT fmi2Status fmi2SetTime(fmi2Component c, fmi2Real time) {
  GUARD("fmi2SetTime", kEventMode, kContinuousTimeMode);
  instance->state.time = time;
  return fmi2OK;
}

EXPORT fmi2Status fmi2SetContinuousStates(fmi2Component c, const fmi2Real x[], size_t nx) {
  GUARD("fmi2SetContinuousStates", kContinuousTimeMode);
  if (nx != 1) return refuse(instance, "fmi2SetContinuousStates: the FMU has one state");
  instance->state.x = x[0];
  return fmi2OK;
}

EXPORT fmi2Status fmi2GetDerivatives(fmi2Component c, fmi2Real derivatives[], size_t nx) {
  GUARD("fmi2GetDerivatives", kInitializationMode, kEventMode, kContinuousTimeMode, kTerminated);
  if (nx != 1) return refuse(instance, "fmi2GetDerivatives: the FMU has one state");
  derivatives[0] = -instance->state.k * instance->state.x;
  return fmi2OK;
}

EXPORT fmi2Status fmi2GetEventIndicators(fmi2Component c, fmi2Real indicators[], size_t ni) {
  GUARD("fmi2GetEventIndicators", kInitializationMode, kEventMode, kContinuousTimeMode, kTerminated);
  if (ni != 1) return refuse(instance, "fmi2GetEventIndicators: the FMU has one indicator");
  indicators[0] = instance->state.x - 0.5;
  return fmi2OK;
}

EXPORT fmi2Status fmi2GetContinuousStates(fmi2Component c, fmi2Real x[], size_t nx) {
  GUARD("fmi2GetContinuousStates", kInitializationMode, kEventMode, kContinuousTimeMode, kTerminated);
  if (nx != 1) return refuse(instance, "fmi2GetContinuousStates: the FMU has one state");
  x[0] = instance->state.x;
  return fmi2OK;
}

EXPORT fmi2Status fmi2GetNominalsOfContinuousStates(fmi2Component c, fmi2Real nominals[], size_t nx) {
  GUARD("fmi2GetNominalsOfContinuousStates", ALIVE);
  if (nx != 1) return refuse(instance, "fmi2GetNominalsOfContinuousStates: the FMU has one state");
  nominals[0] = 1.0;
  return fmi2OK;
}

#else

/* ---- co-simulation (section 4.2) ---- */

EXPORT fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                              const fmi2Integer order[], const fmi2Real value[]) {
  (void)vr;
  (void)n;
  (void)order;
  (void)value;
  return c == NULL ? fmi2Error : refuse((Instance*)c, "fmi2SetRealInputDerivatives: the FMU has no inputs");
}

EXPORT fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                               const fmi2Integer order[], fmi2Real value[]) {
  (void)vr;
  (void)n;
  (void)order;
  (void)value;
  return c == NULL ? fmi2Error : refuse((Instance*)c, "fmi2GetRealOutputDerivatives: not provided");
}

EXPORT fmi2Status fmi2DoStep(fmi2Component c, fmi2Real t, fmi2Real h, fmi2Boolean noSetFMUStatePriorToCurrentPoint) {
  Instance* instance = (Instance*)c;
  (void)noSetFMUStatePriorToCurrentPoint;
  if (instance == NULL) return fmi2Error;
#if defined(DECAY_HANGS_AFTER_TERMINATE)
  if (instance->state.mode == kTerminated)
    for (;;) pause();
#elif defined(DECAY_CRASHES_AFTER_TERMINATE)
  if (instance->state.mode == kTerminated) raise(SIGSEGV);
#endif
  if (instance->state.mode != kStepComplete) return refuse(instance, "fmi2DoStep");
  if (!(h > 0.0) || fabs(t - instance->state.time) > 1e-9 * (1.0 + fabs(t)))
    return refuse(instance, "fmi2DoStep at another time than the FMU's, or with a step that is not positive");
  instance->state.x *= exp(-instance->state.k * h);
  instance->state.time = t + h;
  updateDiscrete(&instance->state);
  return fmi2OK;
}

EXPORT fmi2Status fmi2CancelStep(fmi2Component c) {
  return c == NULL ? fmi2Error : refuse((Instance*)c, "fmi2CancelStep: fmi2DoStep never runs asynchronously");
}

EXPORT fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind s, fmi2Status* value) {
  (void)s;
  (void)value;
  return c == NULL ? fmi2Error : fmi2Discard;
}

EXPORT fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind s, fmi2Real* value) {
  Instance* instance = (Instance*)c;
  if (instance == NULL || s != fmi2LastSuccessfulTime) return fmi2Discard;
  *value = instance->state.time;
  return fmi2OK;
}

EXPORT fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind s, fmi2Integer* value) {
  (void)s;
  (void)value;
  return c == NULL ? fmi2Error : fmi2Discard;
}

EXPORT fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s, fmi2Boolean* value) {
  if (c == NULL || s != fmi2Terminated) return fmi2Discard;
  *value = fmi2False;
  return fmi2OK;
}

EXPORT fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind s, fmi2String* value) {
  (void)s;
  (void)value;
  return c == NULL ? fmi2Error : fmi2Discard;
}

#endif
