#include "modelDescription/fmi3_export.hpp"

#include <gtest/gtest.h>

#include "common/error.hpp"

using namespace flexarm::md;

namespace {

VariableDeclaration declare(std::string name, std::uint32_t vr, VariableType type, Causality c, Variability v,
                            std::vector<std::string> dependsOn = {}) {
  VariableDeclaration d;
  d.name = std::move(name);
  d.valueReference = vr;
  d.type = type;
  d.causality = c;
  d.variability = v;
  d.dependsOn = std::move(dependsOn);
  if (c == Causality::Input || c == Causality::Parameter) d.start = type == VariableType::Boolean ? "false" : "0";
  return d;
}

ModelInfo info() {
  ModelInfo i;
  i.modelName = "Example";
  i.modelIdentifier = "Example";
  i.capabilities.canHandleVariableCommunicationStepSize = true;
  i.capabilities.canGetAndSetFMUstate = true;
  i.capabilities.providesDirectionalDerivative = true;
  return i;
}

// A two-link-like table: a Real family torque[1..2] (inputs), a parameter T, an Integer n, a
// Boolean b, a family y[1..3] of outputs and a calculated parameter c.
std::vector<VariableDeclaration> table() {
  using T = VariableType;
  return {
      declare("T", 1, T::Real, Causality::Parameter, Variability::Fixed),
      declare("n", 1, T::Integer, Causality::Parameter, Variability::Fixed),
      declare("b", 1, T::Boolean, Causality::Parameter, Variability::Fixed),
      declare("torque[1]", 10, T::Real, Causality::Input, Variability::Continuous),
      declare("torque[2]", 11, T::Real, Causality::Input, Variability::Continuous),
      declare("y[1]", 20, T::Real, Causality::Output, Variability::Continuous, {"torque[1]"}),
      declare("y[2]", 21, T::Real, Causality::Output, Variability::Continuous, {"torque[2]", "T"}),
      declare("y[3]", 22, T::Real, Causality::Output, Variability::Continuous),
      declare("c", 30, T::Real, Causality::CalculatedParameter, Variability::Fixed, {"n", "b"}),
  };
}

Fmi3Export exported(const std::vector<VariableDeclaration>& t, const Fmi3ExportOptions& options = {}) {
  return exportFmi3(describe(info(), t), t, options);
}

std::string exportError(std::vector<VariableDeclaration> t, const Fmi3ExportOptions& options = {}) {
  try {
    exported(t, options);
  } catch (const flexarm::Error& e) {
    EXPECT_EQ(e.code(), flexarm::ErrorCode::InvalidArgument);
    return e.what();
  }
  return "";
}

TEST(Fmi3Export, FamiliesBecomeArraysAtTheirFirstElementsPlace) {
  const Fmi3Export d = exported(table());
  std::vector<std::string> names;
  for (const auto& v : d.variables) names.push_back(v.name);
  EXPECT_EQ(names, (std::vector<std::string>{"time", "T", "n", "b", "torque", "y", "c"}));
  const Fmi3ExportVariable& torque = *d.findByName("torque");
  EXPECT_EQ(torque.extent, std::optional<std::uint64_t>(2));
  EXPECT_EQ(torque.elements, (std::vector<std::size_t>{3, 4}));  // the FMI 2.0 positions of torque[1], torque[2]
  EXPECT_EQ(torque.start, (std::vector<std::string>{"0", "0"}));
  EXPECT_EQ(d.findByName("y")->extent, std::optional<std::uint64_t>(3));
  EXPECT_FALSE(d.findByName("T")->extent);  // a scalar has no Dimension
}

TEST(Fmi3Export, ValueReferencesAreUniqueOverAllTypesByTheirBlocks) {
  const Fmi3Export d = exported(table());
  EXPECT_EQ(d.findByName("time")->valueReference, 0u);
  EXPECT_EQ(d.findByName("T")->valueReference, 1u);        // Real: its own
  EXPECT_EQ(d.findByName("n")->valueReference, 1001u);     // Integer: 1000 + 1
  EXPECT_EQ(d.findByName("b")->valueReference, 2001u);     // Boolean: 2000 + 1
  EXPECT_EQ(d.findByName("torque")->valueReference, 10u);  // an array: its first element's
  EXPECT_EQ(d.findByName("y")->type, Fmi3ExportType::Float64);
  EXPECT_EQ(d.findByName("n")->type, Fmi3ExportType::Int32);
}

TEST(Fmi3Export, TimeIsTheOneIndependentVariableWithoutStart) {
  const Fmi3Export d = exported(table());
  int independent = 0;
  for (const auto& v : d.variables) independent += v.causality == Causality::Independent ? 1 : 0;
  EXPECT_EQ(independent, 1);
  EXPECT_TRUE(d.findByName("time")->start.empty());
  EXPECT_TRUE(d.findByName("time")->elements.empty());
}

TEST(Fmi3Export, DependenciesNameTheArraysAndIncludeParametersAsFmi3Knowns) {
  const Fmi3Export d = exported(table());
  // y[1] on torque[1], y[2] on torque[2] and T: the array y on torque (10) and T (1).
  ASSERT_EQ(d.outputs.size(), 1u);
  EXPECT_EQ(d.outputs[0].valueReference, 20u);
  EXPECT_EQ(d.outputs[0].dependencies, (std::vector<std::uint32_t>{1, 10}));
  // InitialUnknowns: the output (initial calculated) and the calculated parameter on n and b.
  ASSERT_EQ(d.initialUnknowns.size(), 2u);
  EXPECT_EQ(d.initialUnknowns[1].valueReference, 30u);
  EXPECT_EQ(d.initialUnknowns[1].dependencies, (std::vector<std::uint32_t>{1001, 2001}));
}

TEST(Fmi3Export, CapabilityFlagsFollowTheFmi2OnesAndTheOptions) {
  Fmi3ExportOptions options;
  options.maxOutputDerivativeOrder = 1;
  const Fmi3Export d = exported(table(), options);
  EXPECT_TRUE(d.coSimulation.canHandleVariableCommunicationStepSize);
  EXPECT_TRUE(d.coSimulation.canGetAndSetFMUState);
  EXPECT_TRUE(d.coSimulation.providesDirectionalDerivatives);
  EXPECT_TRUE(d.coSimulation.providesAdjointDerivatives);
  EXPECT_EQ(d.coSimulation.maxOutputDerivativeOrder, 1u);
  EXPECT_TRUE(d.coSimulation.hasEventMode);  // for direct feedthrough at communication points
  EXPECT_FALSE(d.coSimulation.mightReturnEarlyFromDoStep);  // no clock, no tick to return early at
}

TEST(Fmi3Export, AClockTicksWithItsFixedIntervalParameter) {
  auto t = table();
  t[0].start = "0.002";
  Fmi3ExportOptions options;
  options.clocks = {{"sampleClock", "T", "sampling"}};
  const Fmi3Export d = exported(t, options);
  const Fmi3ExportVariable& clock = *d.findByName("sampleClock");
  EXPECT_EQ(clock.type, Fmi3ExportType::Clock);
  EXPECT_EQ(clock.valueReference, 4000u);
  EXPECT_EQ(clock.causality, Causality::Input);
  EXPECT_EQ(clock.intervalElement, std::optional<std::size_t>(0));  // T's FMI 2.0 position
  EXPECT_EQ(clock.intervalDecimal, std::optional<double>(0.002));
  EXPECT_TRUE(d.coSimulation.hasEventMode);
  EXPECT_TRUE(d.coSimulation.mightReturnEarlyFromDoStep);
}

TEST(Fmi3Export, RefusesAFamilyWithAGapNamingTheMissingElement) {
  auto t = table();
  t.erase(t.begin() + 6);  // y[2]
  EXPECT_NE(exportError(t).find("'y[2]': is missing"), std::string::npos) << exportError(t);
}

TEST(Fmi3Export, RefusesElementsThatCannotShareOneDeclaration) {
  auto t = table();
  t[4].unit = "N.m";  // torque[2] alone has a unit
  EXPECT_NE(exportError(t).find("'torque[2]': cannot share one array declaration with torque[1]"), std::string::npos)
      << exportError(t);
}

TEST(Fmi3Export, RefusesAValueReferenceOutsideItsBlockAndAClockWithoutAFixedInterval) {
  auto t = table();
  t[1].valueReference = 1000;
  EXPECT_NE(exportError(t).find("'n': its value reference 1000 does not fit"), std::string::npos) << exportError(t);
  Fmi3ExportOptions options;
  options.clocks = {{"sampleClock", "torque[1]", ""}};  // an input, not a fixed parameter
  EXPECT_NE(exportError(table(), options).find("must be a fixed Real parameter"), std::string::npos);
}

TEST(Fmi3Export, TheTokenChangesWithTheContentAndOnlyWithIt) {
  const std::string token = exported(table()).instantiationToken;
  EXPECT_EQ(token, exported(table()).instantiationToken);
  EXPECT_EQ(token.size(), 38u);  // {8-4-4-4-12}
  auto t = table();
  t[0].description = "another text";
  EXPECT_NE(exported(t).instantiationToken, token);
  Fmi3ExportOptions options;
  options.maxOutputDerivativeOrder = 1;  // an FMI 3.0 field alone
  EXPECT_NE(exported(table(), options).instantiationToken, token);
  // Not the FMI 2.0 GUID: an FMI 2.0 description is never taken for an FMI 3.0 one.
  EXPECT_NE(token, describe(info(), table()).guid);
}

}  // namespace
