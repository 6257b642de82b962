// The project's FMI 3.0 headers against the standard (FMI 3.0.2 sections 2.2.2 to 2.2.5, 2.2.9,
// 2.2.8.4 and 4.2.1): they compile as C++ (this file) and as C99 (fmi3_*_functions.c), the types
// have the standard's definitions, and FMI3_FUNCTION_PREFIX and FMI3_OVERRIDE_FUNCTION_PREFIX
// name the functions as section 2.2.2 says. fmi3_standard_headers_test.cpp compares every type
// with the standard's own headers where ../shared/fmi3-standard is present.
#include <gtest/gtest.h>

#include <cstdint>
#include <type_traits>

#include "fmi3/fmi3FunctionTypes.h"
#include "fmi3/fmi3PlatformTypes.h"

// The C translation units defined these (fmi3_prefixed_functions.c with the prefix headerTest_,
// fmi3_override_prefix_functions.c with the prefix overridden).
extern "C" {
const char* headerTest_fmi3GetVersion(void);
fmi3DoStepTYPE headerTest_fmi3DoStep;
fmi3GetNumberOfContinuousStatesTYPE fmi3GetNumberOfContinuousStates;
}

namespace {

TEST(Fmi3Headers, platformTypesAreTheStandardFixedWidthOnes) {
  static_assert(std::is_same_v<fmi3Instance, void*>);
  static_assert(std::is_same_v<fmi3InstanceEnvironment, void*>);
  static_assert(std::is_same_v<fmi3FMUState, void*>);
  static_assert(std::is_same_v<fmi3ValueReference, std::uint32_t>);
  static_assert(std::is_same_v<fmi3Float32, float> && sizeof(fmi3Float32) == 4);
  static_assert(std::is_same_v<fmi3Float64, double> && sizeof(fmi3Float64) == 8);
  static_assert(std::is_same_v<fmi3Int8, std::int8_t> && std::is_same_v<fmi3UInt8, std::uint8_t>);
  static_assert(std::is_same_v<fmi3Int16, std::int16_t> &&
                std::is_same_v<fmi3UInt16, std::uint16_t>);
  static_assert(std::is_same_v<fmi3Int32, std::int32_t> &&
                std::is_same_v<fmi3UInt32, std::uint32_t>);
  static_assert(std::is_same_v<fmi3Int64, std::int64_t> &&
                std::is_same_v<fmi3UInt64, std::uint64_t>);
  static_assert(std::is_same_v<fmi3Boolean, bool>);
  static_assert(std::is_same_v<fmi3Char, char>);
  static_assert(std::is_same_v<fmi3String, const char*>);
  static_assert(std::is_same_v<fmi3Byte, std::uint8_t>);
  static_assert(std::is_same_v<fmi3Binary, const std::uint8_t*>);
  static_assert(std::is_same_v<fmi3Clock, bool>);
  EXPECT_TRUE(fmi3True);
  EXPECT_FALSE(fmi3False);
  EXPECT_TRUE(fmi3ClockActive);
  EXPECT_FALSE(fmi3ClockInactive);
}

TEST(Fmi3Headers, enumerationsFollowTheStandardOrder) {
  EXPECT_EQ(static_cast<int>(fmi3OK), 0);
  EXPECT_EQ(static_cast<int>(fmi3Warning), 1);
  EXPECT_EQ(static_cast<int>(fmi3Discard), 2);
  EXPECT_EQ(static_cast<int>(fmi3Error), 3);
  EXPECT_EQ(static_cast<int>(fmi3Fatal), 4);
  EXPECT_EQ(static_cast<int>(fmi3Independent), 0);
  EXPECT_EQ(static_cast<int>(fmi3Dependent), 5);
  EXPECT_EQ(static_cast<int>(fmi3IntervalNotYetKnown), 0);
  EXPECT_EQ(static_cast<int>(fmi3IntervalChanged), 2);
}

TEST(Fmi3Headers, functionTypesHaveTheStandardSignatures) {
  static_assert(std::is_same_v<fmi3DoStepTYPE,
                               fmi3Status(fmi3Instance, fmi3Float64, fmi3Float64, fmi3Boolean,
                                          fmi3Boolean*, fmi3Boolean*, fmi3Boolean*,
                                          fmi3Float64*)>);
  static_assert(std::is_same_v<fmi3InstantiateCoSimulationTYPE,
                               fmi3Instance(fmi3String, fmi3String, fmi3String, fmi3Boolean,
                                            fmi3Boolean, fmi3Boolean, fmi3Boolean,
                                            const fmi3ValueReference*, size_t,
                                            fmi3InstanceEnvironment, fmi3LogMessageCallback,
                                            fmi3IntermediateUpdateCallback)>);
  static_assert(std::is_same_v<fmi3LogMessageCallback,
                               void (*)(fmi3InstanceEnvironment, fmi3Status, fmi3String,
                                        fmi3String)>);
  static_assert(std::is_same_v<fmi3GetFloat64TYPE,
                               fmi3Status(fmi3Instance, const fmi3ValueReference*, size_t,
                                          fmi3Float64*, size_t)>);
  static_assert(std::is_same_v<fmi3SetBinaryTYPE,
                               fmi3Status(fmi3Instance, const fmi3ValueReference*, size_t,
                                          const size_t*, const fmi3Binary*, size_t)>);
  static_assert(std::is_same_v<fmi3GetClockTYPE, fmi3Status(fmi3Instance,
                                                             const fmi3ValueReference*, size_t,
                                                             fmi3Clock*)>);
  static_assert(std::is_same_v<fmi3EnterInitializationModeTYPE,
                               fmi3Status(fmi3Instance, fmi3Boolean, fmi3Float64, fmi3Float64,
                                          fmi3Boolean, fmi3Float64)>);
  SUCCEED();
}

TEST(Fmi3Headers, functionPrefixRenamesEveryDefinedFunction) {
  EXPECT_STREQ(headerTest_fmi3GetVersion(), "3.0");
  fmi3Boolean eventHandlingNeeded = fmi3False;
  fmi3Boolean terminateSimulation = fmi3True;
  fmi3Boolean earlyReturn = fmi3False;
  fmi3Float64 lastSuccessfulTime = 0.0;
  ASSERT_EQ(headerTest_fmi3DoStep(nullptr, 1.0, 0.5, fmi3True, &eventHandlingNeeded,
                                  &terminateSimulation, &earlyReturn, &lastSuccessfulTime),
            fmi3OK);
  // Every out-argument crossed the C boolean (one byte) intact, and 1 + 0.5 / 2 exactly.
  EXPECT_TRUE(eventHandlingNeeded);
  EXPECT_FALSE(terminateSimulation);
  EXPECT_TRUE(earlyReturn);
  EXPECT_EQ(lastSuccessfulTime, 1.25);
  EXPECT_EQ(headerTest_fmi3DoStep(nullptr, 1.0, -0.5, fmi3True, &eventHandlingNeeded,
                                  &terminateSimulation, &earlyReturn, &lastSuccessfulTime),
            fmi3Error);
}

TEST(Fmi3Headers, overridingThePrefixKeepsThePlainNames) {
  size_t count = 0;
  ASSERT_EQ(fmi3GetNumberOfContinuousStates(nullptr, &count), fmi3OK);
  EXPECT_EQ(count, 7u);
}

#ifndef FLEXARM_FMI3_STANDARD_HEADERS
TEST(Fmi3Headers, matchTheStandardsOwnHeaders) {
  GTEST_SKIP() << "../shared/fmi3-standard/headers absent at configure time "
                  "(FLEXARM_FMI3_STANDARD_DIR): the comparison with the standard's headers "
                  "was not compiled";
}
#endif

}  // namespace
