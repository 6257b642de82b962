/* Compiled as C99 with FMI3_FUNCTION_PREFIX defined, the way an FMU shipped as source code or a
   static library is built (FMI 3.0 section 2.2.2): every function defined under its standard name
   must become the symbol <prefix><name>. fmi3_headers_test.cpp calls the prefixed symbols. */
#define FMI3_FUNCTION_PREFIX headerTest_
#include "fmi3Functions.h"

const char* fmi3GetVersion(void) { return fmi3Version; }

/* The step refuses what section 4.2.1 forbids (a negative time or a non-positive step size) and
   otherwise reports an early return halfway through the step, to show that every out-argument
   arrives. */
fmi3Status fmi3DoStep(fmi3Instance instance, fmi3Float64 currentCommunicationPoint,
                      fmi3Float64 communicationStepSize,
                      fmi3Boolean noSetFMUStatePriorToCurrentPoint,
                      fmi3Boolean* eventHandlingNeeded, fmi3Boolean* terminateSimulation,
                      fmi3Boolean* earlyReturn, fmi3Float64* lastSuccessfulTime) {
  (void)instance;
  (void)noSetFMUStatePriorToCurrentPoint;
  if (currentCommunicationPoint < 0.0 || communicationStepSize <= 0.0) {
    return fmi3Error;
  }
  *eventHandlingNeeded = fmi3True;
  *terminateSimulation = fmi3False;
  *earlyReturn = fmi3True;
  *lastSuccessfulTime = currentCommunicationPoint + 0.5 * communicationStepSize;
  return fmi3OK;
}
