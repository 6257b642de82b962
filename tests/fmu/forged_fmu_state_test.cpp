// A restored FMU state whose calling state and model part disagree, through the C ABI of every
// packaged FMU: the bytes of a state saved right after fmi2Instantiate, with the calling state
// rewritten to stepComplete and the frame's checksum recomputed (what a corrupting importer or a
// forger can hand over). fmi2SetFMUstate must refuse it, since the slave never built what doStep
// needs, and leave the instance exactly as it was: restoring its own state and running on gives
// the same outputs, bit for bit, as an instance that never saw the forged state.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "fmu/state_archive.hpp"
#include "fmu_test_support.hpp"
#include "tests/robustness/robustness_support.hpp"

namespace flexarm {
namespace {

using robustness::fmuTestName;
using robustness::projectFmuIds;
using test::projectFmu;
using test::RawInstance;

// The calling state is the payload's first field, a little-endian u32 of fmu::CallState's bit
// (instantiated 1, stepComplete 4: fmu/call_state.hpp).
constexpr std::uint32_t kInstantiated = 1, kStepComplete = 4;

std::vector<std::uint8_t> serialized(RawInstance& raw, fmi2FMUstate state) {
  std::size_t size = 0;
  EXPECT_EQ(raw.f().serializedFMUstateSize(raw.c(), state, &size), fmi2OK);
  std::vector<std::uint8_t> bytes(size);
  EXPECT_EQ(raw.f().serializeFMUstate(raw.c(), state, reinterpret_cast<fmi2Byte*>(bytes.data()), size), fmi2OK);
  return bytes;
}

// Initialise from the current point, take two steps of 10 ms and read every Real output.
std::vector<double> outputsAfterTwoSteps(RawInstance& raw, const md::ModelDescription& description) {
  raw.initialise();
  EXPECT_EQ(raw.f().doStep(raw.c(), 0.0, 0.01, fmi2True), fmi2OK);
  EXPECT_EQ(raw.f().doStep(raw.c(), 0.01, 0.01, fmi2True), fmi2OK);
  std::vector<double> outputs;
  for (const auto& v : description.modelVariables)
    if (v.causality == md::Causality::Output && v.type == md::VariableType::Real) outputs.push_back(raw.real(v.valueReference));
  return outputs;
}

class ForgedFmuStateTest : public ::testing::TestWithParam<std::string> {};

TEST_P(ForgedFmuStateTest, AStepCompleteStateWithAModelPartFromBeforeInitialisationIsRefused) {
  const master::FmuPackage package(projectFmu(GetParam()));
  const std::string& guid = package.description().guid;
  RawInstance raw(package, "forged");
  ASSERT_NE(raw.c(), nullptr);
  fmi2FMUstate own = nullptr;
  ASSERT_EQ(raw.f().getFMUstate(raw.c(), &own), fmi2OK);
  const std::vector<std::uint8_t> framed = serialized(raw, own);
  std::vector<std::uint8_t> payload = fmu::unframeState(guid, framed.data(), framed.size());
  ASSERT_GE(payload.size(), 4u);
  std::uint32_t phase = 0;
  std::memcpy(&phase, payload.data(), 4);  // little-endian on linux64, as the archive writes it
  ASSERT_EQ(phase, kInstantiated);
  std::memcpy(payload.data(), &kStepComplete, 4);
  const std::vector<std::uint8_t> forged = fmu::frameState(guid, payload);

  fmi2FMUstate state = nullptr;
  ASSERT_EQ(raw.f().deSerializeFMUstate(raw.c(), reinterpret_cast<const fmi2Byte*>(forged.data()), forged.size(), &state),
            fmi2OK)
      << "the frame is valid: only the restore can judge the contents";
  const fmi2Status set = raw.f().setFMUstate(raw.c(), state);
  if (GetParam() == "BangBangTorque") {
    // Its torque is a function of time and the parameters: nothing is built at initialisation, so
    // the pairing is consistent and the state is accepted.
    EXPECT_EQ(set, fmi2OK) << raw.log().text();
  } else {
    EXPECT_EQ(set, fmi2Error);
    EXPECT_TRUE(raw.log().contains("from before initialisation")) << raw.log().text();
  }
  // Its own state restores (also from the error state), and the run that follows is the same as an
  // untouched instance's.
  ASSERT_EQ(raw.f().setFMUstate(raw.c(), own), fmi2OK) << raw.log().text();
  RawInstance untouched(package, "untouched");
  EXPECT_EQ(outputsAfterTwoSteps(raw, package.description()), outputsAfterTwoSteps(untouched, package.description()));
  EXPECT_EQ(raw.f().freeFMUstate(raw.c(), &state), fmi2OK);
  EXPECT_EQ(raw.f().freeFMUstate(raw.c(), &own), fmi2OK);
}

INSTANTIATE_TEST_SUITE_P(EveryProjectFmu, ForgedFmuStateTest, ::testing::ValuesIn(projectFmuIds()), fmuTestName);

}  // namespace
}  // namespace flexarm
