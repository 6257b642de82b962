#pragma once
// The sampling instants t_j = t0 + j T of a sampled-data device (the rig's converters, a control
// computer), seen from the communication points of a co-simulation. An instant is "due" at a
// communication point that has reached it and until the device commits it (at the start of the
// step that leaves the instant): while due, the device's sampled outputs follow its inputs, so a
// master may set and read them several times at that instant. Communication points land on the
// instants only up to rounding (t0 + k h against t0 + j T): a relative 1e-9 counts as reached.
// A coarse step that jumps over instants samples late, at the first point after them.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>

#include "common/error.hpp"

namespace flexarm::model {

class SampleClock {
 public:
  SampleClock(double startTime = 0.0, double period = 1.0) : start_(startTime), period_(period) {}

  double instant(std::int64_t index) const { return start_ + static_cast<double>(index) * period_; }
  double period() const { return period_; }
  double startTime() const { return start_; }

  // The index of the instant due at communication point t, if any: the latest instant <= t not yet
  // committed.
  // Constant time for any step: the index comes from (t + slack - t0) / T, with the slack of
  // reached(), and is then corrected by at most a few instants for rounding. (Stepping instant by
  // instant hung on a step of 1e300 s; and at t = 1e12 s the relative slack alone spans a million
  // periods of 1 ms.) Beyond kMaxIndex periods doubles no longer tell instants apart; the index
  // saturates there.
  std::optional<std::int64_t> due(double t) const {
    if (!reached(t, instant(next_))) return std::nullopt;
    const double periods = (t + slack(t) - start_) / period_;
    if (!(periods < static_cast<double>(kMaxIndex))) return std::max(next_, kMaxIndex);
    std::int64_t j = std::max(next_, static_cast<std::int64_t>(std::floor(periods)));
    for (int k = 0; k < 4 && j > next_ && !reached(t, instant(j)); ++k) --j;
    for (int k = 0; k < 4 && j < kMaxIndex && reached(t, instant(j + 1)); ++k) ++j;
    return j;
  }
  static constexpr std::int64_t kMaxIndex = std::int64_t{1} << 52;
  // Saturates at kMaxIndex + 1, the most due() can ask for (an index from a forged state must not
  // overflow: a soak's API fuzzing found next_ = 2^63 - 1 + 1).
  void commit(std::int64_t index) { next_ = std::max(next_, std::min(index, kMaxIndex) + 1); }

  std::int64_t nextIndex() const { return next_; }
  // Throws flexarm::Error(InvalidArgument) for an index outside [0, kMaxIndex + 1], which no run
  // reaches (a restored FMU state is refused then, and the instance keeps its own).
  void restore(std::int64_t nextIndex) {
    if (nextIndex < 0 || nextIndex > kMaxIndex + 1)
      throw Error(ErrorCode::InvalidArgument, "sample clock: the next sampling index " + std::to_string(nextIndex) +
                                                  " is outside [0, 2^52 + 1]");
    next_ = nextIndex;
  }

  static bool reached(double t, double instant) { return t >= instant - slack(instant); }
  static double slack(double time) { return 1e-9 * std::max(1.0, std::abs(time)); }

 private:
  double start_;
  double period_;
  std::int64_t next_ = 0;
};

}  // namespace flexarm::model
