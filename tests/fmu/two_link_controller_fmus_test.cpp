// The packaged TwoLinkComputedTorque.fmu through the importer against the controller library
// (controllers/two_link_computed_torque.*) evaluated on its own at the same instants.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "controllers/sampled_design.hpp"
#include "controllers/two_link_computed_torque.hpp"
#include "controllers/two_link_lqr.hpp"
#include "fmu_test_support.hpp"
#include "model/two_link/arm.hpp"

using namespace flexarm;
using flexarm::test::projectFmu;
using flexarm::test::vr;
namespace tl = flexarm::model::two_link;

namespace {

constexpr double kStep = 1e-3;
constexpr double kDegree = std::numbers::pi / 180.0;

// Measurements that wander off the plan, so the PD terms show.
Eigen::Vector4d measuredAt(double t) {
  return {0.05 + 0.2 * std::sin(3.0 * t), -0.1 * t, 0.6 * std::cos(3.0 * t), -0.1};
}

}  // namespace

TEST(TwoLinkControllerFmus, ComputedTorqueFmuEqualsTheLibraryWithFeedback) {
  const importer::FmuPackage package(projectFmu("TwoLinkComputedTorque"));
  const auto& d = package.description();
  auto ct = package.instantiate("ct");
  ct.setupExperiment(std::nullopt, 0.0, 2.0);
  ct.enterInitializationMode();
  const Eigen::Vector2d kp(30.0, 4.0), kd(3.0, 0.4);
  ct.setReal(vr(d, "proportionalGain[1]"), kp(0));
  ct.setReal(vr(d, "proportionalGain[2]"), kp(1));
  ct.setReal(vr(d, "derivativeGain[1]"), kd(0));
  ct.setReal(vr(d, "derivativeGain[2]"), kd(1));
  const char* inputs[] = {"measuredJointAngle[1]", "measuredJointAngle[2]", "measuredJointVelocity[1]",
                          "measuredJointVelocity[2]"};
  auto setInputs = [&](double t) {
    const Eigen::Vector4d m = measuredAt(t);
    for (int i = 0; i < 4; ++i) ct.setReal(vr(d, inputs[i]), m(i));
  };
  setInputs(0.0);
  ct.exitInitializationMode();

  // The library: the seed's manoeuvre from the angles measured at t0, on the default design arm.
  const tl::TwoLinkParameters p;
  const tl::TwoLinkArm arm(p);
  control::TwoLinkComputedTorqueSpecification spec;
  spec.start = measuredAt(0.0).head<2>();
  const control::TwoLinkComputedTorqueDesign design = control::designTwoLinkComputedTorque(arm, spec);
  EXPECT_EQ(ct.getReal(vr(d, "rotationDuration[1]")), design.moves[0].duration());
  EXPECT_EQ(ct.getReal(vr(d, "rotationDuration[2]")), design.moves[1].duration());
  EXPECT_EQ(ct.getReal(vr(d, "predictedResidualAmplitude[1]")), design.residualAmplitude(0));
  for (int k = 0; k <= 2000; ++k) {
    const double t = k * kStep;
    if (k > 0) {
      ASSERT_EQ(ct.doStep((k - 1) * kStep, kStep), importer::StepResult::Completed);
      setInputs(t);
    }
    const Eigen::Vector4d m = measuredAt(t);
    const Eigen::Vector2d expected = design.torque(p, t) + kp.cwiseProduct(design.desiredAngle(t) - m.head<2>()) +
                                     kd.cwiseProduct(design.desiredVelocity(t) - m.tail<2>());
    ASSERT_NEAR(ct.getReal(vr(d, "torque[1]")), expected(0), 1e-12 * (1.0 + std::abs(expected(0)))) << t;
    ASSERT_NEAR(ct.getReal(vr(d, "torque[2]")), expected(1), 1e-12 * (1.0 + std::abs(expected(1)))) << t;
  }
  // The move ends at the start plus +30 deg and -30 deg.
  EXPECT_NEAR(ct.getReal(vr(d, "desiredJointAngle[1]")), spec.start(0) + 30 * kDegree, 1e-12);
  EXPECT_NEAR(ct.getReal(vr(d, "desiredJointAngle[2]")), spec.start(1) - 30 * kDegree, 1e-12);
  ct.terminate();
}

TEST(TwoLinkControllerFmus, ComputedTorqueHoldsTheArmAgainstGravityBeforeTheMove) {
  const importer::FmuPackage package(projectFmu("TwoLinkComputedTorque"));
  const auto& d = package.description();
  auto ct = package.instantiate("ct");
  ct.setupExperiment(std::nullopt, 0.0, 2.0);
  ct.enterInitializationMode();
  ct.setBoolean(vr(d, "boundBraking"), false);
  ct.exitInitializationMode();
  // Both links horizontal (seed eq 33's c): m1 = 2700 * 0.5 * 0.04 * 0.004 = 0.216 kg per link,
  // tau1 = g (m1 l1/2 + (m_a + m2 + m_t) l1 + m2 l2/2 + m_t l2) = 9.81 (0.054 + 0.358 + 0.104),
  // tau2 = g (m2 l2/2 + m_t l2) = 9.81 * 0.104.
  EXPECT_NEAR(ct.getReal(vr(d, "torque[1]")), 9.81 * 0.516, 1e-9);
  EXPECT_NEAR(ct.getReal(vr(d, "torque[2]")), 9.81 * 0.104, 1e-9);
  // Unbounded: the symmetric move in T = 1.18 s on both joints.
  EXPECT_NEAR(ct.getReal(vr(d, "rotationDuration[1]")), 1.18, 1e-12);
  EXPECT_NEAR(ct.getReal(vr(d, "rotationDuration[2]")), 1.18, 1e-12);
  EXPECT_NEAR(ct.getReal(vr(d, "brakingAcceleration[1]")), 4 * 30 * kDegree / (1.18 * 1.18), 1e-12);
  ct.terminate();
}

TEST(TwoLinkControllerFmus, ComputedTorqueRefusesABadBoundNamingIt) {
  const importer::FmuPackage package(projectFmu("TwoLinkComputedTorque"));
  const auto& d = package.description();
  auto ct = package.instantiate("ct");
  ct.setupExperiment(std::nullopt, 0.0, 2.0);
  ct.enterInitializationMode();
  EXPECT_ANY_THROW(ct.setReal(vr(d, "vibrationBound[2]"), -1e-3));
  EXPECT_NE(ct.lastLogLine().find("vibrationBound[2]"), std::string::npos) << ct.lastLogLine();
  EXPECT_ANY_THROW(ct.setReal(vr(d, "measuredJointAngle[1]"), std::nan("")));
  EXPECT_NE(ct.lastLogLine().find("measuredJointAngle[1]"), std::string::npos) << ct.lastLogLine();
}

TEST(TwoLinkControllerFmus, LqrFmuEqualsTheLibraryDesignAndObserver) {
  const importer::FmuPackage package(projectFmu("TwoLinkLqr"));
  const auto& d = package.description();
  auto lqr = package.instantiate("lqr");
  lqr.setupExperiment(std::nullopt, 0.0, 1.0);
  lqr.enterInitializationMode();
  const char* inputs[] = {"feedforwardTorque[1]", "feedforwardTorque[2]", "measuredTipDeflection[1]",
                          "measuredTipDeflection[2]"};
  // Feed-forward and measured deflections that vary about their values at t0.
  auto inputsAt = [](double t) {
    return Eigen::Vector4d(5.0 + std::sin(7.0 * t), 1.0 - 0.2 * t, -0.027 + 2e-3 * std::sin(21.6 * t),
                           -3e-3 + 1e-3 * std::cos(48.6 * t));
  };
  auto setInputs = [&](double t) {
    const Eigen::Vector4d v = inputsAt(t);
    for (int i = 0; i < 4; ++i) lqr.setReal(vr(d, inputs[i]), v(i));
  };
  setInputs(0.0);
  lqr.exitInitializationMode();

  // The library: the seed's weights on the default arm, the observer with the feedback discretised
  // over the step with the inputs held.
  const tl::TwoLinkArm arm{tl::TwoLinkParameters{}};
  const control::TwoLinkLqrWeights weights;  // mu = 2, eta = sqrt 2
  std::array<control::LinkLqrDesign, 2> design{control::designLinkLqr(arm, 1, weights),
                                               control::designLinkLqr(arm, 2, weights)};
  std::array<control::SampledPlant, 2> observer;
  std::array<Eigen::VectorXd, 2> estimate;
  for (std::size_t i = 0; i < 2; ++i) {
    const control::FlexibleSubsystem& s = design[i].subsystem;
    Eigen::MatrixXd g(s.A.rows(), 2);
    g << s.B, design[i].observerGain;
    observer[i] = control::discretisePlant(s.A - s.B * design[i].gain - design[i].observerGain * s.C, g, kStep);
    estimate[i] = Eigen::VectorXd::Zero(s.A.rows());
  }
  const Eigen::Vector4d start = inputsAt(0.0);
  // Nothing to estimate at t0: the output is the feed-forward.
  EXPECT_EQ(lqr.getReal(vr(d, "torque[1]")), start(0));
  EXPECT_EQ(lqr.getReal(vr(d, "torque[2]")), start(1));
  for (int k = 1; k <= 1000; ++k) {
    const Eigen::Vector4d previous = inputsAt((k - 1) * kStep);
    for (std::size_t i = 0; i < 2; ++i) {
      const auto j = static_cast<Eigen::Index>(i);
      const Eigen::Vector2d u(previous(j) - start(j), previous(2 + j) - start(2 + j));
      estimate[i] = observer[i].A * estimate[i] + observer[i].B * u;
    }
    ASSERT_EQ(lqr.doStep((k - 1) * kStep, kStep), importer::StepResult::Completed);
    setInputs(k * kStep);
    const Eigen::Vector4d now = inputsAt(k * kStep);
    for (std::size_t i = 0; i < 2; ++i) {
      const auto j = static_cast<Eigen::Index>(i);
      const double expected = now(j) - (design[i].gain * estimate[i])(0);  // eq 88
      ASSERT_NEAR(lqr.getReal(vr(d, i == 0 ? "torque[1]" : "torque[2]")), expected, 1e-12) << k;
      ASSERT_NEAR(lqr.getReal(vr(d, i == 0 ? "estimatedTipDeflection[1]" : "estimatedTipDeflection[2]")),
                  (design[i].subsystem.C * estimate[i])(0), 1e-15) << k;
    }
  }
  // The observer follows the measured vibration: by 1 s its estimate of link 1's deflection about
  // the sag at t0 is within 10 % of the measurement's amplitude (2 mm).
  const double measured = inputsAt(1.0)(2) - start(2);
  EXPECT_NEAR(lqr.getReal(vr(d, "estimatedTipDeflection[1]")), measured, 0.2e-3);
  lqr.terminate();
}

TEST(TwoLinkControllerFmus, LqrRefusesABadWeightNamingIt) {
  const importer::FmuPackage package(projectFmu("TwoLinkLqr"));
  const auto& d = package.description();
  auto lqr = package.instantiate("lqr");
  lqr.setupExperiment(std::nullopt, 0.0, 1.0);
  lqr.enterInitializationMode();
  EXPECT_ANY_THROW(lqr.setReal(vr(d, "torqueWeight"), 0.0));
  EXPECT_NE(lqr.lastLogLine().find("torqueWeight"), std::string::npos) << lqr.lastLogLine();
}
