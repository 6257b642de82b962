#pragma once
// Small pieces the sections share: a study of a built scenario, looking rows up in a study's
// table, numbers for a table cell.
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "tools/master/cli.hpp"
#include "tools/report/csv_table.hpp"
#include "tools/report/report_runs.hpp"

namespace flexarm::report {

// Degrees per radian: the report shows angles in degrees, the model works in radians.
inline constexpr double kDeg = 180.0 / std::numbers::pi;

master::SweepCommand studyOf(const ReportContext& context, const std::string& scenario);
master::RunOptions runOf(const ReportContext& context, const std::string& scenario);

// The value of `column` in the one row whose columns equal the given values (to 1e-12 relative).
// Throws flexarm::Error when no row or a failed row matches.
double valueAt(const CsvTable& table, const std::vector<std::pair<std::string, double>>& where,
               const std::string& column);

// "13.31" (4 significant digits), "-12.0 %" (relative difference of a to b).
std::string cell(double value, int digits = 4);
std::string percent(double value, double reference);

// "a,b,c" of the values, shortest form.
std::string listOf(const std::vector<double>& values);
// n values from a to b evenly spaced on a log scale.
std::vector<double> logSpaced(double a, double b, int n);

}  // namespace flexarm::report
