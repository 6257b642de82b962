// The cross-built master runs the shipped scenarios with its own platform's FMU binaries (the
// same .fmu files as linux64: binaries/aarch64-linux under qemu-user, binaries/win64 under Wine)
// and every recorded signal equals the linux64 master's run with the linux64 binaries
// (max |a - b| / max |b| per column, to the tolerance below). The counts of bit-identical samples are printed:
// docs/platforms.md reports them. The win64 master also runs a study (worker threads) and checks
// an FMU (in its own process: Windows has no fork), as a Windows user would.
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
// win64 is x86-64 without FMA, like linux64: 1e-12, the bound; the results are in fact
// bit-identical. ARM: 1e-9 (measured up to 5.8e-11): Eigen's NEON kernels order a product's
// operations differently from the SSE2 ones (with vectorisation off on both, the platforms agree bit
// for bit), so the matrices the FMUs build at initialisation differ in their last bits
// (docs/platforms.md).
double toleranceFor(const std::string& platform) { return platform == "aarch64-linux" ? 1e-9 : 1e-12; }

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

std::string scenarioFile(const std::string& scenario) {
  std::string ssd = FLEXARM_SCENARIO_DIR;
  ssd += "/";
  ssd += scenario;
  ssd += ".ssd";
  return ssd;
}

// `launcher... master <arguments...>` in `folder`.
flexarm::testing::ProcessResult runMaster(std::vector<std::string> command, const std::vector<std::string>& arguments,
                                          const fs::path& folder) {
  command.insert(command.end(), arguments.begin(), arguments.end());
  flexarm::testing::ChildOptions options;
  options.environment = wineEnvironment();
  flexarm::testing::ChildProcess child(command, folder, options);
  return child.wait();
}

// `launcher... master run <scenario>.ssd -o <folder>/result.csv --quiet`; the CSV's path.
fs::path run(const std::vector<std::string>& command, const std::string& scenario, const fs::path& folder) {
  const fs::path csv = folder / "result.csv";
  const flexarm::testing::ProcessResult result =
      runMaster(command, {"run", scenarioFile(scenario), "-o", csv.string(), "--quiet"}, folder);
  EXPECT_EQ(result.exitStatus, 0) << command[0] << " failed:\n" << result.standardError;
  return csv;
}

std::string fileText(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

void expectSameResult(const std::string& platform, const std::vector<std::string>& command,
                      const std::string& scenario) {
  const Table host = readCsv(run({FLEXARM_HOST_MASTER}, scenario, scratchFolder(scenario + "-linux64-beside-" + platform)));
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

// The checker on ARM: its child processes run binaries/aarch64-linux under qemu-user.
TEST(CrossResults, TheArmCheckerPassesTheBangBangFmuWithItsArmBinary) {
  const fs::path folder = scratchFolder("check-aarch64");
  const flexarm::testing::ProcessResult result = runMaster(
      {FLEXARM_QEMU_AARCH64, FLEXARM_CROSS_AARCH64_MASTER}, {"check", FLEXARM_FMU_OUTPUT_DIR "/BangBangTorque.fmu"}, folder);
  EXPECT_EQ(result.exitStatus, 0) << result.standardOutput << result.standardError;
  EXPECT_NE(result.standardOutput.find("passed: 0 errors, 0 warnings"), std::string::npos) << result.standardOutput;
}
#endif

#if defined(FLEXARM_CROSS_WIN64_MASTER)
TEST(CrossResults, TheWindowsMasterWithWindowsBinariesReproducesTheOpenLoopBangBangRun) {
  expectSameResult("win64", {FLEXARM_WINE64, FLEXARM_CROSS_WIN64_MASTER}, "bang_bang_open_loop");
}

TEST(CrossResults, TheWindowsMasterWithWindowsBinariesReproducesTheLqrRun) {
  expectSameResult("win64", {FLEXARM_WINE64, FLEXARM_CROSS_WIN64_MASTER}, "lqr_30deg");
}

// A study over the payload with two worker threads: the same bytes as linux64's study file (the
// metrics are printed with 17 digits, so equal bytes are equal numbers).
TEST(CrossResults, TheWindowsMasterRunsAStudyInWorkerThreadsToTheSameBytesAsLinux64) {
  const std::vector<std::string> study = {"sweep", scenarioFile("lqr_30deg"), "--vary",
                                          "plant.payloadMass=0,0.02,0.06", "-j2", "--quiet", "-o"};
  const fs::path folder = scratchFolder("study");
  std::vector<std::string> host = study, windows = study;
  host.push_back((folder / "linux64.csv").string());
  windows.push_back((folder / "win64.csv").string());
  ASSERT_EQ(runMaster({FLEXARM_HOST_MASTER}, host, folder).exitStatus, 0);
  const flexarm::testing::ProcessResult result = runMaster({FLEXARM_WINE64, FLEXARM_CROSS_WIN64_MASTER}, windows, folder);
  ASSERT_EQ(result.exitStatus, 0) << result.standardError;
  const std::string expected = fileText(folder / "linux64.csv");
  EXPECT_NE(expected.find("\n2,0.06,"), std::string::npos) << expected;
  EXPECT_EQ(fileText(folder / "win64.csv"), expected);
}

// Worker processes need POSIX processes: the win64 master refuses them with one line that says so.
TEST(CrossResults, TheWindowsMasterRefusesWorkerProcessesWithOneLineThatSaysWhy) {
  const fs::path folder = scratchFolder("isolate");
  const flexarm::testing::ProcessResult result = runMaster(
      {FLEXARM_WINE64, FLEXARM_CROSS_WIN64_MASTER},
      {"sweep", scenarioFile("lqr_30deg"), "--vary", "plant.payloadMass=0,0.02", "--isolate", "--quiet", "-o",
       (folder / "study.csv").string()},
      folder);
  EXPECT_NE(result.exitStatus, 0);
  EXPECT_NE(result.standardError.find("--isolate"), std::string::npos) << result.standardError;
  EXPECT_NE(result.standardError.find("win64"), std::string::npos) << result.standardError;
  EXPECT_EQ(std::count(result.standardError.begin(), result.standardError.end(), '\n'), 1) << result.standardError;
}

// The checker on Windows loads binaries/win64 (in its own process) and passes the project's FMU.
TEST(CrossResults, TheWindowsCheckerPassesThePlantFmuWithItsWin64Binary) {
  const fs::path folder = scratchFolder("check-win64");
  const flexarm::testing::ProcessResult result = runMaster(
      {FLEXARM_WINE64, FLEXARM_CROSS_WIN64_MASTER}, {"check", FLEXARM_FMU_OUTPUT_DIR "/FlexibleArm.fmu"}, folder);
  EXPECT_EQ(result.exitStatus, 0) << result.standardOutput << result.standardError;
  EXPECT_NE(result.standardOutput.find("passed: 0 errors, 0 warnings"), std::string::npos) << result.standardOutput;
  EXPECT_NE(result.standardOutput.find("win64"), std::string::npos) << result.standardOutput;
}
#endif

}  // namespace
