#include "controllers/two_link_lqr.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <complex>
#include <iostream>
#include <vector>

#include "common/error.hpp"

namespace flexarm::control {
namespace {

namespace tl = model::two_link;

std::vector<std::complex<double>> upperHalf(const Eigen::VectorXcd& poles) {
  std::vector<std::complex<double>> out;
  for (const auto& p : poles)
    if (p.imag() > 0.0) out.push_back(p);
  std::sort(out.begin(), out.end(), [](auto a, auto b) { return a.imag() < b.imag(); });
  return out;
}

TEST(TwoLinkLqr, SubsystemPolesAreTheModalFrequenciesWithSeedEq39Damping) {
  for (const tl::TwoLinkParameters& p : {tl::TwoLinkParameters{}, tl::aluminiumStripArm()}) {  // both shipped sets
    const tl::TwoLinkArm arm{p};
    for (int link = 1; link <= 2; ++link) {
      const auto poles = upperHalf(flexibleSubsystem(arm, link).A.eigenvalues());
      const tl::LinkModes& m = arm.modes(link);
      const double c = link == 1 ? p.link1.dampingCoefficient : p.link2.dampingCoefficient;
      ASSERT_EQ(poles.size(), 3u);
      for (int i = 0; i < 3; ++i) {
        // s^2 + (c/m) s + omega^2 = 0: Re = -c/2m, |s| = omega.
        EXPECT_NEAR(poles[static_cast<std::size_t>(i)].real(), -0.5 * c / m.modalMass(i), 1e-9);
        EXPECT_NEAR(std::abs(poles[static_cast<std::size_t>(i)]), m.frequency(i), 1e-9 * m.frequency(i));
      }
    }
  }
}

TEST(TwoLinkLqr, WithTheSeedWeightsRealPartsMoveLeftAndImaginaryPartsStayClose) {
  // Seed 002 section 4.3.2: open-loop -1.12 +- 10.24i becomes -1.29 +- 10.24i, and so on.
  // `ctest -R TwoLinkLqr -V` prints the poles quoted in docs/two_link.md for the aluminium-strip
  // arm (weights read in SI); the fitted arm under the seed's weights: two_link_seed_comparison_test.
  const tl::TwoLinkArm arm{tl::aluminiumStripArm()};
  for (int link = 1; link <= 2; ++link) {
    const LinkLqrDesign d = designLinkLqr(arm, link, TwoLinkLqrWeights{});
    const auto open = upperHalf(d.openLoopPoles), closed = upperHalf(d.closedLoopPoles);
    ASSERT_EQ(open.size(), closed.size());
    std::cout << "link " << link << " K = " << d.gain << "\n";
    for (std::size_t i = 0; i < open.size(); ++i) {
      std::cout << "  open " << open[i] << "  closed " << closed[i] << "\n";
      EXPECT_LT(closed[i].real(), open[i].real()) << "link " << link << " mode " << i;
      EXPECT_NEAR(closed[i].imag() / open[i].imag(), 1.0, 0.02) << "link " << link << " mode " << i;
    }
    EXPECT_LT(d.riccatiResidual, 1e-8);
  }
}

TEST(TwoLinkLqr, GainIsRInverseBTransposeP) {
  // Eq 87, and P solves eq 93 (checked here, not by the solver's own residual).
  const tl::TwoLinkArm arm{tl::TwoLinkParameters{}};
  const TwoLinkLqrWeights w;
  const LinkLqrDesign d = designLinkLqr(arm, 1, w);
  const auto& s = d.subsystem;
  const Eigen::MatrixXd& p = d.riccati;
  EXPECT_LT((d.gain - s.B.transpose() * p / w.torque).norm(), 1e-9 * d.gain.norm());
  const Eigen::MatrixXd residual = s.A.transpose() * p + p * s.A - p * s.B * s.B.transpose() * p / w.torque +
                                   w.tipDeflection * s.C.transpose() * s.C;
  EXPECT_LT(residual.norm(), 1e-7 * (w.tipDeflection * s.C.squaredNorm()));
}

TEST(TwoLinkLqr, ObserverIsStableAndFasterOnTheFirstMode) {
  const tl::TwoLinkArm arm{tl::TwoLinkParameters{}};
  const LinkLqrDesign d = designLinkLqr(arm, 1, TwoLinkLqrWeights{});
  EXPECT_LT(d.observerPoles.real().maxCoeff(), 0.0);
  EXPECT_LT(upperHalf(d.observerPoles)[0].real(), upperHalf(d.openLoopPoles)[0].real());
}

TEST(TwoLinkLqr, ABadWeightIsRefusedNamingIt) {
  const tl::TwoLinkArm arm{tl::TwoLinkParameters{}};
  TwoLinkLqrWeights w;
  w.torque = 0.0;
  try {
    designLinkLqr(arm, 1, w);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("TwoLinkLqrWeights.torque"), std::string::npos);
  }
}

}  // namespace
}  // namespace flexarm::control
