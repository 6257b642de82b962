#include "controllers/two_link_computed_torque.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <vector>

#include "model/two_link/cvode_stepper.hpp"
#include "model/two_link/rigid_dynamics.hpp"

namespace flexarm::control {
namespace {

namespace tl = model::two_link;

TEST(TwoLinkComputedTorque, AJointMoveTurnsByItsAngleAndStops) {
  const JointMove m = JointMove::plan(0.1, -0.5, 2.0, 0.5);
  // Trapezoidal integration of the acceleration, independent of the closed-form position.
  double v = 0.0, x = 0.0, previousA = m.acceleration(0.0);
  const double h = 1e-5;
  for (double t = h; t < 3.0; t += h) {
    const double a = m.acceleration(t);
    const double vNext = v + 0.5 * h * (a + previousA);
    x += 0.5 * h * (v + vNext);
    v = vNext;
    previousA = a;
  }
  EXPECT_NEAR(x, -0.5, 1e-4);
  EXPECT_NEAR(v, 0.0, 1e-4);
  EXPECT_NEAR(m.position(5.0), -0.5, 1e-15);
  EXPECT_NEAR(m.accelerationDuration * 2.0, m.brakingDuration * 0.5, 1e-12);  // a T_a = b T_b
}

// The residual tip vibration of a link's undamped modes under the design's base acceleration, by RK4
// on q'' + w^2 q = -(sigma alpha'' + P a + rho beta'') / m, alpha'' the base's angular acceleration, a =
// l1 theta1'' its acceleration across link 2 and beta'' = theta2'' the turn of the body beyond link 1's
// tip (the design's closed form is not used).
double simulatedResidual(const tl::TwoLinkArm& arm, const TwoLinkComputedTorqueDesign& d, int link) {
  const tl::LinkModes& modes = arm.modes(link);
  const int n = modes.count;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(n), v = Eigen::VectorXd::Zero(n);
  auto base = [&](double t) {
    const Eigen::Vector2d a = d.desiredAcceleration(t);
    return link == 1 ? a(0) : a(0) + a(1);
  };
  auto across = [&](double t) { return link == 1 ? 0.0 : arm.parameters().link1.length * d.desiredAcceleration(t)(0); };
  auto beyond = [&](double t) { return link == 1 ? d.desiredAcceleration(t)(1) : 0.0; };
  const double h = 2e-5, end = d.moves[0].start + std::max(d.moves[0].duration(), d.moves[1].duration());
  double t = 0.0;
  auto accel = [&](double time, const Eigen::VectorXd& x) {
    Eigen::VectorXd a(n);
    for (int i = 0; i < n; ++i)
      a(i) = -modes.frequency(i) * modes.frequency(i) * x(i) -
             (modes.rotationCoupling(i) * base(time) + modes.translationCoupling(i) * across(time) +
              modes.tipRotationCoupling(i) * beyond(time)) /
                 modes.modalMass(i);
    return a;
  };
  while (t < end + 0.5) {
    // RK4 with the acceleration sampled inside the step (the jumps fall between steps only
    // approximately; h is small against the periods).
    const Eigen::VectorXd k1v = accel(t, q), k1q = v;
    const Eigen::VectorXd k2v = accel(t + h / 2, q + h / 2 * k1q), k2q = v + h / 2 * k1v;
    const Eigen::VectorXd k3v = accel(t + h / 2, q + h / 2 * k2q), k3q = v + h / 2 * k2v;
    const Eigen::VectorXd k4v = accel(t + h, q + h * k3q), k4q = v + h * k3v;
    q += h / 6 * (k1q + 2 * k2q + 2 * k3q + k4q);
    v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    t += h;
  }
  // Each mode's amplitude from its energy after the move, summed as the design bound does.
  double amplitude = 0.0;
  for (int i = 0; i < n; ++i) amplitude += std::hypot(q(i), v(i) / modes.frequency(i));
  return amplitude;
}

TEST(TwoLinkComputedTorque, BoundedBrakingKeepsEachLinksResidualVibrationUnderItsBound) {
  // Both shipped sets; docs/two_link.md quotes the aluminium-strip arm's figures (printed first).
  for (const tl::TwoLinkParameters& p : {tl::aluminiumStripArm(), tl::TwoLinkParameters{}}) {
    const tl::TwoLinkArm arm{p};
    TwoLinkComputedTorqueSpecification spec;
    spec.move << 0.5, 0.5;             // both joints the same way: link 2's base turns by 1 rad
    spec.uncontrolledDuration = 0.6;
    // Tight enough to bind on either arm: 70 % of link 1's uncontrolled residual on link 1, in 0.6 s,
    // where the symmetric move's braking does not already cancel what its acceleration excites. Link
    // 2 is left free: its base is carried by link 1's tip (l1 theta1''), which braking joint 2 does not
    // reach.
    spec.boundBraking = false;
    const double unbounded = designTwoLinkComputedTorque(arm, spec).residualAmplitude(0);
    spec.boundBraking = true;
    spec.vibrationBound << 0.7 * unbounded, 1.0;
    const TwoLinkComputedTorqueDesign d = designTwoLinkComputedTorque(arm, spec);
    for (int link = 1; link <= 2; ++link) {
      const double simulated = simulatedResidual(arm, d, link);
      EXPECT_LE(d.residualAmplitude(link - 1), spec.vibrationBound(link - 1));
      EXPECT_NEAR(simulated, d.residualAmplitude(link - 1), 0.02 * spec.vibrationBound(link - 1)) << link;
    }
    spec.boundBraking = false;
    const TwoLinkComputedTorqueDesign free = designTwoLinkComputedTorque(arm, spec);
    std::cout << "free residual " << free.residualAmplitude.transpose() * 1e3 << " mm in " << free.moves[0].duration()
              << " s; bounded " << d.residualAmplitude.transpose() * 1e3 << " mm in " << d.moves[0].duration() << ", "
              << d.moves[1].duration() << " s\n";
    EXPECT_NEAR(free.moves[0].duration(), 0.6, 1e-12);
    EXPECT_GT(free.residualAmplitude(0), spec.vibrationBound(0));  // the bound binds
    EXPECT_GT(d.moves[0].duration(), free.moves[0].duration());
    EXPECT_LT(d.moves[0].brakingMagnitude, free.moves[0].brakingMagnitude);
    EXPECT_EQ(d.moves[0].accelerationMagnitude, free.moves[0].accelerationMagnitude);  // acceleration intact
  }
}

TEST(TwoLinkComputedTorque, SeedManoeuvreRotationTimesAreReported) {
  // Seed 4.2.2: 30 deg in 1.18 s uncontrolled; bounds 24 mm and 8 mm. Printed for docs/two_link.md, on
  // the aluminium-strip arm (the fitted arm's: tests/master/two_link_scenarios_test.cpp).
  const tl::TwoLinkArm arm{tl::aluminiumStripArm()};
  TwoLinkComputedTorqueSpecification spec;
  const TwoLinkComputedTorqueDesign d = designTwoLinkComputedTorque(arm, spec);
  spec.boundBraking = false;
  const TwoLinkComputedTorqueDesign free = designTwoLinkComputedTorque(arm, spec);
  std::cout << "uncontrolled: " << free.moves[0].duration() << " s, " << free.moves[1].duration()
            << " s, residual " << free.residualAmplitude.transpose() * 1e3 << " mm\n"
            << "computed torque (24 / 8 mm): " << d.moves[0].duration() << " s, " << d.moves[1].duration()
            << " s, residual " << d.residualAmplitude.transpose() * 1e3 << " mm\n";
  EXPECT_LE(d.residualAmplitude(0), 24e-3);
  EXPECT_LE(d.residualAmplitude(1), 8e-3);
}

TEST(TwoLinkComputedTorque, TheDecoupledArmUnderTheTorqueReachesItsTargets) {
  // Eq 60 is the exact inverse of the decoupled arm's rigid motion: open loop, it arrives. RK4 on
  // the arm's own derivative with the torque of every stage; checked at the end of the move (the
  // arm held against gravity is open-loop unstable, so no longer).
  tl::TwoLinkParameters p = tl::aluminiumStripArm();
  p.formulation = tl::Formulation::Decoupled;
  const tl::TwoLinkArm arm(p);
  TwoLinkComputedTorqueSpecification spec;
  spec.move << 0.5, 0.5;
  spec.uncontrolledDuration = 0.6;
  spec.boundBraking = false;
  const double unbounded = designTwoLinkComputedTorque(arm, spec).residualAmplitude(0);
  spec.boundBraking = true;
  spec.vibrationBound << 0.7 * unbounded, 1.0;  // binds on link 1 and can be met (the test above)
  const TwoLinkComputedTorqueDesign d = designTwoLinkComputedTorque(arm, spec);
  ASSERT_GT(d.moves[0].duration(), 0.6);  // the braking is bounded
  const double end = spec.moveStart + std::max(d.moves[0].duration(), d.moves[1].duration());
  Eigen::VectorXd x = arm.equilibriumState(spec.start);
  const double h = 1e-4;
  const auto n = x.size();
  auto f = [&](double t, const Eigen::VectorXd& state) {
    Eigen::VectorXd dx(n);
    arm.derivative(state, d.torque(p, t), dx);
    return dx;
  };
  // Steps end on the switching times, where the desired acceleration jumps.
  std::vector<double> breaks = {0.0, end};
  for (const JointMove& m : d.moves)
    for (double b : {m.start, m.start + m.accelerationDuration, m.start + m.duration()}) breaks.push_back(b);
  std::sort(breaks.begin(), breaks.end());
  for (std::size_t s = 0; s + 1 < breaks.size(); ++s) {
    const double span = breaks[s + 1] - breaks[s];
    if (span <= 0.0) continue;
    const long steps = std::max(1L, static_cast<long>(std::ceil(span / h)));
    const double step = span / static_cast<double>(steps);
    for (long k = 0; k < steps; ++k) {
      const double t = breaks[s] + static_cast<double>(k) * step;
      // The last stage just inside the segment, so that it sees this segment's acceleration.
      const Eigen::VectorXd k1 = f(t, x), k2 = f(t + step / 2, x + step / 2 * k1),
                            k3 = f(t + step / 2, x + step / 2 * k2), k4 = f(t + step * (1 - 1e-9), x + step * k3);
      x += step / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
  }
  EXPECT_NEAR(x(0), spec.start(0) + spec.move(0), 1e-4);
  EXPECT_NEAR(x(1), spec.start(1) + spec.move(1), 1e-4);
  EXPECT_NEAR(x(arm.coordinateCount()), 0.0, 1e-3);  // at rest
}

}  // namespace
}  // namespace flexarm::control
