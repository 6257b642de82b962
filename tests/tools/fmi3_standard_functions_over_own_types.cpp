// Compile-only: the standard's fmi3Functions.h over the project's type headers (the shared
// guards keep the standard's type headers out). It compiles only if the project defines every
// type and function type the standard's declarations use.
#include "fmi3/fmi3FunctionTypes.h"
#include "fmi3/fmi3PlatformTypes.h"

#include "headers/fmi3Functions.h"
