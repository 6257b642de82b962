// Why the per-link LQR of the two-link scenarios does not damp (docs/two_link.md "The seed's results"):
// its torque acts through a joint that the scenarios' PD also holds, so at the first modes the base
// acceleration per unit torque is neither the design's 1/I_j nor in phase with it
// (controllers/two_link_joint_servo.hpp); and even fed with the plant's own modal states, on the
// decoupled arm it was designed for, it leaves more residual vibration than the feed-forward alone.
// And the PD cannot go: without it the target pose diverges under gravity.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>

#include "common/error.hpp"
#include "controllers/two_link_joint_servo.hpp"
#include "controllers/two_link_seed_comparison.hpp"
#include "controllers/two_link_subsystem.hpp"
#include "model/two_link/arm.hpp"
#include "model/two_link/rigid_dynamics.hpp"

namespace flexarm::control {
namespace {

namespace tl = model::two_link;

const Eigen::Vector2d kScenarioP(30.0, 4.0), kScenarioD(3.0, 0.4);  // tools/scenarios/two_link_*.ssd

tl::TwoLinkParameters decoupledFittedArm() {
  tl::TwoLinkParameters p;
  p.formulation = tl::Formulation::Decoupled;  // its rigid motion is eq 33, untouched by the modes
  return p;
}

// The rigid arm held by the PD at rest on the horizontal, plus a small torque eps sin(omega t) at
// joint `link`, integrated by RK4; the base acceleration's sine and cosine parts over whole periods
// after the transient give alpha''/tau as (a + i b) / eps for alpha'' = a sin + b cos.
std::complex<double> simulatedBaseAcceleration(const tl::TwoLinkArm& arm, int link, double omega) {
  const double eps = 1e-3, period = 2 * std::numbers::pi / omega;
  const int perPeriod = 2000, settle = 200, measure = 20;
  const double h = period / perPeriod;
  const Eigen::Index n = arm.coordinateCount();
  const Eigen::Vector2d hold = arm.holdingTorque(Eigen::Vector2d::Zero());
  auto torque = [&](const Eigen::VectorXd& x, double t) {
    Eigen::Vector2d tau = hold - kScenarioP.cwiseProduct(x.head<2>()) - kScenarioD.cwiseProduct(x.segment<2>(n));
    tau(link - 1) += eps * std::sin(omega * t);
    return tau;
  };
  auto f = [&](const Eigen::VectorXd& x, double t) {
    Eigen::VectorXd dx(x.size());
    arm.derivative(x, torque(x, t), dx);
    return dx;
  };
  Eigen::VectorXd x = arm.equilibriumState(Eigen::Vector2d::Zero());
  double t = 0.0, a = 0.0, b = 0.0;
  for (int k = 0; k < (settle + measure) * perPeriod; ++k) {
    if (k >= settle * perPeriod) {
      const Eigen::VectorXd dx = f(x, t);
      const double acc = link == 1 ? dx(n) : dx(n) + dx(n + 1);
      a += acc * std::sin(omega * t) * h;
      b += acc * std::cos(omega * t) * h;
    }
    const Eigen::VectorXd k1 = f(x, t), k2 = f(x + h / 2 * k1, t + h / 2), k3 = f(x + h / 2 * k2, t + h / 2),
                          k4 = f(x + h * k3, t + h);
    x += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    t += h;
  }
  const double scale = 2.0 / (measure * period) / eps;
  return {a * scale, b * scale};
}

TEST(TwoLinkLqrServo, TheClosedFormEqualsASimulatedSinusoidalTorqueAtEachLinksFirstMode) {
  const tl::TwoLinkArm arm{decoupledFittedArm()};
  for (int link = 1; link <= 2; ++link) {
    const double omega = arm.modes(link).frequency(0);
    const std::complex<double> closed = jointServoBaseAcceleration(arm.parameters(), link, omega, kScenarioP, kScenarioD);
    const std::complex<double> simulated = simulatedBaseAcceleration(arm, link, omega);
    const double design = 1.0 / flexibleSubsystem(arm, link).jointInertia;
    std::printf("link %d at %.3f rad/s: alpha''/tau = %.3f at %+.1f deg (simulated %.3f at %+.1f deg); design 1/I = %.3f\n",
                link, omega, std::abs(closed), std::arg(closed) * 180 / std::numbers::pi, std::abs(simulated),
                std::arg(simulated) * 180 / std::numbers::pi, design);
    EXPECT_LT(std::abs(simulated - closed), 2e-3 * std::abs(closed)) << "link " << link;
    // The figures docs/two_link.md prints: far from 1/I_j at phase 0.
    EXPECT_NEAR(std::abs(closed), link == 1 ? 1.862 : 13.645, 5e-4) << "link " << link;
    EXPECT_NEAR(std::arg(closed) * 180 / std::numbers::pi, link == 1 ? 87.7 : 70.3, 0.05) << "link " << link;
    EXPECT_NEAR(design, link == 1 ? 2.708 : 20.833, 5e-4) << "link " << link;
  }
}

TEST(TwoLinkLqrServo, TheJointsUnderThePdHaveModesThatBracketTheLinksFirstModes) {
  // det(K_p - omega^2 D(0)) = 0; docs/two_link.md prints 6.85 and 18.18 rad/s.
  const tl::TwoLinkArm arm{decoupledFittedArm()};
  const Eigen::Matrix2d d = tl::rigidTerms(arm.parameters(), Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()).inertia;
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix2d> modes(kScenarioP.asDiagonal().toDenseMatrix(), d);
  const double low = std::sqrt(modes.eigenvalues()(0)), high = std::sqrt(modes.eigenvalues()(1));
  std::printf("joint servo modes: %.4f and %.4f rad/s\n", low, high);
  EXPECT_NEAR(low, 6.854, 5e-4);
  EXPECT_NEAR(high, 18.184, 5e-4);
  for (int link = 1; link <= 2; ++link) {
    EXPECT_LT(low, arm.modes(link).frequency(0));
    EXPECT_GT(high, arm.modes(link).frequency(0));
  }
}

TEST(TwoLinkLqrServo, WithoutThePdAndOnOneJointItIsOneOverTheJointsEffectiveInertia) {
  // K = 0, link 1: alpha1'' = (D^-1)_11 tau1 = D22 / det D, real; written out from D (eq 31).
  const tl::TwoLinkParameters p = decoupledFittedArm();
  const std::complex<double> g = jointServoBaseAcceleration(p, 1, 7.0, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero());
  const tl::TwoLinkArm arm{p};
  const double i2 = flexibleSubsystem(arm, 2).jointInertia, i1 = flexibleSubsystem(arm, 1).jointInertia;
  const double b = p.link1.length * (p.link2.mass() / 2 + p.payloadMass) * p.link2.length;  // D12 - D22 at theta2 = 0
  const double d12 = i2 + b;
  EXPECT_NEAR(g.real(), i2 / (i1 * i2 - d12 * d12), 1e-12 * std::abs(g));
  EXPECT_NEAR(g.imag(), 0.0, 1e-12 * std::abs(g));
  EXPECT_THROW(jointServoBaseAcceleration(p, 3, 7.0, kScenarioP, kScenarioD), Error);
  EXPECT_THROW(jointServoBaseAcceleration(p, 1, -1.0, kScenarioP, kScenarioD), Error);
}

TEST(TwoLinkLqrServo, OnTheDecoupledArmWithItsOwnModalStatesTheLqrStillRaisesTheResidual) {
  // Not the observer: the seed's per-link LQR on the plant's true modal coordinates.
  const tl::TwoLinkParameters plant = decoupledFittedArm();
  TwoLinkSeedLoopOptions options = seedLoopOptions();
  options.controller = TwoLinkSeedController::OpenLoop;
  const TwoLinkSeedTrace open = runTwoLinkSeedLoop(plant, tl::TwoLinkParameters{}, options);
  options.controller = TwoLinkSeedController::Lqr;
  options.lqrOnPlantModes = true;
  const TwoLinkSeedTrace lqr = runTwoLinkSeedLoop(plant, tl::TwoLinkParameters{}, options);
  const double printed[2][2] = {{0.798e-3, 1.500e-3}, {1.417e-3, 4.267e-3}};  // docs/two_link.md
  for (int link = 0; link < 2; ++link) {
    const double r0 = residualTipAmplitude(open, link, 1.5), r1 = residualTipAmplitude(lqr, link, 1.5);
    std::printf("decoupled arm, link %d residual from 1.5 s: open loop %.3f mm, LQR on its modal states %.3f mm\n",
                link + 1, r0 * 1e3, r1 * 1e3);
    EXPECT_GT(r1, r0) << "link " << link + 1;
    EXPECT_NEAR(r0, printed[0][link], 5e-7) << "link " << link + 1;
    EXPECT_NEAR(r1, printed[1][link], 5e-7) << "link " << link + 1;
  }
  options.lqrOnPlantModes = true;
  EXPECT_THROW(runTwoLinkSeedLoop(tl::TwoLinkParameters{}, tl::TwoLinkParameters{}, options), Error);  // coupled
}

TEST(TwoLinkLqrServo, InTheUnitsOfTheSeedsPrintedGainsTheLqrScenarioDoesWorse) {
  // mu = 2000 /m^2 puts link 1's gains near the seed's printed K_11 (eq 96; K_2 is then 6 times K_12);
  // the shipped scenario's loop (coupled plant, joint PD) with it leaves more vibration, not less.
  TwoLinkSeedLoopOptions options = seedLoopOptions();
  options.weights.tipDeflection = 2000.0;
  options.controller = TwoLinkSeedController::Lqr;
  const TwoLinkSeedTrace lqr = runTwoLinkSeedLoop(tl::TwoLinkParameters{}, tl::TwoLinkParameters{}, options);
  std::printf("mu = 2000 /m^2: K_1 = [%.3g %.3g ...], K_2 = [%.3g %.3g ...], residuals %.3f / %.3f mm, final %.2f / %.2f deg\n",
              lqr.lqr[0].gain(0), lqr.lqr[0].gain(1), lqr.lqr[1].gain(0), lqr.lqr[1].gain(1),
              residualTipAmplitude(lqr, 0, 1.5) * 1e3, residualTipAmplitude(lqr, 1, 1.5) * 1e3,
              lqr.theta.back()(0) * 180 / std::numbers::pi, lqr.theta.back()(1) * 180 / std::numbers::pi);
  EXPECT_NEAR(lqr.lqr[0].gain(0), -7.41, 0.005);
  EXPECT_NEAR(lqr.lqr[1].gain(0), -29.3, 0.05);
  EXPECT_NEAR(residualTipAmplitude(lqr, 0, 1.5), 2.715e-3, 5e-7);
  EXPECT_NEAR(residualTipAmplitude(lqr, 1, 1.5), 12.236e-3, 5e-7);
  EXPECT_NEAR(lqr.theta.back()(1) * 180 / std::numbers::pi, -26.05, 0.005);
  options.weights.tipDeflection = seedLqrWeights().tipDeflection;
  const TwoLinkSeedTrace shipped = runTwoLinkSeedLoop(tl::TwoLinkParameters{}, tl::TwoLinkParameters{}, options);
  for (int link = 0; link < 2; ++link)
    EXPECT_GT(residualTipAmplitude(lqr, link, 1.5), residualTipAmplitude(shipped, link, 1.5)) << "link " << link + 1;
}

TEST(TwoLinkLqrServo, WithoutThePdTheTargetPoseDivergesAtTheRateGravityGivesIt) {
  // Seed 002's eq 100 drives the rigid motion with the torque alone. Above the horizontal a held
  // torque cannot keep the arm there: linearised at (30, -30) deg, D theta'' = -dc/dtheta theta with
  // dc/dtheta (eq 32's c) by central differences, the fastest root of det(lambda^2 D + dc/dtheta) = 0.
  const tl::TwoLinkParameters p = decoupledFittedArm();
  const Eigen::Vector2d target(30.0 * std::numbers::pi / 180, -30.0 * std::numbers::pi / 180);
  const Eigen::Matrix2d d = tl::rigidTerms(p, target, Eigen::Vector2d::Zero()).inertia;
  Eigen::Matrix2d stiffness;
  for (int j = 0; j < 2; ++j) {
    const Eigen::Vector2d e = 1e-6 * Eigen::Vector2d::Unit(j);
    stiffness.col(j) = (tl::rigidTerms(p, target + e, Eigen::Vector2d::Zero()).gravity -
                        tl::rigidTerms(p, target - e, Eigen::Vector2d::Zero()).gravity) / 2e-6;
  }
  const Eigen::VectorXcd roots = (-d.inverse() * stiffness).eigenvalues();  // lambda^2
  const double rate = std::sqrt(std::max(roots(0).real(), roots(1).real()));
  // The decoupled arm under the feed-forward alone (its rigid model is eq 33 exactly): the joints
  // leave the target by the held torque's O(h) error, which then grows at that rate.
  TwoLinkSeedLoopOptions options = seedLoopOptions();
  options.controller = TwoLinkSeedController::OpenLoop;
  options.proportionalGain.setZero();
  options.derivativeGain.setZero();
  options.step = 1e-4;
  const TwoLinkSeedTrace run = runTwoLinkSeedLoop(p, tl::TwoLinkParameters{}, options);
  auto offTarget = [&](double t) {
    const auto k = static_cast<std::size_t>(std::llround(t / options.step));
    return (run.theta[k] - target).norm();
  };
  const double measured = std::log(offTarget(2.5) / offTarget(2.0)) / 0.5;
  std::printf("the target pose diverges at %.3f /s (e-folding %.3f s); the arm without the PD: %.3f /s, "
              "%.4f deg off at 2 s, %.3f deg at 3 s\n",
              rate, 1.0 / rate, measured, offTarget(2.0) * 180 / std::numbers::pi,
              offTarget(3.0) * 180 / std::numbers::pi);
  EXPECT_NEAR(rate, 3.40, 0.005);  // docs/two_link.md
  EXPECT_NEAR(measured, rate, 0.03 * rate);
}

}  // namespace
}  // namespace flexarm::control
