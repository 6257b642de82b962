// Derivatives of the FMI 3.0 plant: directional and adjoint derivatives (section 2.2.12) and the
// time derivatives of its continuous outputs (section 4.1.2, fmi3GetOutputDerivatives), each
// against a second method: the outputs they are the derivatives of (hubAngle' = hubVelocity, ...),
// finite differences of the trajectory, and the FMI 2.0 version's fmi2GetDirectionalDerivative.
#include <gtest/gtest.h>

#include <cmath>

#include "fmi3_test_support.hpp"
#include "fmu_test_support.hpp"

namespace flexarm::test {
namespace {

const Fmi3Package& plant() {
  static const Fmi3Package p(projectFmi3Fmu("FlexibleArm"));
  return p;
}

const std::vector<std::string> kContinuousOutputs = {"hubAngle",        "hubVelocity",     "tipDisplacement",
                                                     "tipDeflection",   "tipVelocity",     "tipAcceleration",
                                                     "kineticEnergy",   "potentialEnergy"};

// The plant after 200 steps of 1 ms with a torque of 0.3 N m, and the derivative of each output.
struct Moving {
  Fmi3Raw raw{plant(), "plant"};
  explicit Moving(double torque = 0.3) {
    EXPECT_EQ(raw.initialise(), fmi3OK);
    EXPECT_EQ(raw.setReal("torque", torque), fmi3OK);
    for (int k = 0; k < 200; ++k) EXPECT_EQ(raw.step(k * 1e-3, 1e-3), fmi3OK);
  }
  double rate(const std::string& name, fmi3Int32 order = 1) {
    const fmi3ValueReference r = raw.vr(name);
    double d = std::nan("");
    EXPECT_EQ(raw.f().GetOutputDerivatives(raw.i(), &r, 1, &order, &d, 1), fmi3OK) << raw.log().text();
    return d;
  }
};

TEST(Fmi3Derivatives, OutputDerivativesAreTheOutputsTheyDifferentiateInto) {
  Moving m;
  const auto close = [](double a, double b) { return std::abs(a - b) <= 1e-10 * std::max(1.0, std::abs(b)); };
  EXPECT_TRUE(close(m.rate("hubAngle"), m.raw.real("hubVelocity"))) << m.rate("hubAngle");
  EXPECT_TRUE(close(m.rate("tipDisplacement"), m.raw.real("tipVelocity")));
  EXPECT_TRUE(close(m.rate("tipVelocity"), m.raw.real("tipAcceleration")))
      << m.rate("tipVelocity") << " " << m.raw.real("tipAcceleration");
  EXPECT_NE(m.rate("hubVelocity"), 0.0);
}

// Forward differences over a step of 1e-9 s (the exact zero-order hold, so the trajectory itself
// has no error): y(t + h) - y(t) = h y' + h^2 / 2 y'', which bounds the difference by h |y''|.
TEST(Fmi3Derivatives, OutputDerivativesMatchForwardDifferencesOfTheTrajectory) {
  Moving m;
  std::vector<double> before, rates;
  for (const auto& name : kContinuousOutputs) {
    before.push_back(m.raw.real(name));
    rates.push_back(m.rate(name));
  }
  const double h = 1e-9;
  ASSERT_EQ(m.raw.step(0.2, h), fmi3OK);
  for (std::size_t i = 0; i < kContinuousOutputs.size(); ++i) {
    const double difference = (m.raw.real(kContinuousOutputs[i]) - before[i]) / h;
    EXPECT_NEAR(difference, rates[i], 1e-3 * std::abs(rates[i]) + 1e-12) << kContinuousOutputs[i];
  }
}

TEST(Fmi3Derivatives, OutputDerivativesRefuseOtherOrdersVariablesAndFmus) {
  Moving m;
  const fmi3ValueReference r = m.raw.vr("hubAngle"), mass = m.raw.vr("payloadMass");
  const fmi3Int32 two = 2, one = 1;
  double d = 0.0;
  EXPECT_EQ(m.raw.f().GetOutputDerivatives(m.raw.i(), &r, 1, &two, &d, 1), fmi3Error);
  EXPECT_TRUE(m.raw.log().contains("order 2 for 'hubAngle' is out of range: allowed 1 <= order <= 1"));
  EXPECT_EQ(m.raw.f().GetOutputDerivatives(m.raw.i(), &mass, 1, &one, &d, 1), fmi3Error);
  EXPECT_TRUE(m.raw.log().contains("'payloadMass' is not a continuous output"));
  const Fmi3Package rig(projectFmi3Fmu("RigAdapter"));
  Fmi3Raw raw(rig, "rig");
  ASSERT_EQ(raw.initialise(), fmi3OK);
  const fmi3ValueReference torque = raw.vr("torque");
  EXPECT_EQ(raw.f().GetOutputDerivatives(raw.i(), &torque, 1, &one, &d, 1), fmi3Error);
  EXPECT_TRUE(raw.log().contains("maxOutputDerivativeOrder = 0"));
}

TEST(Fmi3Derivatives, DirectionalAndAdjointDerivativesAreTransposesAndEqualTheFmi2Ones) {
  Moving m;
  const auto& f = m.raw.f();
  const fmi3ValueReference knowns[] = {m.raw.vr("torque")};
  const fmi3ValueReference unknowns[] = {m.raw.vr("hubAngle"), m.raw.vr("tipAcceleration")};
  const double seed = 1.0;
  double column[2] = {};
  ASSERT_EQ(f.GetDirectionalDerivative(m.raw.i(), unknowns, 2, knowns, 1, &seed, 1, column, 2), fmi3OK) << m.raw.log().text();
  EXPECT_EQ(column[0], 0.0);  // the hub angle does not feed through from the torque
  // A second method: the acceleration is linear in the torque (seed 000 eq 8), so its change
  // over a torque change of 1 N m is the derivative (up to rounding).
  const double a0 = m.raw.real("tipAcceleration");
  ASSERT_EQ(m.raw.setReal("torque", 1.3), fmi3OK);
  const double a1 = m.raw.real("tipAcceleration");
  EXPECT_NEAR(column[1], a1 - a0, 1e-9 * std::abs(column[1]));
  // Adjoint: seed^T J over the unknowns (2, 3): 2 * 0 + 3 * d(tipAcceleration)/d(torque).
  const double adjointSeed[] = {2.0, 3.0};
  double sensitivity = 0.0;
  ASSERT_EQ(f.GetAdjointDerivative(m.raw.i(), unknowns, 2, knowns, 1, adjointSeed, 2, &sensitivity, 1), fmi3OK);
  EXPECT_EQ(sensitivity, 3.0 * column[1]);
  // The FMI 2.0 version's directional derivative: the same number.
  const importer::FmuPackage fmi2(fs::path(FLEXARM_FMU_OUTPUT_DIR) / "FlexibleArm.fmu");
  RawInstance v2(fmi2, "fmi2");
  v2.initialise();
  const fmi2ValueReference u = vr(fmi2.description(), "tipAcceleration"), k = vr(fmi2.description(), "torque");
  double d2 = 0.0;
  ASSERT_EQ(v2.f().getDirectionalDerivative(v2.c(), &u, 1, &k, 1, &seed, &d2), fmi2OK);
  EXPECT_EQ(d2, column[1]);
  // Counts that do not match the variables are refused.
  EXPECT_EQ(f.GetDirectionalDerivative(m.raw.i(), unknowns, 2, knowns, 1, &seed, 1, column, 1), fmi3Error);
  EXPECT_TRUE(m.raw.log().contains("nValues = 1, but the 2 value references hold 2 values")) << m.raw.log().text();
}

}  // namespace
}  // namespace flexarm::test
