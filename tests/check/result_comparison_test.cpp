// The FMI cross-check comparison (tools/check/result_comparison.hpp, FMPy's validate_signal and
// validate_result). Every expected count is derived by hand from the rule:
//   band half-width w = 0.1 (max - min) of the reference, or 0.1 |c| for a constant c (0.5 for 0);
//   the reference resampled on 1000 points t_j = j / 999 (for a span [0, 1]); the band's edges at t_j
//   are the min and max over j-10 .. j+9, minus and plus w; result samples at the first and last
//   reference times are never counted; a variable fails at 10 % of its samples outside.
#include "tools/check/result_comparison.hpp"

#include "common/error.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace flexarm::check {
namespace {

TimeSeries series(const std::string& name, std::vector<double> time, std::vector<double> values) {
  TimeSeries s;
  s.names = {name};
  s.time = std::move(time);
  s.columns = {std::move(values)};
  return s;
}

// n + 1 samples t = i / n of f(t).
TimeSeries sampled(const std::string& name, int n, const std::function<double(double)>& f) {
  TimeSeries s;
  s.names = {name};
  s.columns.assign(1, {});
  for (int i = 0; i <= n; ++i) {
    const double t = static_cast<double>(i) / n;
    s.time.push_back(t);
    s.columns[0].push_back(f(t));
  }
  return s;
}

// A constant reference 1 over [0, 1]: w = 0.1 |1| = 0.1, the band is [0.9, 1.1] everywhere.
const TimeSeries kConstantOne = series("y", {0.0, 1.0}, {1.0, 1.0});

TEST(ResultComparison, AResultWithinTheConstantBandPasses) {
  const ComparisonResult r = compareWithReference(sampled("y", 10, [](double) { return 1.05; }), kConstantOne);
  ASSERT_EQ(r.variables.size(), 1u);
  EXPECT_EQ(r.variables[0].outside, 0u);
  EXPECT_TRUE(r.passed);
}

TEST(ResultComparison, AResultBeyondTheConstantBandFailsAtEveryInnerSample) {
  // 1.2 > 1.1 at all 11 samples; the first and the last (t = 0 and t = 1) are not counted: 9 of 11.
  const ComparisonResult r = compareWithReference(sampled("y", 10, [](double) { return 1.2; }), kConstantOne);
  EXPECT_EQ(r.variables[0].outside, 9u);
  EXPECT_DOUBLE_EQ(r.variables[0].fraction, 9.0 / 11.0);
  EXPECT_FALSE(r.passed);
  EXPECT_DOUBLE_EQ(r.variables[0].firstOutsideTime.value(), 0.1);
}

TEST(ResultComparison, AZeroReferenceGetsAHalfUnitBand) {
  const TimeSeries zero = series("y", {0.0, 1.0}, {0.0, 0.0});
  EXPECT_TRUE(compareWithReference(sampled("y", 10, [](double) { return 0.45; }), zero).passed);
  EXPECT_EQ(compareWithReference(sampled("y", 10, [](double) { return 0.55; }), zero).variables[0].outside, 9u);
}

// The ramp y = t: range 1, w = 0.1; the upper edge at t is t + 9/999 + 0.1 = t + 0.10901 (up to
// the clip at 1.1), the lower t - 10/999 - 0.1.
const TimeSeries kRamp = series("y", {0.0, 1.0}, {0.0, 1.0});

TEST(ResultComparison, AnOffsetBelowTheWidenedRampBandPasses) {
  const ComparisonResult r = compareWithReference(sampled("y", 100, [](double t) { return t + 0.105; }), kRamp);
  EXPECT_EQ(r.variables[0].outside, 0u);
  EXPECT_TRUE(r.passed);
}

TEST(ResultComparison, AnOffsetBeyondTheWidenedRampBandFailsAtTheNinetyNineInnerSamples) {
  const ComparisonResult r = compareWithReference(sampled("y", 100, [](double t) { return t + 0.115; }), kRamp);
  EXPECT_EQ(r.variables[0].outside, 99u);
  EXPECT_FALSE(r.passed);
}

TEST(ResultComparison, NineOutliersInAHundredPassAndTenFail) {
  // 100 samples t = i / 99 on the ramp; k inner samples moved up by 1 (far outside).
  auto withOutliers = [](int k) {
    TimeSeries s = sampled("y", 99, [](double t) { return t; });
    for (int i = 1; i <= k; ++i) s.columns[0][static_cast<std::size_t>(5 * i)] += 1.0;
    return s;
  };
  const ComparisonResult nine = compareWithReference(withOutliers(9), kRamp);
  EXPECT_EQ(nine.variables[0].outside, 9u);
  EXPECT_TRUE(nine.passed);
  const ComparisonResult ten = compareWithReference(withOutliers(10), kRamp);
  EXPECT_EQ(ten.variables[0].outside, 10u);
  EXPECT_FALSE(ten.passed);  // FMPy passes rel_out < 0.1 only
}

TEST(ResultComparison, TheWideningAcceptsAStepOneGridPointLateAndAOnePointWindowDoesNot) {
  // A step 0 -> 1 at t = 0.5 (a repeated time). Grid points j <= 499 (t <= 0.4995) resample to 0,
  // j >= 500 to 1. A result still at 0 at t = 0.504: with the 20-point window the lower edge there
  // is 0 - 0.1 (the window reaches back to j = 493); with a window of 1 point it is 1 - 0.1.
  const TimeSeries step = series("y", {0.0, 0.5, 0.5, 1.0}, {0.0, 0.0, 1.0, 1.0});
  const TimeSeries late = series("y", {0.0, 0.25, 0.504, 0.75, 1.0}, {0.0, 0.0, 0.0, 1.0, 1.0});
  EXPECT_EQ(compareWithReference(late, step).variables[0].outside, 0u);
  ComparisonSettings narrow;
  narrow.window = 1;
  const ComparisonResult r = compareWithReference(late, step, {}, narrow);
  EXPECT_EQ(r.variables[0].outside, 1u);  // 1 of 5 = 20 %
  EXPECT_FALSE(r.passed);
}

TEST(ResultComparison, ANanSampleCountsAsOutside) {
  TimeSeries r = sampled("y", 10, [](double) { return 1.0; });
  r.columns[0][3] = std::nan("");
  EXPECT_EQ(compareWithReference(r, kConstantOne).variables[0].outside, 1u);
}

TEST(ResultComparison, FewerThanTwoSamplesFail) {
  const ComparisonResult r = compareWithReference(series("y", {0.5}, {1.0}), kConstantOne);
  EXPECT_EQ(r.variables[0].fraction, 1.0);
  EXPECT_FALSE(r.passed);
}

TEST(ResultComparison, AReferenceColumnTheResultLacksIsListedAndNotCompared) {
  TimeSeries reference = kConstantOne;
  reference.names.push_back("z");
  reference.columns.push_back({0.0, 0.0});
  const ComparisonResult r = compareWithReference(sampled("y", 10, [](double) { return 1.0; }), reference);
  EXPECT_EQ(r.notInResult, (std::vector<std::string>{"z"}));
  EXPECT_EQ(r.variables.size(), 1u);
  EXPECT_TRUE(r.passed);
}

TEST(ResultComparison, TheLargestDeviationIsTakenAtTheReferenceTimes) {
  // Reference y = t at t = 0, 0.5, 1; result y = t + 0.01 t^2 sampled every 0.25: at t = 1 it is
  // 1.01, the largest deviation 0.01; at t = 0.5 it is 0.0025.
  const TimeSeries reference = series("y", {0.0, 0.5, 1.0}, {0.0, 0.5, 1.0});
  const ComparisonResult r = compareWithReference(sampled("y", 4, [](double t) { return t + 0.01 * t * t; }), reference);
  EXPECT_NEAR(r.variables[0].largestDeviation, 0.01, 1e-15);
  EXPECT_EQ(r.variables[0].range, 1.0);
}

TEST(ResultComparison, RowsFedOneAtATimeResampleAtTheReferenceTimesAsATableWould) {
  // Result rows (t, y): (0, 0), (0.5, 1), (0.5, 3) (an event: the later row holds from 0.5 on),
  // (1, 3). At the reference times 0.25, 0.5, 0.75 the result is 0.5 (halfway from 0 to 1), 3 and
  // 3; against the reference 0.4, 2.5, 3.2 the deviations are 0.1, 0.5 and 0.2.
  const TimeSeries reference = series("y", {0.25, 0.5, 0.75}, {0.4, 2.5, 3.2});
  StreamingComparison streaming(reference, {"y"});
  for (const std::vector<double>& row : std::vector<std::vector<double>>{{0.0, 0.0}, {0.5, 1.0}, {0.5, 3.0}, {1.0, 3.0}})
    streaming.add(row);
  EXPECT_EQ(streaming.rows(), 4u);
  EXPECT_EQ(streaming.lastTime(), 1.0);
  const ComparisonResult r = streaming.result();
  ASSERT_EQ(r.variables.size(), 1u);
  EXPECT_NEAR(r.variables[0].largestDeviation, 0.5, 1e-15);
  EXPECT_EQ(r.variables[0].samples, 4u);
  // A row of the wrong width is refused, not misread.
  EXPECT_THROW(streaming.add(std::vector<double>{1.0}), Error);
}

TEST(ResultComparison, AnIntegerResultIsResampledWithAZeroOrderHold) {
  EXPECT_EQ(resampleAt(std::vector<double>{0.0, 1.0}, std::vector<double>{0.0, 10.0}, 0.5, Interpolation::ZeroOrderHold),
            0.0);
  EXPECT_EQ(resampleAt(std::vector<double>{0.0, 1.0}, std::vector<double>{0.0, 10.0}, 0.5, Interpolation::Linear), 5.0);
}

}  // namespace
}  // namespace flexarm::check
