// The cross-check sets the build writes for the project's FMUs (tools/crosscheck): they follow the
// FMI cross-check rules, and the references show what the models must do, derived independently
// of the code that computed them (seed 000 and the rig's data).
#include "tools/crosscheck/cross_check_set.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "check_test_support.hpp"
#include "modelDescription/parser.hpp"
#include "tools/check/cross_check_files.hpp"

namespace flexarm::crosscheck {
namespace {

using namespace check::testing;

const std::vector<std::string> kModels = {"FlexibleArm", "TwoLinkArm", "BangBangTorque", "RigAdapter", "LqrController",
                                          "ComputedTorqueController", "TwoLinkComputedTorque", "TwoLinkLqr"};

// The value of column `name` of a series at its first row with time >= t.
double at(const check::TimeSeries& s, const std::string& name, double t) {
  const int c = s.columnOf(name);
  if (c < 0) throw std::runtime_error("no column " + name);
  for (std::size_t r = 0; r < s.rows(); ++r)
    if (s.time[r] >= t - 1e-12) return s.columns[static_cast<std::size_t>(c)][r];
  throw std::runtime_error("no row at " + std::to_string(t));
}

class CrossCheckSetOf : public ::testing::TestWithParam<std::string> {};

TEST_P(CrossCheckSetOf, FollowsTheCrossCheckFileRules) {
  const std::string model = GetParam();
  const md::ModelDescription d = md::parseModelDescriptionFile(stagedFile(model, "modelDescription.xml"));
  const check::ReferenceOptions options = check::readReferenceOptions(crossCheckFile(model, "_ref.opt"));
  const check::TimeSeries reference = check::readCrossCheckCsv(crossCheckFile(model, "_ref.csv"));
  EXPECT_LE(std::filesystem::file_size(crossCheckFile(model, "_ref.csv")), check::kMaxCrossCheckFileBytes);
  EXPECT_LE(reference.names.size(), 10u);
  EXPECT_EQ(reference.timeName, "time");
  EXPECT_EQ(reference.time.front(), options.startTime);  // "must contain StartTime and EndTime"
  EXPECT_EQ(reference.time.back(), options.stopTime);
  EXPECT_EQ(readBytes(crossCheckFile(model, "_ref.csv")).front(), '"') << "names are quoted";
  for (const std::string& name : reference.names) EXPECT_NE(d.findVariable(name), nullptr) << name;

  std::vector<std::string> declaredInputs;
  for (const md::ScalarVariable& v : d.modelVariables)
    if (v.causality == md::Causality::Input) declaredInputs.push_back(v.name);
  const bool hasInputFile = std::filesystem::exists(crossCheckFile(model, "_in.csv"));
  EXPECT_EQ(hasInputFile, !declaredInputs.empty());
  if (hasInputFile) {
    const check::TimeSeries inputs = check::readCrossCheckCsv(crossCheckFile(model, "_in.csv"));
    EXPECT_EQ(inputs.names, declaredInputs);  // "must match the input variables"
    EXPECT_LE(std::filesystem::file_size(crossCheckFile(model, "_in.csv")), check::kMaxCrossCheckFileBytes);
    EXPECT_LE(inputs.time.front(), options.startTime);
    EXPECT_GE(inputs.time.back(), options.stopTime);
  }
}

INSTANTIATE_TEST_SUITE_P(CrossCheckSets, CrossCheckSetOf, ::testing::ValuesIn(kModels),
                         [](const ::testing::TestParamInfo<std::string>& parameter) { return parameter.param; });

TEST(CrossCheckSets, TheBangBangReferenceIsTheSeedsProfile) {
  // Seed 000 eq 17 with r = 0.3 N m, a = 0.2 s, b = 0.5 s, c = 0.8 s.
  const check::TimeSeries r = check::readCrossCheckCsv(crossCheckFile("BangBangTorque", "_ref.csv"));
  EXPECT_EQ(at(r, "torque", 0.1), 0.0);
  EXPECT_EQ(at(r, "torque", 0.2), 0.3);
  EXPECT_EQ(at(r, "torque", 0.5), -0.3);
  EXPECT_EQ(at(r, "torque", 0.8), 0.0);
}

TEST(CrossCheckSets, TheArmTurnsByTheRigidBodyAngleOfTheBangBangTorque) {
  // After the torque ends the arm coasts at rest on average: the mean hub angle over 0.8..3 s is
  // the rigid-body rotation r (b - a)^2 / J with J = I_H + rho A L^3 / 3 + M_p L^2
  // = 5.8598e-4 + 2710 * 19.008e-3 * 3.2004e-3 * 0.9^3 / 3 + 0.02 * 0.81 = 0.056844 kg m2.
  const double J = 5.8598e-4 + 2710.0 * 19.008e-3 * 3.2004e-3 * 0.729 / 3.0 + 0.02 * 0.81;
  const double rigid = 0.3 * 0.3 * 0.3 / J;
  const check::TimeSeries r = check::readCrossCheckCsv(crossCheckFile("FlexibleArm", "_ref.csv"));
  double sum = 0.0;
  int count = 0;
  for (std::size_t i = 0; i < r.rows(); ++i)
    if (r.time[i] >= 0.8) {
      sum += r.columns[0][i];
      ++count;
    }
  EXPECT_NEAR(sum / count, rigid, 0.01 * rigid);
  EXPECT_NEAR(at(r, "totalHubAxisInertia", 0.0), J, 1e-9);
}

TEST(CrossCheckSets, TheRigSaturatesAtItsFullScaleWhileTheCommandExceedsIt) {
  // Full scale K_t min(I_max, gain * V_range) = 0.0341 * min(10, 10) = 0.341 N m, below the 0.36 N m
  // command; one encoder count is 2 pi / (2048 * 4) rad.
  const check::TimeSeries r = check::readCrossCheckCsv(crossCheckFile("RigAdapter", "_ref.csv"));
  EXPECT_NEAR(at(r, "maximumTorque", 0.0), 0.341, 1e-12);
  EXPECT_NEAR(at(r, "encoderResolution", 0.0), 2.0 * std::numbers::pi / 8192.0, 1e-15);
  EXPECT_EQ(at(r, "saturated", 0.35), 1.0);
  EXPECT_NEAR(at(r, "torque", 0.35), 0.341, 0.341 / 2048.0);
  EXPECT_NEAR(at(r, "torque", 0.65), -0.341, 0.341 / 2048.0);
  EXPECT_EQ(at(r, "saturated", 0.95), 0.0);
  EXPECT_EQ(at(r, "torque", 0.95), 0.0);
}

TEST(CrossCheckSets, TheLqrLoopMovesTheHubTowardsThirtyDegreesWithinTheTorqueLimit) {
  const check::TimeSeries in = check::readCrossCheckCsv(crossCheckFile("LqrController", "_in.csv"));
  const check::TimeSeries r = check::readCrossCheckCsv(crossCheckFile("LqrController", "_ref.csv"));
  const double target = std::numbers::pi / 6.0;
  EXPECT_NEAR(at(in, "measuredHubAngle", 1.0), target, 0.1 * target);
  for (double u : r.columns[0]) EXPECT_LE(std::abs(u), 0.3 + 1e-12);
  EXPECT_EQ(at(r, "torqueCommand", 0.0), 0.3);  // a 30 deg error saturates the first command
}

TEST(CrossCheckSets, TheComputedTorqueMoveEndsThirtyDegreesFromTheMeasuredStartAngle) {
  const check::TimeSeries r = check::readCrossCheckCsv(crossCheckFile("ComputedTorqueController", "_ref.csv"));
  EXPECT_NEAR(at(r, "desiredHubAngle", 0.0), 0.1, 1e-12);  // the arm rests at 0.1 rad at t0
  EXPECT_NEAR(at(r, "desiredHubAngle", 2.0), 0.1 + std::numbers::pi / 6.0, 1e-9);
  EXPECT_EQ(at(r, "torqueCommand", 0.05), 0.0);   // before the move starts at 0.1 s
  EXPECT_EQ(at(r, "torqueCommand", 2.0), 0.0);    // after it
  // The impulses balance: tau_a T_a = tau_b T_b (the hub stops).
  const double accelerationDuration = at(r, "accelerationDuration", 0.0);
  const double brakingDuration = at(r, "brakingDuration", 0.0);
  EXPECT_NEAR(at(r, "torqueCommand", 0.1) * accelerationDuration, at(r, "brakingTorque", 0.0) * brakingDuration, 1e-12);
}

TEST(CrossCheckSets, AReferenceLargerThanOneMegabyteIsThinnedKeepingTheLastRow) {
  ScratchFolder scratch;
  CrossCheckSet set;
  set.model = "Big";
  set.options = {0.0, 1.0, 1e-5, 1e-6, std::nullopt, std::nullopt};
  set.reference = emptySeries({"a", "b", "c", "d", "e", "f", "g", "h"});
  for (int i = 0; i <= 100000; ++i)
    appendRow(set.reference, i * 1e-5, std::vector<double>(8, 1.0 / 3.0 + i));
  writeCrossCheckSet(set, scratch.path());
  const std::filesystem::path file = scratch.path() / "Big" / "Big_ref.csv";
  EXPECT_LE(std::filesystem::file_size(file), check::kMaxCrossCheckFileBytes);
  const check::TimeSeries back = check::readCrossCheckCsv(file);
  EXPECT_EQ(back.time.back(), 1.0);
  EXPECT_LT(back.rows(), set.reference.rows());
}

}  // namespace
}  // namespace flexarm::crosscheck
