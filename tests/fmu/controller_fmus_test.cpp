// The rig adapter, LQR and computed-torque FMUs through the importer (unzip, dlopen, C ABI).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "fmu_test_support.hpp"

using namespace flexarm;
using flexarm::test::projectFmu;
using flexarm::test::vr;

TEST(ControllerFmus, EveryProjectFmuRunsTheStandardSequenceOverItsDefaultExperiment) {
  for (const char* id : {"FlexibleArm", "TwoLinkArm", "BangBangTorque", "RigAdapter", "LqrController", "ComputedTorqueController",
                         "TwoLinkComputedTorque", "TwoLinkLqr"}) {
    const importer::FmuPackage package(projectFmu(id));
    const auto& experiment = package.description().defaultExperiment;
    ASSERT_TRUE(experiment.stopTime && experiment.stepSize) << id;
    auto instance = package.instantiate(id);
    instance.setupExperiment(std::nullopt, experiment.startTime.value_or(0.0), *experiment.stopTime);
    instance.enterInitializationMode();
    instance.exitInitializationMode();
    const auto steps = static_cast<long>(std::llround((*experiment.stopTime - experiment.startTime.value_or(0.0)) / *experiment.stepSize));
    for (long k = 0; k < steps; ++k)
      ASSERT_EQ(instance.doStep(experiment.startTime.value_or(0.0) + static_cast<double>(k) * *experiment.stepSize,
                                *experiment.stepSize),
                importer::StepResult::Completed)
          << id << " step " << k;
    EXPECT_EQ(instance.terminate(), fmi2OK) << id;
  }
}

TEST(ControllerFmus, RigEncoderReadingsAreWholeCountsAtMostOneCountBelowTheAngle) {
  const importer::FmuPackage package(projectFmu("RigAdapter"));
  const auto& d = package.description();
  auto rig = package.instantiate("rig");
  rig.setupExperiment(std::nullopt, 0.0, std::nullopt);
  rig.enterInitializationMode();
  rig.exitInitializationMode();
  const double resolution = 2 * std::numbers::pi / (2048 * 4);
  EXPECT_DOUBLE_EQ(rig.getReal(vr(d, "encoderResolution")), resolution);
  for (int k = 0; k < 200; ++k) {
    const double t = k * 1e-3, angle = 0.7 * std::sin(3.0 * t) + 1e-7 * k;
    rig.setReal(vr(d, "hubAngle"), angle);  // at a sampling instant: the reading follows
    const double measured = rig.getReal(vr(d, "measuredHubAngle"));
    EXPECT_NEAR(measured / resolution, std::round(measured / resolution), 1e-9);
    EXPECT_LE(measured, angle + 1e-15);
    EXPECT_GT(measured, angle - resolution);
    EXPECT_EQ(rig.getInteger(vr(d, "encoderCount")), static_cast<int>(std::floor(angle / resolution)));
    rig.doStep(t, 1e-3);
  }
}

TEST(ControllerFmus, RigNoiseReplaysAfterRestoringASavedState) {
  const importer::FmuPackage package(projectFmu("RigAdapter"));
  const auto& d = package.description();
  auto rig = package.instantiate("rig");
  rig.setupExperiment(std::nullopt, 0.0, std::nullopt);
  rig.enterInitializationMode();
  rig.exitInitializationMode();
  rig.setReal(vr(d, "hubVelocity"), 0.5);
  auto run = [&](int k0, int k1) {
    std::vector<double> v;
    for (int k = k0; k < k1; ++k) {
      rig.doStep(k * 1e-4, 1e-4);
      v.push_back(rig.getReal(vr(d, "measuredHubVelocity")));
    }
    return v;
  };
  run(0, 200);
  const importer::FmuState saved = rig.getFmuState();
  const std::vector<double> first = run(200, 500);
  rig.setFmuState(saved);
  EXPECT_EQ(run(200, 500), first);
  // Noise is present: the 5 mV rms tachometer noise spans a few A/D codes around 0.5 rad/s.
  EXPECT_NE(*std::min_element(first.begin(), first.end()), *std::max_element(first.begin(), first.end()));
}

TEST(ControllerFmus, LqrDesignFiguresAreCalculatedParametersAndAreLogged) {
  const importer::FmuPackage package(projectFmu("LqrController"));
  const auto& d = package.description();
  std::vector<std::string> messages;
  auto lqr = package.instantiate("lqr", true, [&](const importer::LogMessage& m) { messages.push_back(m.message); });
  lqr.setupExperiment(std::nullopt, 0.0, std::nullopt);
  lqr.enterInitializationMode();
  EXPECT_LT(lqr.getReal(vr(d, "riccatiResidual")), 1e-9);
  EXPECT_LT(lqr.getReal(vr(d, "observerRiccatiResidual")), 1e-9);
  // The default design (20 g, 1 % modal damping) with its own full arm as plant: regression guard
  // of the tabulated 20 g radius, 0.99641, at its five decimals (tests/controllers has all payloads).
  EXPECT_NEAR(lqr.getReal(vr(d, "closedLoopSpectralRadius")), 0.99641, 5e-6);
  for (int i = 1; i <= 6; ++i) EXPECT_NE(lqr.getReal(vr(d, "feedbackGain[" + std::to_string(i) + "]")), 0.0) << i;
  EXPECT_EQ(lqr.getReal(vr(d, "feedbackGain[7]")), 0.0);  // two flexible modes: six states
  lqr.exitInitializationMode();
  bool logged = false;
  for (const auto& m : messages) logged = logged || m.find("LQR on 2 flexible modes") != std::string::npos;
  EXPECT_TRUE(logged);
  // At rest on the reference, no torque; a reference step asks for the limit.
  EXPECT_EQ(lqr.getReal(vr(d, "torqueCommand")), 0.0);
  lqr.setReal(vr(d, "referenceAngle"), 30 * std::numbers::pi / 180);
  EXPECT_DOUBLE_EQ(lqr.getReal(vr(d, "torqueCommand")), 0.3);
}

TEST(ControllerFmus, ComputedTorqueDesignIsOnTheSampleGridWithTheTabulatedFigures) {
  const importer::FmuPackage package(projectFmu("ComputedTorqueController"));
  const auto& d = package.description();
  auto ct = package.instantiate("ct");
  ct.setupExperiment(std::nullopt, 0.0, std::nullopt);
  ct.enterInitializationMode();
  // Whole samples of 1 ms: 277 accelerating, 440 braking (the bound holds before the rounding,
  // tests/controllers/computed_torque_test.cpp; the rounding costs 0.36 %).
  EXPECT_NEAR(ct.getReal(vr(d, "accelerationDuration")), 0.277, 1e-12);
  EXPECT_NEAR(ct.getReal(vr(d, "brakingDuration")), 0.440, 1e-12);
  // Closed form: the braking impulse over J = I_H + rho A L^3 / 3 + M_p L^2 of the 20 g design
  // arm turns the hub by the move angle, tau_b T_b (T_a + T_b) / 2J.
  const double j = 5.8598e-4 + 2710 * 19.008e-3 * 3.2004e-3 * 0.729 / 3 + 0.02 * 0.81;
  const double angle = 30 * std::numbers::pi / 180;
  EXPECT_NEAR(ct.getReal(vr(d, "brakingTorque")) * 0.440 * (0.277 + 0.440) / (2 * j), angle, 1e-12);
  // Regression guards at the printed precision: 0.189 N m, 3.01 mm predicted, 9.98 mm unbounded.
  EXPECT_NEAR(ct.getReal(vr(d, "brakingTorque")), 0.189, 0.0005);
  EXPECT_NEAR(ct.getReal(vr(d, "predictedResidualVibration")), 3.01e-3, 0.005e-3);
  EXPECT_NEAR(ct.getReal(vr(d, "unboundedResidualVibration")), 9.98e-3, 0.005e-3);
  EXPECT_EQ(ct.getReal(vr(d, "vibrationBound")), 3e-3);
  ct.exitInitializationMode();
  // Open loop: before the move no torque, at its start the acceleration torque lowered to keep the
  // angle over the rounded phases, 2 J angle / (T_a (T_a + T_b)) = 0.2997 N m (closed form).
  EXPECT_EQ(ct.getReal(vr(d, "torqueCommand")), 0.0);
  for (int k = 0; k < 100; ++k) ct.doStep(k * 1e-3, 1e-3);
  EXPECT_NEAR(ct.getReal(vr(d, "torqueCommand")), 2 * j * angle / (0.277 * (0.277 + 0.440)), 1e-12);
}
