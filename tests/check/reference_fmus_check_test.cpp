// The Modelica Association's Reference FMUs (v0.0.41, FMI 2.0, ../shared/reference-fmus/2.0) through
// the real `flexarm check` program: each passes (exit status 0), and each still reports exactly
// the findings listed here, so that a new finding on a known-good FMU is noticed. What each
// finding rests on:
//   dependencies-causality  BouncingBall lists the parameter g among the dependencies of der(v);
//                           section 2.2.8 defines the Knowns without forbidding another entry
//   dependencies-kind       Feedthrough declares dependenciesKind="constant" on its Integer,
//                           Boolean, String and Enumeration unknowns; 2.2.8 gives the kinds "only
//                           for Real variables", and no importer reads the kind of another
//   forbidden-call          setting a fixed parameter (and, for Dahlquist and VanDerPol, an output)
//                           after initialisation returns fmi2OK; 4.2.4 forbids the importer to
//                           make the call, it does not oblige the FMU to refuse it
//   step-discarded (info)   Stair ends its simulation at t = 9 with fmi2Discard and
//                           fmi2Terminated = true (4.2.3), which an importer must honour
//   model-exchange-drive (info)  and as Model Exchange with terminateSimulation = true from
//                           fmi2NewDiscreteStates at t = 9 (3.2.2)
// All six declare Model Exchange too, so each also runs the checker's Model Exchange drive.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>

#include "check_test_support.hpp"
#include "tests/support/child_process.hpp"

namespace flexarm::check {
namespace {

namespace fs = std::filesystem;
using testing::ScratchFolder;

// "severity rule" -> how often the report has it.
using FindingCounts = std::map<std::string, int>;

const std::map<std::string, FindingCounts>& expectedFindings() {
  static const std::map<std::string, FindingCounts> expected = {
      {"BouncingBall", {{"warning dependencies-causality", 1}, {"warning forbidden-call", 1}}},
      {"Dahlquist", {{"warning forbidden-call", 2}}},
      {"Feedthrough", {{"warning dependencies-kind", 8}, {"warning forbidden-call", 1}}},
      {"Resource", {}},
      {"Stair", {{"info step-discarded", 1}, {"info model-exchange-drive", 1}}},
      {"VanDerPol", {{"warning forbidden-call", 2}}},
  };
  return expected;
}

// The finding lines of a report ("  warning [forbidden-call, FMI 2.0 section 4.2.4] ...").
FindingCounts findingsOf(const std::string& report) {
  FindingCounts counts;
  std::istringstream lines(report);
  std::string line;
  while (std::getline(lines, line)) {
    for (const char* severity : {"error", "warning", "info"}) {
      const std::string prefix = std::string("  ") + severity + " [";
      if (line.rfind(prefix, 0) != 0) continue;
      const std::size_t comma = line.find(',', prefix.size());
      ++counts[std::string(severity) + " " + line.substr(prefix.size(), comma - prefix.size())];
    }
  }
  return counts;
}

int countOf(const FindingCounts& counts, const std::string& severity) {
  int n = 0;
  for (const auto& [key, count] : counts)
    if (key.rfind(severity + " ", 0) == 0) n += count;
  return n;
}

flexarm::testing::ProcessResult flexarmCheck(const std::vector<std::string>& arguments, const fs::path& folder) {
  std::vector<std::string> commandLine{FLEXARM_EXECUTABLE, "check"};
  commandLine.insert(commandLine.end(), arguments.begin(), arguments.end());
  flexarm::testing::ChildProcess child(commandLine, folder);
  return child.wait();
}

class ReferenceFmus : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::is_directory(folder_))
      GTEST_SKIP() << "the Reference FMUs are not at " << folder_.string()
                   << " (put the Modelica Association Reference FMUs 2.0 folder beside the project's ../shared)";
  }
  std::vector<fs::path> fmus() const {
    std::vector<fs::path> found;
    for (const auto& entry : fs::directory_iterator(folder_))
      if (entry.path().extension() == ".fmu") found.push_back(entry.path());
    std::sort(found.begin(), found.end());
    return found;
  }

  const fs::path folder_ = FLEXARM_REFERENCE_FMU_DIR;
  ScratchFolder scratch_;
};

TEST_F(ReferenceFmus, EachPassesTheCheckAndReportsExactlyItsKnownFindings) {
  const std::vector<fs::path> found = fmus();
  ASSERT_FALSE(found.empty()) << "no .fmu in " << folder_.string();
  for (const fs::path& fmu : found) {
    SCOPED_TRACE(fmu.filename().string());
    const std::string name = fmu.stem().string();
    const auto expected = expectedFindings().find(name);
    if (expected == expectedFindings().end()) {
      ADD_FAILURE() << "a Reference FMU this test does not know: " << fmu.string()
                    << " (run flexarm check on it and add the findings it reports)";
      continue;
    }
    const auto result = flexarmCheck({fmu.string()}, scratch_.path());
    EXPECT_EQ(result.signal, 0);
    EXPECT_EQ(result.exitStatus, 0) << result.standardOutput << result.standardError;
    const FindingCounts findings = findingsOf(result.standardOutput);
    EXPECT_EQ(findings, expected->second) << result.standardOutput;
    const std::string summary = "flexarm check: " + fmu.filename().string() + ": passed: 0 errors, " +
                                std::to_string(countOf(expected->second, "warning")) + " warnings, " +
                                std::to_string(countOf(expected->second, "info")) + " infos\n";
    EXPECT_NE(result.standardOutput.find(summary), std::string::npos) << result.standardOutput;
  }
}

TEST_F(ReferenceFmus, StrictFailsExactlyThoseWithAWarning) {
  for (const fs::path& fmu : fmus()) {
    SCOPED_TRACE(fmu.filename().string());
    const auto expected = expectedFindings().find(fmu.stem().string());
    if (expected == expectedFindings().end()) continue;  // reported by the test above
    const bool warned = countOf(expected->second, "warning") > 0;
    const auto result = flexarmCheck({"--strict", fmu.string()}, scratch_.path());
    EXPECT_EQ(result.exitStatus, warned ? 1 : 0) << result.standardOutput;
    const std::string verdict = fmu.filename().string() + (warned ? ": FAILED (strict): " : ": passed (strict): ");
    EXPECT_NE(result.standardOutput.find(verdict), std::string::npos) << result.standardOutput;
  }
}

}  // namespace
}  // namespace flexarm::check
