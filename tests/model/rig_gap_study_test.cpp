#include "model/rig_gap_study.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <sstream>

#include "common/error.hpp"
#include "model/flexible_arm.hpp"
#include "tests/model/continuous_rig_beam.hpp"

using namespace flexarm::model;
using flexarm::test::ContinuousRigBeam;

namespace {

constexpr double kTarget = 11.72;  // Hz, the rig's mode 1 without payload (seed 000 section 5, figure 13)

ContinuousRigBeam continuousRigArm(const RigGapSettings& s) {
  const ArmParameters& p = s.arm;
  return {p.length, p.massPerLength(), p.flexuralRigidity(), p.hubInertia};
}

double fitted(RigGapCandidate c, const RigGapSettings& s = {}) {
  const RigGapFit fit = fitRigGapCandidate(s, c);
  EXPECT_NEAR(fit.mode1Hz, kTarget, 1e-8) << toString(c);  // the eigensolver's resolution, ~1e-9 relative
  EXPECT_LE(fit.bracketLow, fit.value);
  EXPECT_GE(fit.bracketHigh, fit.value);
  return fit.value;
}

}  // namespace

// Each fitted value, put into the continuous arm (exact, no finite elements), gives 11.72 Hz to the
// discretisation error of 32 elements (2e-7 on mode 1).
TEST(RigGapStudy, TheFittedHubInertiaPutsTheContinuousArmsMode1OnTheRig) {
  auto beam = continuousRigArm({});
  beam.beamSideHubInertia = fitted(RigGapCandidate::HubInertia);
  EXPECT_NEAR(beam.firstFrequencyHz() / kTarget, 1.0, 3e-7);
}

TEST(RigGapStudy, TheFittedTipMassPutsTheContinuousArmsMode1OnTheRig) {
  auto beam = continuousRigArm({});
  beam.tipMass = fitted(RigGapCandidate::TipAccelerometerMass);
  EXPECT_NEAR(beam.firstFrequencyHz() / kTarget, 1.0, 3e-7);
}

TEST(RigGapStudy, TheFittedHubRadiusPutsTheContinuousArmsMode1OnTheRig) {
  auto beam = continuousRigArm({});
  beam.hubRadius = fitted(RigGapCandidate::HubRadius);
  EXPECT_NEAR(beam.firstFrequencyHz() / kTarget, 1.0, 3e-7);
}

TEST(RigGapStudy, TheFittedCouplingPutsTheContinuousArmsMode1OnTheRig) {
  const RigGapSettings s;
  auto beam = continuousRigArm(s);
  beam.beamSideHubInertia = s.arm.hubInertia - s.rotorInertia;
  beam.driveInertia = s.rotorInertia;
  beam.couplingStiffness = fitted(RigGapCandidate::MotorHubCoupling);
  EXPECT_NEAR(beam.firstFrequencyHz() / kTarget, 1.0, 3e-7);
}

TEST(RigGapStudy, TheFittedRootClampPutsTheContinuousArmsMode1OnTheRig) {
  const RigGapSettings s;
  auto beam = continuousRigArm(s);
  beam.beamSideHubInertia = 0.0;
  beam.driveInertia = s.arm.hubInertia;
  beam.couplingStiffness = fitted(RigGapCandidate::RootClampCompliance);
  EXPECT_NEAR(beam.firstFrequencyHz() / kTarget, 1.0, 3e-7);
}

TEST(RigGapStudy, TheFittedModulusScalesEveryFrequencyBySqrtE) {
  // f ~ sqrt(E) exactly, so E_fit = E (11.72 / f_1)^2 from the continuous arm at the seed's E, and
  // modes 2 and 3 scale by the same 11.72 / f_1.
  const RigGapSettings s;
  const double f1 = continuousRigArm(s).firstFrequencyHz();
  EXPECT_NEAR(fitted(RigGapCandidate::YoungsModulus) / (s.arm.youngsModulus * (kTarget / f1) * (kTarget / f1)), 1.0,
              5e-7);
  const auto before = evaluateRigGapCandidate(s, RigGapCandidate::None, 0.0, 0.0);
  const auto after = evaluateRigGapCandidate(s, RigGapCandidate::YoungsModulus, s.arm.youngsModulus * 0.64, 0.0);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(after.modesHz[i] / before.modesHz[i], 0.8, 1e-9);
}

TEST(RigGapStudy, HubDampingRaisesALightlyDampedMode1SoTheBackEmfCannotFit) {
  const RigGapSettings s;
  EXPECT_THROW(fitRigGapCandidate(s, RigGapCandidate::AmplifierBackEmf), flexarm::Error);
  // Damping raises mode 1's damped frequency while it is a resonance.
  EXPECT_GT(evaluateRigGapCandidate(s, RigGapCandidate::AmplifierBackEmf, 0.05, 0.0).modesHz[0],
            evaluateRigGapCandidate(s, RigGapCandidate::None, 0.0, 0.0).modesHz[0]);
  // Small b: the undamped mode, with the first-order damping ratio zeta_1 = b phi_1(theta)^2 / (2 omega_1)
  // of the mass-normalised mode shape (modal damping c_11 = phi_1' C phi_1, C = b e_theta e_theta').
  const double b = 1e-5;
  const auto e = evaluateRigGapCandidate(s, RigGapCandidate::AmplifierBackEmf, b, 0.0);
  const FlexibleArm undamped(s.arm);
  const double omega1 = undamped.modes().flexibleFrequenciesRadPerSecond()(0);
  const double phi = undamped.modes().modes(kHubAngleDof, 1);
  EXPECT_NEAR(e.modesHz[0] / (omega1 / (2 * std::numbers::pi)), 1.0, 1e-9);
  EXPECT_NEAR(e.mode1DampingRatio / (b * phi * phi / (2 * omega1)), 1.0, 1e-4);
}

TEST(RigGapStudy, TheRigidHubAngleIsTheSeedsRatioWithoutDampingAndDecaysWithIt) {
  RigGapSettings s;
  const auto none = evaluateRigGapCandidate(s, RigGapCandidate::None, 0.0, 0.02);
  // r (b - a)^2 / J = 0.3 * 0.09 / J at 20 g (docs/model.md: 27.21 deg).
  ArmParameters p = s.arm;
  p.payloadMass = 0.02;
  EXPECT_NEAR(none.hubAngleDeg, 0.3 * 0.09 / p.totalHubAxisInertia() * 180 / std::numbers::pi, 1e-12);
  // A whisper of damping reads the same at 4 s; any damping returns the hub to 0 in the end, since
  // b theta(inf) = int u dt = 0.
  const double tiny = evaluateRigGapCandidate(s, RigGapCandidate::AmplifierBackEmf, 1e-9, 0.02).hubAngleDeg;
  EXPECT_NEAR(tiny / none.hubAngleDeg, 1.0, 1e-6);
  s.hubAngleTime = 1e5;
  EXPECT_NEAR(evaluateRigGapCandidate(s, RigGapCandidate::AmplifierBackEmf, 0.01, 0.02).hubAngleDeg, 0.0, 1e-9);
}

TEST(RigGapStudy, ThirtyTwoElementsAreConvergedForTheFit) {
  RigGapSettings fine;
  fine.arm.elementCount = 64;
  for (RigGapCandidate c : {RigGapCandidate::HubRadius, RigGapCandidate::TipAccelerometerMass}) {
    EXPECT_NEAR(fitRigGapCandidate(fine, c).value / fitted(c), 1.0, 1e-5) << toString(c);
  }
}

TEST(RigGapStudy, TheTableHasTodaysModelFirstAndEveryCandidateOnTheRigsMode1) {
  const auto rows = rigGapStudy();
  ASSERT_EQ(rows.size(), 1 + allRigGapCandidates().size());
  EXPECT_EQ(rows[0].candidate, "today's model");
  EXPECT_NEAR(rows[0].modesHz[0][0], 13.31, 0.005);  // docs/model.md, n = 32
  for (std::size_t i = 1; i < rows.size(); ++i) {
    if (std::isnan(rows[i].fittedValue)) continue;  // the back-EMF: no fit
    EXPECT_NEAR(rows[i].modesHz[0][0], kTarget, 1e-8) << rows[i].candidate;
    EXPECT_NEAR(rows[i].relativeError[0][0], 0.0, 1e-9);
  }
  std::ostringstream csv;
  writeRigGapTable(csv, rows);
  std::size_t lines = 0;
  for (char ch : csv.str()) lines += ch == '\n';
  EXPECT_EQ(lines, rows.size() + 1);
}
