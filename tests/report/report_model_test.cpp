// What the report computes beside the FMUs, against independent results: the zeros of the
// hub-angle response are the natural frequencies of the arm with its hub held still, a
// clamped-free beam, (beta_i L)^2 sqrt(EI / (rho A L^4)) / 2 pi without payload.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "model/arm_parameters.hpp"
#include "tools/report/closed_loop_radius.hpp"
#include "tools/report/report_sections.hpp"

namespace flexarm::report {
namespace {

TEST(HubAngleZeros, AreTheCantileverFrequenciesWithoutPayload) {
  model::ArmParameters p;
  p.payloadMass = 0.0;
  p.elementCount = 16;
  const double area = p.width * p.thickness;
  const double ei = p.youngsModulus * p.width * std::pow(p.thickness, 3) / 12.0;
  const double scale = std::sqrt(ei / (p.density * area * std::pow(p.length, 4))) / (2.0 * std::numbers::pi);
  const std::vector<double> z = hubAngleZeroFrequencies(p);
  // beta_i L: the roots of 1 + cos(x) cosh(x) = 0.
  const double betaL[3] = {1.8751040687, 4.6940911330, 7.8547574382};
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(z[static_cast<std::size_t>(i)], betaL[i] * betaL[i] * scale, 1e-4 * z[i]) << i;
}

TEST(HubAngleZeros, DoNotDependOnTheHubInertiaAndFallWithThePayload) {
  model::ArmParameters light, heavyHub, payload;
  light.elementCount = heavyHub.elementCount = payload.elementCount = 8;
  heavyHub.hubInertia = 10 * light.hubInertia;
  light.payloadMass = heavyHub.payloadMass = 0.0;
  payload.payloadMass = 0.05;
  const std::vector<double> a = hubAngleZeroFrequencies(light), b = hubAngleZeroFrequencies(heavyHub),
                            c = hubAngleZeroFrequencies(payload);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(a[static_cast<std::size_t>(i)], b[static_cast<std::size_t>(i)], 1e-9 * a[static_cast<std::size_t>(i)]);
    EXPECT_LT(c[static_cast<std::size_t>(i)], a[static_cast<std::size_t>(i)]);
  }
}

TEST(PdSpectralRadius, IsOneWithoutFeedbackAndBelowOneWithDampedPd) {
  model::ArmParameters p;
  p.damping = model::DampingModel::Modal;
  p.modalDampingRatio = 0.01;
  // No feedback: the free rigid-body mode has a double eigenvalue at 1.
  EXPECT_NEAR(pdSpectralRadius(p, 0.0, 0.0, 1e-3), 1.0, 1e-6);  // a Jordan block: 1 +- sqrt(eps)
  EXPECT_LT(pdSpectralRadius(p, 2.0, 0.6, 1e-3), 1.0);
}

}  // namespace
}  // namespace flexarm::report
