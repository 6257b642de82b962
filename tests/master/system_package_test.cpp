// Unpacking SSP packages: the default system at the root, the folder's lifetime, and archives that
// are refused in one line naming them.
#include "tools/master/system_package.hpp"

#include <gtest/gtest.h>

#include "common/error.hpp"
#include "master_test_support.hpp"
#include "tests/tools/zip_builder.hpp"
#include "tools/importer/temporary_folder.hpp"

namespace flexarm::master {
namespace {

using namespace flexarm::master::testing;

class SystemPackageTest : public ::testing::Test {
 protected:
  fs::path path(const std::string& name) const { return folder_.path() / name; }

  std::string error(const fs::path& ssp) {
    try {
      UnpackedSystemPackage package(ssp);
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::Parse) << e.what();
      return e.what();
    }
    ADD_FAILURE() << "accepted";
    return {};
  }

  importer::TemporaryFolder folder_{"flexarm-system-package-test-"};
};

TEST(SystemPackage, PackagesAreKnownByTheirExtension) {
  EXPECT_TRUE(isSystemPackage("study.ssp"));
  EXPECT_TRUE(isSystemPackage("dir/STUDY.SSP"));
  EXPECT_FALSE(isSystemPackage("study.ssd"));
  EXPECT_FALSE(isSystemPackage("study.ssp.ssd"));
  EXPECT_FALSE(isSystemPackage("ssp"));
}

TEST_F(SystemPackageTest, TheDefaultSystemAndItsResourcesAreUnpackedWhileAnOwnerLives) {
  ZipBuilder(path("s.ssp"))
      .addFile("SystemStructure.ssd", "<the system/>")
      .addFile("Variant.ssd", "<another/>")
      .addFile("resources/a.fmu", "fmu bytes")
      .close();
  std::shared_ptr<const importer::TemporaryFolder> owner;
  fs::path root;
  {
    const UnpackedSystemPackage package(path("s.ssp"));
    root = package.root();
    EXPECT_TRUE(root.is_absolute());
    EXPECT_EQ(package.systemFile(), root / "SystemStructure.ssd");
    EXPECT_EQ(readText(package.systemFile()), "<the system/>");
    EXPECT_EQ(readText(root / "resources/a.fmu"), "fmu bytes");
    EXPECT_EQ(package.describe(root.string() + "/SystemStructure.ssd: line 2: bad"),
              path("s.ssp").string() + ": SystemStructure.ssd: line 2: bad");
    owner = package.folder();
  }
  EXPECT_TRUE(fs::exists(root / "resources/a.fmu")) << "the folder's owner keeps it";
  owner.reset();
  EXPECT_FALSE(fs::exists(root));
}

TEST_F(SystemPackageTest, AnArchiveWithoutTheDefaultSystemIsRefused) {
  ZipBuilder(path("variants.ssp")).addFile("Variant.ssd", "<x/>").addFile("resources/SystemStructure.ssd", "<x/>").close();
  EXPECT_EQ(error(path("variants.ssp")),
            "archive '" + path("variants.ssp").string() +
                "' has no SystemStructure.ssd at its top level; an SSP package holds its default system "
                "there (SSP 1.0 section 3)");
}

TEST_F(SystemPackageTest, NotAZipAndHostileEntriesAreRefusedNamingTheArchive) {
  writeText(path("text.ssp"), "<ssd:SystemStructureDescription/>");
  EXPECT_NE(error(path("text.ssp")).find("archive '" + path("text.ssp").string() + "': is not a zip archive"),
            std::string::npos);
  // The climbing entry is named after this test's own folder, so that a file another program left
  // in the shared temporary folder cannot be taken for one this archive wrote.
  const std::string outside = folder_.path().filename().string() + "-outside";
  ZipBuilder(path("climb.ssp")).addFile("SystemStructure.ssd", "<x/>").addFile("../" + outside, "outside").close();
  EXPECT_NE(error(path("climb.ssp")).find("entry '../" + outside + "'"), std::string::npos);
  EXPECT_FALSE(fs::exists(folder_.path().parent_path() / outside));
  ZipBuilder(path("link.ssp")).addFile("SystemStructure.ssd", "<x/>").addSymbolicLink("resources", "/etc").close();
  EXPECT_NE(error(path("link.ssp")).find("is a symbolic link"), std::string::npos);
}

}  // namespace
}  // namespace flexarm::master
