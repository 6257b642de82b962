#include "model/compliant_drive.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/error.hpp"
#include "model/modal_analysis.hpp"
#include "tests/model/continuous_rig_beam.hpp"

using namespace flexarm::model;

namespace {

ArmParameters rigArm(int elements = 32) {
  ArmParameters p;
  p.elementCount = elements;
  return p;
}

Eigen::VectorXd flexibleHz(const StructuralMatrices& m) { return analyseModes(m).flexibleFrequenciesHz(); }

flexarm::test::ContinuousRigBeam continuousArm(const ArmParameters& p) {
  return {p.length, p.massPerLength(), p.flexuralRigidity(), p.hubInertia};
}

}  // namespace

TEST(CompliantDrive, AStiffCouplingGivesTheRigidDriveModesBack) {
  const ArmParameters p = rigArm(8);
  const Eigen::VectorXd rigid = flexibleHz(assembleStructuralMatrices(p));
  const Eigen::VectorXd stiff = flexibleHz(assembleCompliantDriveMatrices(p, {5e-5, 1e9}));
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(stiff(i) / rigid(i), 1.0, 1e-6) << "mode " << i + 1;
  // The added mode is the two-inertia rotor-hub mode, sqrt(k (1/J_r + 1/(I_H - J_r))) / (2 pi): at
  // 2.2 kHz the beam barely moves with the hub.
  const double twoInertia = std::sqrt(1e9 * (1 / 5e-5 + 1 / (p.hubInertia - 5e-5))) / (2 * std::numbers::pi);
  EXPECT_NEAR(stiff(stiff.size() - 1) / twoInertia, 1.0, 1e-2);
}

TEST(CompliantDrive, ASlackRootClampLeavesThePinnedFreeBeamWithoutHubInertia) {
  // k -> 0 with the whole hub on the drive side: the beam alone, pinned at the axis; its mode 1 is
  // the root of tan(lambda) = tanh(lambda), lambda = 3.926602 (seed 000's pinned-free limit).
  const ArmParameters p = rigArm(32);
  const Eigen::VectorXd f = flexibleHz(assembleCompliantDriveMatrices(p, {p.hubInertia, 1e-9}));
  const double lambda = 3.9266023120479;
  const double pinnedFree = lambda * lambda / (2 * std::numbers::pi * p.length * p.length) *
                            std::sqrt(p.flexuralRigidity() / p.massPerLength());
  EXPECT_LT(f(0), 0.01);  // the hub swinging on the slack spring
  EXPECT_NEAR(f(1) / pinnedFree, 1.0, 3e-7);  // 32 elements: mode 1 within 2e-7 of the continuous arm
}

TEST(CompliantDrive, ACouplingModeMatchesTheContinuousArmWithAFrequencyDependentHubInertia) {
  const ArmParameters p = rigArm(32);
  const CompliantDrive drive{1e-4, 2.0};
  auto beam = continuousArm(p);
  beam.beamSideHubInertia = p.hubInertia - drive.driveInertia;
  beam.driveInertia = drive.driveInertia;
  beam.couplingStiffness = drive.couplingStiffness;
  EXPECT_NEAR(flexibleHz(assembleCompliantDriveMatrices(p, drive))(0) / beam.firstFrequencyHz(), 1.0, 3e-7);  // 32 elements: mode 1 within 2e-7 of the continuous arm
}

TEST(CompliantDrive, ADriveInertiaBeyondTheHubOrANonPositiveSpringIsRefused) {
  const ArmParameters p = rigArm(2);
  EXPECT_THROW(assembleCompliantDriveMatrices(p, {2 * p.hubInertia, 1.0}), flexarm::Error);
  EXPECT_THROW(assembleCompliantDriveMatrices(p, {1e-5, 0.0}), flexarm::Error);
  EXPECT_THROW(assembleCompliantDriveMatrices(p, {0.0, 1.0}), flexarm::Error);
}
