// The master's scalar view of an FMI 3.0 description (tools/importer/fmi3_scalar_view.hpp): the
// element names, handles, types and dependencies asserted are the ones the rules of the view give
// for the description written here, counted by hand.
#include "tools/importer/fmi3_scalar_view.hpp"

#include <gtest/gtest.h>

#include "common/error.hpp"
#include "modelDescription/fmi3_parser.hpp"

namespace flexarm::importer {
namespace {

const char* kDescription = R"xml(<fmiModelDescription fmiVersion="3.0" modelName="M" instantiationToken="{t}">
  <CoSimulation modelIdentifier="M" canBeInstantiatedOnlyOncePerProcess="true"/>
  <ModelVariables>
    <UInt64 name="n" valueReference="1" causality="structuralParameter" variability="fixed" start="2"/>
    <Float32 name="A" valueReference="2" causality="parameter" variability="tunable" start="1 2 3 4 5 6">
      <Dimension valueReference="1"/><Dimension start="3"/>
    </Float32>
    <Binary name="blob" valueReference="3" causality="input"/>
    <Float64 name="u" valueReference="4" causality="input" start="7"><Dimension valueReference="1"/></Float64>
    <Int16 name="y" valueReference="5" causality="output"/>
  </ModelVariables>
  <ModelStructure><Output valueReference="5" dependencies="4"/></ModelStructure>
</fmiModelDescription>)xml";

TEST(Fmi3ScalarView, namesEveryArrayElementRowMajorAndLeavesBinaryOut) {
  const Fmi3ScalarView view = makeScalarView(md::parseFmi3ModelDescription(kDescription));
  const md::ModelDescription& d = view.description;
  EXPECT_EQ(d.fmiVersion, "3.0");
  EXPECT_EQ(d.guid, "{t}");
  ASSERT_TRUE(d.coSimulation);
  EXPECT_TRUE(d.coSimulation->canBeInstantiatedOnlyOncePerProcess);
  // n, A (2 x 3 = 6 elements), u (2 elements, the one start value for both), y: 10 scalars.
  ASSERT_EQ(d.modelVariables.size(), 10u);
  const std::vector<std::string> names{"n", "A[1,1]", "A[1,2]", "A[1,3]", "A[2,1]", "A[2,2]", "A[2,3]", "u[1]", "u[2]", "y"};
  for (std::size_t i = 0; i < names.size(); ++i) {
    EXPECT_EQ(d.modelVariables[i].name, names[i]);
    EXPECT_EQ(d.modelVariables[i].valueReference, i);  // the handle is the position
  }
  EXPECT_EQ(*d.modelVariables[5].start, "5");  // A[2,2] is the fifth value in row-major order
  EXPECT_EQ(*d.modelVariables[8].start, "7");
  EXPECT_EQ(d.modelVariables[1].type, md::VariableType::Real);     // Float32
  EXPECT_EQ(d.modelVariables[9].type, md::VariableType::Integer);  // Int16
  EXPECT_EQ(d.modelVariables[0].causality, md::Causality::Parameter);
  EXPECT_TRUE(view.structural[0]);
  EXPECT_EQ(view.elementCounts, (std::vector<std::size_t>{1, 6, 0, 2, 1}));
  EXPECT_EQ(view.elements[5].variable, 1u);
  EXPECT_EQ(view.elements[5].element, 4u);
  // y depends on u: on both its elements, by their 1-based view indices 8 and 9.
  ASSERT_EQ(d.modelStructure.outputs.size(), 1u);
  EXPECT_EQ(d.modelStructure.outputs[0].index, 10u);
  EXPECT_EQ(*d.modelStructure.outputs[0].dependencies, (std::vector<std::uint32_t>{8, 9}));
}

TEST(Fmi3ScalarView, refusesAnArrayWhoseStartValuesDoNotFitItsSize) {
  std::string text = kDescription;
  text.replace(text.find("start=\"1 2 3 4 5 6\""), 19, "start=\"1 2 3\"");
  try {
    makeScalarView(md::parseFmi3ModelDescription(text));
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "array 'A' has 6 elements but 3 start values");
  }
}

}  // namespace
}  // namespace flexarm::importer
