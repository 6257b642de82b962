// FMU states of the FMI 3.0 FMUs (section 2.2.7.4): a state restores the trajectory bit for bit, in
// the same instance and, serialised, in another; garbage, a state of another FMU and an FMI 2.0
// state are refused; fmi3Reset returns to the freshly instantiated instance.
#include <gtest/gtest.h>

#include "fmi3_test_support.hpp"
#include "fmu_test_support.hpp"

namespace flexarm::test {
namespace {

const Fmi3Package& plant() {
  static const Fmi3Package p(projectFmi3Fmu("FlexibleArm"));
  return p;
}

// hubAngle and tipDeflection after each of `steps` steps of 1 ms from t0 with torque 0.2.
std::vector<double> run(Fmi3Raw& raw, double t0, int steps) {
  std::vector<double> values;
  EXPECT_EQ(raw.setReal("torque", 0.2), fmi3OK);
  for (int k = 0; k < steps; ++k) {
    EXPECT_EQ(raw.step(t0 + k * 1e-3, 1e-3), fmi3OK) << raw.log().text();
    values.push_back(raw.real("hubAngle"));
    values.push_back(raw.real("tipDeflection"));
  }
  return values;
}

std::vector<fmi3Byte> serialise(Fmi3Raw& raw, fmi3FMUState state) {
  std::size_t size = 0;
  EXPECT_EQ(raw.f().SerializedFMUStateSize(raw.i(), state, &size), fmi3OK);
  std::vector<fmi3Byte> bytes(size);
  EXPECT_EQ(raw.f().SerializeFMUState(raw.i(), state, bytes.data(), size), fmi3OK);
  return bytes;
}

TEST(Fmi3FmuState, ARestoredStateContinuesBitForBitHereAndSerialisedInAnotherInstance) {
  Fmi3Raw raw(plant(), "first");
  ASSERT_EQ(raw.initialise(), fmi3OK);
  run(raw, 0.0, 50);
  fmi3FMUState state = nullptr;
  ASSERT_EQ(raw.f().GetFMUState(raw.i(), &state), fmi3OK);
  const std::vector<double> continued = run(raw, 0.05, 50);
  ASSERT_EQ(raw.f().SetFMUState(raw.i(), state), fmi3OK);
  EXPECT_EQ(run(raw, 0.05, 50), continued);
  const std::vector<fmi3Byte> bytes = serialise(raw, state);

  Fmi3Raw other(plant(), "second");  // never initialised: the state brings everything
  fmi3FMUState copy = nullptr;
  ASSERT_EQ(other.f().DeserializeFMUState(other.i(), bytes.data(), bytes.size(), &copy), fmi3OK) << other.log().text();
  ASSERT_EQ(other.f().SetFMUState(other.i(), copy), fmi3OK) << other.log().text();
  EXPECT_EQ(run(other, 0.05, 50), continued);
  EXPECT_EQ(serialise(other, copy), bytes);
  EXPECT_EQ(other.f().FreeFMUState(other.i(), &copy), fmi3OK);
  EXPECT_EQ(copy, nullptr);
  EXPECT_EQ(raw.f().FreeFMUState(raw.i(), &state), fmi3OK);
}

TEST(Fmi3FmuState, GarbageAnotherFmusStateAndAnFmi2StateAreRefusedAndChangeNothing) {
  Fmi3Raw raw(plant(), "plant");
  ASSERT_EQ(raw.initialise(), fmi3OK);
  run(raw, 0.0, 10);
  fmi3FMUState state = nullptr;
  ASSERT_EQ(raw.f().GetFMUState(raw.i(), &state), fmi3OK);
  std::vector<fmi3Byte> bytes = serialise(raw, state);
  fmi3FMUState target = nullptr;
  bytes[bytes.size() / 2] ^= 0x40;  // one bit
  EXPECT_EQ(raw.f().DeserializeFMUState(raw.i(), bytes.data(), bytes.size(), &target), fmi3Error);
  EXPECT_TRUE(raw.log().contains("fmi3DeserializeFMUState: FMU state: checksum mismatch")) << raw.log().text();
  EXPECT_EQ(target, nullptr);

  // The rig adapter's state is framed with its own instantiationToken.
  const Fmi3Package rig(projectFmi3Fmu("RigAdapter"));
  Fmi3Raw rigRaw(rig, "rig");
  ASSERT_EQ(rigRaw.initialise(), fmi3OK);
  fmi3FMUState rigState = nullptr;
  ASSERT_EQ(rigRaw.f().GetFMUState(rigRaw.i(), &rigState), fmi3OK);
  const std::vector<fmi3Byte> rigBytes = serialise(rigRaw, rigState);
  EXPECT_EQ(raw.f().DeserializeFMUState(raw.i(), rigBytes.data(), rigBytes.size(), &target), fmi3Error);
  EXPECT_TRUE(raw.log().contains("state of another FMU")) << raw.log().text();

  // A state of the FMI 2.0 version (framed with its GUID) is no FMI 3.0 state either.
  const importer::FmuPackage fmi2(fs::path(FLEXARM_FMU_OUTPUT_DIR) / "FlexibleArm.fmu");
  RawInstance v2(fmi2, "fmi2");
  v2.initialise();
  fmi2FMUstate s2 = nullptr;
  std::size_t size2 = 0;
  ASSERT_EQ(v2.f().getFMUstate(v2.c(), &s2), fmi2OK);
  ASSERT_EQ(v2.f().serializedFMUstateSize(v2.c(), s2, &size2), fmi2OK);
  std::vector<fmi2Byte> bytes2(size2);
  ASSERT_EQ(v2.f().serializeFMUstate(v2.c(), s2, bytes2.data(), size2), fmi2OK);
  EXPECT_EQ(raw.f().DeserializeFMUState(raw.i(), reinterpret_cast<const fmi3Byte*>(bytes2.data()), size2, &target),
            fmi3Error);
  EXPECT_TRUE(raw.log().contains("state of another FMU")) << raw.log().text();

  // A pointer that is not one of this instance's states, and a short buffer.
  EXPECT_EQ(raw.f().SetFMUState(raw.i(), rigState), fmi3Error);
  EXPECT_TRUE(raw.log().contains("FMUState is not a state of this instance"));
  fmi3Byte small[8];
  EXPECT_EQ(raw.f().SerializeFMUState(raw.i(), state, small, sizeof small), fmi3Error);
  EXPECT_TRUE(raw.log().contains("is too small: fmi3SerializedFMUStateSize says"));
  // None of it changed the instance: it continues as one that saw none of it.
  Fmi3Raw reference(plant(), "reference");
  ASSERT_EQ(reference.initialise(), fmi3OK);
  run(reference, 0.0, 10);
  EXPECT_EQ(run(raw, 0.01, 10), run(reference, 0.01, 10));
}

TEST(Fmi3FmuState, ResetReturnsToTheFreshlyInstantiatedInstance) {
  Fmi3Raw fresh(plant(), "fresh");
  ASSERT_EQ(fresh.initialise(), fmi3OK);
  const std::vector<double> expected = run(fresh, 0.0, 20);
  Fmi3Raw raw(plant(), "reused");
  ASSERT_EQ(raw.setReal("payloadMass", 0.5), fmi3OK);
  ASSERT_EQ(raw.initialise(), fmi3OK);
  run(raw, 0.0, 20);
  ASSERT_EQ(raw.f().Reset(raw.i()), fmi3OK);
  EXPECT_EQ(raw.real("payloadMass"), 0.02);  // the start value again
  ASSERT_EQ(raw.initialise(), fmi3OK);
  EXPECT_EQ(run(raw, 0.0, 20), expected);
}

}  // namespace
}  // namespace flexarm::test
