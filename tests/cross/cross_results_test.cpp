// The cross-built master runs the shipped scenarios with its own platform's FMU binaries (the
// same .fmu files as linux64: binaries/aarch64-linux under qemu-user; a win64 master would run
// binaries/win64 under Wine, docs/platforms.md says why there is none) and every recorded signal
// equals the linux64 master's run with the linux64 binaries (max |a - b| / max |b| per column, to
// the tolerance below). The counts of bit-identical samples are printed:
// docs/platforms.md reports them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/child_process.hpp"
#include "tests/support/relative_difference.hpp"

namespace {

namespace fs = std::filesystem;

// Wine's own messages off, and a prefix of the build's own, never the user's ~/.wine. (Built by
// appending: GCC 12 at -O2 warns falsely, -Warray-bounds, on literal + string once inlined.)
std::vector<std::pair<std::string, std::string>> wineEnvironment() {
  std::string prefix = FLEXARM_CROSS_TEST_DIR;
  prefix += "/wineprefix";
  std::vector<std::pair<std::string, std::string>> environment;
  environment.emplace_back("WINEDEBUG", "-all");
  environment.emplace_back("WINEPREFIX", prefix);
  return environment;
}
// win64 (x86-64 without FMA, like linux64): 1e-12, the bound; the results are in fact
// bit-identical. aarch64-linux: 1e-10. Every product and sum rounds as on x86-64
// (-ffp-contract=off, -U__ARM_FEATURE_FMA) except inside Eigen's NEON matrix-product kernel
// (Eigen/src/Core/arch/NEON/GeneralBlockPanelKernel.h: gebp_traits<double, ...>::madd calls
// vfmaq_laneq_f64 whatever the flags), so the matrices the FMUs build at initialisation (modal
// analysis, the exact discretisation, the LQR design) differ in their last bits and the outputs by
// up to 1.3e-11 relative (docs/platforms.md).
double toleranceFor(const std::string& platform) { return platform == "aarch64-linux" ? 1e-10 : 1e-12; }

struct Table {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> values;  // values[column][row]
};

Table readCsv(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  Table table;
  std::string line;
  std::getline(in, line);
  std::stringstream header(line);
  for (std::string name; std::getline(header, name, ',');) table.columns.push_back(name);
  table.values.resize(table.columns.size());
  while (std::getline(in, line)) {
    if (line.empty() || line == "\r") continue;
    std::stringstream row(line);
    std::size_t column = 0;
    for (std::string cell; std::getline(row, cell, ',') && column < table.columns.size(); ++column)
      table.values[column].push_back(std::stod(cell));
  }
  return table;
}

fs::path scratchFolder(const std::string& name) {
  const fs::path folder = fs::path(FLEXARM_CROSS_TEST_DIR) / name;
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

// `launcher... master run <scenario>.ssd -o <folder>/result.csv --quiet`; the CSV's path.
fs::path run(std::vector<std::string> command, const std::string& scenario, const fs::path& folder) {
  const fs::path csv = folder / "result.csv";
  std::string ssd = FLEXARM_SCENARIO_DIR;
  ssd += "/";
  ssd += scenario;
  ssd += ".ssd";
  command.push_back("run");
  command.push_back(ssd);
  command.push_back("-o");
  command.push_back(csv.string());
  command.push_back("--quiet");
  flexarm::testing::ChildOptions options;
  options.environment = wineEnvironment();
  flexarm::testing::ChildProcess child(command, folder, options);
  const flexarm::testing::ProcessResult result = child.wait();
  EXPECT_EQ(result.exitStatus, 0) << command[0] << " failed:\n" << result.standardError;
  return csv;
}

void expectSameResult(const std::string& platform, const std::vector<std::string>& command,
                      const std::string& scenario) {
  const Table host = readCsv(run({FLEXARM_HOST_MASTER}, scenario, scratchFolder(scenario + "-linux64")));
  const Table cross = readCsv(run(command, scenario, scratchFolder(scenario + "-" + platform)));
  ASSERT_EQ(cross.columns, host.columns);
  std::size_t samples = 0, identical = 0;
  double worst = 0;
  for (std::size_t c = 0; c < host.columns.size(); ++c) {
    ASSERT_EQ(cross.values[c].size(), host.values[c].size()) << host.columns[c];
    ASSERT_GT(host.values[c].size(), 10U) << "a run of a few samples would prove little";
    for (std::size_t r = 0; r < host.values[c].size(); ++r) {
      ++samples;
      identical += cross.values[c][r] == host.values[c][r] ? 1 : 0;
    }
    const bool allZero = std::all_of(host.values[c].begin(), host.values[c].end(), [](double v) { return v == 0; });
    const double difference = allZero ? (cross.values[c] == host.values[c] ? 0.0 : 1.0)
                                      : flexarm::testing::maxRelativeDifference(cross.values[c], host.values[c]);
    worst = std::max(worst, difference);
    EXPECT_LE(difference, toleranceFor(platform)) << platform << " " << scenario << " column " << host.columns[c];
  }
  std::cout << platform << " " << scenario << ": " << identical << " of " << samples
            << " samples bit-identical to linux64, largest relative difference " << worst << "\n";
}

#if defined(FLEXARM_CROSS_AARCH64_MASTER)
TEST(CrossResults, TheArmMasterWithArmBinariesReproducesTheOpenLoopBangBangRun) {
  expectSameResult("aarch64-linux", {FLEXARM_QEMU_AARCH64, FLEXARM_CROSS_AARCH64_MASTER}, "bang_bang_open_loop");
}

TEST(CrossResults, TheArmMasterWithArmBinariesReproducesTheLqrRun) {
  expectSameResult("aarch64-linux", {FLEXARM_QEMU_AARCH64, FLEXARM_CROSS_AARCH64_MASTER}, "lqr_30deg");
}
#endif

#if defined(FLEXARM_CROSS_WIN64_MASTER)
TEST(CrossResults, TheWindowsMasterWithWindowsBinariesReproducesTheOpenLoopBangBangRun) {
  expectSameResult("win64", {FLEXARM_WINE64, FLEXARM_CROSS_WIN64_MASTER}, "bang_bang_open_loop");
}

TEST(CrossResults, TheWindowsMasterWithWindowsBinariesReproducesTheLqrRun) {
  expectSameResult("win64", {FLEXARM_WINE64, FLEXARM_CROSS_WIN64_MASTER}, "lqr_30deg");
}
#endif

}  // namespace
