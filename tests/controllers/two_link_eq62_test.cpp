// Seed 002 eq 62 read literally (controllers/two_link_computed_torque.hpp, eq62Spectrum): the tip
// deflection's spectrum against a constant bound. Checked against the Fourier transform of a
// simulated deflection, then evaluated on the seed's move: docs/two_link.md "The seed's results"
// prints these figures.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstdio>

#include "controllers/two_link_computed_torque.hpp"
#include "model/two_link/arm.hpp"

namespace flexarm::control {
namespace {

namespace tl = model::two_link;

std::array<JointMove, 2> seedMove(double brakingFraction1, double brakingFraction2) {
  const TwoLinkComputedTorqueSpecification spec;  // 30 deg, -30 deg, from 0.1 s
  const double a = 4.0 * std::abs(spec.move(0)) / (spec.uncontrolledDuration * spec.uncontrolledDuration);
  return {JointMove::plan(spec.moveStart, spec.move(0), a, brakingFraction1 * a),
          JointMove::plan(spec.moveStart, spec.move(1), a, brakingFraction2 * a)};
}

// The damped modes of link `link` (eqs 52-57: q'' + c/m q' + omega^2 q = -(sigma alpha'' + P a + rho beta'') / m)
// under the moves by RK4 until they have died out; omega |integral u(t) e^(-i omega t) dt| by the trapezoid rule.
double simulatedSpectrum(const tl::TwoLinkArm& arm, int link, const std::array<JointMove, 2>& moves, double omega) {
  const tl::LinkModes& modes = arm.modes(link);
  const double c = link == 1 ? arm.parameters().link1.dampingCoefficient : arm.parameters().link2.dampingCoefficient;
  const double l1 = arm.parameters().link1.length, h = 1e-4, end = 60.0;
  auto force = [&](int i, double t) {
    const double a1 = moves[0].acceleration(t), a2 = moves[1].acceleration(t);
    const double f = link == 1 ? modes.rotationCoupling(i) * a1 + modes.tipRotationCoupling(i) * a2
                               : modes.rotationCoupling(i) * (a1 + a2) + modes.translationCoupling(i) * l1 * a1;
    return -f / modes.modalMass(i);
  };
  std::array<double, 4> q{}, v{};
  std::complex<double> sum = 0.0;
  for (double t = 0.0; t < end; t += h) {
    double u = 0.0;
    for (int i = 0; i < modes.count; ++i) {
      const double w2 = modes.frequency(i) * modes.frequency(i), z = c / modes.modalMass(i);
      auto acc = [&](double x, double y, double s) { return force(i, s) - w2 * x - z * y; };
      auto& x = q[static_cast<std::size_t>(i)];
      auto& y = v[static_cast<std::size_t>(i)];
      const double k1x = y, k1y = acc(x, y, t);
      const double k2x = y + h / 2 * k1y, k2y = acc(x + h / 2 * k1x, y + h / 2 * k1y, t + h / 2);
      const double k3x = y + h / 2 * k2y, k3y = acc(x + h / 2 * k2x, y + h / 2 * k2y, t + h / 2);
      const double k4x = y + h * k3y, k4y = acc(x + h * k3x, y + h * k3y, t + h);
      x += h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
      y += h / 6 * (k1y + 2 * k2y + 2 * k3y + k4y);
      u += x;
    }
    sum += u * std::exp(std::complex<double>(0.0, -omega * (t + h))) * h;
  }
  return omega * std::abs(sum);
}

TEST(TwoLinkEq62, TheSpectrumIsOmegaTimesTheFourierTransformOfTheSimulatedDeflection) {
  const tl::TwoLinkArm arm{tl::TwoLinkParameters{}};
  for (const auto& moves : {seedMove(1.0, 1.0), seedMove(0.5, 0.3)})
    for (int link = 1; link <= 2; ++link)
      for (double omega : {3.0, 6.3, 10.1, 40.0}) {
        const double closed = eq62Spectrum(arm, link, moves, omega), simulated = simulatedSpectrum(arm, link, moves, omega);
        EXPECT_NEAR(simulated, closed, 2e-3 * closed + 1e-7) << "link " << link << " at " << omega << " rad/s";
      }
}

TEST(TwoLinkEq62, OnTheSeedsMoveItBindsOnLinkTwoOnlyAndNoBrakingMeetsIt) {
  const tl::TwoLinkArm arm{tl::TwoLinkParameters{}};
  const TwoLinkComputedTorqueSpecification spec;
  const double link1 = eq62Amplitude(arm, 1, seedMove(1.0, 1.0)), link2 = eq62Amplitude(arm, 2, seedMove(1.0, 1.0));
  std::printf("eq 62 read literally, the uncontrolled move: link 1 %.2f mm (bound %.0f), link 2 %.2f mm (bound %.0f)\n",
              link1 * 1e3, spec.vibrationBound(0) * 1e3, link2 * 1e3, spec.vibrationBound(1) * 1e3);
  EXPECT_NEAR(link1 * 1e3, 23.97, 0.005);  // docs/two_link.md
  EXPECT_NEAR(link2 * 1e3, 46.81, 0.005);
  EXPECT_LT(link1, spec.vibrationBound(0));
  EXPECT_GT(link2, spec.vibrationBound(1));
  // The acceleration phase left intact (the seed's rule), any braking of either joint from a to a / 10:
  // link 2's condition is never met, its deflection being driven by the elbow's acceleration as much
  // as by its own base.
  double lowest = 1e9, at1 = 0.0, at2 = 0.0;
  for (int i = 1; i <= 10; ++i)
    for (int j = 1; j <= 10; ++j) {
      const double value = eq62Amplitude(arm, 2, seedMove(0.1 * i, 0.1 * j));
      if (value < lowest) {
        lowest = value;
        at1 = 0.1 * i;
        at2 = 0.1 * j;
      }
    }
  std::printf("link 2's lowest over the brakings: %.2f mm at b1 = %.1f a, b2 = %.1f a\n", lowest * 1e3, at1, at2);
  EXPECT_GT(lowest, 4 * spec.vibrationBound(1));
}

}  // namespace
}  // namespace flexarm::control
