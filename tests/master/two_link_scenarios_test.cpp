// The two-link scenarios (tools/scenarios/two_link_*.ssd) run by the master through the packaged
// TwoLinkArm, TwoLinkComputedTorque and TwoLinkLqr FMUs, on both shipped parameter sets (the arm
// fitted to seed 002's poles, the FMUs' defaults, and the aluminium strip of
// two_link_aluminium_arm.ssv): each run equals the same closed loop simulated directly on the
// libraries (controllers/two_link_seed_loop.hpp), and the seed 002 manoeuvre (+30 deg, -30 deg)
// ends near its targets.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <numbers>
#include <optional>
#include <utility>

#include "controllers/two_link_seed_comparison.hpp"
#include "controllers/two_link_seed_loop.hpp"
#include "master_test_support.hpp"
#include "model/two_link/arm.hpp"
#include "tools/importer/temporary_folder.hpp"
#include "tools/master/run.hpp"

using namespace flexarm::master;
using namespace flexarm::master::testing;
namespace importer = flexarm::importer;
namespace tl = flexarm::model::two_link;
namespace control = flexarm::control;

namespace {

constexpr double kDegree = std::numbers::pi / 180;

constexpr const char* kAluminium = "two_link_aluminium_arm.ssv";

Csv runScenario(const std::string& file, const char* parameterSet = nullptr) {
  const importer::TemporaryFolder folder("flexarm-two-link-scenario-test-");
  RunOptions options;
  options.systemFile = shippedScenario(file);
  options.outputFile = folder.path() / (file + ".csv");
  if (parameterSet != nullptr) options.parameterFiles.push_back(shippedScenario(parameterSet));
  RunHooks hooks;
  hooks.fmuLog = silentLog();
  runSystem(options, hooks);
  return readCsv(*options.outputFile);
}

// Half the peak-to-peak value of a column from `from` on.
double residual(const Csv& csv, const std::string& column, double from) {
  const auto t = csv.values("time"), v = csv.values(column);
  double lo = 1e300, hi = -1e300;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= from) {
      lo = std::min(lo, v[i]);
      hi = std::max(hi, v[i]);
    }
  return (hi - lo) / 2;
}

// The scenario's loop on the libraries: the coupled plant from rest at (0, 0), the controllers
// designed on the FMUs' design arm (the fitted arm, TwoLinkParameters{}), the scenarios' settings.
control::TwoLinkSeedTrace directLoop(control::TwoLinkSeedController controller,
                                     const tl::TwoLinkParameters& plant = tl::TwoLinkParameters{}) {
  control::TwoLinkSeedLoopOptions options = control::seedLoopOptions();
  options.controller = controller;
  return control::runTwoLinkSeedLoop(plant, tl::TwoLinkParameters{}, options);
}

// The loops on the fitted arm, each run once per process and only when a test asks for it (ctest runs
// every test in its own process; each loop costs about as much as a scenario run).
const control::TwoLinkSeedTrace& fittedLoop(control::TwoLinkSeedController controller) {
  static std::array<std::optional<control::TwoLinkSeedTrace>, 3> loops;
  auto& loop = loops[static_cast<std::size_t>(controller)];
  if (!loop) loop = directLoop(controller);
  return *loop;
}
control::TwoLinkSeedRuns fittedRuns() {
  return {fittedLoop(control::TwoLinkSeedController::OpenLoop),
          fittedLoop(control::TwoLinkSeedController::ComputedTorque), fittedLoop(control::TwoLinkSeedController::Lqr)};
}

void expectEqualsDirect(const Csv& csv, const control::TwoLinkSeedTrace& direct) {
  const auto t = csv.values("time");
  ASSERT_EQ(t.size(), direct.theta.size());
  const auto a1 = csv.values("plant.jointAngle[1]"), a2 = csv.values("plant.jointAngle[2]");
  const auto u1 = csv.values("plant.tipDeflection[1]"), u2 = csv.values("plant.tipDeflection[2]");
  double angleGap = 0, tipGap = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    angleGap = std::max({angleGap, std::abs(a1[k] - direct.theta[k](0)), std::abs(a2[k] - direct.theta[k](1))});
    tipGap = std::max({tipGap, std::abs(u1[k] - direct.tipDeflection[k](0)), std::abs(u2[k] - direct.tipDeflection[k](1))});
  }
  // The same torques through the same stepper: only the CSV's printed digits and the master's
  // communication times (t0 + k h against k h at the switches) may differ.
  EXPECT_LT(angleGap, 1e-9);
  EXPECT_LT(tipGap, 1e-11);
}

// The time from which joint j stays within `band` of its target.
double reachedFor(const Csv& csv, const std::string& column, double target, double band) {
  const auto t = csv.values("time"), v = csv.values(column);
  for (std::size_t i = t.size(); i-- > 0;)
    if (std::abs(v[i] - target) > band) return i + 1 < t.size() ? t[i + 1] : t.back();
  return t.front();
}

void printFigures(const Csv& csv) {
  // The figures of docs/two_link.md (ctest -V prints them; the move starts at 0.1 s).
  std::printf("final angles %.3f and %.3f deg; within 0.5 deg from %.3f s and %.3f s; residual tip "
              "amplitude from 1.5 s %.3f mm and %.3f mm, from 2 s %.3f mm and %.3f mm\n",
              csv.values("plant.jointAngle[1]").back() / kDegree, csv.values("plant.jointAngle[2]").back() / kDegree,
              reachedFor(csv, "plant.jointAngle[1]", 30 * kDegree, 0.5 * kDegree),
              reachedFor(csv, "plant.jointAngle[2]", -30 * kDegree, 0.5 * kDegree),
              residual(csv, "plant.tipDeflection[1]", 1.5) * 1e3, residual(csv, "plant.tipDeflection[2]", 1.5) * 1e3,
              residual(csv, "plant.tipDeflection[1]", 2.0) * 1e3, residual(csv, "plant.tipDeflection[2]", 2.0) * 1e3);
  EXPECT_NEAR(csv.values("controller.desiredJointAngle[1]").back(), 30 * kDegree, 1e-12);
  EXPECT_NEAR(csv.values("controller.desiredJointAngle[2]").back(), -30 * kDegree, 1e-12);
}

// The aluminium-strip arm (the first two-link work's figures, unchanged): the PD holds the joints
// against the gravity the rigid eq 60 misses (link 1's sag, 27 mm: a moment the 30 N m/rad gain
// resists) within 0.5 deg, and the residual tip vibration after the move is under the seed's
// bounds, 24 mm and 8 mm.
void expectAluminiumTargetsReached(const Csv& csv) {
  printFigures(csv);
  EXPECT_NEAR(csv.values("plant.jointAngle[1]").back(), 30 * kDegree, 0.5 * kDegree);
  EXPECT_NEAR(csv.values("plant.jointAngle[2]").back(), -30 * kDegree, 0.5 * kDegree);
  EXPECT_LT(residual(csv, "plant.tipDeflection[1]", 1.5), 24e-3);
  EXPECT_LT(residual(csv, "plant.tipDeflection[2]", 1.5), 8e-3);
}

// The fitted arm sags 54 and 112 mm (its subsystems' first modes are the seed's 1.6 Hz): the same weak
// PD leaves the joints 0.40 and 0.37 deg short (docs/two_link.md "Scenarios"). Asserted as the docs
// print them.
void expectFittedFigures(const Csv& csv, double final1Deg, double final2Deg, double residual1Mm, double residual2Mm) {
  printFigures(csv);
  EXPECT_NEAR(csv.values("plant.jointAngle[1]").back() / kDegree, final1Deg, 0.01);
  EXPECT_NEAR(csv.values("plant.jointAngle[2]").back() / kDegree, final2Deg, 0.01);
  EXPECT_NEAR(residual(csv, "plant.tipDeflection[1]", 1.5) * 1e3, residual1Mm, 0.01);
  EXPECT_NEAR(residual(csv, "plant.tipDeflection[2]", 1.5) * 1e3, residual2Mm, 0.01);
}

}  // namespace

TEST(TwoLinkScenarios, OpenLoopOnTheFittedArmEqualsTheLibraries) {
  const Csv csv = runScenario("two_link_open_loop.ssd");
  expectFittedFigures(csv, 29.596, -29.630, 1.676, 5.964);
  expectEqualsDirect(csv, fittedLoop(control::TwoLinkSeedController::OpenLoop));
}

TEST(TwoLinkScenarios, ComputedTorqueOnTheFittedArmEqualsTheLibraries) {
  const Csv csv = runScenario("two_link_computed_torque.ssd");
  expectFittedFigures(csv, 29.596, -29.630, 1.676, 5.964);
  expectEqualsDirect(csv, fittedLoop(control::TwoLinkSeedController::ComputedTorque));
}

TEST(TwoLinkScenarios, TheSeedsBoundsDoNotBindOnEitherArmSoOpenLoopAndComputedTorqueAreTheSame) {
  // The predicted residual of the unbounded move is below both bounds on both arms, so the braking
  // stays at the acceleration (b = a) and the rotation at the uncontrolled 1.18 s: the runs
  // coincide (docs/two_link.md: the seed's 1.72 s and 1.5 s are not reproduced, and why).
  for (const tl::TwoLinkParameters& p : {tl::TwoLinkParameters{}, tl::aluminiumStripArm()}) {
    const tl::TwoLinkArm arm{p};
    control::TwoLinkComputedTorqueSpecification spec;
    spec.boundBraking = false;
    const control::TwoLinkComputedTorqueDesign unbounded = control::designTwoLinkComputedTorque(arm, spec);
    std::printf("predicted residual of the uncontrolled move: %.3f mm and %.3f mm\n",
                unbounded.residualAmplitude(0) * 1e3, unbounded.residualAmplitude(1) * 1e3);
    ASSERT_LT(unbounded.residualAmplitude(0), 24e-3);
    ASSERT_LT(unbounded.residualAmplitude(1), 8e-3);
  }
  // The loops each scenario run equals (the tests above): the same to the last bit.
  const control::TwoLinkSeedTrace& open = fittedLoop(control::TwoLinkSeedController::OpenLoop);
  const control::TwoLinkSeedTrace& bounded = fittedLoop(control::TwoLinkSeedController::ComputedTorque);
  ASSERT_EQ(open.time.size(), bounded.time.size());
  for (std::size_t k = 0; k < open.time.size(); ++k) {
    ASSERT_EQ(open.theta[k], bounded.theta[k]) << k;
    ASSERT_EQ(open.tipDeflection[k], bounded.tipDeflection[k]) << k;
  }
}

TEST(TwoLinkScenarios, LqrOnTheFittedArmEqualsTheLibraries) {
  const Csv csv = runScenario("two_link_lqr.ssd");
  printFigures(csv);
  expectEqualsDirect(csv, fittedLoop(control::TwoLinkSeedController::Lqr));
  // The LQR acts: the joint torques differ from the computed-torque controller's feed-forward.
  const auto applied = csv.values("plant.torque[1]"), feedforward = csv.values("controller.torque[1]");
  double largest = 0;
  for (std::size_t k = 0; k < applied.size(); ++k) largest = std::max(largest, std::abs(applied[k] - feedforward[k]));
  std::printf("largest LQR correction on joint 1: %.3g N m\n", largest);
  EXPECT_GT(largest, 0.0);
}

TEST(TwoLinkScenarios, TheAluminiumArmParameterSetReachesTheTargetsAndEqualsTheLibraries) {
  for (const auto& [file, controller] :
       {std::pair{"two_link_open_loop.ssd", control::TwoLinkSeedController::OpenLoop},
        std::pair{"two_link_computed_torque.ssd", control::TwoLinkSeedController::ComputedTorque}}) {
    const Csv csv = runScenario(file, kAluminium);
    expectAluminiumTargetsReached(csv);
    expectEqualsDirect(csv, directLoop(controller, tl::aluminiumStripArm()));
  }
}

// Seed 002's results beside the model's on the fitted arm (controllers/two_link_seed_comparison.hpp,
// docs/two_link.md "The seed's results"), from the same loops: the seed's numbers as computed, at the
// precision the docs print (a regression guard), and its qualitative claims.
TEST(TwoLinkScenarios, TheSeedsNumbersAndClaimsAsTheDocsPrintThem) {
  const std::vector<control::SeedComparisonRow> rows = control::seedComparison(tl::TwoLinkParameters{}, fittedRuns());
  control::writeSeedComparison(std::cout, rows);
  // The model's values: rotations (s), the LQR's relative decay shifts, the first phases (deg, s; NaN: none).
  const double expected[] = {1.18, 1.18, 1.18, 1.18, 0.1497, 4.138e-05, 1.447, 0.003678};
  ASSERT_EQ(rows.size(), 12u);
  for (std::size_t i = 0; i < std::size(expected); ++i)
    EXPECT_NEAR(rows[i].model, expected[i], 1e-3 * std::abs(expected[i]) + 1e-7) << rows[i].quantity;
  for (std::size_t i = 8; i < 12; ++i) EXPECT_TRUE(std::isnan(rows[i].model)) << rows[i].quantity << " " << rows[i].model;

  // The seed's qualitative claims on the same runs.
  const std::vector<control::SeedClaim> claims = control::seedClaims(tl::TwoLinkParameters{}, fittedRuns());
  control::writeSeedClaims(std::cout, claims);
  ASSERT_EQ(claims.size(), 11u);
  // Those the model reproduces.
  EXPECT_TRUE(claims[3].holds()) << claims[3].claim;   // link 1's residual under 24 mm
  EXPECT_TRUE(claims[7].holds()) << claims[7].claim;   // link 2's residual under 8 mm
  EXPECT_TRUE(claims[10].holds()) << claims[10].claim;  // LQR ahead of computed torque over the first 0.6 s
  // Those it does not, as the numbers docs/two_link.md explains: the bounds do not bind (rotations
  // stay 1.18 s, the two runs are the same), the LQR adds 24 % and 36 % to the residuals and leaves the
  // feed-forward's peak torque (joint 2's equal to 5 digits).
  const std::array<std::pair<double, double>, 11> values{{{1.18, 1.18},
                                                          {1.18, 1.18},
                                                          {1.6756e-3, 1.6756e-3},
                                                          {1.6756e-3, 24e-3},
                                                          {2.0813e-3, 1.6756e-3},
                                                          {5.4920, 5.4888},
                                                          {5.9636e-3, 5.9636e-3},
                                                          {5.9636e-3, 8e-3},
                                                          {8.1215e-3, 5.9636e-3},
                                                          {1.0602, 1.0602},
                                                          {4.8049, 4.8235}}};
  for (std::size_t i = 0; i < claims.size(); ++i) {
    EXPECT_NEAR(claims[i].leftValue, values[i].first, 1e-4 * std::abs(values[i].first)) << claims[i].claim;
    EXPECT_NEAR(claims[i].rightValue, values[i].second, 1e-4 * std::abs(values[i].second)) << claims[i].claim;
  }
}
