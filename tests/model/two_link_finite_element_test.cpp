// The assumed-mode arm (3 modes per link, coupled formulation) against a second discretisation of
// the same arm, each link as n Hermite elements (model/two_link/finite_element_arm.hpp), on the
// fitted arm of seed 002: the locked-joint frequencies and the seed manoeuvre's tip deflections
// (docs/two_link.md "A second method").
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>

#include "controllers/two_link_computed_torque.hpp"
#include "model/two_link/arm.hpp"
#include "model/two_link/finite_element_arm.hpp"
#include "model/two_link/link_modes.hpp"

namespace tl = flexarm::model::two_link;

namespace {

tl::TwoLinkParameters undampedSeedArm(int modes) {
  tl::TwoLinkParameters p;  // the fitted arm, coupled
  p.link1.dampingCoefficient = p.link2.dampingCoefficient = 0.0;
  p.modeCount = modes;
  return p;
}

// The assumed-mode arm's locked-joint frequencies: the elastic blocks of its M (at rest, undeformed)
// and of K = diag(k_ij).
Eigen::VectorXd assumedModeFrequencies(const tl::TwoLinkParameters& p) {
  const tl::TwoLinkArm arm(p);
  const Eigen::Index n = arm.modeCount(), size = arm.coordinateCount();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(size);
  const Eigen::MatrixXd mass = arm.coupledTerms(zero, zero).mass.bottomRightCorner(2 * n, 2 * n);
  Eigen::VectorXd k(2 * n);
  k << arm.modes(1).modalStiffness, arm.modes(2).modalStiffness;
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(Eigen::MatrixXd(k.asDiagonal()), mass);
  return solver.eigenvalues().cwiseSqrt();
}

}  // namespace

TEST(TwoLinkFiniteElement, TheElementsHaveConvergedAtSixPerLink) {
  const tl::TwoLinkParameters p = undampedSeedArm(3);
  const Eigen::VectorXd f6 = tl::FiniteElementTwoLinkArm(p, 6).lockedJointFrequencies({0, 0});
  const Eigen::VectorXd f8 = tl::FiniteElementTwoLinkArm(p, 8).lockedJointFrequencies({0, 0});
  const Eigen::VectorXd f16 = tl::FiniteElementTwoLinkArm(p, 16).lockedJointFrequencies({0, 0});
  for (int i = 0; i < 3; ++i) {
    std::printf("locked-joint mode %d: 6 elements %.6f, 8 elements %.6f, 16 elements %.6f rad/s\n", i + 1, f6(i),
                f8(i), f16(i));
    EXPECT_NEAR(f8(i) / f16(i), 1.0, 5e-5) << i;
    EXPECT_NEAR(f6(i) / f16(i), 1.0, 2e-4) << i;
  }
}

TEST(TwoLinkFiniteElement, WithARigidLinkOneLinkTwoIsTheClampedBeamUnderItsPayload) {
  // Link 1 rigid and both joints locked: link 2 is clamped at the elbow, and its
  // first frequency is the root of the clamped-free beam's frequency equation with the payload at its
  // tip (link_modes.hpp, tested against the continuous beam's boundary determinant).
  tl::TwoLinkParameters p = undampedSeedArm(3);
  p.link1.youngsModulus = 1e13;  // and 50 mm deep at 1 kg/m3: 5e6 times the fitted link's EI
  p.link1.thickness = 0.05;
  p.link1.density = 1.0;
  const double fe = tl::FiniteElementTwoLinkArm(p, 8).lockedJointFrequencies({0, 0})(0);
  const double exact = tl::computeLinkModes(p.link2, p.payloadMass, 1, false).frequency(0);
  EXPECT_NEAR(fe / exact, 1.0, 1e-5) << fe << " against " << exact;
}

TEST(TwoLinkFiniteElement, WithARigidLinkTwoLinkOneIsTheClampedBeamUnderItsTipBody) {
  // Link 2 rigid (its mass unchanged) and both joints locked: link 1 is clamped at joint 1 and carries
  // motor 2, link 2 and the payload as one rigid body at its tip, the tip condition of link 1's modes
  // (TipLoad::RigidBody, link_modes.hpp): the elements' first frequency is the root of that frequency
  // equation, (beta l)^2 sqrt(EI / (rho A l^4)), not the point mass's of seed eq 42.
  tl::TwoLinkParameters p = undampedSeedArm(3);
  p.link2.youngsModulus = 1e13;  // and ten times as deep at a tenth of the density: the same mass,
  p.link2.thickness *= 10;       // 3e6 times the fitted link's EI, its own mode above 10^4 rad/s
  p.link2.density /= 10;
  const double fe = tl::FiniteElementTwoLinkArm(p, 16).lockedJointFrequencies({0, 0})(0);
  const tl::LinkParameters& l1 = p.link1;
  const double scale = std::sqrt(l1.flexuralRigidity() / (l1.massPerLength() * std::pow(l1.length, 4)));
  const double body = std::pow(tl::computeLinkModes(l1, p.link1TipBody(), 1, false).lambda(0), 2) * scale;
  const double point = std::pow(tl::clampedFreeRoots(1, p.link1TipMass() / (l1.massPerLength() * l1.length))(0), 2) * scale;
  std::printf("link 1 clamped under link 2 rigid: elements %.5f rad/s, tip body %.5f, point mass (eq 42) %.5f\n", fe,
              body, point);
  EXPECT_NEAR(fe / body, 1.0, 1e-4);
  EXPECT_GT(point / fe, 1.3);  // the point mass misses the rotary inertia of link 2 about the elbow
}

TEST(TwoLinkFiniteElement, AssumedModesGiveTheLockedJointFrequenciesOfTheElements) {
  const tl::TwoLinkParameters p = undampedSeedArm(3);
  const Eigen::VectorXd fe = tl::FiniteElementTwoLinkArm(p, 16).lockedJointFrequencies({0, 0});
  const Eigen::VectorXd am = assumedModeFrequencies(p);
  const Eigen::VectorXd am4 = assumedModeFrequencies(undampedSeedArm(4));
  for (int i = 0; i < 6; ++i)
    std::printf("mode %d: elements %.4f rad/s; assumed modes, 3 per link %.4f (%+.3f %%), 4 per link %.4f (%+.3f %%)\n",
                i + 1, fe(i), am(i), 100 * (am(i) / fe(i) - 1), am4(i), 100 * (am4(i) / fe(i) - 1));
  // Rayleigh-Ritz: the assumed modes bound each frequency from above (the elements too, from closer:
  // 16 per link), and a fourth mode per link comes no further away.
  for (int i = 0; i < 6; ++i) EXPECT_GE(am(i), fe(i) * (1 - 1e-6)) << i;
  for (int i = 0; i < 3; ++i) EXPECT_LE(am4(i), am(i) * (1 + 1e-12)) << i;
  // The 0.5 % on the first three coupled modes, with 3 modes per link: link 1's modes carry
  // link 2 as the rigid body it is about the elbow (TipLoad::RigidBody).
  for (int i = 0; i < 3; ++i) EXPECT_LT(std::abs(am(i) / fe(i) - 1), 5e-3) << i;
}

// The elastic coordinates under a prescribed joint motion theta(t): M_ee qe'' = -(M_e0 theta'' + h_e +
// g_e + K_ee qe), from either model's M, h, g and K, by one RK4 (the same for both: only the
// discretisation differs).
struct Prescribed {
  std::function<flexarm::model::two_link::CoupledTerms(const Eigen::VectorXd&, const Eigen::VectorXd&)> terms;
  Eigen::MatrixXd stiffness;  // all coordinates
};

Eigen::VectorXd elasticRate(const Prescribed& model, const Eigen::VectorXd& elastic, const Eigen::Vector2d& theta,
                            const Eigen::Vector2d& omega, const Eigen::Vector2d& alpha) {
  const Eigen::Index e = elastic.size() / 2, size = 2 + e;
  Eigen::VectorXd q(size), qDot(size);
  q << theta, elastic.head(e);
  qDot << omega, elastic.tail(e);
  const auto t = model.terms(q, qDot);
  const Eigen::VectorXd rhs = -(t.mass.bottomLeftCorner(e, 2) * alpha + t.velocity.tail(e) + t.gravity.tail(e) +
                                model.stiffness.bottomRightCorner(e, e) * q.tail(e));
  Eigen::VectorXd rate(2 * e);
  rate << qDot.tail(e), t.mass.bottomRightCorner(e, e).llt().solve(rhs);
  return rate;
}

TEST(TwoLinkFiniteElement, TheSeedManoeuvresTipDeflectionsAgreeWithTheElements) {
  const auto begin = std::chrono::steady_clock::now();
  const tl::TwoLinkParameters p = undampedSeedArm(3);
  const tl::TwoLinkArm am(p);
  const tl::FiniteElementTwoLinkArm fe(p, 6);  // converged to 5e-5 in the first three modes, above
  flexarm::control::TwoLinkComputedTorqueSpecification spec;
  spec.boundBraking = false;  // the uncontrolled move of two_link_open_loop.ssd: 30 deg in 1.18 s
  const auto design = flexarm::control::designTwoLinkComputedTorque(am, spec);
  Eigen::VectorXd modalStiffness(am.coordinateCount());
  modalStiffness << 0, 0, am.modes(1).modalStiffness, am.modes(2).modalStiffness;
  const Prescribed modal{[&](const Eigen::VectorXd& q, const Eigen::VectorXd& v) { return am.coupledTerms(q, v); },
                         Eigen::MatrixXd(modalStiffness.asDiagonal())};
  const Prescribed elements{[&](const Eigen::VectorXd& q, const Eigen::VectorXd& v) { return fe.coupledTerms(q, v); },
                            fe.stiffnessMatrix()};
  const Eigen::Index na = am.coordinateCount() - 2, nf = fe.coordinateCount() - 2;
  Eigen::VectorXd xa = Eigen::VectorXd::Zero(2 * na), xf = Eigen::VectorXd::Zero(2 * nf);
  xa.head(na) = am.equilibriumState({0, 0}).segment(2, na);
  xf.head(nf) = fe.equilibriumState({0, 0}).segment(2, nf);
  const auto tipA = [&](const Eigen::VectorXd& x) {
    Eigen::VectorXd s = Eigen::VectorXd::Zero(am.stateSize());
    s.segment(2, na) = x.head(na);
    return Eigen::Vector2d(am.observe(s).tipDeflection);
  };
  const auto tipF = [&](const Eigen::VectorXd& x) {
    Eigen::VectorXd s = Eigen::VectorXd::Zero(fe.stateSize());
    s.segment(2, nf) = x.head(nf);
    return fe.tipDeflection(s);
  };
  const Eigen::Vector2d restA = tipA(xa), restF = tipF(xf);
  std::printf("static tip deflections: assumed modes %.3f, %.3f mm; elements %.3f, %.3f mm\n", restA(0) * 1e3,
              restA(1) * 1e3, restF(0) * 1e3, restF(1) * 1e3);
  const double h = 1e-3;
  const int substeps = static_cast<int>(std::ceil(h * fe.lockedJointFrequencies({0, 0}).maxCoeff() / 1.8));
  const double dt = h / substeps;
  const auto rk4 = [&](const Prescribed& model, Eigen::VectorXd& x, double t) {
    const auto f = [&](const Eigen::VectorXd& y, double time) {
      // Within a step the planned acceleration is constant (the switches fall on the 1 ms grid).
      return elasticRate(model, y, design.desiredAngle(time), design.desiredVelocity(time),
                         design.desiredAcceleration(t + 0.5 * h));
    };
    const Eigen::VectorXd k1 = f(x, t), k2 = f(x + 0.5 * dt * k1, t + 0.5 * dt), k3 = f(x + 0.5 * dt * k2, t + 0.5 * dt),
                          k4 = f(x + dt * k3, t + dt);
    x += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  };
  Eigen::Vector2d peak = Eigen::Vector2d::Zero(), gap = Eigen::Vector2d::Zero();
  for (int k = 0; k <= 2000; ++k) {
    const Eigen::Vector2d ua = tipA(xa) - restA, uf = tipF(xf) - restF;
    peak = peak.cwiseMax(ua.cwiseAbs());
    gap = gap.cwiseMax((ua - uf).cwiseAbs());
    if (k == 2000) break;
    for (int s = 0; s < substeps; ++s) {
      const double t = k * h + s * dt;
      rk4(modal, xa, t);
      rk4(elements, xf, t);
    }
  }
  std::printf("0-2 s, joints on the planned path: peak tip deflection from rest %.3f, %.3f mm; largest gap "
              "%.4f, %.4f mm (%.2f %%, %.2f %% of the peak); %d substeps of 1 ms; %.1f s\n",
              peak(0) * 1e3, peak(1) * 1e3, gap(0) * 1e3, gap(1) * 1e3, 100 * gap(0) / peak(0), 100 * gap(1) / peak(1),
              substeps, std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count());
  // The 2 % of the peak.
  EXPECT_LT(gap(0), 0.02 * peak(0));
  EXPECT_LT(gap(1), 0.02 * peak(1));
}
