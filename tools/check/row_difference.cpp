#include "tools/check/row_difference.hpp"

#include <algorithm>
#include <cmath>

namespace flexarm::check {

bool sameBits(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

namespace {

RowDifference cellDifference(std::span<const double> first, std::span<const double> second, std::size_t c,
                             const std::vector<VariableRef>& recorded) {
  RowDifference d;
  d.variable = c == 0 || c > recorded.size() ? std::string("time") : recorded[c - 1].name;
  d.time = first[0];
  d.first = first[c];
  d.second = second[c];
  return d;
}

}  // namespace

std::optional<RowDifference> firstCellDifference(std::span<const double> first, std::span<const double> second,
                                                 const std::vector<VariableRef>& recorded) {
  for (std::size_t c = 0; c < first.size() && c < second.size(); ++c)
    if (!sameBits(first[c], second[c])) return cellDifference(first, second, c, recorded);
  if (first.size() == second.size()) return std::nullopt;
  RowDifference d;  // rows of another width: no cell to name, so say so as a count
  d.firstRows = first.size();
  d.secondRows = second.size();
  return d;
}

RelativeDifference::RelativeDifference(const std::vector<VariableRef>& recorded)
    : recorded_(recorded), scale_(recorded.size() + 1, 0.0) {}

void RelativeDifference::observeFirst(std::span<const double> first) {
  for (std::size_t c = 0; c < first.size() && c < scale_.size(); ++c)
    if (std::isfinite(first[c])) scale_[c] = std::max(scale_[c], std::abs(first[c]));
}

void RelativeDifference::compare(std::span<const double> first, std::span<const double> repeat) {
  for (std::size_t c = 0; c < first.size() && c < repeat.size(); ++c) {
    if (sameBits(first[c], repeat[c])) continue;
    if (!first_) first_ = cellDifference(first, repeat, c, recorded_);
    const double denominator = std::max(c < scale_.size() ? scale_[c] : 0.0, std::abs(repeat[c]));
    const double relative = std::isfinite(first[c]) && std::isfinite(repeat[c]) && denominator > 0.0
                                ? std::abs(first[c] - repeat[c]) / denominator
                                : INFINITY;
    if (relative > largest_ || largestAt_.variable.empty()) {
      largest_ = relative;
      largestAt_ = cellDifference(first, repeat, c, recorded_);
    }
  }
}

double RelativeDifference::scaleOf(const std::string& variable) const {
  for (std::size_t c = 0; c < recorded_.size(); ++c)
    if (recorded_[c].name == variable) return scale_[c + 1];
  return scale_[0];
}

std::optional<RowDifference> firstRowDifference(const Rows& first, const Rows& second,
                                                const std::vector<VariableRef>& recorded) {
  const std::size_t rows = std::min(first.size(), second.size());
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t c = 0; c < first[r].size() && c < second[r].size(); ++c) {
      if (sameBits(first[r][c], second[r][c])) continue;
      RowDifference d;
      d.variable = c == 0 || c > recorded.size() ? std::string("time") : recorded[c - 1].name;
      d.time = first[r][0];
      d.first = first[r][c];
      d.second = second[r][c];
      return d;
    }
  }
  if (first.size() == second.size()) return std::nullopt;
  RowDifference d;
  d.firstRows = first.size();
  d.secondRows = second.size();
  return d;
}

}  // namespace flexarm::check
