#include "model/modal_analysis.hpp"

#include <gtest/gtest.h>

#include "continuous_beam.hpp"
#include "model/flexible_arm.hpp"
#include "rig.hpp"

using namespace flexarm::model;
using flexarm::test::ContinuousBeam;

namespace {

ContinuousBeam exactBeam(const ArmParameters& p) {
  return {p.length, p.massPerLength(), p.flexuralRigidity(), p.hubInertia, p.payloadMass, p.payloadRotaryInertia};
}

Eigen::VectorXd feFrequencies(const ArmParameters& p) { return FlexibleArm(p).flexibleFrequenciesHz(); }

}  // namespace

TEST(ModalAnalysis, ContinuousFrequencyEquationReproducesTheTextbookClampedFreeAndPinnedFreeRoots) {
  // Check the test's own reference first: beta L of the classical beams.
  const ContinuousBeam clamped{0.9, 0.16486, 3.6866, 1e12, 0.0};
  const std::vector<double> rc = clamped.roots(3);
  ASSERT_EQ(rc.size(), 3u);
  EXPECT_NEAR(rc[0], 1.8751, 1e-4);
  EXPECT_NEAR(rc[1], 4.6941, 1e-4);
  EXPECT_NEAR(rc[2], 7.8548, 1e-4);
  const ContinuousBeam pinned{0.9, 0.16486, 3.6866, 0.0, 0.0};
  const std::vector<double> rp = pinned.roots(3);
  ASSERT_EQ(rp.size(), 3u);
  EXPECT_NEAR(rp[0], 3.9266, 1e-4);
  EXPECT_NEAR(rp[1], 7.0686, 1e-4);
  EXPECT_NEAR(rp[2], 10.2102, 1e-4);
}

TEST(ModalAnalysis, FrequenciesDecreaseMonotonicallyToTheContinuousBeamAsElementsDouble) {
  for (double payload : {0.0, 0.02, 0.06}) {
    const ArmParameters base = flexarm::test::rig(payload, 1);
    const std::vector<double> exact = exactBeam(base).frequenciesHz(3);
    ASSERT_EQ(exact.size(), 3u);
    Eigen::Vector3d previous = Eigen::Vector3d::Constant(1e300);
    for (int n : {1, 2, 4, 8, 16, 32}) {
      ArmParameters p = base;
      p.elementCount = n;
      const Eigen::VectorXd f = feFrequencies(p);
      const int modes = std::min<int>(3, static_cast<int>(f.size()));
      for (int i = 0; i < modes; ++i) {
        EXPECT_LT(f(i), previous(i)) << "mode " << i + 1 << " n = " << n << " payload " << payload;
        // Rayleigh-Ritz: the consistent-mass FE frequencies bound the exact ones from above.
        EXPECT_GT(f(i), exact[static_cast<std::size_t>(i)] * (1 - 1e-12));
        previous(i) = f(i);
      }
      if (n == 32) {
        for (int i = 0; i < 3; ++i) {
          EXPECT_NEAR(f(i), exact[static_cast<std::size_t>(i)], 1e-3 * exact[static_cast<std::size_t>(i)])
              << "mode " << i + 1 << " payload " << payload;
        }
      }
    }
  }
}

TEST(ModalAnalysis, VeryLargeHubInertiaGivesTheClampedFreeBeam) {
  ArmParameters p = flexarm::test::rig(0.0, 32);
  p.hubInertia = 1e3;  // the upper bound validate() allows: iota_H ~ 1e4
  const Eigen::VectorXd f = feFrequencies(p);
  const double scale = std::sqrt(p.flexuralRigidity() / p.massPerLength()) / (2 * std::numbers::pi * p.length * p.length);
  EXPECT_NEAR(f(0), 1.8751 * 1.8751 * scale, 1e-3 * f(0));
  EXPECT_NEAR(f(1), 4.6941 * 4.6941 * scale, 1e-3 * f(1));
  EXPECT_NEAR(f(2), 7.8548 * 7.8548 * scale, 1e-3 * f(2));
}

TEST(ModalAnalysis, ZeroHubInertiaAndPayloadGiveThePinnedFreeBeam) {
  ArmParameters p = flexarm::test::rig(0.0, 32);
  p.hubInertia = 0.0;
  const Eigen::VectorXd f = feFrequencies(p);
  const double scale = std::sqrt(p.flexuralRigidity() / p.massPerLength()) / (2 * std::numbers::pi * p.length * p.length);
  EXPECT_NEAR(f(0), 3.9266 * 3.9266 * scale, 1e-3 * f(0));
  EXPECT_NEAR(f(1), 7.0686 * 7.0686 * scale, 1e-3 * f(1));
  EXPECT_NEAR(f(2), 10.2102 * 10.2102 * scale, 1e-3 * f(2));
}

TEST(ModalAnalysis, PayloadRotaryInertiaLowersFrequenciesAsTheContinuousBeamPredicts) {
  ArmParameters p = flexarm::test::rig(0.02, 32);
  p.payloadRotaryInertia = 2e-5;
  const std::vector<double> exact = exactBeam(p).frequenciesHz(3);
  const Eigen::VectorXd f = feFrequencies(p);
  const Eigen::VectorXd fWithout = feFrequencies(flexarm::test::rig(0.02, 32));
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(f(i), exact[static_cast<std::size_t>(i)], 1e-3 * exact[static_cast<std::size_t>(i)]);
    EXPECT_LT(f(i), fWithout(i));
  }
}

TEST(ModalAnalysis, SingleElementFrequenciesMatchTheSeedsSymbolicResults) {
  // Seed 000 eq 15 (I_H = 5.8598e-4, M_p = 0): denominator 0.0035 s^6 + 340.36 s^4 + 2571860 s^2,
  // so omega^2 are the roots of 0.0035 x^2 - 340.36 x + 2571860 (x = omega^2). The printed
  // coefficients carry 2-6 digits; the seed's text quotes 14 Hz and 47.5 Hz.
  const double a = 0.0035, b = 340.36, c = 2571860.0;
  const double disc = std::sqrt(b * b - 4 * a * c);
  const double f1 = std::sqrt((b - disc) / (2 * a)) / (2 * std::numbers::pi);
  const double f2 = std::sqrt((b + disc) / (2 * a)) / (2 * std::numbers::pi);
  const Eigen::VectorXd f = feFrequencies(flexarm::test::rig(0.0, 1));
  ASSERT_EQ(f.size(), 2);
  EXPECT_NEAR(f(0), f1, 0.02 * f1);
  EXPECT_NEAR(f(1), f2, 0.02 * f2);
  EXPECT_NEAR(f(0), 14.0, 0.5);
  EXPECT_NEAR(f(1), 47.5, 0.5);
  // With a 20 g payload the seed solves eq 16 for 12.6 Hz and 39.8 Hz.
  const Eigen::VectorXd f20 = feFrequencies(flexarm::test::rig(0.02, 1));
  // Its own eq 15 at M_p = 0.02 gives 12.43 Hz and 39.66 Hz: its s^6 coefficient 0.3 M_p + 0.0035
  // carries one or two digits, so the exact single-element model (12.36 Hz, 39.10 Hz, from the
  // printed matrices) is checked against eq 15 to 2 % and against the text to 2.5 %.
  EXPECT_NEAR(f20(0), 12.6, 0.025 * 12.6);
  EXPECT_NEAR(f20(1), 39.8, 0.025 * 39.8);
  {
    const double a20 = 0.3 * 0.02 + 0.0035, b20 = 15370.2 * 0.02 + 340.36, c20 = 5.13e7 * 0.02 + 2571860.0;
    const double d20 = std::sqrt(b20 * b20 - 4 * a20 * c20);
    EXPECT_NEAR(f20(0), std::sqrt((b20 - d20) / (2 * a20)) / (2 * std::numbers::pi), 0.02 * 12.4);
    EXPECT_NEAR(f20(1), std::sqrt((b20 + d20) / (2 * a20)) / (2 * std::numbers::pi), 0.02 * 39.7);
  }
}

TEST(ModalAnalysis, OneEightAndThirtyTwoElementFrequenciesAreTheTabulatedFigures) {
  // Regression guards at the printed precision (half a unit: 0.005 Hz); the closed forms behind
  // them are the seed's eq 15 (one element, above) and the continuous beam (32 elements, above).
  const struct {
    double payload;
    int elements;
    std::vector<double> hz;
  } table[] = {{0.0, 1, {14.36, 47.45}},
               {0.0, 8, {13.31, 35.11, 64.86}},
               {0.0, 32, {13.31, 35.11, 64.82}},
               {0.02, 1, {12.36, 39.10}},
               {0.02, 8, {11.42, 32.08, 59.09}},
               {0.02, 32, {11.42, 32.07, 59.07}}};
  for (const auto& row : table) {
    const Eigen::VectorXd f = feFrequencies(flexarm::test::rig(row.payload, row.elements));
    for (std::size_t i = 0; i < row.hz.size(); ++i)
      EXPECT_NEAR(f(static_cast<Eigen::Index>(i)), row.hz[i], 0.005)
          << "mode " << i + 1 << ", n = " << row.elements << ", payload " << row.payload;
  }
}

TEST(ModalAnalysis, SecondAndThirdModesAgreeWithTheRigsMeasurementsAndTheFirstLiesAbove) {
  // Second method: the seed's measurements on the rig (11.72, 35.15, 65.60 Hz bare,
  // 10.3, 33, 59.4 Hz with 20 g). The converged model (32 elements) meets modes 2 and 3 to 3 %
  // (1.2 % bare, 2.8 % at 20 g, where the rig's 33 Hz carries two digits); its first mode lies
  // 11 to 14 % above the rig's, as the seed's own model (14 Hz bare) does.
  const struct {
    double payload;
    double measured[3];
  } rigs[] = {{0.0, {11.72, 35.15, 65.60}}, {0.02, {10.3, 33.0, 59.4}}};
  for (const auto& r : rigs) {
    const Eigen::VectorXd f = feFrequencies(flexarm::test::rig(r.payload, 32));
    EXPECT_GT(f(0), 1.10 * r.measured[0]) << "payload " << r.payload;
    EXPECT_LT(f(0), 1.15 * r.measured[0]) << "payload " << r.payload;
    for (int i = 1; i < 3; ++i) EXPECT_NEAR(f(i), r.measured[i], 0.03 * r.measured[i]) << "mode " << i + 1;
  }
}

TEST(ModalAnalysis, ModesAreMassNormalised) {
  const FlexibleArm arm(flexarm::test::rig(0.02, 6));
  const auto& m = arm.structuralMatrices().mass;
  const Eigen::MatrixXd& phi = arm.modes().modes;
  const Eigen::MatrixXd gram = phi.transpose() * m * phi;
  EXPECT_LT((gram - Eigen::MatrixXd::Identity(gram.rows(), gram.cols())).norm(), 1e-10);
}
