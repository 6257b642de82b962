// The SSP 1.0 constructs other tools write, loaded (loaded_system.hpp: flattened once by
// tools/ssp) and run by the master: systems written from the standard's text (tests/data/ssp,
// each file says which sections), each with a result known in closed form.
#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "master_test_support.hpp"
#include "tests/tools/zip_builder.hpp"
#include "tools/importer/archive.hpp"
#include "tools/importer/temporary_folder.hpp"
#include "tools/master/loaded_system.hpp"
#include "tools/master/master.hpp"
#include "tools/master/run.hpp"

namespace flexarm::master {
namespace {

using namespace flexarm::master::testing;

const fs::path kData = fs::path(FLEXARM_TEST_DATA_SOURCE_DIR) / "ssp";
const fs::path kReferenceFmus = FLEXARM_REFERENCE_FMU_DIR;

// Every value of the named variables at every communication point of a run.
using Trace = std::map<std::string, std::vector<Value>>;

class SspConstructsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    fs::create_directories(folder_.path() / "fmus");
    for (const char* id : {"TestSource", "TestGain", "TestIntegrator"}) {
      fs::copy_file(masterTestFmu(id), folder_.path() / "fmus" / (std::string(id) + ".fmu"));
    }
  }
  // The data files copied into the private folder, beside the FMUs under fmus/; returns the first.
  fs::path prepare(const std::vector<std::string>& files) {
    for (const std::string& file : files) fs::copy_file(kData / file, folder_.path() / file);
    return folder_.path() / files.front();
  }
  bool haveFeedthrough() {
    const fs::path fmu = kReferenceFmus / "Feedthrough.fmu";
    if (!fs::exists(fmu)) return false;
    fs::copy_file(fmu, folder_.path() / "fmus/Feedthrough.fmu", fs::copy_options::skip_existing);
    return true;
  }
  // Runs the system over its default experiment (the base step from its annotation, else h).
  static Trace run(const LoadedSystem& system, const std::vector<std::string>& names, double h = 0.125) {
    RunOptions options;
    options.stepSize = system.annotations.stepSize ? std::nullopt : std::optional<double>(h);
    MasterSettings settings = resolveSettings(options, system);
    settings.fmuLog = silentLog();
    Master master(system, std::move(settings));
    master.initialize();
    Trace trace;
    const auto record = [&] {
      for (const std::string& name : names) trace[name].push_back(master.read(system.resolve(name)));
    };
    record();
    while (!master.finished()) {
      master.advance();
      record();
    }
    master.terminate();
    return trace;
  }
  static std::vector<double> reals(const std::vector<Value>& values) {
    std::vector<double> result;
    for (const Value& value : values) result.push_back(std::get<double>(value));
    return result;
  }
  std::string loadError(const fs::path& file) {
    try {
      loadSystem(file);
    } catch (const Error& error) {
      return error.what();
    }
    ADD_FAILURE() << "loaded";
    return {};
  }

  importer::TemporaryFolder folder_{"flexarm-ssp-constructs-test-"};
};

TEST_F(SspConstructsTest, ANestedSystemGivesItsFlatCopysNumbersBitForBit) {
  const fs::path nested = prepare({"nested.ssd", "nested_flat.ssd"});
  const LoadedSystem system = loadSystem(nested);
  const LoadedSystem flat = loadSystem(folder_.path() / "nested_flat.ssd");
  // Flattened once by the loader: plain components, named by their path, and plain links.
  ASSERT_EQ(system.components.size(), 3u);
  EXPECT_EQ(system.components[0].name, "outer.inner.src");
  EXPECT_EQ(system.components[1].name, "outer.inner.gain");
  EXPECT_EQ(system.components[2].name, "integ");
  ASSERT_EQ(system.links.size(), 2u);
  EXPECT_EQ(system.nameOf(system.links[1].source), "outer.inner.gain.y");
  EXPECT_EQ(system.nameOf(system.links[1].target), "integ.u");
  EXPECT_TRUE(system.links[1].conversion.isIdentity());

  const Trace a = run(system, {"outer.inner.src.y", "outer.inner.gain.k", "outer.inner.gain.offset",
                               "outer.inner.gain.y", "integ.y"});
  const Trace b = run(flat, {"src.y", "gain.k", "gain.offset", "gain.y", "integ.y"});
  EXPECT_EQ(a.at("outer.inner.src.y"), b.at("src.y"));
  EXPECT_EQ(a.at("outer.inner.gain.y"), b.at("gain.y"));
  EXPECT_EQ(a.at("integ.y"), b.at("integ.y"));
  // The highest binding wins (k = 3 from the root over 2 from "inner" and 1 of the component's
  // own), and the root's value for the parameter connector of "inner" reached gain.offset.
  EXPECT_EQ(std::get<double>(a.at("outer.inner.gain.k").back()), 3.0);
  EXPECT_EQ(std::get<double>(a.at("outer.inner.gain.offset").back()), 0.25);
  // And the numbers are the ramp's: y = 0.5 + 2 t, gain = 3 y + 0.25.
  const std::vector<double> y = reals(a.at("outer.inner.src.y"));
  ASSERT_EQ(y.size(), 9u);
  for (std::size_t k = 0; k < y.size(); ++k) {
    EXPECT_EQ(y[k], 0.5 + 2.0 * (0.125 * static_cast<double>(k)));
    EXPECT_EQ(std::get<double>(a.at("outer.inner.gain.y")[k]), 3.0 * y[k] + 0.25);
  }
}

TEST_F(SspConstructsTest, ANestedComponentIsSetAndRecordedByItsPath) {
  const LoadedSystem system = loadSystem(prepare({"nested.ssd"}));
  EXPECT_EQ(system.nameOf(system.resolve("outer.inner.gain.k")), "outer.inner.gain.k");
  RunOptions options;
  options.assignments = {"outer.inner.gain.k=5"};
  const std::vector<Assignment> assignments = runAssignments(options, system);
  ASSERT_EQ(assignments.size(), 1u);
  EXPECT_EQ(assignments[0].target, system.resolve("outer.inner.gain.k"));
}

TEST_F(SspConstructsTest, UnitConversionsAndALinearTransformationGiveTheConvertedValuesExactly) {
  const LoadedSystem system = loadSystem(prepare({"units.ssd"}));
  const Trace t = run(system, {"length.y", "heat.y", "metres.u", "kelvin.u", "scaled.u", "both.u", "raw.u"});
  const std::vector<double> length = reals(t.at("length.y"));
  const std::vector<double> heat = reals(t.at("heat.y"));
  ASSERT_EQ(length.size(), 9u);
  for (std::size_t k = 0; k < length.size(); ++k) {
    // mm -> m: value_SI = 0.001 value; degC -> K: value_SI = value + 273.15 (the ssd:Units).
    EXPECT_EQ(std::get<double>(t.at("metres.u")[k]), 0.001 * length[k]);
    EXPECT_EQ(std::get<double>(t.at("kelvin.u")[k]), heat[k] + 273.15);
    EXPECT_EQ(std::get<double>(t.at("scaled.u")[k]), 2.0 * length[k] + 3.0);
    EXPECT_EQ(std::get<double>(t.at("both.u")[k]), 2.0 * (0.001 * length[k]) + 3.0);
    EXPECT_EQ(std::get<double>(t.at("raw.u")[k]), length[k]);
  }
  EXPECT_EQ(length.back(), 12.5 + 7.0);
  EXPECT_GT(heat.front() + 273.15, 293.0);
}

TEST_F(SspConstructsTest, IncompatibleUnitsAreAnErrorNamingBoth) {
  const std::string message = loadError(prepare({"units_incompatible.ssd"}));
  EXPECT_NE(message.find("units_incompatible.ssd: line 22: connection 'torque.y -> position.u'"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("units 'N.m' (kg m2 s-2) and 'm' (m) are incompatible"), std::string::npos)
      << message;
}

TEST_F(SspConstructsTest, AParameterMappingRenamesAndScalesASet) {
  const LoadedSystem system = loadSystem(prepare({"mapping.ssd", "mapping.ssv", "mapping.ssm"}));
  const Trace t = run(system, {"gain.k", "gain.offset", "other.k", "src.y", "gain.y", "other.y"});
  EXPECT_EQ(std::get<double>(t.at("gain.k").back()), 4.0 * 2.5);       // gainValue through factor 4
  EXPECT_EQ(std::get<double>(t.at("gain.offset").back()), 0.001 * 1.5);  // bias [mm] into m
  EXPECT_EQ(std::get<double>(t.at("other.k").back()), 0.25 * 0.5);      // the inline mapping
  const std::vector<double> y = reals(t.at("src.y"));
  for (std::size_t k = 0; k < y.size(); ++k) {
    EXPECT_EQ(std::get<double>(t.at("gain.y")[k]), 10.0 * y[k] + 0.001 * 1.5);
  }
}

TEST_F(SspConstructsTest, EnumerationBooleanAndIntegerMappingsChangeTheValuesTheyList) {
  if (!haveFeedthrough()) GTEST_SKIP() << "no Reference FMUs at " << kReferenceFmus;
  const LoadedSystem system = loadSystem(prepare({"enumerations.ssd"}));
  const Trace t = run(system, {"first.Enumeration_output", "second.Enumeration_output",
                               "second.Boolean_output", "second.Int32_output"});
  for (std::size_t k = 0; k < t.at("first.Enumeration_output").size(); ++k) {
    EXPECT_EQ(std::get<int>(t.at("first.Enumeration_output")[k]), 2);  // "Option 2"
    EXPECT_EQ(std::get<int>(t.at("second.Enumeration_output")[k]), 1);  // mapped to "Option 1"
    EXPECT_EQ(std::get<bool>(t.at("second.Boolean_output")[k]), true);  // false -> true
    EXPECT_EQ(std::get<int>(t.at("second.Int32_output")[k]), 50);       // 5 -> 50
  }
}

TEST_F(SspConstructsTest, SignalDictionariesCarryOneWritersValueToEveryReader) {
  const LoadedSystem system = loadSystem(prepare({"dictionary.ssd", "bus.ssb"}));
  ASSERT_EQ(system.links.size(), 3u);
  const Trace t = run(system, {"src.y", "near.u", "sub.far.u", "metres.u"});
  const std::vector<double> y = reals(t.at("src.y"));
  for (std::size_t k = 0; k < y.size(); ++k) {
    EXPECT_EQ(std::get<double>(t.at("near.u")[k]), y[k]);
    EXPECT_EQ(std::get<double>(t.at("sub.far.u")[k]), y[k]);
    EXPECT_EQ(std::get<double>(t.at("metres.u")[k]), 0.001 * (y[k] / 0.001));
  }
  EXPECT_GT(y.back(), 0.0);
}

TEST_F(SspConstructsTest, ASetInsideTheFmuIsReadWithSourceBaseComponent) {
  // A copy of TestGain with resources/gain.ssv and resources/gain.ssm inside it.
  const fs::path unpacked = folder_.path() / "gain_unpacked";
  fs::create_directories(unpacked);
  importer::extractArchive(masterTestFmu("TestGain"), unpacked);
  flexarm::testing::ZipBuilder zip(folder_.path() / "fmus/GainWithSet.fmu");
  for (const auto& entry : fs::recursive_directory_iterator(unpacked)) {
    if (entry.is_regular_file()) {
      zip.addFile(fs::relative(entry.path(), unpacked).generic_string(), readText(entry.path()));
    }
  }
  zip.addFile("resources/gain.ssv", SsvBuilder().real("gain", 6).real("bias", -1).text());
  zip.addFile("resources/gain.ssm",
              "<ssm:ParameterMapping xmlns:ssm='http://ssp-standard.org/SSP1/SystemStructureParameterMapping' "
              "version='1.0'><ssm:MappingEntry source='gain' target='k'/>"
              "<ssm:MappingEntry source='bias' target='offset'/></ssm:ParameterMapping>");
  zip.close();
  const fs::path ssd = folder_.path() / "inside.ssd";
  writeText(ssd, SsdBuilder().component("g", "fmus/GainWithSet.fmu").text());
  std::string text = readText(ssd);
  text.replace(text.find("</ssd:Component>"), 0,
               "<ssd:ParameterBindings><ssd:ParameterBinding source='resources/gain.ssv' "
               "sourceBase='component'><ssd:ParameterMapping source='resources/gain.ssm' "
               "sourceBase='component'/></ssd:ParameterBinding></ssd:ParameterBindings>");
  writeText(ssd, text);
  const LoadedSystem system = loadSystem(ssd);
  ASSERT_EQ(system.components[0].bindings.size(), 2u);
  EXPECT_EQ(std::get<double>(system.components[0].bindings[0].second), 6.0);
  EXPECT_EQ(std::get<double>(system.components[0].bindings[1].second), -1.0);
  EXPECT_EQ(system.variable({0, system.components[0].bindings[0].first}).name, "k");
}

TEST_F(SspConstructsTest, AnEnumerationValueSetsAnEnumerationVariableByItsItemName) {
  if (!haveFeedthrough()) GTEST_SKIP() << "no Reference FMUs at " << kReferenceFmus;
  const LoadedSystem system = loadSystem(prepare({"enumerations.ssd"}));
  const fs::path ssv = folder_.path() / "option.ssv";
  writeText(ssv, SsvBuilder().parameter("second.Enumeration_output", "Integer", "1").text());
  RunOptions options;
  options.parameterFiles = {ssv};
  // An output cannot be set, whatever the value: the set names the variable the rules allow.
  EXPECT_THROW(runAssignments(options, system), Error);
  writeText(ssv, "<ssv:ParameterSet xmlns:ssv='http://ssp-standard.org/SSP1/SystemStructureParameterValues' "
                 "version='1.0' name='p'><ssv:Parameters><ssv:Parameter name='first.Enumeration_input'>"
                 "<ssv:Enumeration value='Option 1'/></ssv:Parameter></ssv:Parameters></ssv:ParameterSet>");
  const std::vector<Assignment> assignments = runAssignments(options, system);
  ASSERT_EQ(assignments.size(), 1u);
  EXPECT_EQ(std::get<int>(assignments[0].value), 1);  // the item's value in the FMU's type Option
}

}  // namespace
}  // namespace flexarm::master
