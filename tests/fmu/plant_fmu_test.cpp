// The packaged FlexibleArm.fmu, imported as a third-party tool would (unzip, parse, dlopen), against
// the model library's own simulation of the same cases.
#include <gtest/gtest.h>

#include <cstdio>
#include <thread>

#include "fmu_test_support.hpp"
#include "tests/support/relative_difference.hpp"
#include "model/bang_bang_torque.hpp"
#include "model/simulation.hpp"
#include "model/zoh_stepper.hpp"

using namespace flexarm;
using flexarm::test::projectFmu;
using flexarm::test::vr;
using flexarm::testing::maxRelativeDifference;

namespace {

constexpr double kStep = 1e-3;

struct Trajectory {
  std::vector<double> hubAngle, tipDisplacement;
};

// The FMU's defaults: the seed rig, 8 elements, exact stepper.
model::ArmParameters fmuDefaults(double payload) {
  model::ArmParameters p;
  p.payloadMass = payload;
  p.elementCount = 8;
  return p;
}

// The model library on its own: bang-bang torque held over each 1 ms step, from rest.
Trajectory libraryRun(double payload, double stopTime) {
  const model::FlexibleArm arm(fmuDefaults(payload));
  model::ZohStepper stepper(arm);
  const model::BangBangTorque torque;
  model::SimulationOptions o;
  o.stopTime = stopTime;
  o.stepSize = kStep;
  const auto samples = model::simulate(arm, stepper, [&](double t) { return torque.torqueAt(t); }, o);
  Trajectory r;
  for (std::size_t k = 1; k < samples.size(); ++k) {
    r.hubAngle.push_back(samples[k].outputs.hubAngle);
    r.tipDisplacement.push_back(samples[k].outputs.tipDisplacement);
  }
  return r;
}

// The FMU through the importer: setup, initialise, set the torque, step, read.
Trajectory fmuRun(const importer::FmuPackage& package, double payload, double stopTime, const std::string& name = "plant") {
  const auto& d = package.description();
  auto plant = package.instantiate(name);
  plant.setupExperiment(std::nullopt, 0.0, stopTime);
  plant.enterInitializationMode();
  plant.setReal(vr(d, "payloadMass"), payload);
  plant.exitInitializationMode();
  const model::BangBangTorque torque;
  Trajectory r;
  const auto steps = static_cast<long>(std::lround(stopTime / kStep));
  for (long k = 0; k < steps; ++k) {
    const double t = static_cast<double>(k) * kStep;
    plant.setReal(vr(d, "torque"), torque.torqueAt(t));
    EXPECT_EQ(plant.doStep(t, kStep), importer::StepResult::Completed);
    r.hubAngle.push_back(plant.getReal(vr(d, "hubAngle")));
    r.tipDisplacement.push_back(plant.getReal(vr(d, "tipDisplacement")));
  }
  plant.terminate();
  return r;
}

}  // namespace

TEST(PlantFmu, BangBangRunThroughTheCAbiEqualsTheModelLibrary) {
  const importer::FmuPackage package(projectFmu("FlexibleArm"));
  const Trajectory fmu = fmuRun(package, 0.02, 3.0);
  const Trajectory lib = libraryRun(0.02, 3.0);
  ASSERT_EQ(fmu.hubAngle.size(), lib.hubAngle.size());
  // model::simulate steps by t_k+1 - t_k, which differs from h in its last bits, the FMU by h:
  // each step's transition differs by about an ulp and the undamped arm carries it on, so the
  // runs part by up to N eps = 6.7e-13 after N = 3000 steps. 1e-12 is that order.
  const double hub = maxRelativeDifference(fmu.hubAngle, lib.hubAngle);
  const double tip = maxRelativeDifference(fmu.tipDisplacement, lib.tipDisplacement);
  std::printf("FMU vs model::simulate: hub angle %.3g, tip displacement %.3g\n", hub, tip);
  EXPECT_LT(hub, 1e-12);
  EXPECT_LT(tip, 1e-12);
}

TEST(PlantFmu, CalculatedParametersAreAvailableInInitializationMode) {
  const importer::FmuPackage package(projectFmu("FlexibleArm"));
  const auto& d = package.description();
  auto plant = package.instantiate("plant");
  plant.setupExperiment(std::nullopt, 0.0, std::nullopt);
  plant.enterInitializationMode();
  plant.setReal(vr(d, "payloadMass"), 0.0);
  plant.setInteger(vr(d, "elementCount"), 1);
  // J = I_H + rho A L^3 / 3 for the bare rig (closed form); the single-element frequencies at
  // their printed precision, 14.36 and 47.45 Hz (the seed's 14 and 47.5 Hz: tests/model).
  const double rhoA = 2710 * 19.008e-3 * 3.2004e-3;
  EXPECT_NEAR(plant.getReal(vr(d, "totalHubAxisInertia")), 5.8598e-4 + rhoA * 0.729 / 3, 1e-12);
  EXPECT_NEAR(plant.getReal(vr(d, "flexibleFrequency[1]")), 14.36, 0.005);
  EXPECT_NEAR(plant.getReal(vr(d, "flexibleFrequency[2]")), 47.45, 0.005);
  EXPECT_EQ(plant.getReal(vr(d, "flexibleFrequency[3]")), 0.0);  // one element has two flexible modes
  plant.exitInitializationMode();
}

TEST(PlantFmu, TipAccelerationFeedsThroughFromTorqueAndItsDirectionalDerivativeIsExact) {
  const importer::FmuPackage package(projectFmu("FlexibleArm"));
  ASSERT_TRUE(package.coSimulation().providesDirectionalDerivative);
  const auto& d = package.description();
  flexarm::test::RawInstance raw(package, "plant");
  ASSERT_NE(raw.c(), nullptr);
  raw.initialise();
  const fmi2ValueReference torque = vr(d, "torque"), accel = vr(d, "tipAcceleration"), hub = vr(d, "hubAngle");
  // From rest, the acceleration is linear in the torque: a finite difference of two sets gives the slope.
  raw.setReal(torque, 0.1);
  const double a1 = raw.real(accel);
  raw.setReal(torque, 0.3);
  const double a3 = raw.real(accel);
  const double slope = (a3 - a1) / 0.2;
  EXPECT_NE(slope, 0.0);
  double dv = 1.0, dAccel = 0.0, dHub = 1.0;
  ASSERT_EQ(raw.f().getDirectionalDerivative(raw.c(), &accel, 1, &torque, 1, &dv, &dAccel), fmi2OK);
  ASSERT_EQ(raw.f().getDirectionalDerivative(raw.c(), &hub, 1, &torque, 1, &dv, &dHub), fmi2OK);
  EXPECT_NEAR(dAccel, slope, 1e-9 * std::abs(slope));
  EXPECT_EQ(dHub, 0.0);
  // Independent figure: D = c^T M^-1 e_theta of the model with the FMU's defaults.
  const model::FlexibleArm arm(fmuDefaults(0.02));
  EXPECT_NEAR(dAccel, arm.feedthrough(model::ArmOutput::TipAcceleration), 1e-9 * std::abs(dAccel));
}

TEST(PlantFmu, TwoInstancesWithDifferentPayloadsInOneProcessAreIndependent) {
  const importer::FmuPackage package(projectFmu("FlexibleArm"));
  const auto& d = package.description();
  auto light = package.instantiate("light");
  auto heavy = package.instantiate("heavy");
  for (auto* p : {&light, &heavy}) {
    p->setupExperiment(std::nullopt, 0.0, 1.0);
    p->enterInitializationMode();
  }
  light.setReal(vr(d, "payloadMass"), 0.0);
  heavy.setReal(vr(d, "payloadMass"), 0.06);
  light.exitInitializationMode();
  heavy.exitInitializationMode();
  const model::BangBangTorque torque;
  Trajectory a, b;
  for (int k = 0; k < 1000; ++k) {  // interleaved, step by step
    const double t = k * kStep;
    light.setReal(vr(d, "torque"), torque.torqueAt(t));
    heavy.setReal(vr(d, "torque"), torque.torqueAt(t));
    light.doStep(t, kStep);
    heavy.doStep(t, kStep);
    a.hubAngle.push_back(light.getReal(vr(d, "hubAngle")));
    b.hubAngle.push_back(heavy.getReal(vr(d, "hubAngle")));
  }
  // Each its own payload's run, to the round-off of the steps (above); a payload mix-up would
  // differ by about half (38 against 17 deg of rigid rotation).
  EXPECT_LT(maxRelativeDifference(a.hubAngle, libraryRun(0.0, 1.0).hubAngle), 1e-12);
  EXPECT_LT(maxRelativeDifference(b.hubAngle, libraryRun(0.06, 1.0).hubAngle), 1e-12);
}

TEST(PlantFmu, InstancesInTwoThreadsGiveTheSameResultsAsOneAfterAnother) {
  const importer::FmuPackage package(projectFmu("FlexibleArm"));
  Trajectory threaded[2];
  std::thread first([&] { threaded[0] = fmuRun(package, 0.0, 1.0, "first"); });
  std::thread second([&] { threaded[1] = fmuRun(package, 0.06, 1.0, "second"); });
  first.join();
  second.join();
  EXPECT_EQ(threaded[0].hubAngle, fmuRun(package, 0.0, 1.0).hubAngle);
  EXPECT_EQ(threaded[1].hubAngle, fmuRun(package, 0.06, 1.0).hubAngle);
  EXPECT_NE(threaded[0].hubAngle.back(), threaded[1].hubAngle.back());
}

TEST(PlantFmu, RestoringAStateSavedAtOneSecondReproducesTheTrajectoryExactly) {
  const importer::FmuPackage package(projectFmu("FlexibleArm"));
  const auto& d = package.description();
  const model::BangBangTorque torque;
  for (int stepperKind : {1, 2}) {  // exact, cvode
    auto plant = package.instantiate("plant");
    plant.setupExperiment(std::nullopt, 0.0, 3.0);
    plant.enterInitializationMode();
    plant.setInteger(vr(d, "stepper"), stepperKind);
    plant.setInteger(vr(d, "elementCount"), 2);
    plant.exitInitializationMode();
    auto runFrom = [&](importer::Fmi2Instance& inst, int k0, int k1) {
      std::vector<double> out;
      for (int k = k0; k < k1; ++k) {
        const double t = k * kStep;
        inst.setReal(vr(d, "torque"), torque.torqueAt(t));
        inst.doStep(t, kStep);
        out.push_back(inst.getReal(vr(d, "tipDisplacement")));
        out.push_back(inst.getReal(vr(d, "hubVelocity")));
      }
      return out;
    };
    runFrom(plant, 0, 1000);
    const importer::FmuState atOneSecond = plant.getFmuState();
    const std::vector<double> first = runFrom(plant, 1000, 1600);
    plant.setFmuState(atOneSecond);
    EXPECT_EQ(runFrom(plant, 1000, 1600), first) << "stepper " << stepperKind;
    // Through serialisation, into a second, fresh instance of the same FMU.
    const std::vector<fmi2Byte> bytes = plant.serializeFmuState(atOneSecond);
    auto other = package.instantiate("other");
    const importer::FmuState copy = other.deserializeFmuState(bytes);
    other.setFmuState(copy);
    EXPECT_EQ(runFrom(other, 1000, 1600), first) << "stepper " << stepperKind;
  }
}

TEST(PlantFmu, ResetReturnsToTheFreshlyInstantiatedStateWithStartValues) {
  const importer::FmuPackage package(projectFmu("FlexibleArm"));
  const auto& d = package.description();
  auto plant = package.instantiate("plant");
  plant.setupExperiment(std::nullopt, 0.0, 1.0);
  plant.enterInitializationMode();
  plant.setReal(vr(d, "payloadMass"), 0.06);
  plant.exitInitializationMode();
  plant.setReal(vr(d, "torque"), 0.3);
  for (int k = 0; k < 100; ++k) plant.doStep(k * kStep, kStep);
  plant.reset();
  plant.setupExperiment(std::nullopt, 0.0, 1.0);
  plant.enterInitializationMode();
  // The start value from the description, not the 0.06 set before the reset.
  EXPECT_EQ(plant.getReal(vr(d, "payloadMass")), std::stod(*d.findVariable("payloadMass")->start));
  EXPECT_EQ(plant.getReal(vr(d, "torque")), 0.0);
  EXPECT_EQ(plant.getReal(vr(d, "hubAngle")), 0.0);
  plant.exitInitializationMode();
  EXPECT_EQ(plant.doStep(0.0, kStep), importer::StepResult::Completed);  // time starts again at 0
}

TEST(PlantFmu, ASolverThatCannotFinishAStepDiscardsItAndKeepsTheStartState) {
  const importer::FmuPackage package(projectFmu("FlexibleArm"));
  const auto& d = package.description();
  flexarm::test::RawInstance raw(package, "plant");
  raw.f().setupExperiment(raw.c(), fmi2False, 0, 0.0, fmi2False, 0);
  raw.f().enterInitializationMode(raw.c());
  const fmi2ValueReference stepper = vr(d, "stepper"), maxSteps = vr(d, "maxSolverSteps");
  ASSERT_EQ(raw.setInteger(stepper, 2), fmi2OK);
  ASSERT_EQ(raw.setInteger(maxSteps, 3), fmi2OK);
  raw.f().exitInitializationMode(raw.c());
  raw.setReal(vr(d, "torque"), 0.3);
  EXPECT_EQ(raw.f().doStep(raw.c(), 0.0, 0.1, fmi2True), fmi2Discard);
  EXPECT_TRUE(raw.log().contains("discarded"));
  double lastTime = -1;
  fmi2Boolean terminated = fmi2True;
  EXPECT_EQ(raw.f().getRealStatus(raw.c(), fmi2LastSuccessfulTime, &lastTime), fmi2OK);
  EXPECT_EQ(raw.f().getBooleanStatus(raw.c(), fmi2Terminated, &terminated), fmi2OK);
  EXPECT_EQ(lastTime, 0.0);
  EXPECT_EQ(terminated, fmi2False);
  EXPECT_EQ(raw.real(vr(d, "hubVelocity")), 0.0);  // values after a discard are those at the step's start
  EXPECT_EQ(raw.f().doStep(raw.c(), 0.0, 1e-3, fmi2True), fmi2Error);  // StepFailed: no more steps
  EXPECT_EQ(raw.f().terminate(raw.c()), fmi2OK);
}

TEST(PlantFmu, CoulombFrictionWithTheExactStepperIsRefusedAtExitInitializationWithTheReason) {
  const importer::FmuPackage package(projectFmu("FlexibleArm"));
  const auto& d = package.description();
  flexarm::test::RawInstance raw(package, "plant");
  raw.f().setupExperiment(raw.c(), fmi2False, 0, 0.0, fmi2False, 0);
  raw.f().enterInitializationMode(raw.c());
  raw.setReal(vr(d, "hubCoulombFriction"), 0.01);
  EXPECT_EQ(raw.f().exitInitializationMode(raw.c()), fmi2Error);
  EXPECT_TRUE(raw.log().contains("Coulomb"));
  // Nothing was changed: choose the CVODE stepper and initialise again.
  raw.setInteger(vr(d, "stepper"), 2);
  EXPECT_EQ(raw.f().exitInitializationMode(raw.c()), fmi2OK);
}

TEST(PlantFmu, TheHubRadiusOptionThroughTheFmuEqualsTheModelLibrary) {
  // docs/rig_gap.md: the rig-gap fit r = 0.0715 m; off (0) by default.
  const importer::FmuPackage package(projectFmu("FlexibleArm"));
  const auto& d = package.description();
  auto plant = package.instantiate("plant");
  plant.setupExperiment(std::nullopt, 0.0, 1.0);
  plant.enterInitializationMode();
  EXPECT_EQ(plant.getReal(vr(d, "hubRadius")), 0.0);  // the start value: off
  plant.setReal(vr(d, "hubRadius"), 0.0715);
  model::ArmParameters p = fmuDefaults(0.02);
  p.hubRadius = 0.0715;
  const model::FlexibleArm arm(p);
  EXPECT_EQ(plant.getReal(vr(d, "totalHubAxisInertia")), p.totalHubAxisInertia());
  for (int i = 1; i <= 3; ++i)
    EXPECT_EQ(plant.getReal(vr(d, "flexibleFrequency[" + std::to_string(i) + "]")), arm.flexibleFrequenciesHz()(i - 1));
  plant.exitInitializationMode();
  // A constant 0.3 N m for 0.2 s: the library's exact stepper gives the same tip displacement,
  // (L + r) theta + w_n, step for step.
  model::ZohStepper stepper(arm);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(arm.stateSize());
  for (int k = 0; k < 200; ++k) {
    plant.setReal(vr(d, "torque"), 0.3);
    ASSERT_EQ(plant.doStep(k * kStep, kStep), importer::StepResult::Completed);
    stepper.advance(x, 0.3, kStep);
  }
  const double library = arm.motionOutputs(x, 0.3).tipDisplacement;
  EXPECT_NEAR(plant.getReal(vr(d, "tipDisplacement")), library, 1e-10 * std::abs(library));
  plant.terminate();
}
