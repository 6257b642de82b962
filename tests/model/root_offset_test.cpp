#include "model/root_offset.hpp"

#include <gtest/gtest.h>

#include "model/flexible_arm.hpp"
#include "model/modal_analysis.hpp"
#include "tests/model/continuous_rig_beam.hpp"

using namespace flexarm::model;

namespace {

ArmParameters rigArm(double hubRadius, double payload = 0.0) {
  ArmParameters p;
  p.elementCount = 32;
  p.hubRadius = hubRadius;
  p.payloadMass = payload;
  return p;
}

}  // namespace

TEST(RootOffset, ZeroRadiusLeavesTheSeedModelBitForBit) {
  ArmParameters p = rigArm(0.0, 0.02);
  p.payloadRotaryInertia = 1e-5;
  StructuralMatrices m = assembleStructuralMatrices(p);
  const StructuralMatrices before = m;
  addRootOffset(m, p, 0.0);
  EXPECT_TRUE(m.mass == before.mass);
  // The seed's hub-axis inertia, written as it was before the option: I_H + rho A L^3/3 + M_p L^2 + J_p.
  const double L = p.length;
  EXPECT_EQ(p.totalHubAxisInertia(),
            p.hubInertia + p.massPerLength() * L * L * L / 3.0 + p.payloadMass * L * L + p.payloadRotaryInertia);
  EXPECT_EQ(p.tipRadius(), L);
}

TEST(RootOffset, TheOffsetArmMatchesTheContinuousArmClampedOffTheAxis) {
  for (double payload : {0.0, 0.02}) {
    const ArmParameters p = rigArm(0.05, payload);
    flexarm::test::ContinuousRigBeam beam{p.length, p.massPerLength(), p.flexuralRigidity(), p.hubInertia, payload,
                                          p.hubRadius};
    const double fe = FlexibleArm(p).flexibleFrequenciesHz()(0);
    EXPECT_NEAR(fe / beam.firstFrequencyHz(), 1.0, 3e-7) << payload << " kg";  // 32 elements
  }
}

TEST(RootOffset, TheRigidBodyInertiaAndTheTipOutputUseTheTipRadius) {
  const ArmParameters p = rigArm(0.05, 0.02);
  const double R = p.length + 0.05, r = 0.05, rhoA = p.massPerLength();
  EXPECT_NEAR(p.totalHubAxisInertia(), p.hubInertia + rhoA * (R * R * R - r * r * r) / 3.0 + 0.02 * R * R, 1e-15);
  // The undeformed arm turned by theta: the mass matrix's hub entry is that inertia, the tip at R theta.
  const FlexibleArm arm(p);
  EXPECT_NEAR(arm.structuralMatrices().mass(kHubAngleDof, kHubAngleDof), p.totalHubAxisInertia(), 1e-15);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(arm.stateSize());
  x(kHubAngleDof) = 0.1;
  EXPECT_DOUBLE_EQ(arm.motionOutputs(x, 0.0).tipDisplacement, R * 0.1);
  EXPECT_DOUBLE_EQ(arm.displacementAt(x, 0.0), r * 0.1);
}
