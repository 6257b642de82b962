// The packaged TwoLinkArm.fmu through the importer (unzip, parse, dlopen) against the two-link model
// library run on its own with the same held torques.
#include <gtest/gtest.h>

#include <cmath>
#include <utility>

#include "fmu_test_support.hpp"
#include "model/two_link/arm.hpp"
#include "model/two_link/stepper.hpp"

using namespace flexarm;
using flexarm::test::projectFmu;
using flexarm::test::vr;
namespace tl = flexarm::model::two_link;

namespace {

constexpr double kStep = 1e-3;

// Holding torques plus pulses that swing both links (the same for both runs).
Eigen::Vector2d torqueAt(double t, const Eigen::Vector2d& holding) {
  const double pulse = t < 0.2 ? 1.0 : (t < 0.4 ? -1.0 : 0.0);
  return holding + Eigen::Vector2d(0.8 * pulse, -0.15 * pulse);
}

struct Sample {
  double theta1, theta2, tip1, tip2, x, y;
};

std::vector<Sample> libraryRun(tl::Formulation formulation, int steps,
                               tl::TwoLinkSolver solver = tl::TwoLinkSolver::Exponential) {
  tl::TwoLinkParameters p;  // the FMU's start values are the library's defaults
  p.formulation = formulation;
  const tl::TwoLinkArm arm(p);
  const auto stepper = tl::makeTwoLinkStepper(solver, arm, model::CvodeOptions{1e-8, 1e-10, 500000, 5});
  Eigen::VectorXd x = arm.equilibriumState(Eigen::Vector2d::Zero());
  const Eigen::Vector2d holding = arm.holdingTorque(Eigen::Vector2d::Zero());
  std::vector<Sample> out;
  for (int k = 0; k < steps; ++k) {
    stepper->advance(x, torqueAt(k * kStep, holding), kStep);
    const tl::Observation o = arm.observe(x);
    out.push_back({x(0), x(1), o.tipDeflection(0), o.tipDeflection(1), o.endEffector(0), o.endEffector(1)});
  }
  return out;
}

std::vector<Sample> fmuRun(importer::Fmi2Instance& plant, const md::ModelDescription& d, int formulation, int steps,
                          int solver = 1) {
  plant.setupExperiment(std::nullopt, 0.0, steps * kStep);
  plant.enterInitializationMode();
  plant.setInteger(vr(d, "formulation"), formulation);
  plant.setInteger(vr(d, "solver"), solver);
  plant.exitInitializationMode();
  const Eigen::Vector2d holding(plant.getReal(vr(d, "holdingTorque[1]")), plant.getReal(vr(d, "holdingTorque[2]")));
  std::vector<Sample> out;
  for (int k = 0; k < steps; ++k) {
    const Eigen::Vector2d u = torqueAt(k * kStep, holding);
    plant.setReal(vr(d, "torque[1]"), u(0));
    plant.setReal(vr(d, "torque[2]"), u(1));
    EXPECT_EQ(plant.doStep(k * kStep, kStep), importer::StepResult::Completed);
    out.push_back({plant.getReal(vr(d, "jointAngle[1]")), plant.getReal(vr(d, "jointAngle[2]")),
                   plant.getReal(vr(d, "tipDeflection[1]")), plant.getReal(vr(d, "tipDeflection[2]")),
                   plant.getReal(vr(d, "endEffectorX")), plant.getReal(vr(d, "endEffectorY"))});
  }
  plant.terminate();
  return out;
}

void expectSame(const std::vector<Sample>& a, const std::vector<Sample>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    // The same held torques through the same stepper: equal to the last bit.
    EXPECT_EQ(a[k].theta1, b[k].theta1) << k;
    EXPECT_EQ(a[k].theta2, b[k].theta2) << k;
    EXPECT_EQ(a[k].tip1, b[k].tip1) << k;
    EXPECT_EQ(a[k].tip2, b[k].tip2) << k;
    EXPECT_EQ(a[k].x, b[k].x) << k;
    EXPECT_EQ(a[k].y, b[k].y) << k;
    if (::testing::Test::HasFailure()) return;
  }
}

}  // namespace

TEST(TwoLinkPlantFmu, CoupledRunThroughTheCAbiEqualsTheModelLibrary) {
  const importer::FmuPackage package(projectFmu("TwoLinkArm"));
  auto plant = package.instantiate("plant");
  const auto fmu = fmuRun(plant, package.description(), 2, 600);
  const auto lib = libraryRun(tl::Formulation::Coupled, 600);
  expectSame(fmu, lib);
  EXPECT_GT(std::abs(fmu.back().theta1), 0.01);  // the pulses did move the arm
}

TEST(TwoLinkPlantFmu, DecoupledRunThroughTheCAbiEqualsTheModelLibrary) {
  const importer::FmuPackage package(projectFmu("TwoLinkArm"));
  auto plant = package.instantiate("plant");
  expectSame(fmuRun(plant, package.description(), 1, 400), libraryRun(tl::Formulation::Decoupled, 400));
}

TEST(TwoLinkPlantFmu, TheCvodeSolverThroughTheCAbiEqualsTheModelLibrarysCvodeStepper) {
  const importer::FmuPackage package(projectFmu("TwoLinkArm"));
  auto plant = package.instantiate("plant");
  expectSame(fmuRun(plant, package.description(), 2, 300, 2),
             libraryRun(tl::Formulation::Coupled, 300, tl::TwoLinkSolver::Cvode));
}

TEST(TwoLinkPlantFmu, CalculatedParametersAreTheClosedFormsInInitializationMode) {
  const importer::FmuPackage package(projectFmu("TwoLinkArm"));
  const auto& d = package.description();
  auto plant = package.instantiate("plant");
  plant.setupExperiment(std::nullopt, 0.0, std::nullopt);
  plant.enterInitializationMode();
  plant.setReal(vr(d, "payloadMass"), 0.0);
  plant.setReal(vr(d, "actuatorMass"), 0.0);
  // Both shipped sets: the start values (the fitted arm) and the aluminium strip's 70 GPa.
  for (const auto& [e1, e2] : {std::pair{tl::kSeedLink1YoungsModulus, tl::kSeedLink2YoungsModulus},
                               std::pair{70e9, 70e9}}) {
    plant.setReal(vr(d, "link1YoungsModulus"), e1);
    plant.setReal(vr(d, "link2YoungsModulus"), e2);
    // Link 2 without payload: the bare clamped-free beam, f1 = 1.8751^2 sqrt(EI / (rho A l^4)) / 2 pi.
    const double i = 0.04 * std::pow(0.004, 3) / 12.0, rhoA = 2700.0 * 0.04 * 0.004, l = 0.5;
    const double ei1 = e1 * i, ei2 = e2 * i;
    const double beam = std::sqrt(ei2 / (rhoA * std::pow(l, 4))) / (2.0 * std::numbers::pi);
    EXPECT_NEAR(plant.getReal(vr(d, "link2Frequency[1]")), 1.87510406871 * 1.87510406871 * beam, 1e-9);
    EXPECT_NEAR(plant.getReal(vr(d, "link2Frequency[2]")), 4.69409113297 * 4.69409113297 * beam, 1e-8);
    // Eq 34 with m_t = 0 and eq 35 with link 2 as link 1's only tip load.
    const double g = 9.81, m = rhoA * l;
    EXPECT_NEAR(plant.getReal(vr(d, "link2StaticTipDeflection")), -l * l * l * g / (2 * ei2) * (m / 4), 1e-14);
    EXPECT_NEAR(plant.getReal(vr(d, "link1StaticTipDeflection")), -l * l * l * g / (2 * ei1) * (m / 4 + 2 * m / 3),
                1e-14);
  }
  plant.setInteger(vr(d, "modeCount"), 2);
  EXPECT_EQ(plant.getReal(vr(d, "link1Frequency[3]")), 0.0);
  plant.exitInitializationMode();
}

TEST(TwoLinkPlantFmu, HeldByItsHoldingTorquesTheArmStaysAtRest) {
  const importer::FmuPackage package(projectFmu("TwoLinkArm"));
  const auto& d = package.description();
  auto plant = package.instantiate("plant");
  plant.setupExperiment(std::nullopt, 0.0, 1.0);
  plant.enterInitializationMode();
  plant.setReal(vr(d, "initialJointAngle[1]"), 0.5);
  plant.setReal(vr(d, "initialJointAngle[2]"), -0.5);
  plant.exitInitializationMode();
  plant.setReal(vr(d, "torque[1]"), plant.getReal(vr(d, "holdingTorque[1]")));
  plant.setReal(vr(d, "torque[2]"), plant.getReal(vr(d, "holdingTorque[2]")));
  const double tip = plant.getReal(vr(d, "tipDeflection[1]"));
  for (int k = 0; k < 200; ++k) plant.doStep(k * kStep, kStep);
  EXPECT_NEAR(plant.getReal(vr(d, "jointAngle[1]")), 0.5, 1e-9);
  EXPECT_NEAR(plant.getReal(vr(d, "jointAngle[2]")), -0.5, 1e-9);
  EXPECT_NEAR(plant.getReal(vr(d, "tipDeflection[1]")), tip, 1e-9);
  EXPECT_LT(tip, -0.01);  // sagging under gravity
}

TEST(TwoLinkPlantFmu, ASavedStateContinuesBitForBitInAnotherInstance) {
  const importer::FmuPackage package(projectFmu("TwoLinkArm"));
  const auto& d = package.description();
  auto plant = package.instantiate("plant");
  plant.setupExperiment(std::nullopt, 0.0, 1.0);
  plant.enterInitializationMode();
  plant.exitInitializationMode();
  const fmi2ValueReference tau1 = vr(d, "torque[1]"), tip = vr(d, "tipDeflection[1]");
  plant.setReal(tau1, 6.0);
  for (int k = 0; k < 100; ++k) plant.doStep(k * kStep, kStep);
  const importer::FmuState saved = plant.getFmuState();
  auto runOn = [&](importer::Fmi2Instance& instance) {
    std::vector<double> out;
    for (int k = 100; k < 200; ++k) {
      instance.doStep(k * kStep, kStep);
      out.push_back(instance.getReal(tip));
    }
    return out;
  };
  const std::vector<double> first = runOn(plant);
  auto other = package.instantiate("other");
  other.setFmuState(other.deserializeFmuState(plant.serializeFmuState(saved)));
  EXPECT_EQ(runOn(other), first);
}

TEST(TwoLinkPlantFmu, ANonFiniteTorqueIsRefusedWithTheReasonLogged) {
  const importer::FmuPackage package(projectFmu("TwoLinkArm"));
  const auto& d = package.description();
  flexarm::test::RawInstance raw(package, "plant");
  ASSERT_NE(raw.c(), nullptr);
  raw.initialise();
  EXPECT_EQ(raw.setReal(vr(d, "torque[2]"), std::nan("")), fmi2Error);
  EXPECT_TRUE(raw.log().contains("torque[2]")) << raw.log().text();
}

TEST(TwoLinkPlantFmu, AThicknessOutsideItsRangeIsRefusedNamingIt) {
  const importer::FmuPackage package(projectFmu("TwoLinkArm"));
  const auto& d = package.description();
  flexarm::test::RawInstance raw(package, "plant");
  ASSERT_NE(raw.c(), nullptr);
  raw.f().setupExperiment(raw.c(), fmi2False, 0.0, 0.0, fmi2False, 0.0);
  raw.f().enterInitializationMode(raw.c());
  EXPECT_EQ(raw.setReal(vr(d, "link1Thickness"), -1.0), fmi2Error);
  EXPECT_TRUE(raw.log().contains("link1Thickness")) << raw.log().text();
}
