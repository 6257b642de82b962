// The two-link arm fitted to seed 002's open-loop poles
// (model/two_link/seed_pole_fit.hpp, docs/two_link.md "The seed's arm"). The
// poles of the default arm are taken here as the eigenvalues of the
// controllers' subsystem matrix A_j (eq 55, two_link_subsystem.cpp) by Eigen's
// eigensolver, not by the fit's closed form, and compared with the seed's table
// (section 4.2.1).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "controllers/two_link_subsystem.hpp"
#include "model/two_link/link_modes.hpp"
#include "model/two_link/seed_pole_fit.hpp"

namespace tl = flexarm::model::two_link;

namespace {

// Upper-half-plane eigenvalues of A_j, by increasing imaginary part.
std::vector<std::complex<double>> eigenPoles(const tl::TwoLinkParameters& p, int link) {
  const tl::TwoLinkArm arm(p);
  const Eigen::VectorXcd ev = flexarm::control::flexibleSubsystem(arm, link).A.eigenvalues();
  std::vector<std::complex<double>> poles;
  for (Eigen::Index i = 0; i < ev.size(); ++i)
    if (ev(i).imag() > 0) poles.push_back(ev(i));
  std::sort(poles.begin(), poles.end(), [](auto a, auto b) { return a.imag() < b.imag(); });
  return poles;
}

// The residuals docs/two_link.md prints for the default arm: ln(model / seed)
// of the imaginary and of the real part, link 1 modes 1-3 then link 2 modes
// 1-3.
constexpr double kFrequencyResidual[2][3] = {{-0.0164, 0.2240, 1.2002}, {-0.0206, 0.4661, 0.7249}};
constexpr double kDecayResidual[2][3] = {{0.0204, -0.0292, -2.8776}, {0.1119, -2.3343, -4.1095}};

}  // namespace

TEST(TwoLinkSeedFit, TheDefaultArmsPolesAreTheSeedsWithinTheDocumentedResiduals) {
  const tl::TwoLinkParameters p;
  for (int link = 1; link <= 2; ++link) {
    const auto poles = eigenPoles(p, link);
    ASSERT_EQ(poles.size(), 3u);
    for (int i = 0; i < 3; ++i) {
      const std::complex<double> seed = tl::kSeedOpenLoopPoles[link - 1][i], model = poles[i];
      std::printf("link %d mode %d: seed %.2f %+.2fi, model %.4f %+.4fi\n", link, i + 1, seed.real(), seed.imag(),
                  model.real(), model.imag());
      EXPECT_NEAR(std::log(model.imag() / seed.imag()), kFrequencyResidual[link - 1][i], 1e-4);
      EXPECT_NEAR(std::log(model.real() / seed.real()), kDecayResidual[link - 1][i], 1e-4);
    }
  }
}

TEST(TwoLinkSeedFit, FittingFromTheAluminiumArmGivesTheDefaults) {
  const tl::SeedPoleFit fit = tl::fitSeedPoles(tl::aluminiumStripArm());
  tl::TwoLinkParameters fitted = fit.arm, defaults;
  for (tl::SeedFitParameter q : tl::kSeedFitParameters)
    EXPECT_NEAR(tl::parameterValue(fitted, q) / tl::parameterValue(defaults, q), 1.0, 5e-5) << tl::toString(q);
  EXPECT_LT(fit.objective, fit.startObjective);
  EXPECT_NEAR(fit.objective, tl::seedPoleObjective(defaults), 1e-8);
}

TEST(TwoLinkSeedFit, AOnePercentChangeOfAnyFittedParameterRaisesTheObjective) {
  const tl::TwoLinkParameters defaults;
  const double best = tl::seedPoleObjective(defaults);
  for (tl::SeedFitParameter q : tl::kSeedFitParameters)
    for (double factor : {0.99, 1.01}) {
      tl::TwoLinkParameters p = defaults;
      tl::parameterValue(p, q) *= factor;
      EXPECT_GT(tl::seedPoleObjective(p), best * (1 + 1e-6)) << tl::toString(q) << " x " << factor;
    }
}

TEST(TwoLinkSeedFit, NoClampedFreeBeamReachesTheSeedsModeRatios) {
  // The seed's omega_2 / omega_1 and omega_3 / omega_1 (5.14 and 12.14 on link
  // 1, 5.21 and 12.27 on link 2) lie below a clamped-free beam's 6.27 and 17.55
  // (tip mass 0), and a tip mass only raises them: (beta_i l)^2 ratios of the
  // frequency equation over tip mass ratios 0..20.
  double lowest2 = 1e9, lowest3 = 1e9;
  for (double mu : {0.0, 0.01, 0.1, 0.3, 1.0, 3.0, 10.0, 20.0}) {
    const Eigen::VectorXd r = tl::clampedFreeRoots(3, mu);
    lowest2 = std::min(lowest2, std::pow(r(1) / r(0), 2));
    lowest3 = std::min(lowest3, std::pow(r(2) / r(0), 2));
  }
  EXPECT_NEAR(lowest2, std::pow(4.694091 / 1.875104, 2),
              1e-4);  // mu = 0, seed eq 16
  EXPECT_NEAR(lowest3, std::pow(7.854757 / 1.875104, 2), 1e-4);
  for (int link = 0; link < 2; ++link) {
    const auto& s = tl::kSeedOpenLoopPoles[link];
    EXPECT_LT(std::abs(s[1]) / std::abs(s[0]), 0.85 * lowest2);
    EXPECT_LT(std::abs(s[2]) / std::abs(s[0]), 0.75 * lowest3);
  }
}

TEST(TwoLinkSeedFit, WithTheSeedsEqualLinksLinkOnesFirstModeIsAlwaysTheLower) {
  // Seed eq 35 takes the same l and EI for both links; link 1 then carries link
  // 2, motor 2 and the payload, and its first mode lies below link 2's whatever
  // the loads, where the seed's table puts it 1.8 % above (10.24 against 10.06
  // rad/s).
  for (double motor : {0.0, 0.4}) {
    for (double payload : {0.0, 0.1, 1.0}) {
      tl::TwoLinkParameters p = tl::aluminiumStripArm();
      p.actuatorMass = motor;
      p.payloadMass = payload;
      EXPECT_LT(std::abs(tl::subsystemPoles(p, 1)[0]), std::abs(tl::subsystemPoles(p, 2)[0]));
    }
  }
}
