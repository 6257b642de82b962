// `flexarm check` as a program: its report on stdout, exit status 0 without errors and 1 with any,
// and one line on stderr when its own inputs are unusable.
#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>

#include "check_test_support.hpp"
#include "tests/master/subprocess.hpp"

namespace flexarm::check {
namespace {

using testing::crossCheckFile;
using testing::dataFmu;
using testing::projectFmu;
using testing::ScratchFolder;

TEST(CheckExecutable, AProjectFmuWithItsCrossCheckSetExitsWithZero) {
  ScratchFolder scratch;
  const auto result = master::testing::runFlexarm(
      {"check", projectFmu("BangBangTorque").string(), "--reference",
       crossCheckFile("BangBangTorque", "_ref.csv").string()},
      scratch.path());
  EXPECT_EQ(result.exitStatus, 0) << result.standardOutput << result.standardError;
  // Without the schema folder the one finding is the info that says the schema check was skipped.
  std::error_code ignored;
  const bool schemaFound = std::filesystem::is_regular_file(defaultSchemaFolder() / "fmi2ModelDescription.xsd", ignored);
  const std::string infos = schemaFound ? "0 infos" : "1 infos";
  if (!schemaFound) std::cout << "no FMI 2.0 schema at " << defaultSchemaFolder() << ": expecting its 'skipped' info\n";
  EXPECT_NE(result.standardOutput.find("flexarm check: BangBangTorque.fmu: passed: 0 errors, 0 warnings, " + infos +
                                       "; result comparison passed"),
            std::string::npos)
      << result.standardOutput;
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

TEST(CheckExecutable, TheHelpNamesEveryStage) {
  ScratchFolder scratch;
  const auto result = master::testing::runFlexarm({"check", "--help"}, scratch.path());
  EXPECT_EQ(result.exitStatus, 0);
  for (const char* stage : {"archive", "description", "binary", "runtime", "comparison"})
    EXPECT_NE(result.standardOutput.find(stage), std::string::npos) << stage;
}

}  // namespace
}  // namespace flexarm::check
