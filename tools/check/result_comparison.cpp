#include "tools/check/result_comparison.hpp"

#include <algorithm>
#include <cmath>

#include "common/error.hpp"

namespace flexarm::check {
namespace {

// numpy.linspace(first, last, n): first + j (last - first) / (n - 1), the last point exactly `last`.
std::vector<double> linspace(double first, double last, std::size_t n) {
  std::vector<double> grid(n);
  const double step = n > 1 ? (last - first) / static_cast<double>(n - 1) : 0.0;
  for (std::size_t j = 0; j < n; ++j) grid[j] = first + static_cast<double>(j) * step;
  if (n > 1) grid.back() = last;
  return grid;
}

// scipy.interpolate.interp1d on strictly increasing x, evaluated inside [x0, x_last]. 'zero' is
// a zero-order spline: on [x_i, x_i+1) the value y_i, at the last knot the last interval's y.
double interp1d(std::span<const double> x, std::span<const double> y, double at, Interpolation kind) {
  std::size_t i = static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), at) - x.begin());
  i = i == 0 ? 0 : i - 1;
  if (i >= x.size() - 1) i = x.size() - 2;  // at == x_last belongs to the last interval
  if (kind == Interpolation::ZeroOrderHold) return y[i];
  const double w = (at - x[i]) / (x[i + 1] - x[i]);
  return y[i] + w * (y[i + 1] - y[i]);
}

// numpy.interp: linear, clamped to the end values outside xp.
double npInterp(std::span<const double> xp, std::span<const double> fp, double at) {
  if (at <= xp.front()) return fp.front();
  if (at >= xp.back()) return fp.back();
  const std::size_t i = static_cast<std::size_t>(std::upper_bound(xp.begin(), xp.end(), at) - xp.begin()) - 1;
  const double w = (at - xp[i]) / (xp[i + 1] - xp[i]);
  return fp[i] + w * (fp[i + 1] - fp[i]);
}

}  // namespace

double resampleAt(std::span<const double> time, std::span<const double> values, double t, Interpolation kind) {
  if (time.empty() || time.size() != values.size())
    throw Error(ErrorCode::InvalidArgument, "resampleAt: one value per time is required");
  if (t <= time.front()) return values.front();
  if (t >= time.back()) return values.back();
  // The last row at or before t: a repeated time (an event) gives its later value.
  const std::size_t i = static_cast<std::size_t>(std::upper_bound(time.begin(), time.end(), t) - time.begin()) - 1;
  if (kind == Interpolation::ZeroOrderHold || time[i] == t) return values[i];
  const double w = (t - time[i]) / (time[i + 1] - time[i]);
  return values[i] + w * (values[i + 1] - values[i]);
}

namespace {

// Steps 1-3 for one reference signal (at least 2 samples): the band, without result samples.
SignalBand bandOf(std::span<const double> referenceTime, std::span<const double> referenceValues, Interpolation interpolation,
            const ComparisonSettings& settings) {
  SignalBand band;
  band.time = linspace(referenceTime.front(), referenceTime.back(), settings.bandPoints);

  // Strictly increasing reference times (FMPy adds 1e-13 to repeated ones; nextafter where 1e-13
  // is below the spacing of doubles, so that the loop always ends).
  std::vector<double> tRef(referenceTime.begin(), referenceTime.end());
  for (std::size_t i = 1; i < tRef.size(); ++i) {
    while (tRef[i - 1] >= tRef[i]) {
      const double bumped = tRef[i] + 1e-13;
      tRef[i] = bumped > tRef[i] ? bumped : std::nextafter(tRef[i], INFINITY);
    }
  }
  std::vector<double> resampled(band.time.size());
  for (std::size_t j = 0; j < band.time.size(); ++j)
    resampled[j] = interp1d(tRef, referenceValues, band.time[j], interpolation);

  const auto [minIt, maxIt] = std::minmax_element(resampled.begin(), resampled.end());
  const double lowest = *minIt, highest = *maxIt;
  double w = 0.0;
  if (lowest == highest) {
    w = lowest == 0.0 ? 0.5 : std::abs(lowest) * settings.bandFraction;
  } else {
    w = (highest - lowest) * settings.bandFraction;
  }

  // Window [j - dx/2, j + dx - dx/2 - 1], as scipy's filters place an even-sized window.
  const std::size_t n = resampled.size();
  const std::size_t before = settings.window / 2;
  const std::size_t after = settings.window - before - 1;
  band.lower.resize(n);
  band.upper.resize(n);
  for (std::size_t j = 0; j < n; ++j) {
    const std::size_t first = j >= before ? j - before : 0;
    const std::size_t last = std::min(n - 1, j + after);
    const auto [lo, hi] = std::minmax_element(resampled.begin() + static_cast<std::ptrdiff_t>(first),
                                              resampled.begin() + static_cast<std::ptrdiff_t>(last) + 1);
    band.lower[j] = *lo - w;
    band.upper[j] = *hi + w;
  }
  return band;
}

// Step 4 for one result sample: nullopt when it is not counted (at or beyond the reference's ends).
std::optional<bool> outsideBand(const SignalBand& band, double t, double y) {
  if (!(t > band.time.front() && t < band.time.back())) return std::nullopt;
  return !std::isfinite(y) || y < npInterp(band.time, band.lower, t) || y > npInterp(band.time, band.upper, t);
}

void checkSignalArguments(std::span<const double> time, std::span<const double> values,
                          std::span<const double> referenceTime, std::span<const double> referenceValues) {
  if (time.size() != values.size() || referenceTime.size() != referenceValues.size())
    throw Error(ErrorCode::InvalidArgument, "validateSignal: one value per time is required");
}

}  // namespace

SignalBand validateSignal(std::span<const double> time, std::span<const double> values,
                          std::span<const double> referenceTime, std::span<const double> referenceValues,
                          Interpolation interpolation, const ComparisonSettings& settings) {
  checkSignalArguments(time, values, referenceTime, referenceValues);
  if (time.empty()) throw Error(ErrorCode::InvalidArgument, "validateSignal: the result has no samples");
  if (referenceTime.size() < 2 || settings.bandPoints < 2 || settings.window < 1)
    throw Error(ErrorCode::InvalidArgument, "validateSignal: the reference needs at least 2 samples");
  SignalBand band = bandOf(referenceTime, referenceValues, interpolation, settings);
  band.outside.assign(time.size(), false);
  for (std::size_t i = 0; i < time.size(); ++i) {
    if (outsideBand(band, time[i], values[i]).value_or(false)) {
      band.outside[i] = true;
      ++band.outsideCount;
    }
  }
  return band;
}

// ---- StreamingComparison --------------------------------------------------------------------

// One compared variable: its band, and the streaming form of resampleAt at the reference's
// times, which needs only the previous row: a reference time t_r before the new row's time t
// lies between the previous row and this one (or is that row's own time, and a later row at the
// same time replaces it, as resampleAt takes the last row at or before t_r).
struct StreamingComparison::Variable {
  VariableComparison comparison;
  std::size_t resultColumn = 0;     // in a row, time being 0
  std::size_t referenceColumn = 0;
  Interpolation kind = Interpolation::Linear;
  std::optional<SignalBand> band;   // without one (a reference of fewer than 2 rows) it fails
  std::size_t nextReference = 0;
  bool hasPrevious = false;
  double previousTime = 0.0, previousValue = 0.0;
};

StreamingComparison::StreamingComparison(const TimeSeries& reference, const std::vector<std::string>& resultNames,
                                         const std::map<std::string, Interpolation>& interpolation,
                                         const ComparisonSettings& settings)
    : reference_(reference), settings_(settings), width_(resultNames.size() + 1), lastTime_(NAN) {
  reference.requireConsistent();
  for (std::size_t c = 0; c < reference.names.size(); ++c) {
    const std::string& name = reference.names[c];
    const auto at = std::find(resultNames.begin(), resultNames.end(), name);
    if (at == resultNames.end()) {
      notInResult_.push_back(name);
      continue;
    }
    Variable v;
    v.comparison.name = name;
    v.resultColumn = static_cast<std::size_t>(at - resultNames.begin()) + 1;
    v.referenceColumn = c;
    const auto kindIt = interpolation.find(name);
    v.kind = kindIt == interpolation.end() ? Interpolation::Linear : kindIt->second;
    const auto [lo, hi] = std::minmax_element(reference.columns[c].begin(), reference.columns[c].end());
    v.comparison.range = reference.rows() > 0 ? *hi - *lo : 0.0;
    if (reference.rows() >= 2 && settings.bandPoints >= 2 && settings.window >= 1)
      v.band = bandOf(reference.time, reference.columns[c], v.kind, settings);
    variables_.push_back(std::move(v));
  }
}

StreamingComparison::~StreamingComparison() = default;

void StreamingComparison::add(std::span<const double> row) {
  if (row.size() != width_)
    throw Error(ErrorCode::InvalidArgument, "StreamingComparison: a row of " + std::to_string(row.size()) +
                                                " values, not " + std::to_string(width_));
  const double t = row[0];
  ++rows_;
  lastTime_ = t;
  const std::vector<double>& referenceTime = reference_.time;
  for (Variable& v : variables_) {
    const double y = row[v.resultColumn];
    VariableComparison& c = v.comparison;
    if (v.band) {
      if (outsideBand(*v.band, t, y).value_or(false)) {
        if (c.outside == 0) c.firstOutsideTime = t;
        ++c.outside;
      }
    }
    const std::vector<double>& referenceValues = reference_.columns[v.referenceColumn];
    const auto take = [&](double value) {
      const double deviation = std::abs(value - referenceValues[v.nextReference++]);
      c.largestDeviation = std::isnan(deviation) ? INFINITY : std::max(c.largestDeviation, deviation);
    };
    if (!v.hasPrevious) {
      // resampleAt holds the first row's value at and before its time.
      while (v.nextReference < referenceTime.size() && referenceTime[v.nextReference] <= t) take(y);
    } else {
      while (v.nextReference < referenceTime.size() && referenceTime[v.nextReference] < t) {
        const double tr = referenceTime[v.nextReference];
        const double w = (tr - v.previousTime) / (t - v.previousTime);
        take(v.kind == Interpolation::ZeroOrderHold || v.previousTime == tr
                 ? v.previousValue
                 : v.previousValue + w * (y - v.previousValue));
      }
    }
    v.hasPrevious = true;
    v.previousTime = t;
    v.previousValue = y;
  }
}

ComparisonResult StreamingComparison::result() const {
  ComparisonResult comparison;
  comparison.notInResult = notInResult_;
  for (const Variable& v : variables_) {
    VariableComparison c = v.comparison;
    c.samples = rows_;
    // resampleAt holds the last row's value beyond its time.
    if (v.hasPrevious) {
      const std::vector<double>& referenceValues = reference_.columns[v.referenceColumn];
      for (std::size_t r = v.nextReference; r < reference_.rows(); ++r) {
        const double deviation = std::abs(v.previousValue - referenceValues[r]);
        c.largestDeviation = std::isnan(deviation) ? INFINITY : std::max(c.largestDeviation, deviation);
      }
    }
    if (rows_ < 2 || !v.band) {
      c.fraction = 1.0;  // validate_result: "at least two samples are required"
      c.outside = c.samples;
      c.firstOutsideTime.reset();
    } else {
      c.fraction = static_cast<double>(c.outside) / static_cast<double>(c.samples);
    }
    c.passed = c.fraction < settings_.maxOutsideFraction;
    comparison.largestFraction = std::max(comparison.largestFraction, c.fraction);
    comparison.variables.push_back(std::move(c));
  }
  comparison.passed = !comparison.variables.empty() &&
                      std::all_of(comparison.variables.begin(), comparison.variables.end(),
                                  [](const VariableComparison& v) { return v.passed; });
  return comparison;
}

ComparisonResult compareWithReference(const TimeSeries& result, const TimeSeries& reference,
                                      const std::map<std::string, Interpolation>& interpolation,
                                      const ComparisonSettings& settings) {
  result.requireConsistent();
  StreamingComparison comparison(reference, result.names, interpolation, settings);
  std::vector<double> row(result.names.size() + 1);
  for (std::size_t r = 0; r < result.rows(); ++r) {
    row[0] = result.time[r];
    for (std::size_t c = 0; c < result.names.size(); ++c) row[c + 1] = result.columns[c][r];
    comparison.add(row);
  }
  return comparison.result();
}

}  // namespace flexarm::check
