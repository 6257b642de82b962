#include "model/two_link/rigid_dynamics.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace flexarm::model::two_link {
namespace {

// The rigid arm's Lagrangian written independently: kinetic energy of particles along each link
// (the links' mass at Simpson points), the lumped masses and the turning bodies.
struct RigidLagrangian {
  TwoLinkParameters p;
  double kinetic(const Eigen::Vector2d& th, const Eigen::Vector2d& w) const {
    const double l1 = p.link1.length, l2 = p.link2.length;
    double t = 0.5 * p.hub1Inertia * w(0) * w(0) + 0.5 * p.actuatorInertia * w(0) * w(0) +
               0.5 * (p.hub2Inertia + p.payloadInertia) * (w(0) + w(1)) * (w(0) + w(1));
    auto pointSpeed2 = [&](double x1, double x2) {  // |v|^2 of a point x2 along link 2 (x1 = l1)
      const double vx = -x1 * std::sin(th(0)) * w(0) - x2 * std::sin(th(0) + th(1)) * (w(0) + w(1));
      const double vy = x1 * std::cos(th(0)) * w(0) + x2 * std::cos(th(0) + th(1)) * (w(0) + w(1));
      return vx * vx + vy * vy;
    };
    const int n = 200;
    for (int k = 0; k <= n; ++k) {
      const double c = (k == 0 || k == n) ? 1.0 : (k % 2 == 1 ? 4.0 : 2.0);
      const double x1 = l1 * k / n, x2 = l2 * k / n;
      t += 0.5 * c * l1 / n / 3.0 * p.link1.massPerLength() * x1 * x1 * w(0) * w(0);
      t += 0.5 * c * l2 / n / 3.0 * p.link2.massPerLength() * pointSpeed2(l1, x2);
    }
    t += 0.5 * p.actuatorMass * l1 * l1 * w(0) * w(0) + 0.5 * p.payloadMass * pointSpeed2(l1, l2);
    return t;
  }
  double potential(const Eigen::Vector2d& th) const {
    const double l1 = p.link1.length, l2 = p.link2.length, g = p.gravity;
    const double y1 = std::sin(th(0)), y2 = std::sin(th(0) + th(1));
    return g * (p.link1.mass() * l1 / 2 * y1 + (p.actuatorMass + p.link2.mass() + p.payloadMass) * l1 * y1 +
                (p.link2.mass() * l2 / 2 + p.payloadMass * l2) * y2);
  }
  // D_ij = d2T / dw_i dw_j (T is quadratic in w: exact differences).
  Eigen::Matrix2d inertia(const Eigen::Vector2d& th) const {
    Eigen::Matrix2d d;
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j) {
        const Eigen::Vector2d ei = Eigen::Vector2d::Unit(i), ej = Eigen::Vector2d::Unit(j);
        d(i, j) = kinetic(th, ei + ej) - kinetic(th, ei) - kinetic(th, ej);
      }
    return 0.5 * (d + d.transpose()) + Eigen::Matrix2d::Zero();
  }
};

TEST(TwoLinkRigidDynamics, InertiaIsSymmetricPositiveDefiniteEverywhere) {
  const TwoLinkParameters p;
  for (double a = -3.0; a <= 3.0; a += 0.5)
    for (double b = -3.0; b <= 3.0; b += 0.25) {
      const Eigen::Matrix2d d = rigidTerms(p, {a, b}, {0, 0}).inertia;
      EXPECT_EQ(d(0, 1), d(1, 0));
      EXPECT_GT(d(0, 0), 0.0);
      EXPECT_GT(d.determinant(), 0.0);
    }
}

TEST(TwoLinkRigidDynamics, EquationsEqualFiniteDifferencesOfTheLagrangian) {
  TwoLinkParameters p;
  p.payloadInertia = 1e-3;
  const RigidLagrangian lagrangian{p};
  const Eigen::Vector2d th(0.4, -0.9), w(1.3, -2.1);
  const RigidTerms t = rigidTerms(p, th, w);
  // T = 1/2 w^T D w, D(theta) from the polarisation above (Simpson is exact on these quadratics in x).
  const Eigen::Matrix2d dFromT = lagrangian.inertia(th);
  EXPECT_LT((t.inertia - dFromT).cwiseAbs().maxCoeff(), 1e-12);
  // h_i = sum_jk (dD_ij/dth_k - 1/2 dD_jk/dth_i) w_j w_k, and c = dV/dtheta, by central differences.
  const double e = 1e-6;
  Eigen::Matrix2d dD[2];
  Eigen::Vector2d c;
  for (int k = 0; k < 2; ++k) {
    const Eigen::Vector2d step = e * Eigen::Vector2d::Unit(k);
    dD[k] = (lagrangian.inertia(th + step) - lagrangian.inertia(th - step)) / (2 * e);
    c(k) = (lagrangian.potential(th + step) - lagrangian.potential(th - step)) / (2 * e);
  }
  Eigen::Vector2d h = Eigen::Vector2d::Zero();
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      for (int k = 0; k < 2; ++k) h(i) += (dD[k](i, j) - 0.5 * dD[i](j, k)) * w(j) * w(k);
  EXPECT_LT((t.velocity - h).cwiseAbs().maxCoeff(), 1e-7);
  EXPECT_LT((t.gravity - c).cwiseAbs().maxCoeff(), 1e-8);
}

TEST(TwoLinkRigidDynamics, ForwardAndInverseDynamicsAreInverse) {
  const TwoLinkParameters p;
  const Eigen::Vector2d th(0.2, 0.7), w(-0.5, 0.8), a(3.0, -4.0);
  EXPECT_LT((rigidAcceleration(p, th, w, rigidTorque(p, th, w, a)) - a).norm(), 1e-12);
}

}  // namespace
}  // namespace flexarm::model::two_link
