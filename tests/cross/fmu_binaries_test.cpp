// Each cross-built FMU binary runs, not only links: fmu_drive (drive/fmu_drive.c), built for the
// binary's platform, loads it, instantiates it with the GUID of its modelDescription.xml, holds
// every Real input at 0.1 and takes 1000 steps of 1 ms, and the recorded Real outputs equal those
// of the linux64 binary driven the same way (max |a - b| / max |b| per output, to the tolerance
// below).
//   win64: the .dll with fmu_drive.exe under Wine
//   aarch64-linux: the .so with the ARM fmu_drive under qemu-user
// (the cross-built masters' runs of whole systems are cross_results_test)
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "modelDescription/parser.hpp"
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
namespace md = flexarm::md;
// win64 is x86-64 without FMA, like linux64: 1e-12, the results are bit-identical, except where an
// FMU calls the math library every step: the two-link plant's sin and cos are mingw-w64's on
// Windows, not glibc's, and differ in the last bit (7.2e-10 relative after 1000 steps). ARM: Eigen's
// NEON kernels order a product's operations differently from the SSE2 ones (with vectorisation off
// on both, the platforms agree bit for bit), so the matrices built at initialisation differ in
// their last bits: 1e-9 (measured up to 1.3e-11 alone, 5.8e-11 in a scenario). docs/platforms.md has the measurements.
double toleranceFor(const std::string& platform, const std::string& id) {
  if (platform == "aarch64-linux") return 1e-9;
  return id == "TwoLinkArm" ? 1e-8 : 1e-12;
}

// Every FMU the project builds (FLEXARM_FMU_IDS: "FlexibleArm,RigAdapter,...").
std::vector<std::string> projectFmus() {
  std::vector<std::string> ids;
  std::stringstream list(FLEXARM_FMU_IDS);
  for (std::string id; std::getline(list, id, ',');) ids.push_back(id);
  return ids;
}

struct Drive {
  std::string guid;
  std::string outputs;              // "3,4,5"
  std::vector<std::string> inputs;  // "0", "1"
};

Drive driveOf(const std::string& id) {
  const md::ModelDescription d =
      md::parseModelDescriptionFile(fs::path(FLEXARM_FMU_STAGING_DIR) / id / "modelDescription.xml");
  Drive drive{d.guid, "", {}};
  for (const md::ScalarVariable& v : d.modelVariables) {
    if (v.type != md::VariableType::Real) continue;
    if (v.causality == md::Causality::Output)
      drive.outputs += (drive.outputs.empty() ? "" : ",") + std::to_string(v.valueReference);
    if (v.causality == md::Causality::Input) drive.inputs.push_back(std::to_string(v.valueReference));
  }
  return drive;
}

// The columns of fmu_drive's output: values[column][row].
std::vector<std::vector<double>> columns(const std::string& csv) {
  std::stringstream in(csv);
  std::string line;
  std::getline(in, line);
  const std::size_t count = static_cast<std::size_t>(std::count(line.begin(), line.end(), ',')) + 1;
  std::vector<std::vector<double>> values(count);
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::size_t c = 0;
    for (std::string cell; std::getline(row, cell, ',') && c < count; ++c) values[c].push_back(std::stod(cell));
  }
  return values;
}

std::string drive(std::vector<std::string> command, const std::string& binary, const Drive& d, const std::string& tag) {
  command.insert(command.end(), {binary, d.guid, "0.001", "1000", "0.1", d.outputs});
  command.insert(command.end(), d.inputs.begin(), d.inputs.end());
  const fs::path folder = fs::path(FLEXARM_CROSS_TEST_DIR) / tag;
  fs::remove_all(folder);
  fs::create_directories(folder);
  flexarm::testing::ChildOptions options;
  options.environment = wineEnvironment();
  flexarm::testing::ChildProcess child(command, folder, options);
  const flexarm::testing::ProcessResult result = child.wait();
  EXPECT_EQ(result.exitStatus, 0) << command[0] << " " << binary << ":\n" << result.standardError;
  return result.standardOutput;
}

void expectSameOutputs(const std::string& platform, const std::vector<std::string>& launcher, const std::string& suffix) {
  const std::vector<std::string> ids = projectFmus();
  ASSERT_GE(ids.size(), 8U);
  for (const std::string& id : ids) {
    const Drive d = driveOf(id);
    const fs::path staged = fs::path(FLEXARM_FMU_STAGING_DIR) / id / "binaries";
    const auto host = columns(drive({FLEXARM_HOST_DRIVE}, (staged / "linux64" / (id + ".so")).string(), d,
                                   id + "-linux64-beside-" + platform));  // the platforms' tests run side by side
    const auto cross = columns(drive(launcher, (staged / platform / (id + suffix)).string(), d, id + "-" + platform));
    ASSERT_EQ(cross.size(), host.size()) << id;
    std::size_t identical = 0, samples = 0;
    double worst = 0;
    for (std::size_t c = 1; c < host.size(); ++c) {
      ASSERT_EQ(cross[c].size(), 1001U) << id << " output " << c;
      ASSERT_EQ(host[c].size(), 1001U) << id << " output " << c;
      for (std::size_t r = 0; r < host[c].size(); ++r) identical += cross[c][r] == host[c][r] ? 1 : 0;
      samples += host[c].size();
      const bool allZero = std::all_of(host[c].begin(), host[c].end(), [](double v) { return v == 0; });
      const double difference = allZero ? (cross[c] == host[c] ? 0.0 : 1.0)
                                        : flexarm::testing::maxRelativeDifference(cross[c], host[c]);
      worst = std::max(worst, difference);
      EXPECT_LE(difference, toleranceFor(platform, id)) << platform << " " << id << " output column " << c;
    }
    std::cout << platform << " " << id << ": " << identical << " of " << samples
              << " output samples bit-identical to linux64, largest relative difference " << worst << "\n";
  }
}

#if defined(FLEXARM_WIN64_DRIVE)
TEST(CrossFmuBinaries, EveryWin64BinaryRunsUnderWineAsTheLinux64OneDoes) {
  expectSameOutputs("win64", {FLEXARM_WINE64, FLEXARM_WIN64_DRIVE}, ".dll");
}
#endif

#if defined(FLEXARM_AARCH64_DRIVE)
TEST(CrossFmuBinaries, EveryArmBinaryRunsUnderQemuAsTheLinux64OneDoes) {
  expectSameOutputs("aarch64-linux", {FLEXARM_QEMU_AARCH64, FLEXARM_AARCH64_DRIVE}, ".so");
}
#endif

}  // namespace
