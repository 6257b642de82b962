// The plant FMU's default integrator against CVODE at rtol 1e-12 over the seed's manoeuvre (the
// accuracy target of the two-link arm: joint angles within 1e-7 rad, tip deflections within 1e-9 m),
// and the properties an FMU state relies on.
#include "model/two_link/exponential_stepper.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/error.hpp"
#include "model/two_link/manoeuvre.hpp"
#include "model/two_link/stepper.hpp"

namespace flexarm::model::two_link {
namespace {

struct Gaps {
  double angle = 0.0, tip = 0.0;
};

Gaps largestGaps(const ManoeuvreTrace& a, const ManoeuvreTrace& b) {
  Gaps g;
  for (std::size_t k = 0; k < std::min(a.time.size(), b.time.size()); ++k) {
    g.angle = std::max(g.angle, (a.theta[k] - b.theta[k]).cwiseAbs().maxCoeff());
    g.tip = std::max(g.tip, (a.tipDeflection[k] - b.tipDeflection[k]).cwiseAbs().maxCoeff());
  }
  return g;
}

ManoeuvreOptions manoeuvre(TwoLinkSolver solver, double relativeTolerance, double absoluteTolerance) {
  ManoeuvreOptions o;  // the seed's +30 / -30 deg in 1.18 s, 3 s at 1 ms
  o.solver = solver;
  o.cvode = CvodeOptions{relativeTolerance, absoluteTolerance, 5000000, 5};
  return o;
}

ManoeuvreTrace reference(const TwoLinkParameters& p) {
  return runManoeuvre(p, manoeuvre(TwoLinkSolver::Cvode, 1e-12, 1e-14));
}

// The arms these figures were measured on: the aluminium strip and the point-mass fit to seed 002's
// poles, both on eq 42's point-mass modes (the default arm since, TwoLinkParameters{}, is the
// rigid-body-tip fit of docs/two_link.md).
TwoLinkParameters pointMassStrip() {
  TwoLinkParameters p = aluminiumStripArm();
  p.tipLoad = TipLoad::PointMass;
  return p;
}

TEST(TwoLinkExponentialStepper, FollowsTheSeedsManoeuvreWithinTheTargetsOfAReferenceAtRtol1e12) {
  const TwoLinkParameters p = pointMassStrip();
  const ManoeuvreTrace ref = reference(p);
  const Gaps exponential = largestGaps(runManoeuvre(p, manoeuvre(TwoLinkSolver::Exponential, 1e-8, 1e-10)), ref);
  EXPECT_LT(exponential.angle, 1e-7);
  EXPECT_LT(exponential.tip, 1e-9);
  // The substep falls as sqrt(rtol) and the error as its square: 1e-10 takes 10 substeps.
  const Gaps tight = largestGaps(runManoeuvre(p, manoeuvre(TwoLinkSolver::Exponential, 1e-10, 1e-12)), ref);
  EXPECT_LT(tight.angle, exponential.angle / 30.0);
  EXPECT_LT(tight.tip, exponential.tip / 30.0);
  // The reference itself: CVODE at rtol 1e-11 agrees with it far below the gaps above.
  const Gaps cvode = largestGaps(runManoeuvre(p, manoeuvre(TwoLinkSolver::Cvode, 1e-11, 1e-13)), ref);
  EXPECT_LT(cvode.angle, 1e-9);
  EXPECT_LT(cvode.tip, 1e-11);
}

TEST(TwoLinkExponentialStepper, OnTheArmFittedToTheSeedsPolesIsAtLeastAsAccurateAsCvodeAtItsDefaultTolerance) {
  // The strips with each link's stiffness and damping fitted to seed 002's open-loop poles (section
  // 4.2.1; E = 14.415 and 3.0592 GPa, c = 2.0852 and 0.76466 kg/s): first modes near 1.6 Hz.
  TwoLinkParameters p = pointMassStrip();
  p.link1.youngsModulus = 14.415e9;
  p.link2.youngsModulus = 3.0592e9;
  p.link1.dampingCoefficient = 2.0852;
  p.link2.dampingCoefficient = 0.76466;
  const ManoeuvreTrace ref = reference(p);
  const Gaps exponential = largestGaps(runManoeuvre(p, manoeuvre(TwoLinkSolver::Exponential, 1e-8, 1e-10)), ref);
  const Gaps cvode = largestGaps(runManoeuvre(p, manoeuvre(TwoLinkSolver::Cvode, 1e-8, 1e-10)), ref);
  EXPECT_LT(exponential.angle, cvode.angle);
  EXPECT_LT(exponential.tip, cvode.tip);
}

TEST(TwoLinkExponentialStepper, StepsWhereTheStaticDeflectionsFixedPointDoesNotConverge) {
  // The seed-fitted arm under 0.6 kg: at (0, -0.3) rad TwoLinkArm::equilibriumState finds no rest,
  // so the stepper linearises about the first-order sag there; it still follows CVODE through the
  // 0.2 s fall from that pose (to a few millionths of the angles it moves through).
  TwoLinkParameters p = pointMassStrip();
  p.link1.youngsModulus = 14.415e9;
  p.link2.youngsModulus = 3.0592e9;
  p.link1.dampingCoefficient = 2.0852;
  p.link2.dampingCoefficient = 0.76466;
  p.payloadMass = 0.6;
  const TwoLinkArm arm(p);
  EXPECT_THROW(arm.equilibriumState(Eigen::Vector2d(0.0, -0.3)), Error);
  Eigen::VectorXd x = arm.equilibriumState(Eigen::Vector2d::Zero());
  x(1) = -0.3;
  Eigen::VectorXd y = x;
  TwoLinkExponentialStepper exponential(arm);
  const auto cvode = makeTwoLinkStepper(TwoLinkSolver::Cvode, arm, CvodeOptions{1e-11, 1e-13, 5000000, 5});
  const Eigen::Vector2d torque = arm.holdingTorque(Eigen::Vector2d::Zero());
  for (int k = 0; k < 200; ++k) {
    exponential.advance(x, torque, 1e-3);
    cvode->advance(y, torque, 1e-3);
  }
  EXPECT_LT((x.head<2>() - y.head<2>()).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_GT(std::abs(x(1) + 0.3), 1e-3);  // it did fall
}

TEST(TwoLinkExponentialStepper, HeldByItsHoldingTorquesTheArmStaysAtRest) {
  const TwoLinkArm arm{TwoLinkParameters{}};
  const Eigen::Vector2d pose(0.43, -0.61);  // off the grid of linearisation poses
  Eigen::VectorXd x = arm.equilibriumState(pose);
  const Eigen::VectorXd rest = x;
  TwoLinkExponentialStepper stepper(arm);
  for (int k = 0; k < 500; ++k) stepper.advance(x, arm.holdingTorque(pose), 1e-3);
  EXPECT_LT((x - rest).cwiseAbs().maxCoeff(), 1e-10);
}

TEST(TwoLinkExponentialStepper, AStepDependsOnlyOnStateTorquesAndStepSize) {
  // A fresh stepper (no phi functions computed yet) continues a run bit for bit: what an FMU state
  // restored into another instance relies on.
  const TwoLinkArm arm{TwoLinkParameters{}};
  TwoLinkExponentialStepper first(arm), second(arm);
  Eigen::VectorXd x = arm.equilibriumState(Eigen::Vector2d::Zero());
  const Eigen::Vector2d holding = arm.holdingTorque(Eigen::Vector2d::Zero());
  auto torque = [&](int k) -> Eigen::Vector2d { return holding + Eigen::Vector2d(k < 200 ? 1.5 : -1.0, 0.3); };
  for (int k = 0; k < 300; ++k) first.advance(x, torque(k), 1e-3);
  Eigen::VectorXd y = x;
  for (int k = 300; k < 600; ++k) {
    first.advance(x, torque(k), 1e-3);
    second.advance(y, torque(k), 1e-3);
    ASSERT_EQ(x, y) << k;
  }
  EXPECT_GT(std::abs(x(0)), 0.05);  // the arm did move across grid poses
  EXPECT_GT(first.linearisationCount(), 1);
}

TEST(TwoLinkExponentialStepper, ALongStepIsCutIntoSubstepsOfAtMostTheInternalStep) {
  const TwoLinkArm arm{TwoLinkParameters{}};
  TwoLinkExponentialStepper stepper(arm);
  Eigen::VectorXd x = arm.equilibriumState(Eigen::Vector2d::Zero());
  stepper.advance(x, Eigen::Vector2d::Zero(), 1e-3);
  EXPECT_EQ(stepper.lastSubstepCount(), 1);
  stepper.advance(x, Eigen::Vector2d::Zero(), 0.0105);
  EXPECT_EQ(stepper.lastSubstepCount(), 11);
}

TEST(TwoLinkExponentialStepper, BadArgumentsAreRefusedAndLeaveTheStateAsItWas) {
  const TwoLinkArm arm{TwoLinkParameters{}};
  TwoLinkExponentialStepper stepper(arm);
  Eigen::VectorXd x = arm.equilibriumState(Eigen::Vector2d::Zero());
  const Eigen::VectorXd before = x;
  EXPECT_THROW(stepper.advance(x, Eigen::Vector2d::Zero(), 0.0), Error);
  EXPECT_THROW(stepper.advance(x, Eigen::Vector2d(std::nan(""), 0.0), 1e-3), Error);
  Eigen::VectorXd wrong(3);
  EXPECT_THROW(stepper.advance(wrong, Eigen::Vector2d::Zero(), 1e-3), Error);
  EXPECT_EQ(x, before);
  ExponentialOptions o;
  o.poseGrid = 0.0;
  EXPECT_THROW(TwoLinkExponentialStepper(arm, o), Error);
}

}  // namespace
}  // namespace flexarm::model::two_link
