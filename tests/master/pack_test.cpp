// `flexarm pack` through the library: the package's entries and bytes, the rewritten sources read
// back inside the package, name clashes, determinism, and the inputs it refuses.
#include "tools/master/pack.hpp"

#include <gtest/gtest.h>

#include "common/error.hpp"
#include "master_test_support.hpp"
#include "tools/importer/archive.hpp"
#include "tools/importer/temporary_folder.hpp"
#include "tools/master/flexarm_annotations.hpp"
#include "tools/ssp/ssd_reader.hpp"

namespace flexarm::master {
namespace {

using namespace flexarm::master::testing;

// The structure without the file-and-line texts of its stages and bindings (the packed .ssd has
// other line numbers: libxml2 writes each start tag on one line, the component annotations move)
// and with the sources of `other`: what must be the same after packing.
ssp::SystemStructure comparable(ssp::SystemStructure structure, const ssp::SystemStructure& other) {
  for (ssp::Connection& connection : structure.connections) {
    for (ssp::ValueStep& step : connection.path) step.what.clear();
  }
  for (std::size_t i = 0; i < structure.components.size() && i < other.components.size(); ++i) {
    ssp::Component& component = structure.components[i];
    component.sourceText = other.components[i].sourceText;
    component.source = other.components[i].source;
    for (ssp::ParameterBinding& binding : component.parameterBindings) {
      binding.origin.clear();
      binding.sourceText.clear();
      binding.source.clear();
      for (ssp::ParameterValue& value : binding.values) {
        for (ssp::ValueStep& step : value.path) step.what.clear();
      }
    }
  }
  structure.file = other.file;
  structure.sources = other.sources;
  return structure;
}

class PackTest : public ::testing::Test {
 protected:
  fs::path path(const std::string& name) const { return folder_.path() / name; }
  // A copy of a test FMU at `relative`, so that two files can share a name.
  fs::path copyOf(const std::string& id, const std::string& relative) {
    const fs::path file = path(relative);
    fs::create_directories(file.parent_path());
    fs::copy_file(masterTestFmu(id), file);
    return file;
  }
  // The package unpacked by the importer; returns the folder.
  fs::path unpack(const fs::path& ssp) {
    const fs::path out = path("unpacked_" + ssp.stem().string());
    fs::create_directories(out);
    importer::extractArchive(ssp, out);
    return out;
  }
  std::string error(const fs::path& ssd, const fs::path& output, ErrorCode expectedCode) {
    try {
      packSystem(ssd, output);
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), expectedCode) << e.what();
      return e.what();
    }
    ADD_FAILURE() << "accepted";
    return {};
  }

  importer::TemporaryFolder folder_{"flexarm-pack-test-"};
};

TEST_F(PackTest, EveryFileOnceUnderResourcesWithClashingNamesNumbered) {
  const fs::path a = copyOf("TestGain", "a/TestGain.fmu");
  const fs::path b = copyOf("TestGain", "b/TestGain.fmu");
  fs::create_directories(path("system/sets"));
  SsvBuilder().real("slope", 2).writeTo(path("system/sets/src.ssv"));
  const fs::path ssd = SsdBuilder()
                           .component("g1", "../a/TestGain.fmu")
                           .component("g2", "../b/TestGain.fmu")
                           .component("g3", "../b/../a/TestGain.fmu")  // the same file as g1
                           .component("src", masterTestFmu("TestSource"))
                           .parameterFile("sets/src.ssv")
                           .writeTo(path("system/s.ssd"));
  const PackReport report = packSystem(ssd, path("s.ssp"));
  std::vector<std::string> names;
  for (const PackedEntry& entry : report.entries) names.push_back(entry.name);
  const std::vector<std::string> expected{"SystemStructure.ssd", "resources/TestGain.fmu", "resources/TestGain_2.fmu",
                                          "resources/TestSource.fmu", "resources/src.ssv"};
  EXPECT_EQ(names, expected);
  std::vector<std::string> stored;
  for (const auto& entry : importer::listEntries(path("s.ssp"))) stored.push_back(entry.name);
  EXPECT_EQ(stored, expected);

  const fs::path root = unpack(path("s.ssp"));
  EXPECT_EQ(readText(root / "resources/TestGain.fmu"), readText(a));
  EXPECT_EQ(readText(root / "resources/TestGain_2.fmu"), readText(b));
  EXPECT_EQ(readText(root / "resources/TestSource.fmu"), readText(masterTestFmu("TestSource")));
  EXPECT_EQ(readText(root / "resources/src.ssv"), readText(path("system/sets/src.ssv")));

  const ssp::SystemStructure packed = ssp::readSystemStructure(root / "SystemStructure.ssd", {}, root);
  ASSERT_EQ(packed.components.size(), 4u);
  EXPECT_EQ(packed.components[0].sourceText, "resources/TestGain.fmu");
  EXPECT_EQ(packed.components[1].sourceText, "resources/TestGain_2.fmu");
  EXPECT_EQ(packed.components[2].sourceText, "resources/TestGain.fmu");
  EXPECT_EQ(packed.components[3].sourceText, "resources/TestSource.fmu");
  const ssp::ParameterBinding& binding = packed.components[3].parameterBindings.at(0);
  EXPECT_EQ(binding.sourceText, "resources/src.ssv");
  EXPECT_EQ(binding.values, (std::vector<ssp::ParameterValue>{{"slope", 2.0, ""}}));
}

TEST_F(PackTest, TheSameInputsGiveTheSameBytes) {
  const fs::path ssd = SsdBuilder()
                           .component("src", masterTestFmu("TestSource"))
                           .real("slope", 1)
                           .experiment(0, 1, 0.25)
                           .writeTo(path("s.ssd"));
  packSystem(ssd, path("first.ssp"));
  packSystem(ssd, path("second.ssp"));
  EXPECT_TRUE(readText(path("first.ssp")) == readText(path("second.ssp")));  // no megabytes printed on failure
  EXPECT_GT(fs::file_size(path("first.ssp")), fs::file_size(masterTestFmu("TestSource")));
}

TEST_F(PackTest, TheFlexarmAnnotationsAndEverythingElseOfTheSsdAreKept) {
  const fs::path ssd = SsdBuilder()
                           .component("g", masterTestFmu("TestGain"), 4)
                           .real("k", 3)
                           .component("i", masterTestFmu("TestIntegrator"))
                           .connect("g.y", "i.u")
                           .experiment(0, 2, 0.25, "jacobi")
                           .writeTo(path("s.ssd"));
  packSystem(ssd, path("s.ssp"));
  const fs::path root = unpack(path("s.ssp"));
  const FlexarmAnnotations before = readFlexarmAnnotations(ssd);
  const FlexarmAnnotations after = readFlexarmAnnotations(root / "SystemStructure.ssd");
  EXPECT_EQ(after.stepMultiples, before.stepMultiples);
  EXPECT_EQ(after.stepMultiples.at("g"), 4);
  EXPECT_EQ(after.stepSize, 0.25);
  EXPECT_EQ(after.algorithm, Algorithm::Jacobi);
  const ssp::SystemStructure original = ssp::readSystemStructure(ssd);
  const ssp::SystemStructure packed = ssp::readSystemStructure(root / "SystemStructure.ssd", {}, root);
  EXPECT_EQ(comparable(packed, packed), comparable(original, packed));
}

TEST_F(PackTest, FileNamesBecomePortableEntryNames) {
  copyOf("TestGain", "my gain+v2.fmu");
  const fs::path ssd = SsdBuilder().component("g", "my%20gain%2Bv2.fmu").writeTo(path("s.ssd"));
  EXPECT_EQ(packSystem(ssd, path("s.ssp")).entries.at(1).name, "resources/my_gain_v2.fmu");
}

TEST_F(PackTest, ItsOwnInputAPackageAndAnOutputNotNamedSspAreRefused) {
  const fs::path ssd = SsdBuilder().component("g", masterTestFmu("TestGain")).writeTo(path("s.ssd"));
  const std::string before = readText(ssd);
  EXPECT_NE(error(ssd, ssd, ErrorCode::InvalidArgument).find("is one of its own inputs"), std::string::npos);
  EXPECT_NE(error(ssd, folder_.path() / "." / "s.ssd", ErrorCode::InvalidArgument).find("is one of its own inputs"),
            std::string::npos);
  EXPECT_EQ(readText(ssd), before);
  EXPECT_NE(error(ssd, path("s.zip"), ErrorCode::InvalidArgument).find("must be named *.ssp"), std::string::npos);
  packSystem(ssd, path("s.ssp"));
  EXPECT_NE(error(path("s.ssp"), path("t.ssp"), ErrorCode::InvalidArgument).find("is a package already"),
            std::string::npos);
  EXPECT_FALSE(fs::exists(path("s.zip")));
  EXPECT_FALSE(fs::exists(path("t.ssp")));
}

TEST_F(PackTest, AMissingFmuIsNamedWithItsComponentAndNothingIsWritten) {
  const fs::path ssd = SsdBuilder().component("ghost", path("absent.fmu")).writeTo(path("s.ssd"));
  const std::string message = error(ssd, path("s.ssp"), ErrorCode::Io);
  EXPECT_NE(message.find("component 'ghost' source '"), std::string::npos) << message;
  EXPECT_NE(message.find("absent.fmu' is not a file that can be read"), std::string::npos) << message;
  EXPECT_FALSE(fs::exists(path("s.ssp")));
}

}  // namespace
}  // namespace flexarm::master
