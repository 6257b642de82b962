#ifndef fmi3PlatformTypes_h
#define fmi3PlatformTypes_h

/* flexarm's declaration of the FMI 3.0 platform types, written from the FMI 3.0.2 standard,
   section 2.2.3 "Platform Dependent Definitions".

   Unlike FMI 2.0 there is no platform string to compare: the types are fixed-width C99 types, so
   every FMU and every importer agree on them by construction. Plain C99 so that C FMUs, C++ FMUs
   and the C++ importer share one definition. */

#include <stdbool.h> /* bool, true, false */
#include <stdint.h>  /* the fixed-width integers */

typedef void* fmi3Instance;            /* an FMU instance, opaque to the importer */
typedef void* fmi3InstanceEnvironment; /* the importer's context, opaque to the FMU */
typedef void* fmi3FMUState;            /* a saved internal FMU state, opaque to the importer */
typedef uint32_t fmi3ValueReference;   /* one variable: a scalar or a whole array */

typedef float fmi3Float32;
typedef double fmi3Float64;
typedef int8_t fmi3Int8;
typedef uint8_t fmi3UInt8;
typedef int16_t fmi3Int16;
typedef uint16_t fmi3UInt16;
typedef int32_t fmi3Int32;
typedef uint32_t fmi3UInt32;
typedef int64_t fmi3Int64;
typedef uint64_t fmi3UInt64;
typedef bool fmi3Boolean; /* fmi3True or fmi3False; one byte, not an int as in FMI 2.0 */
typedef char fmi3Char;
typedef const fmi3Char* fmi3String; /* NUL-terminated, UTF-8 encoded */
typedef uint8_t fmi3Byte;           /* the smallest addressable unit, used for serialised states */
typedef const fmi3Byte* fmi3Binary; /* its length travels beside it (fmi3GetBinary's valueSizes) */
typedef bool fmi3Clock;             /* fmi3ClockActive or fmi3ClockInactive */

#define fmi3True true
#define fmi3False false

#define fmi3ClockActive true
#define fmi3ClockInactive false

#endif /* fmi3PlatformTypes_h */
