#include "model/two_link/arm.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "model/two_link/cvode_stepper.hpp"
#include "model/two_link/rigid_dynamics.hpp"

namespace flexarm::model::two_link {
namespace {

// The coupled arm's Lagrangian written independently of TwoLinkArm: particle positions along the
// links (Simpson weights), turning bodies, and everything else by central differences.
struct FlexibleLagrangian {
  const TwoLinkArm& arm;
  struct Point {
    double mass;
    int link;
    double x;
  };
  std::vector<Point> points() const {
    const TwoLinkParameters& p = arm.parameters();
    std::vector<Point> out;
    const int n = 400;
    for (int link = 1; link <= 2; ++link) {
      const LinkParameters& l = link == 1 ? p.link1 : p.link2;
      for (int k = 0; k <= n; ++k) {
        const double c = (k == 0 || k == n) ? 1.0 : (k % 2 == 1 ? 4.0 : 2.0);
        out.push_back({c * l.length / n / 3.0 * l.massPerLength(), link, l.length * k / n});
      }
    }
    out.push_back({p.actuatorMass, 1, p.link1.length});
    out.push_back({p.payloadMass, 2, p.link2.length});
    return out;
  }
  Eigen::Vector2d position(const Eigen::VectorXd& q, const Point& pt) const {
    const Eigen::Index n = arm.modeCount();
    const auto d1 = q.segment(2, n), d2 = q.segment(2 + n, n);
    auto rot = [](double a, const Eigen::Vector2d& v) {
      return Eigen::Vector2d(std::cos(a) * v(0) - std::sin(a) * v(1), std::sin(a) * v(0) + std::cos(a) * v(1));
    };
    const double l1 = arm.parameters().link1.length;
    if (pt.link == 1) return rot(q(0), {pt.x, arm.modes(1).shape(pt.x).dot(d1)});
    const double alpha = q(0) + arm.modes(1).slope(l1).dot(d1) + q(1);
    return rot(q(0), {l1, arm.modes(1).shape(l1).dot(d1)}) + rot(alpha, {pt.x, arm.modes(2).shape(pt.x).dot(d2)});
  }
  // Angles of the hub 1, actuator 2 housing, hub 2 and payload bodies.
  Eigen::Vector4d angles(const Eigen::VectorXd& q) const {
    const Eigen::Index n = arm.modeCount();
    const TwoLinkParameters& p = arm.parameters();
    const double link1Tip = q(0) + arm.modes(1).slope(p.link1.length).dot(q.segment(2, n));
    return {q(0), link1Tip, link1Tip + q(1), link1Tip + q(1) + arm.modes(2).slope(p.link2.length).dot(q.segment(2 + n, n))};
  }
  Eigen::MatrixXd mass(const Eigen::VectorXd& q) const {
    const Eigen::Index size = q.size();
    Eigen::MatrixXd m = Eigen::MatrixXd::Zero(size, size);
    const double e = 1e-6;
    for (const Point& pt : points()) {
      Eigen::MatrixXd j(2, size);
      for (Eigen::Index k = 0; k < size; ++k) {
        Eigen::VectorXd qp = q, qm = q;
        qp(k) += e;
        qm(k) -= e;
        j.col(k) = (position(qp, pt) - position(qm, pt)) / (2 * e);
      }
      m += pt.mass * j.transpose() * j;
    }
    const TwoLinkParameters& p = arm.parameters();
    const Eigen::Vector4d inertia(p.hub1Inertia, p.actuatorInertia, p.hub2Inertia, p.payloadInertia);
    Eigen::MatrixXd a(4, size);
    for (Eigen::Index k = 0; k < size; ++k) {
      Eigen::VectorXd qp = q, qm = q;
      qp(k) += e;
      qm(k) -= e;
      a.col(k) = (angles(qp) - angles(qm)) / (2 * e);
    }
    m += a.transpose() * inertia.asDiagonal() * a;
    return m;
  }
  double gravityEnergy(const Eigen::VectorXd& q) const {
    double v = 0.0;
    for (const Point& pt : points()) v += pt.mass * arm.parameters().gravity * position(q, pt)(1);
    return v;
  }
};

TwoLinkParameters testArm() {
  TwoLinkParameters p;
  p.payloadInertia = 2e-4;
  p.modeCount = 2;
  return p;
}

Eigen::VectorXd someCoordinates(const TwoLinkArm& arm) {
  Eigen::VectorXd q(arm.coordinateCount());
  q << 0.4, -0.7, -0.012, 0.002, -0.004, 0.001;
  return q;
}

TEST(TwoLinkArm, CoupledMassMatrixEqualsTheHessianOfAnIndependentKineticEnergy) {
  const TwoLinkArm arm(testArm());
  const FlexibleLagrangian lagrangian{arm};
  const Eigen::VectorXd q = someCoordinates(arm);
  const CoupledTerms t = arm.coupledTerms(q, Eigen::VectorXd::Zero(q.size()));
  const Eigen::MatrixXd expected = lagrangian.mass(q);
  EXPECT_LT((t.mass - expected).cwiseAbs().maxCoeff(), 1e-7 * expected.cwiseAbs().maxCoeff());
  EXPECT_LT((t.mass - t.mass.transpose()).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(t.mass).eigenvalues().minCoeff(), 0.0);
}

TEST(TwoLinkArm, CoupledVelocityAndGravityTermsEqualFiniteDifferencesOfTheLagrangian) {
  const TwoLinkArm arm(testArm());
  const FlexibleLagrangian lagrangian{arm};
  const Eigen::VectorXd q = someCoordinates(arm);
  Eigen::VectorXd w(q.size());
  w << 1.1, -1.7, 0.05, -0.2, 0.03, 0.4;
  const CoupledTerms t = arm.coupledTerms(q, w);
  const Eigen::Index size = q.size();
  const double e = 1e-4;
  std::vector<Eigen::MatrixXd> dM;
  Eigen::VectorXd g(size);
  // Central differences with one Richardson step (the tip slope of link 1's second mode is steep).
  auto difference = [&](auto f, Eigen::Index k) {
    auto central = [&](double step) {
      Eigen::VectorXd qp = q, qm = q;
      qp(k) += step;
      qm(k) -= step;
      return decltype(f(q))((f(qp) - f(qm)) / (2 * step));
    };
    return decltype(f(q))((4.0 * central(e / 2) - central(e)) / 3.0);
  };
  for (Eigen::Index k = 0; k < size; ++k) {
    dM.push_back(difference([&](const Eigen::VectorXd& x) { return lagrangian.mass(x); }, k));
    g(k) = difference([&](const Eigen::VectorXd& x) { return lagrangian.gravityEnergy(x); }, k);
  }
  // h_i = sum_jk (dM_ij/dq_k - 1/2 dM_jk/dq_i) w_j w_k
  Eigen::VectorXd h = Eigen::VectorXd::Zero(size);
  for (Eigen::Index i = 0; i < size; ++i)
    for (Eigen::Index k = 0; k < size; ++k) h(i) += (dM[static_cast<std::size_t>(k)].row(i).dot(w)) * w(k);
  for (Eigen::Index i = 0; i < size; ++i) h(i) -= 0.5 * w.dot(dM[static_cast<std::size_t>(i)] * w);
  EXPECT_LT((t.velocity - h).cwiseAbs().maxCoeff(), 1e-5 * h.cwiseAbs().maxCoeff()) << t.velocity.transpose()
                                                                                       << "\n" << h.transpose();
  EXPECT_LT((t.gravity - g).cwiseAbs().maxCoeff(), 1e-6 * g.cwiseAbs().maxCoeff()) << t.gravity.transpose() << "\n" << g.transpose();
  EXPECT_NEAR(t.gravityEnergy, lagrangian.gravityEnergy(q), 1e-9);
}

TEST(TwoLinkArm, CoupledRigidBlockEqualsTheSeedRigidInertiaWhenUndeformed) {
  const TwoLinkParameters p = testArm();
  const TwoLinkArm arm(p);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(arm.coordinateCount());
  q.head<2>() << 0.3, 1.2;
  const CoupledTerms t = arm.coupledTerms(q, Eigen::VectorXd::Zero(q.size()));
  const RigidTerms rigid = rigidTerms(p, q.head<2>(), Eigen::Vector2d::Zero());
  EXPECT_LT((t.mass.topLeftCorner<2, 2>() - rigid.inertia).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((t.gravity.head<2>() - rigid.gravity).cwiseAbs().maxCoeff(), 1e-12);
}

double conservedEnergyDrift(Formulation formulation, double* scale, TwoLinkParameters p) {
  p.formulation = formulation;
  p.link1.dampingCoefficient = p.link2.dampingCoefficient = 0.0;
  const TwoLinkArm arm(p);
  TwoLinkCvodeStepper stepper(arm, CvodeOptions{1e-10, 1e-12, 500000, 5});
  Eigen::VectorXd state = arm.equilibriumState(Eigen::Vector2d(0.3, -0.5));
  state(2) += 0.01;  // a plucked link 1
  const Eigen::Index size = arm.coordinateCount();
  // The decoupled arm's conserved energy is that of its rigid part (its modes are driven by it).
  auto energy = [&](const Eigen::VectorXd& x) {
    if (formulation == Formulation::Coupled) return arm.totalEnergy(x);
    const Eigen::Vector2d th = x.head<2>(), w = x.segment(size, 2);
    const RigidInertia r = rigidInertia(p);
    return 0.5 * w.dot(rigidTerms(p, th, w).inertia * w) +
           p.gravity * (r.gravity1 * std::sin(th(0)) + r.gravity2 * std::sin(th(0) + th(1)));
  };
  const double start = energy(state);
  double drift = 0.0, kinetic = 0.0;
  for (int k = 0; k < 20; ++k) {
    stepper.advance(state, Eigen::Vector2d::Zero(), 0.05);  // unforced: the arm falls and swings
    drift = std::max(drift, std::abs(energy(state) - start));
    kinetic = std::max(kinetic, arm.observe(state).kineticEnergy);
  }
  *scale = kinetic;
  return drift;
}

TEST(TwoLinkArm, UnforcedUndampedCoupledArmConservesEnergyToTheIntegratorTolerance) {
  for (const TwoLinkParameters& p : {TwoLinkParameters{}, aluminiumStripArm()}) {  // both shipped sets
    double scale = 0.0;
    const double drift = conservedEnergyDrift(Formulation::Coupled, &scale, p);
    EXPECT_GT(scale, 0.1);  // it did swing
    EXPECT_LT(drift, 1e-6 * scale) << drift << " J of " << scale << " J";
  }
}

TEST(TwoLinkArm, UnforcedDecoupledRigidMotionConservesEnergyToTheIntegratorTolerance) {
  for (const TwoLinkParameters& p : {TwoLinkParameters{}, aluminiumStripArm()}) {  // both shipped sets
    double scale = 0.0;
    const double drift = conservedEnergyDrift(Formulation::Decoupled, &scale, p);
    EXPECT_GT(scale, 0.1);
    EXPECT_LT(drift, 1e-6 * scale) << drift << " J of " << scale << " J";
  }
}

TEST(TwoLinkArm, EquilibriumIsAtRestUnderItsHoldingTorque) {
  for (Formulation f : {Formulation::Coupled, Formulation::Decoupled}) {
    for (TwoLinkParameters p : {TwoLinkParameters{}, aluminiumStripArm()}) {  // both shipped sets
      p.formulation = f;
      const TwoLinkArm arm(p);
      const Eigen::Vector2d theta(0.5, -0.5);
      const Eigen::VectorXd x = arm.equilibriumState(theta);
      Eigen::VectorXd xDot(x.size());
      arm.derivative(x, arm.holdingTorque(theta), xDot);
      EXPECT_LT(xDot.cwiseAbs().maxCoeff(), 1e-9) << toString(f);
    }
  }
}

TEST(TwoLinkArm, TheEndEffectorOfTheUndeformedArmIsTheRigidForwardKinematics) {
  TwoLinkParameters p;
  const TwoLinkArm arm(p);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(arm.stateSize());
  x.head<2>() << std::numbers::pi / 6, -std::numbers::pi / 3;
  const Observation o = arm.observe(x);
  EXPECT_NEAR(o.endEffector(0), 0.5 * std::cos(std::numbers::pi / 6) + 0.5 * std::cos(-std::numbers::pi / 6), 1e-15);
  EXPECT_NEAR(o.endEffector(1), 0.5 * std::sin(std::numbers::pi / 6) + 0.5 * std::sin(-std::numbers::pi / 6), 1e-15);
}

}  // namespace
}  // namespace flexarm::model::two_link
