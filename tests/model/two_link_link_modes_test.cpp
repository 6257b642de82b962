#include "model/two_link/link_modes.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/model/continuous_beam.hpp"

namespace flexarm::model::two_link {
namespace {

TEST(TwoLinkLinkModes, ClampedFreeRootsAreTheTextbookValues) {
  const Eigen::VectorXd roots = clampedFreeRoots(4, 0.0);
  EXPECT_NEAR(roots(0), 1.8751, 5e-5);
  EXPECT_NEAR(roots(1), 4.6941, 5e-5);
  EXPECT_NEAR(roots(2), 7.8548, 5e-5);
  EXPECT_NEAR(roots(3), 10.9955, 5e-5);
}

TEST(TwoLinkLinkModes, WithoutTipLoadTheFrequenciesAreBetaLSquaredTimesTheBeamConstant) {
  const LinkParameters link;
  const LinkModes modes = computeLinkModes(link, 0.0, 4, false);
  const double beam = std::sqrt(link.flexuralRigidity() / (link.massPerLength() * std::pow(link.length, 4)));
  const double betaL[] = {1.87510406871196, 4.69409113297418, 7.85475743823761, 10.9955407348755};
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(modes.frequency(i) / (betaL[i] * betaL[i] * beam), 1.0, 1e-9) << i;
}

TEST(TwoLinkLinkModes, WithATipLoadTheFrequenciesAreTheRootsOfTheTipMassDeterminant) {
  // The exact continuous beam of tests/model/continuous_beam.hpp, clamped by an enormous hub
  // inertia, solved by bisection on its 4 x 4 boundary determinant.
  const LinkParameters link;
  for (double tipMass : {0.1, 0.716, 3.0}) {
    const LinkModes modes = computeLinkModes(link, tipMass, 4, false);
    const test::ContinuousBeam beam{link.length, link.massPerLength(), link.flexuralRigidity(), 1e12, tipMass};
    const std::vector<double> exact = beam.frequenciesHz(4);
    ASSERT_EQ(exact.size(), 4u);
    for (int i = 0; i < 4; ++i)
      EXPECT_NEAR(modes.frequency(i) / (2.0 * std::numbers::pi) / exact[static_cast<std::size_t>(i)], 1.0, 1e-7)
          << "tip mass " << tipMass << " mode " << i;
  }
}

TEST(TwoLinkLinkModes, ATipLoadLowersEveryFrequency) {
  const LinkParameters link;
  const LinkModes bare = computeLinkModes(link, 0.0, 3, false), loaded = computeLinkModes(link, 0.5, 3, false);
  for (int i = 0; i < 3; ++i) EXPECT_LT(loaded.frequency(i), bare.frequency(i));
}

TEST(TwoLinkLinkModes, ShapesAreClampedUnitAtTheTipAndFreeOfMoment) {
  const LinkParameters link;
  const LinkModes modes = computeLinkModes(link, 0.3, 4, false);
  EXPECT_LT(modes.shape(0.0).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT(modes.slope(0.0).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((modes.shape(link.length) - Eigen::VectorXd::Ones(4)).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT(modes.curvature(link.length).cwiseAbs().maxCoeff(), 1e-6 * modes.curvature(0.0).cwiseAbs().maxCoeff());
}

TEST(TwoLinkLinkModes, ModalMassAndStiffnessMatchASimpsonIntegration) {
  // Seed eqs 42 and 43 by composite Simpson with finite-difference curvature, not Gauss-Legendre.
  const LinkParameters link;
  const double tip = 0.716;
  const LinkModes modes = computeLinkModes(link, tip, 3, false);
  const int intervals = 2000;
  const double h = link.length / intervals, d = 1e-4;
  for (int i = 0; i < 3; ++i) {
    double mass = 0.0, stiffness = 0.0;
    for (int k = 0; k <= intervals; ++k) {
      const double x = k * h, w = (k == 0 || k == intervals) ? 1.0 : (k % 2 == 1 ? 4.0 : 2.0);
      const double phi = modes.shape(x)(i);
      const double xm = std::max(x - d, 0.0), xp = std::min(x + d, link.length), xc = 0.5 * (xm + xp);
      const double curvature =
          (modes.shape(xp)(i) - 2.0 * modes.shape(xc)(i) + modes.shape(xm)(i)) / (0.25 * (xp - xm) * (xp - xm));
      mass += w * link.massPerLength() * phi * phi;
      stiffness += w * link.flexuralRigidity() * curvature * curvature;
    }
    mass = mass * h / 3.0 + tip;
    stiffness *= h / 3.0;
    EXPECT_NEAR(modes.modalMass(i) / mass, 1.0, 1e-8) << i;
    EXPECT_NEAR(modes.modalStiffness(i) / stiffness, 1.0, 1e-4) << i;
  }
}

TEST(TwoLinkLinkModes, ShearCorrectionFollowsSeedEq29) {
  LinkParameters link;
  link.thickness = 0.05;  // a stubby link, where shear matters
  const LinkModes plain = computeLinkModes(link, 0.1, 3, false), sheared = computeLinkModes(link, 0.1, 3, true);
  for (int i = 0; i < 3; ++i) {
    const double beta = plain.lambda(i) / link.length;
    const double expected =
        1.0 - 0.5 * link.youngsModulus * link.width * std::pow(link.thickness, 3) / 12.0 * beta * beta /
                  (1.5 * link.width * link.thickness * link.shearModulus);
    EXPECT_NEAR(sheared.frequency(i) / plain.frequency(i), expected, 1e-12) << i;
    EXPECT_LT(sheared.frequency(i), plain.frequency(i));
  }
  // The higher mode is lowered more (the beta^2 of eq 29).
  EXPECT_LT(sheared.frequency(2) / plain.frequency(2), sheared.frequency(0) / plain.frequency(0));
}

}  // namespace
}  // namespace flexarm::model::two_link
