/* An FMI 3.0 co-simulation binary for the description of the Reference FMU Dahlquist 3.0
   (x' = -k x, x(0) = 1; value references 0 time, 1 x, 2 der(x), 3 k), stepped by explicit Euler
   at 0.1 s, with a strict state machine (FMI 3.0 sections 2.3 and 4.2): without a ROGUE3_* macro
   it passes `flexarm check --strict`; each macro breaks one rule:
     ROGUE3_ACCEPTS_ANY_TOKEN   instantiates whatever instantiationToken it is given
     ROGUE3_STEPS_PAST_STOP     fmi3DoStep past the stopTime of fmi3EnterInitializationMode succeeds
     ROGUE3_FORGETS_STATE       fmi3SetFMUState restores the time but not x
     ROGUE3_COMPUTES_ON_READ    reading der(x) advances x by one part in a million
     ROGUE3_ALLOWS_ANY_CALL     no state machine: every call is accepted in every state
   The 75 functions of fmi3Functions.h are all exported; those of other interface types and
   capabilities return fmi3Error. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fmi3Functions.h"

#define TOKEN "{221063D2-EF4A-45FE-B954-B5BFEEA9A59B}"
#define EULER_STEP 0.1

typedef enum { Instantiated, InitializationMode, StepMode, Terminated } State;

typedef struct {
  State state;
  double time, x, k, stopTime;
  int stopTimeDefined;
  fmi3InstanceEnvironment environment;
  fmi3LogMessageCallback log;
} Rogue;

typedef struct {
  double time, x;
} Saved;

static fmi3Status fail(Rogue* r, const char* message) {
  if (r != NULL && r->log != NULL) r->log(r->environment, fmi3Error, "logStatusError", message);
  return fmi3Error;
}

/* The state machine: the call is allowed in the states of `mask` (1 << State). */
static int allowed(Rogue* r, unsigned mask) {
#ifdef ROGUE3_ALLOWS_ANY_CALL
  (void)r;
  (void)mask;
  return 1;
#else
  return r != NULL && (mask & (1u << r->state)) != 0;
#endif
}
#define IN(states) if (!allowed(r, (states))) return fail(r, "call not allowed in this state")
#define S(x) (1u << (x))

const char* fmi3GetVersion(void) { return fmi3Version; }

fmi3Status fmi3SetDebugLogging(fmi3Instance i, fmi3Boolean on, size_t n, const fmi3String c[]) {
  (void)on;
  (void)n;
  (void)c;
  return i == NULL ? fmi3Error : fmi3OK;
}

fmi3Instance fmi3InstantiateCoSimulation(fmi3String name, fmi3String token, fmi3String resources, fmi3Boolean visible,
                                         fmi3Boolean loggingOn, fmi3Boolean eventModeUsed,
                                         fmi3Boolean earlyReturnAllowed, const fmi3ValueReference required[],
                                         size_t nRequired, fmi3InstanceEnvironment environment,
                                         fmi3LogMessageCallback log, fmi3IntermediateUpdateCallback update) {
  (void)name;
  (void)resources;
  (void)visible;
  (void)loggingOn;
  (void)earlyReturnAllowed;
  (void)required;
  (void)nRequired;
  (void)update;
#ifndef ROGUE3_ACCEPTS_ANY_TOKEN
  if (token == NULL || strcmp(token, TOKEN) != 0) return NULL;
#else
  (void)token;
#endif
  if (eventModeUsed) return NULL; /* it has no events */
  Rogue* r = calloc(1, sizeof(Rogue));
  if (r == NULL) return NULL;
  r->state = Instantiated;
  r->x = 1.0;
  r->k = 1.0;
  r->environment = environment;
  r->log = log;
  return r;
}

void fmi3FreeInstance(fmi3Instance i) { free(i); }

fmi3Status fmi3EnterInitializationMode(fmi3Instance i, fmi3Boolean toleranceDefined, fmi3Float64 tolerance,
                                       fmi3Float64 startTime, fmi3Boolean stopTimeDefined, fmi3Float64 stopTime) {
  Rogue* r = i;
  (void)toleranceDefined;
  (void)tolerance;
  IN(S(Instantiated));
  r->time = startTime;
  r->stopTimeDefined = stopTimeDefined;
  r->stopTime = stopTime;
  r->state = InitializationMode;
  return fmi3OK;
}

fmi3Status fmi3ExitInitializationMode(fmi3Instance i) {
  Rogue* r = i;
  IN(S(InitializationMode));
  r->state = StepMode;
  return fmi3OK;
}

fmi3Status fmi3Terminate(fmi3Instance i) {
  Rogue* r = i;
  IN(S(StepMode));
  r->state = Terminated;
  return fmi3OK;
}

fmi3Status fmi3Reset(fmi3Instance i) {
  Rogue* r = i;
  if (r == NULL) return fmi3Error;
  r->state = Instantiated;
  r->time = 0.0;
  r->x = 1.0;
  r->k = 1.0;
  return fmi3OK;
}

fmi3Status fmi3GetFloat64(fmi3Instance i, const fmi3ValueReference vr[], size_t nvr, fmi3Float64 v[], size_t nv) {
  Rogue* r = i;
  IN(S(InitializationMode) | S(StepMode) | S(Terminated));
  if (nv != nvr) return fail(r, "one value per value reference");
  for (size_t j = 0; j < nvr; ++j) {
    switch (vr[j]) {
      case 0: v[j] = r->time; break;
      case 1: v[j] = r->x; break;
      case 2:
        v[j] = -r->k * r->x;
#ifdef ROGUE3_COMPUTES_ON_READ
        r->x *= 1.000001;
#endif
        break;
      case 3: v[j] = r->k; break;
      default: return fail(r, "no such Float64");
    }
  }
  return fmi3OK;
}

fmi3Status fmi3SetFloat64(fmi3Instance i, const fmi3ValueReference vr[], size_t nvr, const fmi3Float64 v[], size_t nv) {
  Rogue* r = i;
  IN(S(Instantiated) | S(InitializationMode));  /* x and k have initial exact, k is fixed */
  if (nv != nvr) return fail(r, "one value per value reference");
  for (size_t j = 0; j < nvr; ++j) {
    if (vr[j] == 1) r->x = v[j];
    else if (vr[j] == 3) r->k = v[j];
    else return fail(r, "not settable");
  }
  return fmi3OK;
}

fmi3Status fmi3DoStep(fmi3Instance i, fmi3Float64 t, fmi3Float64 h, fmi3Boolean noSetFMUStatePriorToCurrentPoint,
                      fmi3Boolean* eventHandlingNeeded, fmi3Boolean* terminateSimulation, fmi3Boolean* earlyReturn,
                      fmi3Float64* lastSuccessfulTime) {
  Rogue* r = i;
  (void)noSetFMUStatePriorToCurrentPoint;
  IN(S(StepMode));
  if (!(h > 0.0)) return fail(r, "the step size must be positive");
#ifndef ROGUE3_STEPS_PAST_STOP
  if (r->stopTimeDefined && t + h > r->stopTime * (1.0 + 1e-12) + 1e-12) return fail(r, "step past the stop time");
#endif
  const double end = t + h;
  while (r->time < end - 1e-12) {
    const double dt = fmin(EULER_STEP, end - r->time);
    r->x += dt * (-r->k * r->x);
    r->time += dt;
  }
  r->time = end;
  *eventHandlingNeeded = fmi3False;
  *terminateSimulation = fmi3False;
  *earlyReturn = fmi3False;
  *lastSuccessfulTime = end;
  return fmi3OK;
}

fmi3Status fmi3GetFMUState(fmi3Instance i, fmi3FMUState* state) {
  Rogue* r = i;
  IN(S(InitializationMode) | S(StepMode) | S(Terminated));
  Saved* s = *state != NULL ? *state : malloc(sizeof(Saved));
  if (s == NULL) return fail(r, "out of memory");
  s->time = r->time;
  s->x = r->x;
  *state = s;
  return fmi3OK;
}

fmi3Status fmi3SetFMUState(fmi3Instance i, fmi3FMUState state) {
  Rogue* r = i;
  IN(S(InitializationMode) | S(StepMode) | S(Terminated));
  const Saved* s = state;
  if (s == NULL) return fail(r, "no state");
  r->time = s->time;
#ifndef ROGUE3_FORGETS_STATE
  r->x = s->x;
#endif
  return fmi3OK;
}

fmi3Status fmi3FreeFMUState(fmi3Instance i, fmi3FMUState* state) {
  if (i == NULL || state == NULL) return fmi3Error;
  free(*state);
  *state = NULL;
  return fmi3OK;
}

fmi3Status fmi3SerializedFMUStateSize(fmi3Instance i, fmi3FMUState state, size_t* size) {
  (void)state;
  if (i == NULL) return fmi3Error;
  *size = sizeof(Saved);
  return fmi3OK;
}

fmi3Status fmi3SerializeFMUState(fmi3Instance i, fmi3FMUState state, fmi3Byte bytes[], size_t size) {
  if (i == NULL || state == NULL || size < sizeof(Saved)) return fmi3Error;
  memcpy(bytes, state, sizeof(Saved));
  return fmi3OK;
}

fmi3Status fmi3DeserializeFMUState(fmi3Instance i, const fmi3Byte bytes[], size_t size, fmi3FMUState* state) {
  if (i == NULL || size < sizeof(Saved)) return fmi3Error;
  Saved* s = malloc(sizeof(Saved));
  if (s == NULL) return fmi3Error;
  memcpy(s, bytes, sizeof(Saved));
  *state = s;
  return fmi3OK;
}

/* ---- What this FMU does not offer: present (section 2.5), refused ---- */
#define REFUSED(name, ...) \
  fmi3Status name(__VA_ARGS__) { return fmi3Error; }

fmi3Instance fmi3InstantiateModelExchange(fmi3String a, fmi3String b, fmi3String c, fmi3Boolean d, fmi3Boolean e,
                                          fmi3InstanceEnvironment f, fmi3LogMessageCallback g) {
  (void)a; (void)b; (void)c; (void)d; (void)e; (void)f; (void)g;
  return NULL;
}
fmi3Instance fmi3InstantiateScheduledExecution(fmi3String a, fmi3String b, fmi3String c, fmi3Boolean d, fmi3Boolean e,
                                               fmi3InstanceEnvironment f, fmi3LogMessageCallback g,
                                               fmi3ClockUpdateCallback h, fmi3LockPreemptionCallback k,
                                               fmi3UnlockPreemptionCallback l) {
  (void)a; (void)b; (void)c; (void)d; (void)e; (void)f; (void)g; (void)h; (void)k; (void)l;
  return NULL;
}

#define GETTER(Name, T) REFUSED(fmi3Get##Name, fmi3Instance i, const fmi3ValueReference v[], size_t n, T x[], size_t m)
#define SETTER(Name, T) \
  REFUSED(fmi3Set##Name, fmi3Instance i, const fmi3ValueReference v[], size_t n, const T x[], size_t m)
GETTER(Float32, fmi3Float32)
GETTER(Int8, fmi3Int8)
GETTER(UInt8, fmi3UInt8)
GETTER(Int16, fmi3Int16)
GETTER(UInt16, fmi3UInt16)
GETTER(Int32, fmi3Int32)
GETTER(UInt32, fmi3UInt32)
GETTER(Int64, fmi3Int64)
GETTER(UInt64, fmi3UInt64)
GETTER(Boolean, fmi3Boolean)
GETTER(String, fmi3String)
SETTER(Float32, fmi3Float32)
SETTER(Int8, fmi3Int8)
SETTER(UInt8, fmi3UInt8)
SETTER(Int16, fmi3Int16)
SETTER(UInt16, fmi3UInt16)
SETTER(Int32, fmi3Int32)
SETTER(UInt32, fmi3UInt32)
SETTER(Int64, fmi3Int64)
SETTER(UInt64, fmi3UInt64)
SETTER(Boolean, fmi3Boolean)
SETTER(String, fmi3String)
REFUSED(fmi3GetBinary, fmi3Instance i, const fmi3ValueReference v[], size_t n, size_t s[], fmi3Binary x[], size_t m)
REFUSED(fmi3SetBinary, fmi3Instance i, const fmi3ValueReference v[], size_t n, const size_t s[], const fmi3Binary x[],
        size_t m)
REFUSED(fmi3GetClock, fmi3Instance i, const fmi3ValueReference v[], size_t n, fmi3Clock x[])
REFUSED(fmi3SetClock, fmi3Instance i, const fmi3ValueReference v[], size_t n, const fmi3Clock x[])
REFUSED(fmi3EnterEventMode, fmi3Instance i)
REFUSED(fmi3GetNumberOfVariableDependencies, fmi3Instance i, fmi3ValueReference v, size_t* n)
REFUSED(fmi3GetVariableDependencies, fmi3Instance i, fmi3ValueReference v, size_t a[], fmi3ValueReference b[],
        size_t c[], fmi3DependencyKind d[], size_t n)
REFUSED(fmi3GetDirectionalDerivative, fmi3Instance i, const fmi3ValueReference a[], size_t b,
        const fmi3ValueReference c[], size_t d, const fmi3Float64 e[], size_t f, fmi3Float64 g[], size_t h)
REFUSED(fmi3GetAdjointDerivative, fmi3Instance i, const fmi3ValueReference a[], size_t b, const fmi3ValueReference c[],
        size_t d, const fmi3Float64 e[], size_t f, fmi3Float64 g[], size_t h)
REFUSED(fmi3EnterConfigurationMode, fmi3Instance i)
REFUSED(fmi3ExitConfigurationMode, fmi3Instance i)
REFUSED(fmi3GetIntervalDecimal, fmi3Instance i, const fmi3ValueReference v[], size_t n, fmi3Float64 x[],
        fmi3IntervalQualifier q[])
REFUSED(fmi3GetIntervalFraction, fmi3Instance i, const fmi3ValueReference v[], size_t n, fmi3UInt64 a[],
        fmi3UInt64 b[], fmi3IntervalQualifier q[])
REFUSED(fmi3GetShiftDecimal, fmi3Instance i, const fmi3ValueReference v[], size_t n, fmi3Float64 x[])
REFUSED(fmi3GetShiftFraction, fmi3Instance i, const fmi3ValueReference v[], size_t n, fmi3UInt64 a[], fmi3UInt64 b[])
REFUSED(fmi3SetIntervalDecimal, fmi3Instance i, const fmi3ValueReference v[], size_t n, const fmi3Float64 x[])
REFUSED(fmi3SetIntervalFraction, fmi3Instance i, const fmi3ValueReference v[], size_t n, const fmi3UInt64 a[],
        const fmi3UInt64 b[])
REFUSED(fmi3SetShiftDecimal, fmi3Instance i, const fmi3ValueReference v[], size_t n, const fmi3Float64 x[])
REFUSED(fmi3SetShiftFraction, fmi3Instance i, const fmi3ValueReference v[], size_t n, const fmi3UInt64 a[],
        const fmi3UInt64 b[])
REFUSED(fmi3EvaluateDiscreteStates, fmi3Instance i)
REFUSED(fmi3UpdateDiscreteStates, fmi3Instance i, fmi3Boolean* a, fmi3Boolean* b, fmi3Boolean* c, fmi3Boolean* d,
        fmi3Boolean* e, fmi3Float64* f)
REFUSED(fmi3EnterContinuousTimeMode, fmi3Instance i)
REFUSED(fmi3CompletedIntegratorStep, fmi3Instance i, fmi3Boolean a, fmi3Boolean* b, fmi3Boolean* c)
REFUSED(fmi3SetTime, fmi3Instance i, fmi3Float64 t)
REFUSED(fmi3SetContinuousStates, fmi3Instance i, const fmi3Float64 x[], size_t n)
REFUSED(fmi3GetContinuousStateDerivatives, fmi3Instance i, fmi3Float64 x[], size_t n)
REFUSED(fmi3GetEventIndicators, fmi3Instance i, fmi3Float64 x[], size_t n)
REFUSED(fmi3GetContinuousStates, fmi3Instance i, fmi3Float64 x[], size_t n)
REFUSED(fmi3GetNominalsOfContinuousStates, fmi3Instance i, fmi3Float64 x[], size_t n)
REFUSED(fmi3GetNumberOfEventIndicators, fmi3Instance i, size_t* n)
REFUSED(fmi3GetNumberOfContinuousStates, fmi3Instance i, size_t* n)
REFUSED(fmi3EnterStepMode, fmi3Instance i)
REFUSED(fmi3GetOutputDerivatives, fmi3Instance i, const fmi3ValueReference v[], size_t n, const fmi3Int32 o[],
        fmi3Float64 x[], size_t m)
REFUSED(fmi3ActivateModelPartition, fmi3Instance i, fmi3ValueReference c, fmi3Float64 t)
