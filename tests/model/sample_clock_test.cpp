// SampleClock: the instants t_j = t0 + j T due at a communication point, against the closed form
// j = floor((t + slack - t0) / T) (away from the rounding band around an instant), and in constant
// time for steps of any length (the API fuzzing found steps of 1e300 s and 1e12 s hanging the
// sampled FMUs: the clock walked instant by instant).
#include "model/sample_clock.hpp"

#include "common/error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>

namespace flexarm::model {
namespace {

TEST(SampleClock, TheDueInstantIsTheLatestReachedAndNotYetCommitted) {
  SampleClock clock(0.5, 1e-3);
  EXPECT_FALSE(clock.due(0.4999));
  EXPECT_EQ(clock.due(0.5), 0);
  EXPECT_EQ(clock.due(0.5 + 2.5e-3), 2);
  clock.commit(2);
  EXPECT_FALSE(clock.due(0.5 + 2.9e-3));
  EXPECT_EQ(clock.due(0.5 + 3e-3), 3);  // 0.5 + 3 T up to rounding counts as reached
}

TEST(SampleClock, LongStepsGiveTheClosedFormIndex) {
  const double t0 = 0.25, T = 1e-3;
  SampleClock clock(t0, T);
  clock.commit(0);
  // The instants reached are t0 + j T <= t + 1e-9 t (the relative slack of reached(), which at
  // t = 1e12 s spans a million periods); none of these points lies within rounding of an instant.
  for (double t : {7.0004, 123.4567, 1e3 + 0.5e-3, 1e6 + 0.25e-3, 3.3e9 + 0.5e-3, 1e12 + 0.5e-3}) {
    const double periods = (t + 1e-9 * t - t0) / T;
    EXPECT_EQ(clock.due(t), static_cast<std::int64_t>(std::floor(periods))) << t;
  }
}

TEST(SampleClock, AStepToAnAstronomicalTimeSaturatesInsteadOfHangingOrOverflowing) {
  SampleClock clock(0.0, 1e-3);
  EXPECT_EQ(clock.due(1e300), SampleClock::kMaxIndex);
  EXPECT_EQ(clock.due(std::numeric_limits<double>::infinity()), SampleClock::kMaxIndex);
  EXPECT_FALSE(clock.due(std::numeric_limits<double>::quiet_NaN()));
  clock.commit(SampleClock::kMaxIndex);
  EXPECT_EQ(clock.nextIndex(), SampleClock::kMaxIndex + 1);
}

TEST(SampleClock, AnIndexFromAForgedStateIsRefusedAndCommitNeverOverflows) {
  // The soak's API fuzzing restored a state whose next index was 2^63 - 1, and commit added one.
  SampleClock clock(0.0, 1e-3);
  const std::int64_t largest = std::numeric_limits<std::int64_t>::max();
  EXPECT_THROW(clock.restore(largest), Error);
  EXPECT_THROW(clock.restore(-1), Error);
  EXPECT_EQ(clock.nextIndex(), 0);  // unchanged by the refused restores
  clock.restore(SampleClock::kMaxIndex + 1);
  EXPECT_EQ(clock.nextIndex(), SampleClock::kMaxIndex + 1);
  clock.commit(largest);
  EXPECT_EQ(clock.nextIndex(), SampleClock::kMaxIndex + 1);
}

}  // namespace
}  // namespace flexarm::model
