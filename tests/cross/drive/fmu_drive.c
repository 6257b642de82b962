/* fmu_drive: the smallest FMI 2.0 co-simulation importer, in portable C, to run an FMU binary on
   a platform the master is not built for (win64 under Wine; docs/platforms.md says why) and the
   same way on linux64 for comparison:

     fmu_drive BINARY GUID STEP STEPS INPUT_VALUE OUTPUTS INPUTS...
       OUTPUTS  comma-separated value references of the Real outputs to record
       INPUTS   value references of the Real inputs, each held at INPUT_VALUE

   Instantiates, sets up the experiment from t = 0, holds the inputs, takes STEPS steps of STEP
   (t_k = k STEP from the step count) and prints "time,<vr>..." and one row per communication
   point with %.17g (every double exactly). Exit status 1 on any status other than fmi2OK. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2FunctionTypes.h"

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

static void logMessage(fmi2ComponentEnvironment environment, fmi2String instance, fmi2Status status,
                       fmi2String category, fmi2String message, ...) {
  (void)environment;
  va_list arguments;
  va_start(arguments, message);
  fprintf(stderr, "[%s] %s (status %d): ", category != NULL ? category : "", instance != NULL ? instance : "",
          (int)status);
  vfprintf(stderr, message, arguments);
  fputc('\n', stderr);
  va_end(arguments);
}

static AnyFunction function(Library library, const char* name) {
  AnyFunction f = findFunction(library, name);
  if (f == NULL) {
    fprintf(stderr, "fmu_drive: the binary does not export %s\n", name);
    exit(1);
  }
  return f;
}

static size_t parseReferences(const char* text, fmi2ValueReference* references) {
  size_t count = 0;
  while (*text != '\0' && count < MAX_VARIABLES) {
    char* end = NULL;
    const unsigned long value = strtoul(text, &end, 10);
    if (end == text) break;
    references[count++] = (fmi2ValueReference)value;
    text = *end == ',' ? end + 1 : end;
  }
  return count;
}

#define CHECK(call)                                                        \
  do {                                                                     \
    const fmi2Status status_ = (call);                                     \
    if (status_ != fmi2OK) {                                               \
      fprintf(stderr, "fmu_drive: %s returned status %d\n", #call, (int)status_); \
      return 1;                                                            \
    }                                                                      \
  } while (0)

int main(int argc, char** argv) {
  if (argc < 7) {
    fprintf(stderr, "usage: fmu_drive BINARY GUID STEP STEPS INPUT_VALUE OUTPUTS INPUTS...\n");
    return 2;
  }
  const double step = strtod(argv[3], NULL);
  const long steps = strtol(argv[4], NULL, 10);
  const double inputValue = strtod(argv[5], NULL);
  fmi2ValueReference outputs[MAX_VARIABLES], inputs[MAX_VARIABLES];
  const size_t nOutputs = parseReferences(argv[6], outputs);
  size_t nInputs = 0;
  for (int i = 7; i < argc && nInputs < MAX_VARIABLES; ++i) inputs[nInputs++] = (fmi2ValueReference)strtoul(argv[i], NULL, 10);
  fmi2Real inputValues[MAX_VARIABLES], outputValues[MAX_VARIABLES];
  for (size_t i = 0; i < nInputs; ++i) inputValues[i] = inputValue;

  Library library = openLibrary(argv[1]);
  if (library == NULL) {
    fprintf(stderr, "fmu_drive: cannot load %s\n", argv[1]);
    return 1;
  }
  fmi2InstantiateTYPE* instantiate = (fmi2InstantiateTYPE*)function(library, "fmi2Instantiate");
  fmi2SetupExperimentTYPE* setupExperiment = (fmi2SetupExperimentTYPE*)function(library, "fmi2SetupExperiment");
  fmi2EnterInitializationModeTYPE* enterInitialization =
      (fmi2EnterInitializationModeTYPE*)function(library, "fmi2EnterInitializationMode");
  fmi2ExitInitializationModeTYPE* exitInitialization =
      (fmi2ExitInitializationModeTYPE*)function(library, "fmi2ExitInitializationMode");
  fmi2SetRealTYPE* setReal = (fmi2SetRealTYPE*)function(library, "fmi2SetReal");
  fmi2GetRealTYPE* getReal = (fmi2GetRealTYPE*)function(library, "fmi2GetReal");
  fmi2DoStepTYPE* doStep = (fmi2DoStepTYPE*)function(library, "fmi2DoStep");
  fmi2TerminateTYPE* terminate = (fmi2TerminateTYPE*)function(library, "fmi2Terminate");
  fmi2FreeInstanceTYPE* freeInstance = (fmi2FreeInstanceTYPE*)function(library, "fmi2FreeInstance");

  const fmi2CallbackFunctions callbacks = {logMessage, calloc, free, NULL, NULL};
  fmi2Component instance = instantiate("drive", fmi2CoSimulation, argv[2], "", &callbacks, fmi2False, fmi2False);
  if (instance == NULL) {
    fprintf(stderr, "fmu_drive: fmi2Instantiate failed\n");
    return 1;
  }
  CHECK(setupExperiment(instance, fmi2False, 0.0, 0.0, fmi2False, 0.0));
  CHECK(enterInitialization(instance));
  if (nInputs > 0) CHECK(setReal(instance, inputs, nInputs, inputValues));
  CHECK(exitInitialization(instance));
  printf("time");
  for (size_t i = 0; i < nOutputs; ++i) printf(",%u", (unsigned)outputs[i]);
  printf("\n");
  for (long k = 0; k <= steps; ++k) {
    const double t = (double)k * step;
    CHECK(getReal(instance, outputs, nOutputs, outputValues));
    printf("%.17g", t);
    for (size_t i = 0; i < nOutputs; ++i) printf(",%.17g", outputValues[i]);
    printf("\n");
    if (k == steps) break;
    if (nInputs > 0) CHECK(setReal(instance, inputs, nInputs, inputValues));
    CHECK(doStep(instance, t, step, fmi2True));
  }
  CHECK(terminate(instance));
  freeInstance(instance);
  return 0;
}
