// `flexarm pack` through the library: the package's entries and bytes, the rewritten sources read
// back inside the package, name clashes, determinism, and the inputs it refuses.
#include "tools/master/pack.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "common/error.hpp"
#include "master_test_support.hpp"
#include "tools/importer/archive.hpp"
#include "tools/importer/temporary_folder.hpp"
#include "tests/support/ssp_schema.hpp"
#include "tools/master/flexarm_annotations.hpp"
#include "tools/master/loaded_system.hpp"
#include "tools/master/package_annotations.hpp"
#include "tools/ssp/hardened_xml.hpp"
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

// ---- packages other tools import ----

// The qualified name as OMSimulator's reader (pugixml, no namespaces) sees it: "ssd:System".
std::string qualifiedName(const xmlNode* node) { return ssp::xml::displayName(node); }

std::vector<const xmlNode*> elementChildren(const xmlNode* node) {
  std::vector<const xmlNode*> children;
  for (const xmlNode* child = node->children; child != nullptr; child = child->next) {
    if (child->type == XML_ELEMENT_NODE) children.push_back(child);
  }
  return children;
}

// What OMSimulator 2.1's importer accepts, by the element names it compares with (its
// Model.cpp importFromSSD, System.cpp importFromSSD, ComponentFMUCS.cpp NewComponent): anything
// else stops the import ("wrong xml schema detected").
void expectWhatOmSimulatorAccepts(const xmlNode* system, const std::string& where) {
  for (const xmlNode* child : elementChildren(system)) {
    const std::string name = qualifiedName(child);
    EXPECT_TRUE(name == "ssd:Connectors" || name == "ssd:ElementGeometry" || name == "ssd:ParameterBindings" ||
                name == "ssd:Connections" || name == "ssd:Elements" || name == "ssd:Annotations")
        << where << ": " << name << " in a system";
    if (name != "ssd:Elements") continue;
    for (const xmlNode* element : elementChildren(child)) {
      const std::string kind = qualifiedName(element);
      ASSERT_TRUE(kind == "ssd:Component" || kind == "ssd:System") << where << ": " << kind;
      if (kind == "ssd:System") {
        expectWhatOmSimulatorAccepts(element, where);
        continue;
      }
      for (const xmlNode* part : elementChildren(element)) {
        const std::string partName = qualifiedName(part);
        EXPECT_TRUE(partName == "ssd:Connectors" || partName == "ssd:ElementGeometry" ||
                    partName == "ssd:ParameterBindings")
            << where << ": " << partName << " in component " << *ssp::xml::attribute(element, "name");
      }
    }
  }
}

class PackedScenariosTest : public PackTest {
 protected:
  // Every shipped scenario's .ssd (as the build copies them next to ../fmus/).
  static std::vector<fs::path> scenarios() {
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(FLEXARM_SCENARIO_DIR)) {
      if (entry.path().extension() == ".ssd") files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    return files;
  }
  // The scenario packed into this test's folder, and its SystemStructure.ssd unpacked.
  std::pair<fs::path, fs::path> packed(const fs::path& ssd) {
    const fs::path ssp = path(ssd.stem().string() + ".ssp");
    packSystem(ssd, ssp);
    return {ssp, unpack(ssp) / "SystemStructure.ssd"};
  }
};

TEST_F(PackedScenariosTest, EveryScenarioHasWhatOmSimulatorRequiresAndStaysValidSsp) {
  const std::vector<fs::path> files = scenarios();
  ASSERT_GE(files.size(), 9u);
  for (const fs::path& ssd : files) {
    const auto [ssp, packedSsd] = packed(ssd);
    const std::string text = readText(packedSsd);
    const ssp::xml::Document document = ssp::xml::parse(text, packedSsd.string());
    const xmlNode* root = xmlDocGetRootElement(document.get());
    ASSERT_EQ(qualifiedName(root), "ssd:SystemStructureDescription");
    const xmlNode* system = nullptr;
    for (const xmlNode* child : elementChildren(root)) {
      const std::string name = qualifiedName(child);
      // OMSimulator 2.1 takes these two only (later versions take ssd:Units and ssd:Enumerations).
      EXPECT_TRUE(name == "ssd:System" || name == "ssd:DefaultExperiment") << ssd << ": " << name;
      if (name == "ssd:System") system = child;
    }
    ASSERT_NE(system, nullptr);
    expectWhatOmSimulatorAccepts(system, ssd.string());
    // The first annotation of the root system is OpenModelica's, with a fixed-step master at the
    // system's base step (OMSimulator reads only the first).
    const xmlNode* annotations = elementChildren(system).back();
    ASSERT_EQ(qualifiedName(annotations), "ssd:Annotations") << ssd;
    const xmlNode* first = elementChildren(annotations).front();
    ASSERT_EQ(qualifiedName(first), "ssc:Annotation");
    EXPECT_EQ(ssp::xml::attribute(first, "type"), std::optional<std::string>("org.openmodelica")) << ssd;
    const xmlNode* oms = elementChildren(first).front();
    ASSERT_EQ(qualifiedName(oms), "oms:Annotations");
    const xmlNode* information = elementChildren(oms).front();
    ASSERT_EQ(qualifiedName(information), "oms:SimulationInformation");
    const xmlNode* master = elementChildren(information).front();
    ASSERT_EQ(qualifiedName(master), "oms:FixedStepMaster");
    EXPECT_EQ(ssp::xml::attribute(master, "description"), std::optional<std::string>("oms-ma"));
    const FlexarmAnnotations before = readFlexarmAnnotations(ssd);
    EXPECT_EQ(std::stod(*ssp::xml::attribute(master, "stepSize")), before.stepSize.value_or(1e-3)) << ssd;
    // The step multiples moved to the system and read the same; nothing else of flexarm's changed.
    const FlexarmAnnotations after = readFlexarmAnnotations(packedSsd);
    EXPECT_EQ(after.stepMultiples, before.stepMultiples) << ssd;
    EXPECT_EQ(after.stepSize, before.stepSize);
    EXPECT_EQ(after.algorithm, before.algorithm);
    EXPECT_EQ(after.outputInterval, before.outputInterval);
    EXPECT_EQ(after.move.has_value(), before.move.has_value());
    if (haveSspSchemas()) {
      EXPECT_EQ(sspSchemaProblems(text, sspSchemaFolder() / "SystemStructureDescription.xsd"), "") << ssd;
    }
  }
  if (!haveSspSchemas()) GTEST_SKIP() << "checked without the schemas: none at " << sspSchemaFolder();
}

TEST_F(PackedScenariosTest, EveryScenarioPackedReadsBackAsTheSameSystem) {
  for (const fs::path& ssd : scenarios()) {
    const auto [ssp, packedSsd] = packed(ssd);
    const LoadedSystem original = loadSystem(ssd);
    const LoadedSystem roundTrip = loadSystem(ssp);
    ASSERT_EQ(roundTrip.components.size(), original.components.size()) << ssd;
    for (std::size_t c = 0; c < original.components.size(); ++c) {
      const SystemComponent& a = original.components[c];
      const SystemComponent& b = roundTrip.components[c];
      EXPECT_EQ(b.name, a.name);
      EXPECT_EQ(b.description().guid, a.description().guid) << a.name;
      EXPECT_EQ(b.stepMultiple, a.stepMultiple) << a.name;
      EXPECT_EQ(b.bindings, a.bindings) << a.name;
    }
    ASSERT_EQ(roundTrip.links.size(), original.links.size()) << ssd;
    for (std::size_t l = 0; l < original.links.size(); ++l) {
      EXPECT_EQ(roundTrip.links[l].source, original.links[l].source);
      EXPECT_EQ(roundTrip.links[l].target, original.links[l].target);
      EXPECT_EQ(roundTrip.links[l].conversion, original.links[l].conversion);
    }
    EXPECT_EQ(roundTrip.structure.defaultExperiment, original.structure.defaultExperiment);
    EXPECT_EQ(roundTrip.annotations.stepSize, original.annotations.stepSize);
    EXPECT_EQ(roundTrip.annotations.algorithm, original.annotations.algorithm);
    EXPECT_EQ(roundTrip.annotations.outputInterval, original.annotations.outputInterval);
  }
}

TEST_F(PackTest, ACompoundSystemPacksItsMappingsAndDictionariesAndReadsTheSame) {
  const fs::path data = fs::path(FLEXARM_SOURCE_DIR) / "tests/data/ssp";
  fs::create_directories(path("fmus"));
  for (const char* id : {"TestSource", "TestGain", "TestIntegrator"}) {
    fs::copy_file(masterTestFmu(id), path("fmus") / (std::string(id) + ".fmu"));
  }
  for (const char* file : {"mapping.ssd", "mapping.ssv", "mapping.ssm", "dictionary.ssd", "bus.ssb", "nested.ssd"}) {
    fs::copy_file(data / file, path(file));
  }
  for (const char* name : {"mapping", "dictionary", "nested"}) {
    const fs::path ssd = path(std::string(name) + ".ssd");
    const fs::path ssp = path(std::string(name) + ".ssp");
    const PackReport report = packSystem(ssd, ssp);
    const LoadedSystem original = loadSystem(ssd);
    const LoadedSystem roundTrip = loadSystem(ssp);
    ASSERT_EQ(roundTrip.components.size(), original.components.size()) << name;
    for (std::size_t c = 0; c < original.components.size(); ++c) {
      EXPECT_EQ(roundTrip.components[c].name, original.components[c].name);
      EXPECT_EQ(roundTrip.components[c].bindings, original.components[c].bindings);
    }
    ASSERT_EQ(roundTrip.links.size(), original.links.size());
    for (std::size_t l = 0; l < original.links.size(); ++l) {
      EXPECT_EQ(roundTrip.links[l].conversion, original.links[l].conversion);
    }
    if (haveSspSchemas()) {
      const fs::path root = unpack(ssp);
      for (const PackedEntry& entry : report.entries) {
        if (sspSchemaFor(entry.name).empty()) continue;
        EXPECT_EQ(sspSchemaProblems(readText(root / entry.name), sspSchemaFor(entry.name)), "") << entry.name;
      }
    }
  }
  std::vector<std::string> names;
  for (const PackedEntry& entry : packSystem(path("mapping.ssd"), path("m2.ssp")).entries) names.push_back(entry.name);
  EXPECT_EQ(names, (std::vector<std::string>{"SystemStructure.ssd", "resources/TestGain.fmu",
                                             "resources/TestSource.fmu", "resources/mapping.ssm",
                                             "resources/mapping.ssv"}));
}

TEST_F(PackTest, TheTestSystemsTheBuildersWriteAreValidSsp) {
  if (!haveSspSchemas()) GTEST_SKIP() << "no SSP 1.0 schemas at " << sspSchemaFolder();
  const std::string ssd = SsdBuilder()
                              .component("g", masterTestFmu("TestGain"), 4)
                              .real("k", 3)
                              .parameterFile("p.ssv", "pre")
                              .component("i", masterTestFmu("TestIntegrator"))
                              .connect("g.y", "i.u")
                              .experiment(0, 2, 0.25, "jacobi")
                              .text();
  EXPECT_EQ(sspSchemaProblems(ssd, sspSchemaFolder() / "SystemStructureDescription.xsd"), "");
  EXPECT_EQ(sspSchemaProblems(SsdBuilder().component("g", "g.fmu").text(),
                              sspSchemaFolder() / "SystemStructureDescription.xsd"),
            "");
  EXPECT_EQ(sspSchemaProblems(SsvBuilder().real("a", 1).text(),
                              sspSchemaFolder() / "SystemStructureParameterValues.xsd"),
            "");
}

}  // namespace
}  // namespace flexarm::master
