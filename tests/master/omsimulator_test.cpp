// A package `flexarm pack` writes, run as it is by OpenModelica's OMSimulator (another SSP tool,
// knowing nothing of flexarm), gives flexarm's own numbers. Skipped with a message where
// OMSimulator is absent: FLEXARM_OMSIMULATOR names the program, else OMSimulator on PATH. The
// parts of the package OMSimulator needs are checked without it in pack_test.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "subprocess.hpp"
#include "tools/importer/temporary_folder.hpp"
#include "tools/master/pack.hpp"
#include "tools/ssp/ssd_reader.hpp"

namespace flexarm::master {
namespace {

using namespace flexarm::master::testing;

fs::path omSimulator() {
  if (const char* named = std::getenv("FLEXARM_OMSIMULATOR"); named != nullptr && *named != '\0') {
    return fs::exists(named) ? fs::path(named) : fs::path();
  }
  if (const char* path = std::getenv("PATH")) {
    std::istringstream folders(path);
    std::string folder;
    while (std::getline(folders, folder, ':')) {
      const fs::path candidate = fs::path(folder) / "OMSimulator";
      if (!folder.empty() && fs::exists(candidate)) return candidate;
    }
  }
  return {};
}

// OMSimulator's CSV result: a "sep=," line, then quoted names ("time", "model.system.c.v"),
// then rows, the first at a time written twice when an event iteration repeats it.
struct OmsResult {
  std::vector<double> times;
  std::vector<double> values;
};

OmsResult readOmsColumn(const fs::path& file, const std::string& suffix) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  if (line.rfind("\"sep=", 0) == 0) std::getline(in, line);
  std::size_t column = std::string::npos;
  std::size_t index = 0;
  for (std::string name : splitCsvLine(line)) {
    name.erase(0, name.find_first_not_of(" \""));
    name.erase(name.find_last_not_of(" \"") + 1);
    if (name.size() >= suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0) {
      column = index;
    }
    ++index;
  }
  if (column == std::string::npos) throw std::runtime_error(file.string() + ": no column ending with " + suffix);
  OmsResult result;
  while (std::getline(in, line)) {
    const std::vector<std::string> fields = splitCsvLine(line);
    if (fields.size() <= column) continue;
    const double time = std::stod(fields[0]);
    if (!result.times.empty() && time == result.times.back()) continue;  // the first of a repeated time
    result.times.push_back(time);
    result.values.push_back(std::stod(fields[column]));
  }
  return result;
}

// The open-loop scenario (the bang-bang torque into the arm, no multi-rate, Jacobi: what
// OMSimulator's oms-ma master does too) and the LQR loop through the rig, whose controller steps
// every 10 base steps in flexarm and samples its own period inside the FMU.
class OmSimulatorTest : public ::testing::TestWithParam<std::string> {};

TEST_P(OmSimulatorTest, APackedScenarioRunsThereAsItIsWithFlexarmsHubAngle) {
  const fs::path program = omSimulator();
  if (program.empty()) {
    GTEST_SKIP() << "OMSimulator not found (set FLEXARM_OMSIMULATOR to the program, or put it on PATH)";
  }
  importer::TemporaryFolder folder("flexarm-omsimulator-test-");
  const fs::path ssd = shippedScenario(GetParam() + ".ssd");
  const fs::path ssp = folder.path() / (GetParam() + ".ssp");
  packSystem(ssd, ssp);
  const fs::path omsCsv = folder.path() / "oms.csv";
  fs::create_directories(folder.path() / "oms");
  // OMSimulator 2.1's command line sets start and stop from its own options (defaults 0 and 1 s)
  // over the package's ssd:DefaultExperiment, so they are given as the package has them.
  const ssp::SystemStructure structure = ssp::readSystemStructure(ssd);
  const auto experiment = structure.defaultExperiment.value_or(ssp::DefaultExperiment{});
  flexarm::testing::ChildProcess oms(
      {program.string(), "--resultFile=" + omsCsv.string(), "--tempDir=" + (folder.path() / "oms").string(),
       "--startTime=" + exactText(experiment.startTime.value_or(0.0)),
       "--stopTime=" + exactText(experiment.stopTime.value_or(1.0)), ssp.string()},
      folder.path());
  const ProcessResult ran = oms.wait();
  ASSERT_EQ(ran.exitStatus, 0) << ran.standardOutput << ran.standardError;
  const ProcessResult own = runFlexarm({"run", ssp.string(), "-o", (folder.path() / "own.csv").string()},
                                       folder.path());
  ASSERT_EQ(own.exitStatus, 0) << own.standardError;

  const OmsResult theirs = readOmsColumn(omsCsv, ".plant.hubAngle");
  const Csv ours = readCsv(folder.path() / "own.csv");
  const std::size_t ourAngle = ours.column("plant.hubAngle");
  // Row by row at the times both wrote (OMSimulator writes every step, flexarm every output
  // interval).
  std::size_t compared = 0;
  double largest = 0.0;
  std::size_t j = 0;
  for (const auto& row : ours.rows) {
    while (j < theirs.times.size() && theirs.times[j] < row[0] - 1e-12) ++j;
    if (j == theirs.times.size()) break;
    if (std::abs(theirs.times[j] - row[0]) > 1e-12) continue;
    largest = std::max(largest, std::abs(theirs.values[j] - row[ourAngle]));
    ++compared;
  }
  EXPECT_EQ(compared, ours.rows.size()) << "every flexarm row has an OMSimulator row at its time";
  EXPECT_LT(largest, 1e-9) << "largest hub angle difference, rad";
  std::printf("%s: OMSimulator and flexarm, %zu rows: largest hub angle difference %.3g rad\n",
              GetParam().c_str(), compared, largest);
}

INSTANTIATE_TEST_SUITE_P(Scenarios, OmSimulatorTest, ::testing::Values("bang_bang_open_loop", "lqr_30deg"));

}  // namespace
}  // namespace flexarm::master
