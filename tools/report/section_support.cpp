#include "tools/report/section_support.hpp"

#include <cmath>
#include <cstdio>

#include "common/error.hpp"
#include "common/number_text.hpp"

namespace flexarm::report {

master::SweepCommand studyOf(const ReportContext& context, const std::string& scenario) {
  master::SweepCommand sweep;
  sweep.run.systemFile = context.scenario(scenario);
  return sweep;
}

master::RunOptions runOf(const ReportContext& context, const std::string& scenario) {
  master::RunOptions options;
  options.systemFile = context.scenario(scenario);
  return options;
}

double valueAt(const CsvTable& table, const std::vector<std::pair<std::string, double>>& where,
               const std::string& column) {
  std::vector<std::vector<double>> keys;
  for (const auto& [name, value] : where) keys.push_back(table.numbers(name));
  const std::vector<double> values = table.numbers(column);
  const std::size_t status = table.columnIndex("status");
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    bool match = true;
    for (std::size_t k = 0; k < where.size() && match; ++k)
      match = std::abs(keys[k][r] - where[k].second) <= 1e-12 * std::max(1.0, std::abs(where[k].second));
    if (!match) continue;
    if (status < table.rows[r].size() && table.rows[r][status] != "ok")
      throw Error(ErrorCode::InvalidArgument, "report: the case for " + column + " failed");
    return values[r];
  }
  throw Error(ErrorCode::InvalidArgument, "report: no case in the study gives " + column);
}

std::string cell(double value, int digits) {
  if (!std::isfinite(value)) return "-";
  return roundedNumber(value, digits);
}

std::string percent(double value, double reference) {
  if (!std::isfinite(value) || !std::isfinite(reference) || reference == 0.0) return "-";
  char text[32];
  std::snprintf(text, sizeof text, "%+.1f %%", 100.0 * (value - reference) / reference);
  return text;
}

std::string listOf(const std::vector<double>& values) {
  std::string text;
  for (std::size_t i = 0; i < values.size(); ++i) text += (i ? "," : "") + shortestNumber(values[i]);
  return text;
}

std::vector<double> logSpaced(double a, double b, int n) {
  std::vector<double> values;
  for (int i = 0; i < n; ++i) {
    const double v = a * std::pow(b / a, n > 1 ? static_cast<double>(i) / (n - 1) : 0.0);
    values.push_back(std::stod(roundedNumber(v, 3)));  // 3 digits: readable in the command line
  }
  return values;
}

}  // namespace flexarm::report
