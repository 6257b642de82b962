// `flexarm check` as a program: its report on stdout, exit status 0 without errors and 1 with any,
// and one line on stderr when its own inputs are unusable; its memory bounded whatever the step
// count, and nothing of it left behind (folder or process) when it is stopped.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "check_test_support.hpp"
#include "tests/master/subprocess.hpp"
#include "tests/support/child_process.hpp"

namespace flexarm::check {
namespace {

using testing::crossCheckFile;
using testing::dataFmu;
using testing::decayFmu;
using testing::projectFmu;
using testing::ScratchFolder;

TEST(CheckExecutable, AProjectFmuWithItsCrossCheckSetExitsWithZero) {
  ScratchFolder scratch;
  const auto result = master::testing::runFlexarm(
      {"check", projectFmu("BangBangTorque").string(), "--reference",
       crossCheckFile("BangBangTorque", "_ref.csv").string()},
      scratch.path());
  EXPECT_EQ(result.exitStatus, 0) << result.standardOutput << result.standardError;
  EXPECT_NE(result.standardOutput.find("flexarm check: BangBangTorque.fmu: passed: 0 errors, 0 warnings, 0 infos; "
                                       "result comparison passed in both drives"),
            std::string::npos)
      << result.standardOutput;
}

TEST(CheckExecutable, StrictTurnsAWarningIntoExitStatusOne) {
  // The Dahlquist test FMU's one finding is the warning that fmi2GetReal in Instantiated is not
  // refused (a call section 4.2.4 forbids the importer to make).
  ScratchFolder scratch;
  const auto plain = master::testing::runFlexarm({"check", dataFmu("dahlquist").string()}, scratch.path());
  EXPECT_EQ(plain.exitStatus, 0) << plain.standardOutput;
  EXPECT_NE(plain.standardOutput.find("dahlquist.fmu: passed: 0 errors, 1 warnings, 0 infos\n"), std::string::npos)
      << plain.standardOutput;
  const auto strict =
      master::testing::runFlexarm({"check", "--strict", dataFmu("dahlquist").string()}, scratch.path());
  EXPECT_EQ(strict.exitStatus, 1) << strict.standardOutput;
  EXPECT_NE(strict.standardOutput.find("dahlquist.fmu: FAILED (strict): 0 errors, 1 warnings, 0 infos\n"),
            std::string::npos)
      << strict.standardOutput;
}

TEST(CheckExecutable, StrictTakesNoValue) {
  ScratchFolder scratch;
  const auto result =
      master::testing::runFlexarm({"check", "--strict=yes", dataFmu("dahlquist").string()}, scratch.path());
  EXPECT_EQ(result.exitStatus, 1);
  EXPECT_EQ(result.standardError, "flexarm: --strict takes no value (see 'flexarm check --help')\n");
}

TEST(CheckExecutable, AnErrorFindingMakesTheExitStatusOne) {
  ScratchFolder scratch;
  const auto result = master::testing::runFlexarm({"check", dataFmu("dahlquist_stale_guid").string()}, scratch.path());
  EXPECT_EQ(result.exitStatus, 1);
  EXPECT_NE(result.standardOutput.find("  error [instantiate, FMI 2.0 section 2.1.5] fmi2Instantiate: returned NULL"),
            std::string::npos)
      << result.standardOutput;
  EXPECT_NE(result.standardOutput.find("dahlquist_stale_guid.fmu: FAILED: 1 errors"), std::string::npos);
}

TEST(CheckExecutable, AMissingReferenceFileIsOneLineOnStandardError) {
  ScratchFolder scratch;
  const std::string missing = (scratch.path() / "missing_ref.csv").string();
  const auto result =
      master::testing::runFlexarm({"check", projectFmu("BangBangTorque").string(), "--reference", missing}, scratch.path());
  EXPECT_EQ(result.exitStatus, 1);
  EXPECT_EQ(result.standardError, "flexarm: cannot read '" + missing + "'\n");
  EXPECT_EQ(result.standardOutput, "");
}

TEST(CheckExecutable, ANonexistentFmuIsOneLineOnStandardError) {
  ScratchFolder scratch;
  const std::string missing = (scratch.path() / "nothing.fmu").string();
  const auto result = master::testing::runFlexarm({"check", missing}, scratch.path());
  EXPECT_EQ(result.exitStatus, 1);
  EXPECT_EQ(result.standardError, "flexarm: cannot read '" + missing + "'\n");
}

// `flexarm check FMU` with FLEXARM_FMI2_SCHEMA_DIR set to `schemaFolder`.
flexarm::testing::ProcessResult checkWithSchemaEnvironment(const std::string& fmu, const std::string& schemaFolder,
                                                           const std::filesystem::path& outputFolder) {
  flexarm::testing::ChildOptions options;
  options.environment = {{"FLEXARM_FMI2_SCHEMA_DIR", schemaFolder}};
  flexarm::testing::ChildProcess child({FLEXARM_EXECUTABLE, "check", fmu}, outputFolder, options);
  return child.wait();
}

std::string secondLine(const std::string& text) {
  const std::size_t first = text.find('\n');
  if (first == std::string::npos) return {};
  const std::size_t second = text.find('\n', first + 1);
  return text.substr(first + 1, second == std::string::npos ? std::string::npos : second - first - 1);
}

TEST(CheckExecutable, TheReportsFirstLineNamesTheSchemaOfTheEnvironmentAndTheDescriptionIsValidatedWithIt) {
  const std::filesystem::path real = FLEXARM_DEFAULT_FMI2_SCHEMA_DIR;
  if (!std::filesystem::exists(real / "fmi2ModelDescription.xsd"))
    GTEST_SKIP() << "no FMI 2.0 schema at " << real.string();
  ScratchFolder scratch;
  const std::filesystem::path link = scratch.path() / "schema-link";
  std::filesystem::create_directory_symlink(real, link);
  const auto result = checkWithSchemaEnvironment(projectFmu("BangBangTorque").string(), link.string(), scratch.path());
  EXPECT_EQ(result.exitStatus, 0) << result.standardOutput;
  EXPECT_EQ(secondLine(result.standardOutput),
            "  schema: FMI 2.0 XSD from FLEXARM_FMI2_SCHEMA_DIR: " + (link / "fmi2ModelDescription.xsd").string());
  EXPECT_NE(result.standardOutput.find("  description: 0 violations of the XSD\n"), std::string::npos)
      << result.standardOutput;
}

TEST(CheckExecutable, AnEnvironmentSchemaFolderWithoutTheSchemaIsPassedOverAndTheFirstLineSaysSo) {
  ScratchFolder scratch;
  const std::filesystem::path empty = scratch.path() / "empty";
  std::filesystem::create_directories(empty);
  const auto result = checkWithSchemaEnvironment(projectFmu("BangBangTorque").string(), empty.string(), scratch.path());
  EXPECT_EQ(result.exitStatus, 0) << result.standardOutput;
  const std::string line = secondLine(result.standardOutput);
  EXPECT_EQ(line.rfind("  schema: ", 0), 0u) << line;
  EXPECT_NE(line.find("(FLEXARM_FMI2_SCHEMA_DIR='" + empty.string() +
                      "' holds no fmi2ModelDescription.xsd, so it was passed over)"),
            std::string::npos)
      << line;
}

// ---- Bounded memory, and clean ends ------------------------------------------------------------

namespace fs = std::filesystem;
using namespace std::chrono_literals;

TEST(CheckExecutable, AMillionStepsTakeLessThan200MebibytesInAll) {
  // The peak resident set of the checker and of every child it waited for (wait4). Kept whole,
  // the rows of the four runs of 10^6 steps alone would take more than 300 MiB.
  ScratchFolder scratch;
  flexarm::testing::ChildProcess child({FLEXARM_EXECUTABLE, "check", decayFmu("decay_million_steps").string()},
                                       scratch.path());
  const auto result = child.wait();
  EXPECT_EQ(result.exitStatus, 0) << result.standardOutput << result.standardError;
  EXPECT_NE(result.standardOutput.find("master drive (set the inputs of t_k, read, step): 1000001 rows"),
            std::string::npos)
      << result.standardOutput;
  EXPECT_GT(result.peakKibibytes, 0);
  EXPECT_LT(result.peakKibibytes, 200 * 1024) << "peak resident set " << result.peakKibibytes << " KiB";
}

// The processes whose environment holds FLEXARM_CHECK_TEST_MARKER=marker: the checker and every
// process it started inherit it.
std::vector<int> processesMarkedWith(const std::string& marker) {
  const std::string entry = "FLEXARM_CHECK_TEST_MARKER=" + marker;
  std::vector<int> found;
  std::error_code ignored;
  for (const auto& process : fs::directory_iterator("/proc", ignored)) {
    const std::string name = process.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream in(process.path() / "environ", std::ios::binary);
    const std::string environment((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::string status;
    std::ifstream stat(process.path() / "stat");
    std::getline(stat, status);
    const bool zombie = status.find(") Z ") != std::string::npos;
    if (!zombie && environment.find(entry + '\0') != std::string::npos) found.push_back(std::stoi(name));
  }
  return found;
}

std::vector<fs::path> checkFolders(const fs::path& temporary) {
  std::vector<fs::path> folders;
  for (const auto& e : fs::directory_iterator(temporary))
    if (e.path().filename().string().rfind("flexarm-check-", 0) == 0) folders.push_back(e.path());
  return folders;
}

template <typename Condition>
bool within(std::chrono::milliseconds wait, Condition&& condition) {
  const auto end = std::chrono::steady_clock::now() + wait;
  while (std::chrono::steady_clock::now() < end) {
    if (condition()) return true;
    std::this_thread::sleep_for(20ms);
  }
  return condition();
}

// `flexarm check` on an FMU whose every probe hangs for 30 s, stopped by `signal` once a probe
// hangs; its temporary folder in a TMPDIR of the test's own, its processes marked.
struct StoppedCheck {
  flexarm::testing::ProcessResult result;
  std::vector<fs::path> foldersLeft;
  std::vector<int> processesLeft;
};

StoppedCheck stopCheckWith(int signal, const fs::path& scratch) {
  const fs::path temporary = scratch / "tmp";
  fs::create_directories(temporary);
  const std::string marker = std::to_string(::getpid()) + "-" + std::to_string(signal);
  flexarm::testing::ChildOptions options;
  options.environment = {{"TMPDIR", temporary.string()}, {"FLEXARM_CHECK_TEST_MARKER", marker}};
  flexarm::testing::ChildProcess child(
      {FLEXARM_EXECUTABLE, "check", decayFmu("decay_hangs_on_forbidden_calls").string(), "--probe-timeout", "30"},
      scratch, options);
  // The FMU is extracted and a child runs; the drives take well under a second, then a probe hangs.
  EXPECT_TRUE(within(20s, [&] { return !checkFolders(temporary).empty() && processesMarkedWith(marker).size() >= 2; }));
  std::this_thread::sleep_for(1500ms);
  child.signal(signal);
  StoppedCheck stopped;
  stopped.result = child.wait();
  within(3s, [&] { return processesMarkedWith(marker).empty(); });
  stopped.processesLeft = processesMarkedWith(marker);
  stopped.foldersLeft = checkFolders(temporary);
  return stopped;
}

TEST(CheckExecutable, SigtermEndsTheCheckWithoutLeavingAFolderOrAProcess) {
  ScratchFolder scratch;
  const StoppedCheck stopped = stopCheckWith(SIGTERM, scratch.path());
  EXPECT_EQ(stopped.result.signal, SIGTERM) << stopped.result.standardError;
  EXPECT_NE(stopped.result.standardError.find("flexarm: the check was stopped by signal 15"), std::string::npos)
      << stopped.result.standardError;
  EXPECT_TRUE(stopped.foldersLeft.empty()) << stopped.foldersLeft.front();
  EXPECT_TRUE(stopped.processesLeft.empty()) << "process " << stopped.processesLeft.front() << " lives on";
}

TEST(CheckExecutable, SigintEndsTheCheckWithoutLeavingAFolderOrAProcess) {
  ScratchFolder scratch;
  const StoppedCheck stopped = stopCheckWith(SIGINT, scratch.path());
  EXPECT_EQ(stopped.result.signal, SIGINT) << stopped.result.standardError;
  EXPECT_TRUE(stopped.foldersLeft.empty()) << stopped.foldersLeft.front();
  EXPECT_TRUE(stopped.processesLeft.empty()) << "process " << stopped.processesLeft.front() << " lives on";
}

TEST(CheckExecutable, WhenTheCheckerIsKilledItsChildDiesWithIt) {
  // SIGKILL runs no code of the checker: its folder stays, but the hanging child must not.
  ScratchFolder scratch;
  const StoppedCheck stopped = stopCheckWith(SIGKILL, scratch.path());
  EXPECT_EQ(stopped.result.signal, SIGKILL);
  EXPECT_TRUE(stopped.processesLeft.empty()) << "process " << stopped.processesLeft.front() << " lives on";
}

TEST(CheckExecutable, TheHelpNamesEveryStageAndStrict) {
  ScratchFolder scratch;
  const auto result = master::testing::runFlexarm({"check", "--help"}, scratch.path());
  EXPECT_EQ(result.exitStatus, 0);
  for (const char* stage : {"archive", "description", "binary", "runtime", "comparison", "--strict",
                            "FLEXARM_FMI2_SCHEMA_DIR", "after-step", "Model Exchange", "--timeout", "--probe-timeout",
                            "--budget"})
    EXPECT_NE(result.standardOutput.find(stage), std::string::npos) << stage;
}

}  // namespace
}  // namespace flexarm::check
