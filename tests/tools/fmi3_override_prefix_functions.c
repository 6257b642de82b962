/* Compiled as C99 with both FMI3_FUNCTION_PREFIX and FMI3_OVERRIDE_FUNCTION_PREFIX defined, the
   way a source FMU is built as a shared library from the command line (FMI 3.0 section 2.2.2):
   the override wins and the function keeps its plain name. fmi3_headers_test.cpp calls it. */
#define FMI3_FUNCTION_PREFIX ignored_
#define FMI3_OVERRIDE_FUNCTION_PREFIX
#include "fmi3Functions.h"

fmi3Status fmi3GetNumberOfContinuousStates(fmi3Instance instance, size_t* nContinuousStates) {
  (void)instance;
  *nContinuousStates = 7;
  return fmi3OK;
}
