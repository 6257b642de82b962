#pragma once
// The report's data come from the master and its studies, run in this process exactly as
// `flexarm run` and `flexarm sweep` run them; each run also gives the command line that
// regenerates its file by hand.
#include <filesystem>
#include <string>

#include "tools/master/cli.hpp"
#include "tools/master/run.hpp"
#include "tools/report/csv_table.hpp"

namespace flexarm::report {

struct ReportContext {
  std::filesystem::path scenarios;  // the built scenarios (build/scenarios)
  std::filesystem::path out;        // the report's folder; data under out/data
  int jobs = 1;
  bool quick = false;
  std::filesystem::path scenario(const std::string& name) const { return scenarios / name; }
  std::filesystem::path data(const std::string& file) const { return out / "data" / file; }
};

struct StudyResult {
  std::string command;
  CsvTable table;
};

struct RunResult {
  std::string command;
  CsvTable table;
  master::RunReport report;
};

// Writes data/<file>. Failed cases are rows (status "failed"), as in `flexarm sweep`.
StudyResult runSweep(const ReportContext& context, master::SweepCommand sweep, const std::string& file);
RunResult runScenario(const ReportContext& context, master::RunOptions options, const std::string& file);

std::string commandLine(const master::SweepCommand& sweep);
std::string commandLine(const master::RunOptions& options);

}  // namespace flexarm::report
