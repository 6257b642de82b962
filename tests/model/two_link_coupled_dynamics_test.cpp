// The coupled formulation's right-hand side (closed-form moments, a Cholesky written out per size)
// against its terms solved by Eigen's LU; the terms themselves are checked against an independent
// particle Lagrangian in two_link_arm_test.cpp.
#include "model/two_link/coupled_dynamics.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "model/two_link/arm.hpp"

namespace flexarm::model::two_link {
namespace {

TEST(CoupledDynamics, TheRightHandSideSolvesLagrangesEquationsForEveryModeCount) {
  // M qDDot + h + g + K q + C qDot = [tau; 0] at a deflected, moving state.
  for (int modes = 1; modes <= 4; ++modes) {
    TwoLinkParameters p;
    p.payloadInertia = 2e-4;
    p.modeCount = modes;
    const TwoLinkArm arm(p);
    const Eigen::Index size = arm.coordinateCount(), n = modes;
    Eigen::VectorXd x(2 * size);
    for (Eigen::Index i = 0; i < 2 * size; ++i)
      x(i) = (i % size < 2 ? 0.6 : 3e-3) * std::sin(1.7 * static_cast<double>(i) + 0.3);
    const Eigen::Vector2d tau(2.5, -0.7);
    Eigen::VectorXd f(2 * size);
    arm.derivative(x, tau, f);
    const CoupledTerms t = arm.coupledTerms(x.head(size), x.tail(size));
    Eigen::VectorXd force = -t.velocity - t.gravity;
    force.head<2>() += tau;
    force.segment(2, n) -= arm.modes(1).modalStiffness.cwiseProduct(x.segment(2, n)) +
                           p.link1.dampingCoefficient * x.segment(size + 2, n);
    force.segment(2 + n, n) -= arm.modes(2).modalStiffness.cwiseProduct(x.segment(2 + n, n)) +
                               p.link2.dampingCoefficient * x.segment(size + 2 + n, n);
    const Eigen::VectorXd expected = t.mass.fullPivLu().solve(force);
    EXPECT_EQ(f.head(size), x.tail(size)) << modes;
    EXPECT_LT((f.tail(size) - expected).cwiseAbs().maxCoeff(), 1e-11 * expected.cwiseAbs().maxCoeff()) << modes;
  }
}

TEST(CoupledDynamics, TheMomentsAreTheLinksMassAndItsFirstAndSecondMoments) {
  // Link 2 with the payload at its tip: sum m = rho A l + m_t, sum m x = rho A l^2/2 + m_t l,
  // sum m x^2 = rho A l^3/3 + m_t l^2 (24-point Gauss-Legendre is exact for these polynomials).
  const TwoLinkParameters p;
  const TwoLinkArm arm(p);
  const CoupledDynamics dynamics(p, arm.modes(1), arm.modes(2));
  const LinkMoments& two = dynamics.moments(2);
  const double rhoA = p.link2.massPerLength(), l = p.link2.length, mt = p.payloadMass;
  EXPECT_NEAR(two.mass, rhoA * l + mt, 1e-15);
  EXPECT_NEAR(two.firstMoment, rhoA * l * l / 2 + mt * l, 1e-15);
  EXPECT_NEAR(two.secondMoment, rhoA * l * l * l / 3 + mt * l * l, 1e-15);
  // sum m x phi_i is the modes' rotation coupling sigma_i (seed eq 44 as read in docs/two_link.md).
  EXPECT_LT((two.shapeMoment - arm.modes(2).rotationCoupling).cwiseAbs().maxCoeff(), 1e-12);
}

}  // namespace
}  // namespace flexarm::model::two_link
