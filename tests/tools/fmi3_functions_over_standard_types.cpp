// Compile-only: the project's fmi3Functions.h over the standard's type headers (the shared guards
// keep the project's own type headers out). It compiles only if the project declares each
// function with a function type the standard defines, under the standard's macro names.
#include "headers/fmi3FunctionTypes.h"
#include "headers/fmi3PlatformTypes.h"

#include "fmi3/fmi3Functions.h"

static_assert(sizeof(fmi3Version) == sizeof("3.0"), "fmi3Version must be \"3.0\" (section 2.2.5)");
