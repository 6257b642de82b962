// Units and transformations along a value's way, resolved against the two ends
// (tools/ssp/value_resolution.hpp), against the formulas of SSP 1.0 sections 4.4.2 and 4.5.2.
#include "tools/ssp/value_resolution.hpp"

#include <gtest/gtest.h>

#include <functional>

#include "common/error.hpp"

namespace flexarm::ssp {
namespace {

const md::BaseUnit kMetre{0, 1, 0, 0, 0, 0, 0, 0, 1.0, 0.0};
const md::BaseUnit kMillimetre{0, 1, 0, 0, 0, 0, 0, 0, 0.001, 0.0};
const md::BaseUnit kKelvin{0, 0, 0, 0, 1, 0, 0, 0, 1.0, 0.0};
const md::BaseUnit kCelsius{0, 0, 0, 0, 1, 0, 0, 0, 1.0, 273.15};

VariableEnd realEnd(const std::string& name, const std::string& unit = "") {
  VariableEnd end;
  end.name = name;
  end.unit = unit;
  return end;
}

ValueStep stage(const std::string& fromUnit, std::optional<md::BaseUnit> fromDefinition,
                const std::string& toUnit, std::optional<md::BaseUnit> toDefinition,
                std::optional<Transformation> transformation = std::nullopt) {
  ValueStep step;
  step.what = "x.ssd: line 5: connection 'a.y -> b.u'";
  step.from = {ConnectorType::Real, fromUnit, fromDefinition, std::nullopt};
  step.to = {ConnectorType::Real, toUnit, toDefinition, std::nullopt};
  step.transformation = std::move(transformation);
  return step;
}

std::string failure(const std::function<void()>& resolve) {
  try {
    resolve();
  } catch (const Error& error) {
    return error.what();
  }
  ADD_FAILURE() << "resolved";
  return {};
}

TEST(ValueResolution, MillimetresBecomeMetresThroughTheirSiFactors) {
  const ValueConversion c =
      resolveConversion(realEnd("a.y"), {stage("mm", kMillimetre, "m", kMetre)}, realEnd("b.u"));
  EXPECT_EQ(c.apply(250.0), 0.001 * 250.0);
  const ValueConversion back =
      resolveConversion(realEnd("a.y"), {stage("m", kMetre, "mm", kMillimetre)}, realEnd("b.u"));
  EXPECT_EQ(back.apply(0.25), 0.25 / 0.001);
}

TEST(ValueResolution, CelsiusBecomesKelvinWithItsOffset) {
  const ValueConversion c =
      resolveConversion(realEnd("a.y"), {stage("degC", kCelsius, "K", kKelvin)}, realEnd("b.u"));
  EXPECT_EQ(c.apply(21.5), 21.5 + 273.15);
  const ValueConversion back =
      resolveConversion(realEnd("a.y"), {stage("K", kKelvin, "degC", kCelsius)}, realEnd("b.u"));
  EXPECT_EQ(back.apply(300.0), 300.0 - 273.15);
}

TEST(ValueResolution, ALinearTransformationComesAfterTheUnitConversion) {
  const ValueConversion c = resolveConversion(
      realEnd("a.y"), {stage("mm", kMillimetre, "m", kMetre, LinearTransformation{2.0, 3.0})}, realEnd("b.u"));
  EXPECT_EQ(c.apply(40.0), 2.0 * (0.001 * 40.0) + 3.0);
  ValueStep suppressed = stage("mm", kMillimetre, "m", kMetre, LinearTransformation{2.0, 3.0});
  suppressed.suppressUnitConversion = true;
  EXPECT_EQ(resolveConversion(realEnd("a.y"), {suppressed}, realEnd("b.u")).apply(40.0), 2.0 * 40.0 + 3.0);
}

TEST(ValueResolution, AConnectorWithoutAUnitPassesTheUnitItReceived) {
  // mm -> (a system connector, no unit) -> m: converted once, at the stage into the metres.
  const ValueConversion c = resolveConversion(
      realEnd("a.y"), {stage("mm", kMillimetre, "", std::nullopt), stage("", std::nullopt, "m", kMetre)},
      realEnd("b.u"));
  EXPECT_EQ(c.apply(7.0), 0.001 * 7.0);
  // The FMU variable's unit at the last end when its connector declares none.
  const ValueConversion toVariable = resolveConversion(
      realEnd("a.y"), {stage("mm", kMillimetre, "", std::nullopt)}, [] {
        VariableEnd end = realEnd("b.u", "m");
        end.unitDefinition = kMetre;
        return end;
      }());
  EXPECT_EQ(toVariable.apply(7.0), 0.001 * 7.0);
}

TEST(ValueResolution, IncompatibleAndUndefinedUnitsAreRefusedNamingBoth) {
  const md::BaseUnit torque{1, 2, -2, 0, 0, 0, 0, 0, 1.0, 0.0};
  const std::string incompatible = failure([&] {
    resolveConversion(realEnd("a.y"), {stage("N.m", torque, "m", kMetre)}, realEnd("b.u"));
  });
  EXPECT_EQ(incompatible,
            "x.ssd: line 5: connection 'a.y -> b.u': units 'N.m' (kg m2 s-2) and 'm' (m) are incompatible: "
            "their SI base-unit exponents differ");
  const std::string undefined = failure([&] {
    resolveConversion(realEnd("a.y"), {stage("furlong", std::nullopt, "m", kMetre)}, realEnd("b.u"));
  });
  EXPECT_NE(undefined.find("cannot convert unit 'furlong' to 'm': 'furlong' has no definition"),
            std::string::npos)
      << undefined;
  // The same names need no definition: nothing is converted.
  EXPECT_TRUE(resolveConversion(realEnd("a.y"), {stage("furlong", std::nullopt, "furlong", std::nullopt)},
                                realEnd("b.u"))
                  .isIdentity());
}

TEST(ValueResolution, AnEnumerationMappingBecomesATableOfItemValues) {
  const EnumerationDefinition from{"Gear", {{"low", 1}, {"high", 2}}};
  const EnumerationDefinition to{"Mode", {{"slow", 10}, {"fast", 20}}};
  VariableEnd a;
  a.type = ConnectorType::Enumeration;
  a.enumeration = from;
  VariableEnd b;
  b.type = ConnectorType::Enumeration;
  b.enumeration = to;
  ValueStep step;
  step.what = "connection";
  step.transformation = EnumerationMappingTransformation{{{"low", "slow"}, {"high", "fast"}}};
  const ValueConversion c = resolveConversion(a, {step}, b);
  EXPECT_EQ(c.apply(1), 10);
  EXPECT_EQ(c.apply(2), 20);
  step.transformation = EnumerationMappingTransformation{{{"low", "reverse"}}};
  EXPECT_NE(failure([&] { resolveConversion(a, {step}, b); }).find("'reverse' is not an item of enumeration 'Mode'"),
            std::string::npos);
}

TEST(ValueResolution, ATransformationMustFitTheTypeItCarries) {
  VariableEnd integer;
  integer.type = ConnectorType::Integer;
  ValueStep step;
  step.what = "connection 'a.i -> b.i'";
  step.transformation = LinearTransformation{2.0, 0.0};
  EXPECT_NE(failure([&] { resolveConversion(integer, {step}, integer); })
                .find("ssc:LinearTransformation applies to Real values, but this one carries Integer"),
            std::string::npos);
}

TEST(ValueResolution, AParameterIsConvertedToItsVariablesUnitAndAnItemToItsValue) {
  ParameterValue mass{"m", 250.0, "g"};
  mass.unitDefinition = md::BaseUnit{1, 0, 0, 0, 0, 0, 0, 0, 0.001, 0.0};
  VariableEnd kilograms = realEnd("plant.m", "kg");
  kilograms.unitDefinition = md::BaseUnit{1, 0, 0, 0, 0, 0, 0, 0, 1.0, 0.0};
  EXPECT_EQ(std::get<double>(resolveParameter(mass, kilograms)), 0.001 * 250.0);

  VariableEnd option;
  option.name = "f.Enumeration_input";
  option.type = ConnectorType::Enumeration;
  option.enumeration = EnumerationDefinition{"Option", {{"Option 1", 1}, {"Option 2", 2}}};
  EXPECT_EQ(std::get<int>(resolveParameter({"e", EnumerationItemValue{"Option 2", ""}, ""}, option)), 2);
  EXPECT_NE(failure([&] { resolveParameter({"e", EnumerationItemValue{"Option 3", ""}, ""}, option); })
                .find("'Option 3' is not an item of enumeration 'Option'"),
            std::string::npos);
}

}  // namespace
}  // namespace flexarm::ssp
