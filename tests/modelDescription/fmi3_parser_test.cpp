// The FMI 3.0 parser against descriptions written here from the standard's schema (FMI 3.0.2
// section 2.4): the values asserted are the ones the XML says, read by hand.
#include "modelDescription/fmi3_parser.hpp"

#include <gtest/gtest.h>

#include "common/error.hpp"

namespace flexarm::md {
namespace {

const char* kDescription = R"xml(<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Arrays" instantiationToken="{token}">
  <CoSimulation modelIdentifier="Arrays" hasEventMode="true" fixedInternalStepSize="1e-3"
                canHandleVariableCommunicationStepSize="true"/>
  <DefaultExperiment startTime="0" stopTime="2" stepSize="0.5"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous"/>
    <UInt64 name="n" valueReference="1" causality="structuralParameter" variability="fixed" start="2"/>
    <Float64 name="A" valueReference="2" causality="parameter" variability="tunable" start="1 2 3 4 5 6">
      <Dimension valueReference="1"/>
      <Dimension start="3"/>
    </Float64>
    <Int32 name="count" valueReference="3" causality="output"/>
    <String name="label" valueReference="4" causality="input"><Start value=" two words "/></String>
    <Float64 name="der(x)" valueReference="5" derivative="6"/>
    <Float64 name="x" valueReference="6" causality="output"><Alias name="xAlias"/></Float64>
    <Float64 name="k" valueReference="7" causality="parameter" start="1"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="3" dependencies="2 4" dependenciesKind="constant independent"/>
    <Output valueReference="6"/>
    <ContinuousStateDerivative valueReference="5" dependencies=""/>
  </ModelStructure>
</fmiModelDescription>)xml";

TEST(Fmi3Parser, readsArraysStructuralParametersAndTheirTypesAsWritten) {
  const Fmi3ModelDescription d = parseFmi3ModelDescription(kDescription);
  EXPECT_EQ(d.instantiationToken, "{token}");
  ASSERT_TRUE(d.coSimulation);
  EXPECT_TRUE(d.coSimulation->hasEventMode);
  EXPECT_EQ(*d.coSimulation->fixedInternalStepSize, 1e-3);
  EXPECT_FALSE(d.modelExchange);
  ASSERT_EQ(d.modelVariables.size(), 8u);
  const Fmi3Variable& a = d.modelVariables[2];
  EXPECT_EQ(a.type, Fmi3Type::Float64);
  ASSERT_EQ(a.dimensions.size(), 2u);
  EXPECT_EQ(*a.dimensions[0].valueReference, 1u);
  EXPECT_EQ(*a.dimensions[1].start, 3u);
  EXPECT_EQ(a.start, (std::vector<std::string>{"1", "2", "3", "4", "5", "6"}));
  EXPECT_EQ(d.modelVariables[1].causality, Fmi3Causality::StructuralParameter);
  // Section 2.4.7.4: variability defaults to discrete for every type but Float32 and Float64.
  EXPECT_EQ(d.modelVariables[3].variability, Variability::Discrete);
  EXPECT_EQ(d.modelVariables[6].variability, Variability::Continuous);
  // ... and to fixed for a parameter, whatever its type.
  EXPECT_EQ(d.modelVariables[7].variability, Variability::Fixed);
  EXPECT_EQ(d.modelVariables[4].start, std::vector<std::string>{" two words "});  // xs:string keeps its spaces
  EXPECT_EQ(*d.modelVariables[5].derivative, 6u);
  EXPECT_EQ(d.modelVariables[6].aliases, std::vector<std::string>{"xAlias"});
  ASSERT_EQ(d.modelStructure.outputs.size(), 2u);
  EXPECT_EQ(*d.modelStructure.outputs[0].dependencies, (std::vector<std::uint32_t>{2, 4}));
  EXPECT_FALSE(d.modelStructure.outputs[1].dependencies);  // absent: depends on all knowns
  EXPECT_TRUE(d.modelStructure.continuousStateDerivatives[0].dependencies->empty());
  EXPECT_EQ(readFmiVersion(kDescription), "3.0");
}

TEST(Fmi3Parser, refusesAnotherVersionAndADimensionWithBothStartAndReference) {
  std::string v2 = kDescription;
  v2.replace(v2.find("fmiVersion=\"3.0\""), 16, "fmiVersion=\"2.0\"");
  EXPECT_EQ(readFmiVersion(v2), "2.0");
  EXPECT_THROW(parseFmi3ModelDescription(v2), Error);
  std::string both = kDescription;
  both.replace(both.find("<Dimension start=\"3\"/>"), 22, "<Dimension start=\"3\" valueReference=\"1\"/>");
  try {
    parseFmi3ModelDescription(both);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("exactly one of start and valueReference"), std::string::npos) << e.what();
  }
  std::string unknown = kDescription;
  unknown.replace(unknown.find("<Int32 name"), 6, "<Int33");
  EXPECT_THROW(parseFmi3ModelDescription(unknown), Error);
}

}  // namespace
}  // namespace flexarm::md
