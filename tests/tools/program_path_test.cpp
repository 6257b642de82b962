#include "tools/importer/program_path.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "tools/importer/temporary_folder.hpp"

namespace flexarm::importer {
namespace {

namespace fs = std::filesystem;

TEST(ProgramData, AProgramInBinBesideShareFlexarmIsInstalledAndReadsItsDataThere) {
  const TemporaryFolder folder("flexarm-program-path-");
  const fs::path prefix = folder.path() / "prefix";
  fs::create_directories(prefix / "bin");
  fs::create_directories(prefix / "share" / "flexarm" / "scenarios");
  const ProgramData data = programData(prefix / "bin" / "flexarm");
  EXPECT_TRUE(data.installed);
  EXPECT_EQ(data.folder, prefix / "share" / "flexarm");
}

TEST(ProgramData, AProgramInTheBuildTreeReadsTheBuildFolderAboveItsOwn) {
  const TemporaryFolder folder("flexarm-program-path-");
  const fs::path build = folder.path() / "build";
  fs::create_directories(build / "tools");
  fs::create_directories(build / "scenarios");
  fs::create_directories(build / "fmus");
  const ProgramData data = programData(build / "tools" / "flexarm");
  EXPECT_FALSE(data.installed);
  EXPECT_EQ(data.folder, build);
}

TEST(ProgramData, AFileNamedShareFlexarmDoesNotMakeAnInstall) {
  const TemporaryFolder folder("flexarm-program-path-");
  fs::create_directories(folder.path() / "bin");
  fs::create_directories(folder.path() / "share");
  std::ofstream(folder.path() / "share" / "flexarm") << "not a folder";
  EXPECT_FALSE(programData(folder.path() / "bin" / "flexarm").installed);
}

TEST(ProgramData, TheRunningTestProgramIsInTheBuildTree) {
  const std::optional<fs::path> self = runningProgramPath();
  ASSERT_TRUE(self.has_value());
  EXPECT_EQ(self->filename(), "program_path_test");
  const ProgramData data = runningProgramData();
  EXPECT_FALSE(data.installed);
  EXPECT_EQ(data.folder, self->parent_path().parent_path().lexically_normal());
}

}  // namespace
}  // namespace flexarm::importer
