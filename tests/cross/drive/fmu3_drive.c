/* fmu3_drive: the smallest FMI 3.0 co-simulation importer, in portable C, the FMI 3.0 twin of
   fmu_drive.c: it runs one FMI 3.0 FMU binary on a platform the master is not built for (win64
   under Wine, aarch64 under qemu-user) and the same way on linux64 for comparison:

     fmu3_drive BINARY TOKEN STEP STEPS INPUT_VALUE OUTPUTS INPUTS...
       OUTPUTS  comma-separated Float64 output value references, an array as vr*count ("30,50*2")
       INPUTS   the Float64 inputs, each as vr or vr*count, every value held at INPUT_VALUE

   Instantiates (eventModeUsed = false: the FMU samples by itself), enters initialisation at t = 0,
   holds the inputs, takes STEPS steps of STEP (t_k = k STEP from the step count) and prints
   "time,<vr>[<i>]..." and one row per communication point with %.17g. Exit status 1 on any status
   other than fmi3OK. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi3FunctionTypes.h"

/* Any function pointer converts to and from this type without a warning (-Wcast-function-type). */
typedef void (*AnyFunction)(void);

#ifdef _WIN32
#include <windows.h>
typedef HMODULE Library;
static Library openLibrary(const char* path) { return LoadLibraryA(path); }
static AnyFunction findFunction(Library library, const char* name) {
  return (AnyFunction)GetProcAddress(library, name);
}
#else
#include <dlfcn.h>
typedef void* Library;
static Library openLibrary(const char* path) { return dlopen(path, RTLD_NOW | RTLD_LOCAL); }
static AnyFunction findFunction(Library library, const char* name) {
  /* POSIX guarantees dlsym's object pointer holds a function's address; ISO C has no cast for it. */
  void* address = dlsym(library, name);
  AnyFunction f;
  memcpy(&f, &address, sizeof f);
  return address != NULL ? f : NULL;
}
#endif

#define MAX_VARIABLES 64
#define MAX_VALUES 256

static void logMessage(fmi3InstanceEnvironment environment, fmi3Status status, fmi3String category,
                       fmi3String message) {
  (void)environment;
  fprintf(stderr, "[%s] (status %d): %s\n", category != NULL ? category : "", (int)status, message);
}

static AnyFunction function(Library library, const char* name) {
  AnyFunction f = findFunction(library, name);
  if (f == NULL) {
    fprintf(stderr, "fmu3_drive: the binary does not export %s\n", name);
    exit(1);
  }
  return f;
}

/* "30,50*2" -> references {30, 50}, counts {1, 2}; returns the number of references. */
static size_t parseReferences(const char* text, fmi3ValueReference* references, size_t* counts) {
  size_t n = 0;
  while (*text != '\0' && n < MAX_VARIABLES) {
    char* end = NULL;
    const unsigned long value = strtoul(text, &end, 10);
    if (end == text) break;
    references[n] = (fmi3ValueReference)value;
    counts[n] = 1;
    if (*end == '*') {
      text = end + 1;
      counts[n] = (size_t)strtoul(text, &end, 10);
    }
    ++n;
    text = *end == ',' ? end + 1 : end;
  }
  return n;
}

static size_t total(const size_t* counts, size_t n) {
  size_t sum = 0;
  for (size_t i = 0; i < n; ++i) sum += counts[i];
  return sum;
}

#define CHECK(call)                                                                 \
  do {                                                                              \
    const fmi3Status status_ = (call);                                              \
    if (status_ != fmi3OK) {                                                        \
      fprintf(stderr, "fmu3_drive: %s returned status %d\n", #call, (int)status_); \
      return 1;                                                                     \
    }                                                                               \
  } while (0)

int main(int argc, char** argv) {
  if (argc < 7) {
    fprintf(stderr, "usage: fmu3_drive BINARY TOKEN STEP STEPS INPUT_VALUE OUTPUTS INPUTS...\n");
    return 2;
  }
  const double step = strtod(argv[3], NULL);
  const long steps = strtol(argv[4], NULL, 10);
  const double inputValue = strtod(argv[5], NULL);
  fmi3ValueReference outputs[MAX_VARIABLES], inputs[MAX_VARIABLES];
  size_t outputCounts[MAX_VARIABLES], inputCounts[MAX_VARIABLES];
  const size_t nOutputs = parseReferences(argv[6], outputs, outputCounts);
  size_t nInputs = 0;
  for (int i = 7; i < argc && nInputs < MAX_VARIABLES; ++i) nInputs += parseReferences(argv[i], inputs + nInputs, inputCounts + nInputs);
  const size_t nOutputValues = total(outputCounts, nOutputs), nInputValues = total(inputCounts, nInputs);
  if (nOutputValues > MAX_VALUES || nInputValues > MAX_VALUES) {
    fprintf(stderr, "fmu3_drive: more than %d values\n", MAX_VALUES);
    return 2;
  }
  fmi3Float64 inputValues[MAX_VALUES], outputValues[MAX_VALUES];
  for (size_t i = 0; i < nInputValues; ++i) inputValues[i] = inputValue;

  Library library = openLibrary(argv[1]);
  if (library == NULL) {
    fprintf(stderr, "fmu3_drive: cannot load %s\n", argv[1]);
    return 1;
  }
  fmi3InstantiateCoSimulationTYPE* instantiate =
      (fmi3InstantiateCoSimulationTYPE*)function(library, "fmi3InstantiateCoSimulation");
  fmi3EnterInitializationModeTYPE* enterInitialization =
      (fmi3EnterInitializationModeTYPE*)function(library, "fmi3EnterInitializationMode");
  fmi3ExitInitializationModeTYPE* exitInitialization =
      (fmi3ExitInitializationModeTYPE*)function(library, "fmi3ExitInitializationMode");
  fmi3SetFloat64TYPE* setFloat64 = (fmi3SetFloat64TYPE*)function(library, "fmi3SetFloat64");
  fmi3GetFloat64TYPE* getFloat64 = (fmi3GetFloat64TYPE*)function(library, "fmi3GetFloat64");
  fmi3DoStepTYPE* doStep = (fmi3DoStepTYPE*)function(library, "fmi3DoStep");
  fmi3TerminateTYPE* terminate = (fmi3TerminateTYPE*)function(library, "fmi3Terminate");
  fmi3FreeInstanceTYPE* freeInstance = (fmi3FreeInstanceTYPE*)function(library, "fmi3FreeInstance");

  fmi3Instance instance = instantiate("drive", argv[2], NULL, fmi3False, fmi3False, fmi3False, fmi3False, NULL, 0,
                                      NULL, logMessage, NULL);
  if (instance == NULL) {
    fprintf(stderr, "fmu3_drive: fmi3InstantiateCoSimulation failed\n");
    return 1;
  }
  CHECK(enterInitialization(instance, fmi3False, 0.0, 0.0, fmi3False, 0.0));
  if (nInputs > 0) CHECK(setFloat64(instance, inputs, nInputs, inputValues, nInputValues));
  CHECK(exitInitialization(instance));
  printf("time");
  for (size_t i = 0; i < nOutputs; ++i)
    for (size_t k = 0; k < outputCounts[i]; ++k) printf(",%u[%u]", (unsigned)outputs[i], (unsigned)(k + 1));
  printf("\n");
  for (long k = 0; k <= steps; ++k) {
    const double t = (double)k * step;
    CHECK(getFloat64(instance, outputs, nOutputs, outputValues, nOutputValues));
    printf("%.17g", t);
    for (size_t i = 0; i < nOutputValues; ++i) printf(",%.17g", outputValues[i]);
    printf("\n");
    if (k == steps) break;
    if (nInputs > 0) CHECK(setFloat64(instance, inputs, nInputs, inputValues, nInputValues));
    fmi3Boolean eventHandlingNeeded = fmi3False, terminateSimulation = fmi3False, earlyReturn = fmi3False;
    fmi3Float64 lastSuccessfulTime = 0.0;
    CHECK(doStep(instance, t, step, fmi3True, &eventHandlingNeeded, &terminateSimulation, &earlyReturn,
                 &lastSuccessfulTime));
  }
  CHECK(terminate(instance));
  freeInstance(instance);
  return 0;
}
