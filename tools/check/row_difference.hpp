#pragma once
// Bit-for-bit comparison of recorded runs (rows of time, then the recorded variables), for the
// checks that run the same experiment twice and require the same result: the FMU-state round
// trip (state_round_trip.hpp) and the read-independence rule (read_independence.hpp). NaN equals
// NaN (an FMU may record NaN on purpose); +0 and -0 are equal, as in IEEE comparison.
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "tools/check/experiment.hpp"

namespace flexarm::check {

using Rows = std::vector<std::vector<double>>;

bool sameBits(double a, double b);

struct RowDifference {
  std::size_t firstRows = 0, secondRows = 0;  // when only the number of rows differs
  std::string variable;                       // "time" or a recorded variable; empty for a count
  double time = 0.0;                          // of the first run's row
  double first = 0.0, second = 0.0;

  bool countOnly() const { return variable.empty(); }
};

// The first cell (row by row, column by column) that differs, else a difference in the number of
// rows, else nothing.
std::optional<RowDifference> firstRowDifference(const Rows& first, const Rows& second,
                                                const std::vector<VariableRef>& recorded);

// The first cell of two rows (time first, then `recorded`) that differs, else nothing.
std::optional<RowDifference> firstCellDifference(std::span<const double> first, std::span<const double> second,
                                                 const std::vector<VariableRef>& recorded);

// How far a repeated run strays from the first, cell by cell (both rows: time, then `recorded`):
// the largest difference relative to the larger of the variable's largest magnitude over the first
// run and the repeated value, which keeps a value passing through zero from looking far off.
// Every row of the first run is observed before the first comparison; a comparer serves one
// repeat (make another for the next).
class RelativeDifference {
 public:
  explicit RelativeDifference(const std::vector<VariableRef>& recorded);
  void observeFirst(std::span<const double> first);
  void compare(std::span<const double> first, std::span<const double> repeat);
  bool identical() const { return !first_; }
  const std::optional<RowDifference>& firstDifference() const { return first_; }
  // The largest relative difference and where: cell and values (NaN against a number: infinite).
  double largest() const { return largest_; }
  const RowDifference& largestAt() const { return largestAt_; }
  double scaleOf(const std::string& variable) const;

 private:
  const std::vector<VariableRef>& recorded_;
  std::vector<double> scale_;  // per column, time first
  std::optional<RowDifference> first_;
  double largest_ = 0.0;
  RowDifference largestAt_;
};

}  // namespace flexarm::check
