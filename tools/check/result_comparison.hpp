#pragma once
// The result comparison of the FMI cross-checks, as FMPy implements it (fmpy/util.py,
// validate_signal and validate_result; the pass mark is that of fmpy/cross_check/cross_check.py,
// which writes "passed" when rel_out < 0.1):
//   1. the reference y_ref(t_ref) is resampled onto num = 1000 equidistant times spanning the
//      reference (linear interpolation for Real results, a zero-order hold for Integer, Boolean
//      and Enumeration); repeated reference times are first made strictly increasing by adding
//      1e-13;
//   2. the band half-width is w = dy (max - min) of the resampled reference, dy = 0.1 (10 % of
//      the range); for a constant reference w = 0.5 when it is 0, else 0.1 |value|;
//   3. the band is widened over neighbouring samples: its lower edge at resampled point j is the
//      minimum of the resampled reference over the dx = 20 points j-10 .. j+9 minus w, its upper
//      edge the maximum plus w (scipy's minimum_filter1d/maximum_filter1d of size 20, the window
//      clipped at the ends);
//   4. both edges are interpolated linearly to the result's own times, and a result sample is
//      outside when it is below the lower or above the upper edge; samples at or beyond the first
//      and last reference times are never counted;
//   5. the fraction outside is counted over all result samples; a variable fails when it is at
//      least maxOutsideFraction (0.1), and so does a result with fewer than 2 samples.
// One deliberate difference: a NaN or infinite result sample counts as outside (numpy's
// comparisons would let a NaN pass). Beside the verdict each variable gets the largest deviation
// of the result, resampled at the reference's own times, from the reference: the band says
// whether two tools agree, the deviation how closely.
//
// The result is compared row by row as it arrives (StreamingComparison): only the reference and
// its bands are held, so the comparison of an experiment of any length takes the same memory.
#include <cstddef>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "tools/check/cross_check_files.hpp"

namespace flexarm::check {

enum class Interpolation { Linear, ZeroOrderHold };

struct ComparisonSettings {
  double bandFraction = 0.1;        // dy
  std::size_t window = 20;          // dx, in resampled points
  std::size_t bandPoints = 1000;    // num
  double maxOutsideFraction = 0.1;  // fails at this fraction or more
};

struct SignalBand {
  std::vector<double> time;   // the resampled grid
  std::vector<double> lower;
  std::vector<double> upper;
  std::vector<bool> outside;  // per result sample
  std::size_t outsideCount = 0;
};

// Steps 1-4 for one signal. Throws flexarm::Error(InvalidArgument) for empty or mismatched input.
SignalBand validateSignal(std::span<const double> time, std::span<const double> values,
                          std::span<const double> referenceTime, std::span<const double> referenceValues,
                          Interpolation interpolation, const ComparisonSettings& settings = {});

struct VariableComparison {
  std::string name;
  std::size_t samples = 0;
  std::size_t outside = 0;
  double fraction = 0.0;  // outside / samples (1 for fewer than 2 samples)
  bool passed = false;
  std::optional<double> firstOutsideTime;
  double range = 0.0;              // max - min of the reference samples
  double largestDeviation = 0.0;   // max |result(t_ref) - reference| over the reference's samples
};

// The result resampled at t (linear or zero-order hold between its rows; held beyond its ends).
double resampleAt(std::span<const double> time, std::span<const double> values, double t, Interpolation kind);

struct ComparisonResult {
  std::vector<VariableComparison> variables;  // in the reference's column order
  std::vector<std::string> notInResult;       // reference columns the result does not have
  double largestFraction = 0.0;               // FMPy's rel_out
  bool passed = false;                        // every compared variable passed, and at least one was compared
};

// The comparison of result rows that arrive one at a time, in time order: time first, then the
// variables `resultNames` in that order. Holds the reference's bands and, per variable, the last
// row; add() costs O(log bandPoints) per variable.
class StreamingComparison {
 public:
  // `interpolation` gives the kind per variable name (Linear when absent). Throws
  // flexarm::Error(InvalidArgument) when the reference's columns do not match its times.
  StreamingComparison(const TimeSeries& reference, const std::vector<std::string>& resultNames,
                      const std::map<std::string, Interpolation>& interpolation = {},
                      const ComparisonSettings& settings = {});
  StreamingComparison(const StreamingComparison&) = delete;
  StreamingComparison& operator=(const StreamingComparison&) = delete;
  ~StreamingComparison();

  // One row; throws flexarm::Error(InvalidArgument) when it has not 1 + resultNames.size() values.
  void add(std::span<const double> row);
  std::size_t rows() const { return rows_; }
  double lastTime() const { return lastTime_; }  // of the last row added (NaN before the first)
  // The comparison of the rows so far.
  ComparisonResult result() const;

 private:
  struct Variable;
  const TimeSeries& reference_;
  ComparisonSettings settings_;
  std::size_t width_ = 0;
  std::vector<Variable> variables_;
  std::vector<std::string> notInResult_;
  std::size_t rows_ = 0;
  double lastTime_;
};

// Compares every reference column that the result also has. `interpolation` gives the kind per
// variable name (Linear when absent).
ComparisonResult compareWithReference(const TimeSeries& result, const TimeSeries& reference,
                                      const std::map<std::string, Interpolation>& interpolation = {},
                                      const ComparisonSettings& settings = {});

}  // namespace flexarm::check
