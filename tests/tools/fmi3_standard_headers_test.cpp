// The project's FMI 3.0 headers type for type against the standard's own (FMI 3.0.2,
// ../shared/fmi3-standard/headers; compiled only where that folder exists). Both
// fmi3FunctionTypes.h are included here, each in a namespace of its own, and every function type,
// callback type and platform type is compared structurally: the same parameters and results in
// the same order, where an enumeration matches an enumeration of the same size and underlying
// type (the two headers' fmi3Status are distinct C++ types with the same layout). The enumerators
// are compared by value. fmi3_functions_over_standard_types.cpp and
// fmi3_standard_functions_over_own_types.cpp check the two fmi3Functions.h against the other's
// types, so that neither declares a function the other lacks.
#include <gtest/gtest.h>

// The C headers the FMI headers include, included first so that their guards keep them out of
// the namespaces below.
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>

#include <type_traits>

namespace standard {
#include "headers/fmi3FunctionTypes.h"
}  // namespace standard

// The project's headers use the standard's include guards (so that a program never sees both
// definitions); lift them to read the second set.
#undef fmi3PlatformTypes_h
#undef fmi3FunctionTypes_h

namespace own {
#include "fmi3/fmi3FunctionTypes.h"
}  // namespace own

namespace {

// Structural equality of two C types.
template <class A, class B>
struct Matches : std::is_same<A, B> {};
template <class A, class B>
  requires(std::is_enum_v<A> && std::is_enum_v<B> && !std::is_const_v<A> && !std::is_const_v<B>)
struct Matches<A, B>
    : std::bool_constant<sizeof(A) == sizeof(B) &&
                         std::is_same_v<std::underlying_type_t<A>, std::underlying_type_t<B>>> {};
template <class A, class B>
struct Matches<A*, B*> : Matches<A, B> {};
template <class A, class B>
struct Matches<const A, const B> : Matches<A, B> {};
template <class RA, class... PA, class RB, class... PB>
  requires(sizeof...(PA) == sizeof...(PB))
struct Matches<RA(PA...), RB(PB...)> : std::conjunction<Matches<RA, RB>, Matches<PA, PB>...> {};

template <class A, class B>
constexpr bool kMatches = Matches<A, B>::value;

// The matcher itself: it tells a different parameter, a missing one, a swapped order and a
// different enumeration size apart from a match.
enum SmallEnum : unsigned char { kSmall };
enum IntEnum { kInt };
static_assert(kMatches<int(double, const char*), int(double, const char*)>);
static_assert(!kMatches<int(double, const char*), int(double, char*)>);
static_assert(!kMatches<int(double, float), int(float, double)>);
static_assert(!kMatches<int(double), int(double, double)>);
static_assert(kMatches<IntEnum(void*), standard::fmi3Status(void*)>);
static_assert(!kMatches<SmallEnum(void*), standard::fmi3Status(void*)>);
static_assert(!kMatches<void (*)(bool), void (*)(int)>);

#define FLEXARM_SAME_TYPE(name) \
  static_assert(kMatches<own::name, standard::name>, #name " differs from the standard's")

// fmi3PlatformTypes.h (section 2.2.3)
FLEXARM_SAME_TYPE(fmi3Instance);
FLEXARM_SAME_TYPE(fmi3InstanceEnvironment);
FLEXARM_SAME_TYPE(fmi3FMUState);
FLEXARM_SAME_TYPE(fmi3ValueReference);
FLEXARM_SAME_TYPE(fmi3Float32);
FLEXARM_SAME_TYPE(fmi3Float64);
FLEXARM_SAME_TYPE(fmi3Int8);
FLEXARM_SAME_TYPE(fmi3UInt8);
FLEXARM_SAME_TYPE(fmi3Int16);
FLEXARM_SAME_TYPE(fmi3UInt16);
FLEXARM_SAME_TYPE(fmi3Int32);
FLEXARM_SAME_TYPE(fmi3UInt32);
FLEXARM_SAME_TYPE(fmi3Int64);
FLEXARM_SAME_TYPE(fmi3UInt64);
FLEXARM_SAME_TYPE(fmi3Boolean);
FLEXARM_SAME_TYPE(fmi3Char);
FLEXARM_SAME_TYPE(fmi3String);
FLEXARM_SAME_TYPE(fmi3Byte);
FLEXARM_SAME_TYPE(fmi3Binary);
FLEXARM_SAME_TYPE(fmi3Clock);

// The enumerations and callbacks of fmi3FunctionTypes.h
FLEXARM_SAME_TYPE(fmi3Status);
FLEXARM_SAME_TYPE(fmi3DependencyKind);
FLEXARM_SAME_TYPE(fmi3IntervalQualifier);
FLEXARM_SAME_TYPE(fmi3LogMessageCallback);
FLEXARM_SAME_TYPE(fmi3ClockUpdateCallback);
FLEXARM_SAME_TYPE(fmi3IntermediateUpdateCallback);
FLEXARM_SAME_TYPE(fmi3LockPreemptionCallback);
FLEXARM_SAME_TYPE(fmi3UnlockPreemptionCallback);

// Every function type, in the order of the standard's fmi3Functions.h.
FLEXARM_SAME_TYPE(fmi3GetVersionTYPE);
FLEXARM_SAME_TYPE(fmi3SetDebugLoggingTYPE);
FLEXARM_SAME_TYPE(fmi3InstantiateModelExchangeTYPE);
FLEXARM_SAME_TYPE(fmi3InstantiateCoSimulationTYPE);
FLEXARM_SAME_TYPE(fmi3InstantiateScheduledExecutionTYPE);
FLEXARM_SAME_TYPE(fmi3FreeInstanceTYPE);
FLEXARM_SAME_TYPE(fmi3EnterInitializationModeTYPE);
FLEXARM_SAME_TYPE(fmi3ExitInitializationModeTYPE);
FLEXARM_SAME_TYPE(fmi3EnterEventModeTYPE);
FLEXARM_SAME_TYPE(fmi3TerminateTYPE);
FLEXARM_SAME_TYPE(fmi3ResetTYPE);
FLEXARM_SAME_TYPE(fmi3GetFloat32TYPE);
FLEXARM_SAME_TYPE(fmi3GetFloat64TYPE);
FLEXARM_SAME_TYPE(fmi3GetInt8TYPE);
FLEXARM_SAME_TYPE(fmi3GetUInt8TYPE);
FLEXARM_SAME_TYPE(fmi3GetInt16TYPE);
FLEXARM_SAME_TYPE(fmi3GetUInt16TYPE);
FLEXARM_SAME_TYPE(fmi3GetInt32TYPE);
FLEXARM_SAME_TYPE(fmi3GetUInt32TYPE);
FLEXARM_SAME_TYPE(fmi3GetInt64TYPE);
FLEXARM_SAME_TYPE(fmi3GetUInt64TYPE);
FLEXARM_SAME_TYPE(fmi3GetBooleanTYPE);
FLEXARM_SAME_TYPE(fmi3GetStringTYPE);
FLEXARM_SAME_TYPE(fmi3GetBinaryTYPE);
FLEXARM_SAME_TYPE(fmi3GetClockTYPE);
FLEXARM_SAME_TYPE(fmi3SetFloat32TYPE);
FLEXARM_SAME_TYPE(fmi3SetFloat64TYPE);
FLEXARM_SAME_TYPE(fmi3SetInt8TYPE);
FLEXARM_SAME_TYPE(fmi3SetUInt8TYPE);
FLEXARM_SAME_TYPE(fmi3SetInt16TYPE);
FLEXARM_SAME_TYPE(fmi3SetUInt16TYPE);
FLEXARM_SAME_TYPE(fmi3SetInt32TYPE);
FLEXARM_SAME_TYPE(fmi3SetUInt32TYPE);
FLEXARM_SAME_TYPE(fmi3SetInt64TYPE);
FLEXARM_SAME_TYPE(fmi3SetUInt64TYPE);
FLEXARM_SAME_TYPE(fmi3SetBooleanTYPE);
FLEXARM_SAME_TYPE(fmi3SetStringTYPE);
FLEXARM_SAME_TYPE(fmi3SetBinaryTYPE);
FLEXARM_SAME_TYPE(fmi3SetClockTYPE);
FLEXARM_SAME_TYPE(fmi3GetNumberOfVariableDependenciesTYPE);
FLEXARM_SAME_TYPE(fmi3GetVariableDependenciesTYPE);
FLEXARM_SAME_TYPE(fmi3GetFMUStateTYPE);
FLEXARM_SAME_TYPE(fmi3SetFMUStateTYPE);
FLEXARM_SAME_TYPE(fmi3FreeFMUStateTYPE);
FLEXARM_SAME_TYPE(fmi3SerializedFMUStateSizeTYPE);
FLEXARM_SAME_TYPE(fmi3SerializeFMUStateTYPE);
FLEXARM_SAME_TYPE(fmi3DeserializeFMUStateTYPE);
FLEXARM_SAME_TYPE(fmi3GetDirectionalDerivativeTYPE);
FLEXARM_SAME_TYPE(fmi3GetAdjointDerivativeTYPE);
FLEXARM_SAME_TYPE(fmi3EnterConfigurationModeTYPE);
FLEXARM_SAME_TYPE(fmi3ExitConfigurationModeTYPE);
FLEXARM_SAME_TYPE(fmi3GetIntervalDecimalTYPE);
FLEXARM_SAME_TYPE(fmi3GetIntervalFractionTYPE);
FLEXARM_SAME_TYPE(fmi3GetShiftDecimalTYPE);
FLEXARM_SAME_TYPE(fmi3GetShiftFractionTYPE);
FLEXARM_SAME_TYPE(fmi3SetIntervalDecimalTYPE);
FLEXARM_SAME_TYPE(fmi3SetIntervalFractionTYPE);
FLEXARM_SAME_TYPE(fmi3SetShiftDecimalTYPE);
FLEXARM_SAME_TYPE(fmi3SetShiftFractionTYPE);
FLEXARM_SAME_TYPE(fmi3EvaluateDiscreteStatesTYPE);
FLEXARM_SAME_TYPE(fmi3UpdateDiscreteStatesTYPE);
FLEXARM_SAME_TYPE(fmi3EnterContinuousTimeModeTYPE);
FLEXARM_SAME_TYPE(fmi3CompletedIntegratorStepTYPE);
FLEXARM_SAME_TYPE(fmi3SetTimeTYPE);
FLEXARM_SAME_TYPE(fmi3SetContinuousStatesTYPE);
FLEXARM_SAME_TYPE(fmi3GetContinuousStateDerivativesTYPE);
FLEXARM_SAME_TYPE(fmi3GetEventIndicatorsTYPE);
FLEXARM_SAME_TYPE(fmi3GetContinuousStatesTYPE);
FLEXARM_SAME_TYPE(fmi3GetNominalsOfContinuousStatesTYPE);
FLEXARM_SAME_TYPE(fmi3GetNumberOfEventIndicatorsTYPE);
FLEXARM_SAME_TYPE(fmi3GetNumberOfContinuousStatesTYPE);
FLEXARM_SAME_TYPE(fmi3EnterStepModeTYPE);
FLEXARM_SAME_TYPE(fmi3GetOutputDerivativesTYPE);
FLEXARM_SAME_TYPE(fmi3DoStepTYPE);
FLEXARM_SAME_TYPE(fmi3ActivateModelPartitionTYPE);

#undef FLEXARM_SAME_TYPE

template <class Own, class Standard>
void expectSameValue(Own own, Standard standard) {
  EXPECT_EQ(static_cast<int>(own), static_cast<int>(standard));
}

TEST(Fmi3Headers, matchTheStandardsOwnHeaders) {
  // The static_asserts above compared every type at compile time; here the enumerators.
  expectSameValue(own::fmi3OK, standard::fmi3OK);
  expectSameValue(own::fmi3Warning, standard::fmi3Warning);
  expectSameValue(own::fmi3Discard, standard::fmi3Discard);
  expectSameValue(own::fmi3Error, standard::fmi3Error);
  expectSameValue(own::fmi3Fatal, standard::fmi3Fatal);
  expectSameValue(own::fmi3Independent, standard::fmi3Independent);
  expectSameValue(own::fmi3Constant, standard::fmi3Constant);
  expectSameValue(own::fmi3Fixed, standard::fmi3Fixed);
  expectSameValue(own::fmi3Tunable, standard::fmi3Tunable);
  expectSameValue(own::fmi3Discrete, standard::fmi3Discrete);
  expectSameValue(own::fmi3Dependent, standard::fmi3Dependent);
  expectSameValue(own::fmi3IntervalNotYetKnown, standard::fmi3IntervalNotYetKnown);
  expectSameValue(own::fmi3IntervalUnchanged, standard::fmi3IntervalUnchanged);
  expectSameValue(own::fmi3IntervalChanged, standard::fmi3IntervalChanged);
}

}  // namespace
