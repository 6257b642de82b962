// Each cross-built FMI 3.0 binary runs, not only links: fmu3_drive (drive/fmu3_drive.c), built for
// the binary's platform, loads it from its platform-tuple folder, instantiates it with the
// instantiationToken of its modelDescription.xml, holds every Float64 input at 0.1 and takes 1000
// steps of 1 ms; the recorded Float64 outputs equal those of the x86_64-linux binary driven the
// same way (the tolerances of fmu_binaries_test, for the same reasons: docs/platforms.md).
//   x86_64-windows: the .dll with fmu3_drive.exe under Wine
//   aarch64-linux: the .so with the ARM fmu3_drive under qemu-user
// The x86_64-linux FMI 3.0 binary driven so also equals the linux64 FMI 2.0 binary driven by
// fmu_drive, bit for bit: the same slave code through another C ABI and another importer.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "modelDescription/parser.hpp"
#include "tests/fmu/fmi3_test_support.hpp"
#include "tests/support/child_process.hpp"
#include "tests/support/relative_difference.hpp"

namespace {

namespace fs = std::filesystem;
namespace md = flexarm::md;

std::vector<std::pair<std::string, std::string>> wineEnvironment() {
  std::string prefix = FLEXARM_CROSS_TEST_DIR;
  prefix += "/wineprefix";
  return {{"WINEDEBUG", "-all"}, {"WINEPREFIX", prefix}};
}

double toleranceFor(const std::string& platform, const std::string& id) {
  if (platform == "aarch64-linux") return 1e-9;
  return id == "TwoLinkArm" ? 1e-8 : 1e-12;
}

std::vector<std::string> projectFmus() {
  std::vector<std::string> ids;
  std::stringstream list(FLEXARM_FMU_IDS);
  for (std::string id; std::getline(list, id, ',');) ids.push_back(id);
  return ids;
}

fs::path stage3(const std::string& id) { return fs::path(FLEXARM_FMU_STAGING_DIR) / "fmi3" / id; }

struct Drive {
  std::string token;
  std::string outputs;              // "30,31,50*2"
  std::vector<std::string> inputs;  // "20", "40*2"
  std::size_t outputValues = 0;
};

Drive driveOf(const std::string& id) {
  const auto d = flexarm::test::readFmi3Description(flexarm::test::readText(stage3(id) / "modelDescription.xml"));
  Drive drive{d.instantiationToken, "", {}, 0};
  for (const auto& v : d.variables) {
    if (v.element != "Float64") continue;
    const std::string ref = std::to_string(v.valueReference) + (v.extent ? "*" + std::to_string(*v.extent) : "");
    if (v.causality == "output") {
      drive.outputs += (drive.outputs.empty() ? "" : ",") + ref;
      drive.outputValues += v.count();
    }
    if (v.causality == "input") drive.inputs.push_back(ref);
  }
  return drive;
}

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

std::string run(std::vector<std::string> command, const std::string& tag) {
  const fs::path folder = fs::path(FLEXARM_CROSS_TEST_DIR) / tag;
  fs::remove_all(folder);
  fs::create_directories(folder);
  flexarm::testing::ChildOptions options;
  options.environment = wineEnvironment();
  flexarm::testing::ChildProcess child(command, folder, options);
  const flexarm::testing::ProcessResult result = child.wait();
  EXPECT_EQ(result.exitStatus, 0) << command[0] << ":\n" << result.standardError;
  return result.standardOutput;
}

std::string drive3(std::vector<std::string> launcher, const std::string& binary, const Drive& d, const std::string& tag) {
  launcher.insert(launcher.end(), {binary, d.token, "0.001", "1000", "0.1", d.outputs});
  launcher.insert(launcher.end(), d.inputs.begin(), d.inputs.end());
  return run(launcher, tag);
}

void expectSameOutputs(const std::string& platform, const std::vector<std::string>& launcher, const std::string& suffix) {
  const std::vector<std::string> ids = projectFmus();
  ASSERT_GE(ids.size(), 8U);
  for (const std::string& id : ids) {
    const Drive d = driveOf(id);
    const fs::path staged = stage3(id) / "binaries";
    const auto host = columns(drive3({FLEXARM_HOST_DRIVE3}, (staged / "x86_64-linux" / (id + ".so")).string(), d,
                                     id + "-fmi3-x86_64-linux-beside-" + platform));
    const auto cross = columns(drive3(launcher, (staged / platform / (id + suffix)).string(), d, id + "-fmi3-" + platform));
    ASSERT_EQ(host.size(), d.outputValues + 1) << id;
    ASSERT_EQ(cross.size(), host.size()) << id;
    std::size_t identical = 0, samples = 0;
    double worst = 0;
    for (std::size_t c = 1; c < host.size(); ++c) {
      ASSERT_EQ(cross[c].size(), 1001U) << id << " output " << c;
      for (std::size_t r = 0; r < host[c].size(); ++r) identical += cross[c][r] == host[c][r] ? 1 : 0;
      samples += host[c].size();
      const bool allZero = std::all_of(host[c].begin(), host[c].end(), [](double v) { return v == 0; });
      const double difference = allZero ? (cross[c] == host[c] ? 0.0 : 1.0)
                                        : flexarm::testing::maxRelativeDifference(cross[c], host[c]);
      worst = std::max(worst, difference);
      EXPECT_LE(difference, toleranceFor(platform, id)) << platform << " " << id << " output column " << c;
    }
    std::cout << platform << " FMI 3.0 " << id << ": " << identical << " of " << samples
              << " output samples bit-identical to x86_64-linux, largest relative difference " << worst << "\n";
  }
}

#if defined(FLEXARM_WIN64_DRIVE3)
TEST(CrossFmi3Binaries, EveryX8664WindowsBinaryRunsUnderWineAsTheX8664LinuxOneDoes) {
  expectSameOutputs("x86_64-windows", {FLEXARM_WINE64, FLEXARM_WIN64_DRIVE3}, ".dll");
}
#endif

#if defined(FLEXARM_AARCH64_DRIVE3)
TEST(CrossFmi3Binaries, EveryAarch64LinuxBinaryRunsUnderQemuAsTheX8664LinuxOneDoes) {
  expectSameOutputs("aarch64-linux", {FLEXARM_QEMU_AARCH64, FLEXARM_AARCH64_DRIVE3}, ".so");
}
#endif

// The two C importers, the two ABIs: fmu_drive on the linux64 FMI 2.0 binary and fmu3_drive on the
// x86_64-linux FMI 3.0 binary, with the same inputs, record the same bits.
TEST(CrossFmi3Binaries, TheX8664LinuxBinaryDrivenByFmu3DriveEqualsTheFmi2OneByFmuDrive) {
  for (const std::string& id : projectFmus()) {
    const md::ModelDescription fmi2 =
        md::parseModelDescriptionFile(fs::path(FLEXARM_FMU_STAGING_DIR) / id / "modelDescription.xml");
    std::string outputs2;
    std::vector<std::string> command2 = {FLEXARM_HOST_DRIVE,
                                         (fs::path(FLEXARM_FMU_STAGING_DIR) / id / "binaries" / "linux64" / (id + ".so")).string(),
                                         fmi2.guid, "0.001", "1000", "0.1"};
    std::vector<std::string> inputs2;
    for (const md::ScalarVariable& v : fmi2.modelVariables) {
      if (v.type != md::VariableType::Real) continue;
      if (v.causality == md::Causality::Output) outputs2 += (outputs2.empty() ? "" : ",") + std::to_string(v.valueReference);
      if (v.causality == md::Causality::Input) inputs2.push_back(std::to_string(v.valueReference));
    }
    command2.push_back(outputs2);
    command2.insert(command2.end(), inputs2.begin(), inputs2.end());
    const auto v2 = columns(run(command2, id + "-fmi2-linux64"));
    const Drive d = driveOf(id);
    const auto v3 = columns(drive3({FLEXARM_HOST_DRIVE3}, (stage3(id) / "binaries" / "x86_64-linux" / (id + ".so")).string(),
                                   d, id + "-fmi3-x86_64-linux"));
    // Both list the Real outputs in description order; an FMI 3.0 array's elements are the FMI 2.0
    // family's scalars in the same order.
    EXPECT_EQ(v3, v2) << id;
  }
}

}  // namespace
