// The two-link scenarios (tools/scenarios/two_link_*.ssd) run by the master through the packaged
// TwoLinkArm and TwoLinkComputedTorque FMUs: the seed 002 manoeuvre (+30 deg, -30 deg) reaches
// its targets, and each run equals the same closed loop simulated directly on the libraries.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "controllers/sampled_design.hpp"
#include "controllers/two_link_computed_torque.hpp"
#include "controllers/two_link_lqr.hpp"
#include "master_test_support.hpp"
#include "model/two_link/arm.hpp"
#include "model/two_link/stepper.hpp"
#include "tools/importer/temporary_folder.hpp"
#include "tools/master/run.hpp"

using namespace flexarm::master;
using namespace flexarm::master::testing;
namespace importer = flexarm::importer;
namespace tl = flexarm::model::two_link;
namespace control = flexarm::control;

namespace {

constexpr double kDegree = std::numbers::pi / 180;
constexpr double kStep = 1e-3;  // the scenarios' step
constexpr int kSteps = 3000;    // 0 to 3 s

Csv runScenario(const std::string& file) {
  const importer::TemporaryFolder folder("flexarm-two-link-scenario-test-");
  RunOptions options;
  options.systemFile = shippedScenario(file);
  options.outputFile = folder.path() / (file + ".csv");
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

struct Direct {
  std::vector<Eigen::Vector2d> theta, tip;  // at t_k, k = 0..kSteps
};

// The scenario's loop on the libraries: the coupled arm at the TwoLinkArm start values from rest
// at (0, 0), eq 60 plus the scenarios' PD (30, 4 N m/rad; 3, 0.4 N m s/rad) at each t_k, held;
// with `lqr`, minus K_j qhat_j of each link's observer (seed weights), the master's propagation
// at t_k feeding the observer the feed-forward and deflection of t_k.
Direct directLoop(bool boundBraking, bool lqr = false) {
  const tl::TwoLinkParameters p;  // the plant's and the design's start values, coupled
  const tl::TwoLinkArm arm(p);
  control::TwoLinkComputedTorqueSpecification spec;
  spec.boundBraking = boundBraking;
  const control::TwoLinkComputedTorqueDesign design = control::designTwoLinkComputedTorque(arm, spec);
  const Eigen::Vector2d kp(30, 4), kd(3, 0.4);
  // The plant FMU's default solver at its default tolerance.
  const auto stepper = tl::makeTwoLinkStepper(tl::TwoLinkSolver::Exponential, arm,
                                              flexarm::model::CvodeOptions{1e-8, 1e-10, 500000, 5});
  Eigen::VectorXd x = arm.equilibriumState(Eigen::Vector2d::Zero());
  const Eigen::Index n = arm.coordinateCount();
  const control::TwoLinkLqrWeights weights;  // mu = 2, eta = sqrt 2
  const std::array<control::LinkLqrDesign, 2> links{control::designLinkLqr(arm, 1, weights),
                                                    control::designLinkLqr(arm, 2, weights)};
  std::array<control::SampledPlant, 2> observer;
  std::array<Eigen::VectorXd, 2> estimate;
  for (std::size_t i = 0; i < 2; ++i) {
    const control::FlexibleSubsystem& s = links[i].subsystem;
    Eigen::MatrixXd g(s.A.rows(), 2);
    g << s.B, links[i].observerGain;
    observer[i] = control::discretisePlant(s.A - s.B * links[i].gain - links[i].observerGain * s.C, g, kStep);
    estimate[i] = Eigen::VectorXd::Zero(s.A.rows());
  }
  Eigen::Vector2d startTorque, startTip;
  Direct out;
  for (int k = 0; k <= kSteps; ++k) {
    const double t = k * kStep;
    const Eigen::Vector2d theta = x.head<2>(), velocity = x.segment<2>(n);
    const Eigen::Vector2d tip = arm.observe(x).tipDeflection;
    out.theta.push_back(theta);
    out.tip.push_back(tip);
    if (k == kSteps) break;
    const Eigen::Vector2d feedforward = design.torque(p, t) + kp.cwiseProduct(design.desiredAngle(t) - theta) +
                                        kd.cwiseProduct(design.desiredVelocity(t) - velocity);
    Eigen::Vector2d torque = feedforward;
    if (lqr) {
      if (k == 0) {
        startTorque = feedforward;
        startTip = tip;
      }
      for (std::size_t i = 0; i < 2; ++i) {
        const auto j = static_cast<Eigen::Index>(i);
        torque(j) -= (links[i].gain * estimate[i])(0);  // eq 88
        estimate[i] = observer[i].A * estimate[i] +
                      observer[i].B * Eigen::Vector2d(feedforward(j) - startTorque(j), tip(j) - startTip(j));
      }
    }
    stepper->advance(x, torque, kStep);
  }
  return out;
}

void expectEqualsDirect(const Csv& csv, const Direct& direct) {
  const auto t = csv.values("time");
  ASSERT_EQ(t.size(), direct.theta.size());
  const auto a1 = csv.values("plant.jointAngle[1]"), a2 = csv.values("plant.jointAngle[2]");
  const auto u1 = csv.values("plant.tipDeflection[1]"), u2 = csv.values("plant.tipDeflection[2]");
  double angleGap = 0, tipGap = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    angleGap = std::max({angleGap, std::abs(a1[k] - direct.theta[k](0)), std::abs(a2[k] - direct.theta[k](1))});
    tipGap = std::max({tipGap, std::abs(u1[k] - direct.tip[k](0)), std::abs(u2[k] - direct.tip[k](1))});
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

void expectTargetsReached(const Csv& csv) {
  // The figures of docs/two_link.md (ctest -V prints them; the move starts at 0.1 s).
  std::printf("final angles %.3f and %.3f deg; within 0.5 deg from %.3f s and %.3f s; residual tip "
              "amplitude from 1.5 s %.3f mm and %.3f mm, from 2 s %.3f mm and %.3f mm\n",
              csv.values("plant.jointAngle[1]").back() / kDegree, csv.values("plant.jointAngle[2]").back() / kDegree,
              reachedFor(csv, "plant.jointAngle[1]", 30 * kDegree, 0.5 * kDegree),
              reachedFor(csv, "plant.jointAngle[2]", -30 * kDegree, 0.5 * kDegree),
              residual(csv, "plant.tipDeflection[1]", 1.5) * 1e3, residual(csv, "plant.tipDeflection[2]", 1.5) * 1e3,
              residual(csv, "plant.tipDeflection[1]", 2.0) * 1e3, residual(csv, "plant.tipDeflection[2]", 2.0) * 1e3);
  // The seed's manoeuvre: +30 deg and -30 deg. The PD holds the joints against the gravity the
  // rigid eq 60 misses (link 1's sag, 27 mm: a moment the 30 N m/rad gain resists): within 0.5 deg.
  EXPECT_NEAR(csv.values("plant.jointAngle[1]").back(), 30 * kDegree, 0.5 * kDegree);
  EXPECT_NEAR(csv.values("plant.jointAngle[2]").back(), -30 * kDegree, 0.5 * kDegree);
  EXPECT_NEAR(csv.values("controller.desiredJointAngle[1]").back(), 30 * kDegree, 1e-12);
  EXPECT_NEAR(csv.values("controller.desiredJointAngle[2]").back(), -30 * kDegree, 1e-12);
  // Residual tip vibration after the move (it ends at 0.1 + 1.18 s) under the seed's bounds,
  // 24 mm and 8 mm.
  EXPECT_LT(residual(csv, "plant.tipDeflection[1]", 1.5), 24e-3);
  EXPECT_LT(residual(csv, "plant.tipDeflection[2]", 1.5), 8e-3);
}

}  // namespace

TEST(TwoLinkScenarios, OpenLoopReachesTheSeedsTargetsAndEqualsTheLibraries) {
  const Csv csv = runScenario("two_link_open_loop.ssd");
  expectTargetsReached(csv);
  expectEqualsDirect(csv, directLoop(false));
}

TEST(TwoLinkScenarios, ComputedTorqueReachesTheSeedsTargetsAndEqualsTheLibraries) {
  const Csv csv = runScenario("two_link_computed_torque.ssd");
  expectTargetsReached(csv);
  expectEqualsDirect(csv, directLoop(true));
}

TEST(TwoLinkScenarios, TheSeedsBoundsDoNotBindOnThisArmSoBothRunsAreTheSame) {
  // The predicted residual of the unbounded move is below both bounds, so the braking stays at
  // the acceleration (b = a) and the rotation at the uncontrolled 1.18 s: the two runs coincide.
  const tl::TwoLinkArm arm{tl::TwoLinkParameters{}};
  control::TwoLinkComputedTorqueSpecification spec;
  spec.boundBraking = false;
  const control::TwoLinkComputedTorqueDesign unbounded = control::designTwoLinkComputedTorque(arm, spec);
  ASSERT_LT(unbounded.residualAmplitude(0), 24e-3);
  ASSERT_LT(unbounded.residualAmplitude(1), 8e-3);
  const Csv open = runScenario("two_link_open_loop.ssd");
  const Csv bounded = runScenario("two_link_computed_torque.ssd");
  EXPECT_EQ(open.values("plant.jointAngle[1]"), bounded.values("plant.jointAngle[1]"));
  EXPECT_EQ(open.values("plant.tipDeflection[1]"), bounded.values("plant.tipDeflection[1]"));
}

TEST(TwoLinkScenarios, LqrReachesTheSeedsTargetsAndEqualsTheLibraries) {
  const Csv csv = runScenario("two_link_lqr.ssd");
  expectTargetsReached(csv);
  expectEqualsDirect(csv, directLoop(true, true));
  // The LQR acts: the joint torques differ from the computed-torque controller's feed-forward.
  const auto applied = csv.values("plant.torque[1]"), feedforward = csv.values("controller.torque[1]");
  double largest = 0;
  for (std::size_t k = 0; k < applied.size(); ++k) largest = std::max(largest, std::abs(applied[k] - feedforward[k]));
  std::printf("largest LQR correction on joint 1: %.3g N m\n", largest);
  EXPECT_GT(largest, 0.0);
}
