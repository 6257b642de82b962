// Row comparisons of repeated runs (tools/check/row_difference.hpp): the first differing cell,
// and the relative difference the state round trip judges by, computed by hand here.
#include "tools/check/row_difference.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace flexarm::check {
namespace {

const std::vector<VariableRef> kRecorded = {{"x", md::VariableType::Real, 0}, {"y", md::VariableType::Real, 1}};

TEST(RowDifference, TheFirstCellThatDiffersIsNamedWithBothValues) {
  const std::vector<double> a{0.5, 1.0, 2.0}, b{0.5, 1.0, 2.5};
  const auto d = firstCellDifference(a, b, kRecorded);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->variable, "y");
  EXPECT_EQ(d->time, 0.5);
  EXPECT_EQ(d->first, 2.0);
  EXPECT_EQ(d->second, 2.5);
  EXPECT_FALSE(firstCellDifference(a, a, kRecorded));
  // NaN equals NaN, +0 equals -0.
  EXPECT_FALSE(firstCellDifference(std::vector<double>{0.0, NAN, 0.0}, std::vector<double>{0.0, NAN, -0.0}, kRecorded));
}

TEST(RowDifference, TheRelativeDifferenceIsToTheVariablesLargestMagnitudeInTheFirstRun) {
  // x runs 4, 2, 0 in the first run; the repeat has 4, 2, 1e-6: near zero the difference of 1e-6
  // is 1e-6 / 4 = 2.5e-7 of x's scale, not infinitely far off.
  RelativeDifference d(kRecorded);
  const std::vector<std::vector<double>> first = {{0.0, 4.0, 1.0}, {1.0, 2.0, 1.0}, {2.0, 0.0, 1.0}};
  for (const auto& row : first) d.observeFirst(row);
  d.compare(first[0], first[0]);
  d.compare(first[1], first[1]);
  EXPECT_TRUE(d.identical());
  d.compare(first[2], std::vector<double>{2.0, 1e-6, 1.0});
  EXPECT_FALSE(d.identical());
  EXPECT_DOUBLE_EQ(d.largest(), 1e-6 / 4.0);
  EXPECT_EQ(d.largestAt().variable, "x");
  EXPECT_EQ(d.largestAt().time, 2.0);
  EXPECT_EQ(d.scaleOf("x"), 4.0);
}

TEST(RowDifference, ARepeatBeyondTheScaleIsMeasuredAgainstItsOwnValue) {
  // y is 1 throughout the first run; a repeat of 3 is |3 - 1| / max(1, 3) = 2/3 off.
  RelativeDifference d(kRecorded);
  const std::vector<double> row{0.0, 1.0, 1.0};
  d.observeFirst(row);
  d.compare(row, std::vector<double>{0.0, 1.0, 3.0});
  EXPECT_DOUBLE_EQ(d.largest(), 2.0 / 3.0);
}

TEST(RowDifference, ANanAgainstANumberIsInfinitelyFarOff) {
  RelativeDifference d(kRecorded);
  const std::vector<double> row{0.0, 1.0, 1.0};
  d.observeFirst(row);
  d.compare(row, std::vector<double>{0.0, NAN, 1.0});
  EXPECT_TRUE(std::isinf(d.largest()));
  ASSERT_TRUE(d.firstDifference());
  EXPECT_EQ(d.firstDifference()->variable, "x");
}

}  // namespace
}  // namespace flexarm::check
