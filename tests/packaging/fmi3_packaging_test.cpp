// The packaged FMI 3.0 FMUs (build/fmus/fmi3/) as an importer's machine sees them, and their
// descriptions against the standard's schema and against the FMI 2.0 versions' descriptions.
#include <gtest/gtest.h>
#include <zip.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "modelDescription/parser.hpp"
#include "modelDescription/xsd_check.hpp"
#include "tests/fmu/fmi3_test_support.hpp"

namespace {

namespace fs = std::filesystem;
namespace md = flexarm::md;
using flexarm::test::Fmi3DescriptionInfo;
using flexarm::test::Fmi3VariableInfo;

std::vector<std::string> fmuIds() {
  std::vector<std::string> ids;
  std::stringstream list(FLEXARM_FMU_IDS);
  for (std::string id; std::getline(list, id, ',');)
    if (!id.empty()) ids.push_back(id);
  return ids;
}

fs::path stage(const std::string& id) { return fs::path(FLEXARM_FMU_STAGING_DIR) / "fmi3" / id; }
fs::path binaryPath(const std::string& id) { return stage(id) / "binaries" / "x86_64-linux" / (id + ".so"); }
fs::path schemaFolder() { return FLEXARM_FMI3_SCHEMA_DIR; }

std::string run(const std::string& command) {
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  std::string out;
  if (!pipe) return out;
  std::array<char, 4096> buffer{};
  while (fgets(buffer.data(), static_cast<int>(buffer.size()), pipe.get()) != nullptr) out += buffer.data();
  return out;
}

std::set<std::string> lines(const std::string& text) {
  std::set<std::string> out;
  std::stringstream s(text);
  for (std::string line; std::getline(s, line);)
    if (!line.empty()) out.insert(line);
  return out;
}

// Every function fmi3Functions.h declares (section 2.5: an FMU implements all of them), as listed
// in tests/cross/fmi3_functions.txt from the standard's header.
std::set<std::string> fmi3Functions() { return lines(flexarm::test::readText(FLEXARM_FMI3_FUNCTION_LIST)); }

Fmi3DescriptionInfo fmi3Description(const std::string& id) {
  return flexarm::test::readFmi3Description(flexarm::test::readText(stage(id) / "modelDescription.xml"));
}

TEST(Fmi3Packaging, EveryFmuIsAZipWithTheFmi3LayoutAndPlatformTuples) {
  ASSERT_FALSE(fmuIds().empty());
  for (const auto& id : fmuIds()) {
    int error = 0;
    zip_t* archive = zip_open((fs::path(FLEXARM_FMU_OUTPUT_DIR) / "fmi3" / (id + ".fmu")).c_str(), ZIP_RDONLY, &error);
    ASSERT_NE(archive, nullptr) << id;
    std::set<std::string> files;
    for (zip_int64_t i = 0; i < zip_get_num_entries(archive, 0); ++i) {
      const std::string name = zip_get_name(archive, static_cast<zip_uint64_t>(i), 0);
      if (name.back() != '/') files.insert(name);
    }
    zip_close(archive);
    // Section 2.5.1.4: binaries/<arch>-<sys>/<modelIdentifier>.<so|dll>.
    std::set<std::string> expected{"modelDescription.xml", "binaries/x86_64-linux/" + id + ".so", "documentation/index.html"};
#if defined(FLEXARM_CROSS_PLATFORMS)
    expected.insert({"binaries/x86_64-windows/" + id + ".dll", "binaries/aarch64-linux/" + id + ".so"});
#endif
    EXPECT_EQ(files, expected) << id;
  }
}

TEST(Fmi3Packaging, BinariesExportExactlyTheFmi3Functions) {
  const std::set<std::string> expected = fmi3Functions();
  ASSERT_EQ(expected.size(), 75u);
  for (const auto& id : fmuIds())
    EXPECT_EQ(lines(run("nm -D --defined-only --format=posix '" + binaryPath(id).string() + "' | cut -d' ' -f1")), expected)
        << id;
}

TEST(Fmi3Packaging, TheFunctionListIsTheStandardHeadersOwn) {
  const fs::path header = fs::path(FLEXARM_FMI3_STANDARD_DIR) / "headers" / "fmi3Functions.h";
  if (!fs::exists(header)) GTEST_SKIP() << header << " is missing: the list is not compared with the standard's header";
  std::set<std::string> declared;
  std::stringstream text(flexarm::test::readText(header));
  for (std::string line; std::getline(text, line);) {
    std::stringstream words(line);
    std::string exportMacro, type, name;
    if (words >> exportMacro >> type >> name && exportMacro == "FMI3_Export" && name.back() == ';')
      declared.insert(name.substr(0, name.size() - 1));
  }
  EXPECT_EQ(declared, fmi3Functions());
}

TEST(Fmi3Packaging, BinariesNeedOnlyTheCLibraryLibmAndTheLoader) {
  for (const auto& id : fmuIds()) {
    const auto needed = lines(run("objdump -p '" + binaryPath(id).string() + "' | awk '/NEEDED/ {print $2}'"));
    ASSERT_FALSE(needed.empty()) << id;
    for (const auto& library : needed)
      EXPECT_TRUE(library == "libc.so.6" || library == "libm.so.6" || library.rfind("ld-linux", 0) == 0)
          << id << " needs " << library;
  }
}

TEST(Fmi3Packaging, EveryDescriptionValidatesAgainstTheFmi3Schema) {
  if (!fs::exists(schemaFolder() / "fmi3ModelDescription.xsd"))
    GTEST_SKIP() << "FMI 3.0 schema folder " << schemaFolder() << " is missing: XSD validation not tested";
  for (const auto& id : fmuIds()) {
    const auto errors = md::validateAgainstFmi3Schema(flexarm::test::readText(stage(id) / "modelDescription.xml"), schemaFolder());
    EXPECT_TRUE(errors.empty()) << id << ": " << (errors.empty() ? "" : errors.front());
  }
}

// Each FMI 2.0 scalar is exactly one element of one FMI 3.0 variable, of the same name ("x" or
// "x[k]"), with the same causality, variability, unit and start value; families are arrays.
TEST(Fmi3Packaging, TheFmi3VariablesAreTheFmi2ScalarsWithTheirFamiliesAsArrays) {
  for (const auto& id : fmuIds()) {
    const md::ModelDescription fmi2 =
        md::parseModelDescription(flexarm::test::readText(fs::path(FLEXARM_FMU_STAGING_DIR) / id / "modelDescription.xml"));
    const Fmi3DescriptionInfo fmi3 = fmi3Description(id);
    EXPECT_EQ(fmi3.fmiVersion, "3.0");
    std::set<std::string> elements;
    std::set<fmi3ValueReference> references;
    int independent = 0;
    for (const Fmi3VariableInfo& v : fmi3.variables) {
      EXPECT_TRUE(references.insert(v.valueReference).second) << id << ": value reference " << v.valueReference << " twice";
      if (v.causality == "independent") {
        ++independent;
        continue;
      }
      if (v.element == "Clock") continue;
      for (std::size_t k = 0; k < v.count(); ++k) {
        const std::string name = v.elementName(k);
        elements.insert(name);
        const md::ScalarVariable* s = fmi2.findVariable(name);
        ASSERT_NE(s, nullptr) << id << ": " << name << " has no FMI 2.0 scalar";
        EXPECT_EQ(v.causality, md::toString(s->causality)) << id << " " << name;
        EXPECT_EQ(v.variability, md::toString(s->variability)) << id << " " << name;
        EXPECT_EQ(v.unit, s->unit) << id << " " << name;
        if (s->start) {
          ASSERT_EQ(v.start.size(), v.count()) << id << " " << name;
          EXPECT_EQ(v.start[k], *s->start) << id << " " << name;
        }
        const std::string expected = s->type == md::VariableType::Real      ? "Float64"
                                     : s->type == md::VariableType::Integer ? "Int32"
                                                                            : std::string(md::toString(s->type));
        EXPECT_EQ(v.element, expected) << id << " " << name;
      }
    }
    EXPECT_EQ(independent, 1) << id << ": section 2.4.7.4 asks for exactly one independent variable";
    std::set<std::string> scalars;
    for (const md::ScalarVariable& s : fmi2.modelVariables)
      if (s.type != md::VariableType::String) scalars.insert(s.name);
    EXPECT_EQ(elements, scalars) << id;
    // ModelStructure: exactly the outputs, in the order of ModelVariables (section 2.4.8).
    std::vector<fmi3ValueReference> outputs, listed;
    for (const Fmi3VariableInfo& v : fmi3.variables)
      if (v.causality == "output") outputs.push_back(v.valueReference);
    for (const auto& u : fmi3.outputs) listed.push_back(u.valueReference);
    EXPECT_EQ(listed, outputs) << id;
  }
}

TEST(Fmi3Packaging, TheVectorsOfTheTwoLinkArmAreArraysOfTwo) {
  const Fmi3DescriptionInfo d = fmi3Description("TwoLinkArm");
  for (const char* name : {"torque", "jointAngle", "jointVelocity", "tipDeflection", "initialJointAngle", "holdingTorque"})
    EXPECT_EQ(d.variable(name).extent, std::optional<std::size_t>(2)) << name;
  EXPECT_EQ(d.variable("link1Frequency").extent, std::optional<std::size_t>(3));
}

TEST(Fmi3Packaging, TheSampledFmusDeclareTheirSamplePeriodAsAFixedPeriodicInputClock) {
  for (const auto& id : fmuIds()) {
    const Fmi3DescriptionInfo d = fmi3Description(id);
    const md::ModelDescription fmi2 =
        md::parseModelDescription(flexarm::test::readText(fs::path(FLEXARM_FMU_STAGING_DIR) / id / "modelDescription.xml"));
    const md::ScalarVariable* period = fmi2.findVariable("samplePeriod");
    std::vector<const Fmi3VariableInfo*> clocks;
    for (const auto& v : d.variables)
      if (v.element == "Clock") clocks.push_back(&v);
    EXPECT_TRUE(d.flag("hasEventMode")) << id << ": every FMU has Event Mode (section 4.4), all the more with clocks";
    if (period == nullptr) {
      EXPECT_TRUE(clocks.empty()) << id << " samples nothing";
      continue;
    }
    ASSERT_EQ(clocks.size(), 1u) << id;
    EXPECT_EQ(clocks[0]->causality, "input") << id;
    // Its interval is the sample period's start (section 2.4.4, intervalDecimal).
    ASSERT_TRUE(clocks[0]->intervalDecimal) << id;
    EXPECT_EQ(*clocks[0]->intervalDecimal, std::stod(*period->start)) << id;
  }
}

}  // namespace
