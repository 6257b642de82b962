#include "modelDescription/fmi3_writer.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "common/error.hpp"
#include "modelDescription/xsd_check.hpp"

using namespace flexarm::md;

namespace {

// The schema folder of the FMI 3.0.2 standard (../shared/fmi3-standard/schema by default).
std::filesystem::path fmi3Schema() { return FLEXARM_FMI3_SCHEMA_DIR; }

#define FLEXARM_SKIP_WITHOUT_FMI3_SCHEMA()                                                          \
  do {                                                                                              \
    if (!std::filesystem::exists(fmi3Schema() / "fmi3ModelDescription.xsd"))                        \
      GTEST_SKIP() << "FMI 3.0 schema folder " << fmi3Schema().string()                             \
                   << " is missing (no fmi3ModelDescription.xsd): FMI 3.0 schema validation not tested"; \
  } while (false)

VariableDeclaration declare(std::string name, std::uint32_t vr, VariableType type, Causality c, Variability v) {
  VariableDeclaration d;
  d.name = std::move(name);
  d.valueReference = vr;
  d.type = type;
  d.causality = c;
  d.variability = v;
  if (c == Causality::Input || c == Causality::Parameter) d.start = type == VariableType::Boolean ? "true" : "1";
  return d;
}

Fmi3Export example() {
  using T = VariableType;
  std::vector<VariableDeclaration> t = {
      declare("T", 1, T::Real, Causality::Parameter, Variability::Fixed),
      declare("mode", 1, T::Enumeration, Causality::Parameter, Variability::Fixed),
      declare("flag", 1, T::Boolean, Causality::Parameter, Variability::Fixed),
      declare("label", 1, T::String, Causality::Parameter, Variability::Fixed),
      declare("u[1]", 10, T::Real, Causality::Input, Variability::Continuous),
      declare("u[2]", 11, T::Real, Causality::Input, Variability::Continuous),
      declare("y", 20, T::Real, Causality::Output, Variability::Discrete),
  };
  t[1].declaredType = "Mode";
  t[6].dependsOn = {"u[1]"};
  t[4].unit = t[5].unit = "N.m";
  ModelInfo info;
  info.modelName = "Example";
  info.modelIdentifier = "Example";
  info.units = {Unit{"N.m", BaseUnit{1, 2, -2}, {}}};
  SimpleType mode;
  mode.name = "Mode";
  mode.type = T::Enumeration;
  mode.items = {{"one", 1, ""}, {"two", 2, "the second"}};
  info.typeDefinitions = {mode};
  info.logCategories = {{"logStatusError", "errors"}};
  Fmi3ExportOptions options;
  options.clocks = {{"sampleClock", "T", "sampling <&> instants"}};
  return exportFmi3(describe(info, t), t, options);
}

TEST(Fmi3Writer, WritesEveryVariableAsItsTypeElementWithArraysAsDimensions) {
  const std::string xml = writeFmi3ModelDescriptionXml(example());
  EXPECT_NE(xml.find("fmiVersion=\"3.0\""), std::string::npos);
  EXPECT_NE(xml.find("<Float64 name=\"u\" valueReference=\"10\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("start=\"1 1\">\n      <Dimension start=\"2\"/>"), std::string::npos) << xml;
  EXPECT_NE(xml.find("<Enumeration name=\"mode\" valueReference=\"1001\""), std::string::npos);
  EXPECT_NE(xml.find("<Boolean name=\"flag\" valueReference=\"2001\""), std::string::npos);
  EXPECT_NE(xml.find("<Start value=\"1\"/>"), std::string::npos);  // a String's start is a child
  EXPECT_NE(xml.find("<Clock name=\"sampleClock\" valueReference=\"4000\" description=\"sampling &lt;&amp;&gt; instants\""),
            std::string::npos);
  EXPECT_NE(xml.find("intervalVariability=\"fixed\" intervalDecimal=\"1\""), std::string::npos);
  EXPECT_NE(xml.find("<EnumerationType name=\"Mode\">"), std::string::npos);
  EXPECT_NE(xml.find("<Output valueReference=\"20\" dependencies=\"10\" dependenciesKind=\"dependent\"/>"), std::string::npos);
}

TEST(Fmi3Writer, ItsOutputValidatesAgainstTheFmi3Schema) {
  FLEXARM_SKIP_WITHOUT_FMI3_SCHEMA();
  const auto errors = validateAgainstFmi3Schema(writeFmi3ModelDescriptionXml(example()), fmi3Schema());
  EXPECT_TRUE(errors.empty()) << errors.front();
}

TEST(Fmi3Writer, TheSchemaCheckFindsAnFmi2DescriptionInvalid) {
  // The check itself, against a second method: an FMI 2.0 description is no FMI 3.0 one.
  FLEXARM_SKIP_WITHOUT_FMI3_SCHEMA();
  const auto errors =
      validateAgainstFmi3Schema("<?xml version=\"1.0\"?><fmiModelDescription fmiVersion=\"2.0\" modelName=\"m\" "
                                "guid=\"{x}\"><ModelVariables/><ModelStructure/></fmiModelDescription>",
                                fmi3Schema());
  EXPECT_FALSE(errors.empty());
}

TEST(Fmi3Writer, RefusesTextXmlCannotHoldNamingWhere) {
  Fmi3Export d = example();
  d.variables[1].description = std::string("bad \x01 character");
  try {
    writeFmi3ModelDescriptionXml(d);
    FAIL() << "written";
  } catch (const flexarm::Error& e) {
    EXPECT_NE(std::string(e.what()).find("variable '" + d.variables[1].name + "'"), std::string::npos) << e.what();
  }
}

}  // namespace
