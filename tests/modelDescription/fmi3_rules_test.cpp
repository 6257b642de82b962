// The FMI 3.0 rules (modelDescription/fmi3_rules.hpp): a hand-written valid description (its
// reasoning in comments, from FMI 3.0.2 sections 2.4.7 and 2.4.8) gives no finding; each rule gets a
// description broken in one place and must report that rule with the severity and section the
// standard's words give; the Reference FMUs 3.0 (../shared/reference-fmus/3.0, read in place) and
// the project's FMI 3.0 descriptions (the staged modelDescription.xml of every fmi3/<id>.fmu) give
// no error.
#include "modelDescription/fmi3_rules.hpp"

#include <gtest/gtest.h>
#include <zip.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "modelDescription/fmi3_parser.hpp"

using namespace flexarm::md;

namespace {

namespace fs = std::filesystem;

// Every rule passes (the numbers are the positions among ModelVariables):
//   1 time        the one independent variable, Float64 continuous, no start, no initial
//   2 n           UInt64 structural parameter, start 2 > 0: the extent of torque
//   3 torque      input array [n], one start per element (2), unit N.m
//   4 angle       output, initial exact (allowed for output x continuous), unit rad, displayUnit
//                 deg: a continuous state (der(angle) names it), so output is an allowed causality
//   5 der(angle)  local continuous, derivative of angle, initial calculated (the default): no start
//   6 gain        fixed parameter, start 1 within [0, 10]
//   7 offset      fixed calculatedParameter, initial calculated: no start, an InitialUnknown
//   8 sampleClock input Clock, periodic (fixed), shiftDecimal 0
//   9 count       discrete Int32 output clocked by sampleClock
//  10 matrix      tunable parameter, 2 x 2 fixed extents, four start values
//  11 on          discrete Boolean input, start true
//  12 g           local constant with start, and an Alias
//  13 k           Float64 parameter without variability: fixed by default (2.4.7.4)
// ModelStructure: every output (angle, count) once; der(angle) the one state derivative, depending
// on torque (input), angle (state) and gain (parameter); InitialUnknowns: der(angle) (a derivative,
// calculated) and offset (calculatedParameter), not angle (exact) nor count (clocked, optional);
// their Knowns are torque (input), angle and gain (initial exact).
const std::string kValidXml = R"xml(<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Valid" instantiationToken="{8c4e810f-3df3-4a00-8276-176fa3c9f000}"
    variableNamingConvention="structured">
  <CoSimulation modelIdentifier="Valid" canGetAndSetFMUState="true" canSerializeFMUState="true"
      providesIntermediateUpdate="true" canReturnEarlyAfterIntermediateUpdate="true"
      fixedInternalStepSize="0.001" hasEventMode="true"/>
  <UnitDefinitions>
    <Unit name="rad"><BaseUnit rad="1"/><DisplayUnit name="deg" factor="57.29577951308232"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
  </UnitDefinitions>
  <LogCategories><Category name="logEvents"/></LogCategories>
  <DefaultExperiment startTime="0" stopTime="1" tolerance="1e-6" stepSize="0.01"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous"/>
    <UInt64 name="n" valueReference="1" causality="structuralParameter" variability="fixed" start="2" min="1" max="4"/>
    <Float64 name="torque" valueReference="2" causality="input" unit="N.m" start="0 0"><Dimension valueReference="1"/></Float64>
    <Float64 name="angle" valueReference="3" causality="output" initial="exact" unit="rad" displayUnit="deg" start="0"/>
    <Float64 name="der(angle)" valueReference="4" derivative="3"/>
    <Float64 name="gain" valueReference="5" causality="parameter" variability="fixed" start="1" min="0" max="10"/>
    <Float64 name="offset" valueReference="6" causality="calculatedParameter" variability="fixed"/>
    <Clock name="sampleClock" valueReference="7" causality="input" intervalVariability="fixed" intervalDecimal="0.01" shiftDecimal="0"/>
    <Int32 name="count" valueReference="8" causality="output" clocks="7"/>
    <Float64 name="matrix" valueReference="9" causality="parameter" variability="tunable" start="1 0 0 1"><Dimension start="2"/><Dimension start="2"/></Float64>
    <Boolean name="on" valueReference="10" causality="input" start="true"/>
    <Float64 name="g" valueReference="11" variability="constant" start="9.81"><Alias name="gravity"/></Float64>
    <Float64 name="k" valueReference="12" causality="parameter" start="2"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="3" dependencies=""/>
    <Output valueReference="8" dependencies="7"/>
    <ContinuousStateDerivative valueReference="4" dependencies="2 3 5" dependenciesKind="dependent constant fixed"/>
    <InitialUnknown valueReference="4" dependencies="2 3 5" dependenciesKind="dependent constant constant"/>
    <InitialUnknown valueReference="6" dependencies="5"/>
    <EventIndicator valueReference="3"/>
  </ModelStructure>
</fmiModelDescription>
)xml";

// kValidXml with the one occurrence of `from` replaced by `to`.
std::string validXmlWith(const std::string& from, const std::string& to) {
  std::string xml = kValidXml;
  const std::size_t at = xml.find(from);
  EXPECT_NE(at, std::string::npos) << "'" << from << "' is not in the valid description";
  EXPECT_EQ(xml.find(from, at + 1), std::string::npos) << "'" << from << "' is in the valid description twice";
  if (at != std::string::npos) xml.replace(at, from.size(), to);
  return xml;
}

std::vector<Finding> findingsOfXml(const std::string& from, const std::string& to) {
  return checkFmi3Rules(parseFmi3ModelDescription(validXmlWith(from, to)));
}

std::vector<Finding> findingsAfter(const std::function<void(Fmi3ModelDescription&)>& change) {
  Fmi3ModelDescription d = parseFmi3ModelDescription(kValidXml);
  change(d);
  return checkFmi3Rules(d);
}

::testing::AssertionResult reports(const std::vector<Finding>& findings, const std::string& rule, Severity severity,
                                   const std::string& section) {
  for (const Finding& f : findings)
    if (f.rule == rule && f.severity == severity && f.section == section && f.standard == "3.0")
      return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "no " << toString(severity) << " " << rule << " (FMI 3.0 section " << section
                                       << ") among:\n"
                                       << formatFindings(findings);
}

int countOf(const std::vector<Finding>& findings, Severity severity) {
  int n = 0;
  for (const Finding& f : findings) n += f.severity == severity ? 1 : 0;
  return n;
}

Fmi3Variable& named(Fmi3ModelDescription& d, const std::string& name) {
  for (Fmi3Variable& v : d.modelVariables)
    if (v.name == name) return v;
  throw std::runtime_error("no variable " + name);
}

}  // namespace

TEST(Fmi3Rules, FindNothingInTheValidDescription) {
  const std::vector<Finding> findings = checkFmi3Rules(parseFmi3ModelDescription(kValidXml));
  EXPECT_TRUE(findings.empty()) << formatFindings(findings);
}

TEST(Fmi3Rules, LocateAVariableByItsElementAndPositionAndCiteFmi3) {
  const auto findings = findingsOfXml(R"(name="gain")", R"(name="gain factor")");
  ASSERT_EQ(findings.size(), 1u) << formatFindings(findings);
  EXPECT_EQ(findings[0].location, "ModelVariables/Float64[6] 'gain factor'");
  EXPECT_NE(formatFindings(findings).find("FMI 3.0 section 2.4.7.5.1"), std::string::npos);
}

// --- fmiModelDescription and interfaces (2.4.1, 2.4.2, 4.4) -------------------------------------

TEST(Fmi3Rules, RequireFmiVersionThreePointZero) {
  // The parser refuses another version; a description made in code can still carry one.
  EXPECT_TRUE(reports(findingsAfter([](auto& d) { d.fmiVersion = "3.1"; }), "fmi-version", Severity::Error, "2.4.1"));
}

TEST(Fmi3Rules, WarnOfAnEmptyInstantiationTokenOrModelName) {
  auto findings =
      findingsOfXml(R"(instantiationToken="{8c4e810f-3df3-4a00-8276-176fa3c9f000}")", R"(instantiationToken="")");
  EXPECT_TRUE(reports(findings, "instantiation-token", Severity::Warning, "2.4.1"));
  EXPECT_TRUE(passes(findings));
  findings = findingsOfXml(R"(modelName="Valid")", R"(modelName="")");
  EXPECT_TRUE(reports(findings, "model-name", Severity::Warning, "2.4.1"));
  EXPECT_TRUE(passes(findings));
}

TEST(Fmi3Rules, RequireOneInterfaceElementOfAnyKind) {
  EXPECT_TRUE(
      reports(findingsAfter([](auto& d) { d.coSimulation.reset(); }), "interface-present", Severity::Error, "2.4.1"));
  const auto scheduledOnly = findingsAfter([](auto& d) {
    d.coSimulation.reset();
    d.scheduledExecution = ModelExchangeInterface{"Valid"};
  });
  EXPECT_TRUE(passes(scheduledOnly)) << formatFindings(scheduledOnly);
}

TEST(Fmi3Rules, RequireEveryModelIdentifierToBeACIdentifier) {
  EXPECT_TRUE(reports(findingsOfXml(R"(modelIdentifier="Valid")", R"(modelIdentifier="flexible-arm")"),
                      "model-identifier", Severity::Error, "2.4.2"));
  EXPECT_TRUE(reports(findingsAfter([](auto& d) { d.scheduledExecution = ModelExchangeInterface{"9lives"}; }),
                      "model-identifier", Severity::Error, "2.4.2"));
  EXPECT_TRUE(reports(findingsAfter([](auto& d) { d.modelExchange = ModelExchangeInterface{""}; }), "model-identifier",
                      Severity::Error, "2.4.2"));
}

TEST(Fmi3Rules, RequireGetAndSetStateForSerialization) {
  EXPECT_TRUE(reports(findingsOfXml(R"(canGetAndSetFMUState="true")", R"(canGetAndSetFMUState="false")"),
                      "serialize-needs-get-set", Severity::Error, "2.4.2"));
}

TEST(Fmi3Rules, RequireIntermediateUpdateForEarlyReturnAfterIt) {
  EXPECT_TRUE(reports(findingsOfXml(R"(providesIntermediateUpdate="true")", R"(providesIntermediateUpdate="false")"),
                      "early-return-needs-intermediate-update", Severity::Error, "4.4"));
}

TEST(Fmi3Rules, RequireEventModeWhenTheFmuHasClocks) {
  EXPECT_TRUE(reports(findingsOfXml(R"(hasEventMode="true")", R"(hasEventMode="false")"), "clocks-need-event-mode",
                      Severity::Error, "4.4"));
}

TEST(Fmi3Rules, WarnOfANonPositiveFixedInternalStepSize) {
  const auto findings = findingsOfXml(R"(fixedInternalStepSize="0.001")", R"(fixedInternalStepSize="0")");
  EXPECT_TRUE(reports(findings, "fixed-internal-step-size", Severity::Warning, "4.4"));
  EXPECT_TRUE(passes(findings));
}

// --- units, log categories, default experiment (2.4.3, 2.4.5, 2.4.6) -----------------------------

TEST(Fmi3Rules, RejectAUnitOrADisplayUnitDefinedTwice) {
  EXPECT_TRUE(reports(findingsOfXml(R"(<Unit name="N.m">)", R"(<Unit name="rad">)"), "unique-unit-names",
                      Severity::Error, "2.4.3"));
  EXPECT_TRUE(reports(
      findingsOfXml(R"(factor="57.29577951308232"/>)", R"(factor="57.29577951308232"/><DisplayUnit name="deg"/>)"),
      "unique-display-unit-names", Severity::Error, "2.4.3"));
}

TEST(Fmi3Rules, RejectALogCategoryDefinedTwice) {
  EXPECT_TRUE(reports(
      findingsOfXml(R"(<Category name="logEvents"/>)", R"(<Category name="logEvents"/><Category name="logEvents"/>)"),
      "unique-log-categories", Severity::Error, "2.4.5"));
}

TEST(Fmi3Rules, WarnOfADefaultExperimentThatCannotRun) {
  for (const auto& [from, to] :
       std::vector<std::pair<std::string, std::string>>{{R"(stopTime="1")", R"(stopTime="-1")"},
                                                        {R"(tolerance="1e-6")", R"(tolerance="0")"},
                                                        {R"(stepSize="0.01")", R"(stepSize="-0.01")"}}) {
    const auto findings = findingsOfXml(from, to);
    EXPECT_TRUE(reports(findings, "default-experiment", Severity::Warning, "2.4.6")) << to;
    EXPECT_TRUE(passes(findings)) << to;
  }
}

// --- ModelVariables (2.4.7) -----------------------------------------------------------------------

TEST(Fmi3Rules, RequireNamesOfTheNamingConvention) {
  EXPECT_TRUE(
      reports(findingsOfXml(R"(name="gain")", R"(name="gain factor")"), "variable-name", Severity::Error, "2.4.7.5.1"));
  EXPECT_TRUE(reports(findingsOfXml(R"(<Alias name="gravity"/>)", R"(<Alias name="9.81"/>)"), "variable-name",
                      Severity::Error, "2.4.7.5.1"));
  // Flat names (the default) only exclude carriage return, line feed and tab.
  const auto spaced = findingsAfter([](auto& d) {
    d.variableNamingConvention = NamingConvention::Flat;
    named(d, "gain").name = "gain factor";
  });
  EXPECT_TRUE(spaced.empty()) << formatFindings(spaced);
  const auto flat = findingsAfter([](auto& d) {
    d.variableNamingConvention = NamingConvention::Flat;
    named(d, "gain").name = "gain\tfactor";
  });
  EXPECT_TRUE(reports(flat, "variable-name", Severity::Error, "2.4.7.5.1"));
}

TEST(Fmi3Rules, RejectANameUsedTwiceAlsoByAnAlias) {
  EXPECT_TRUE(reports(findingsOfXml(R"(name="offset")", R"(name="gain")"), "unique-names", Severity::Error, "2.4.7.4"));
  // An Alias named like a later variable (k) and like an earlier one (offset).
  EXPECT_TRUE(reports(findingsOfXml(R"(<Alias name="gravity"/>)", R"(<Alias name="k"/>)"), "unique-names",
                      Severity::Error, "2.4.7.3"));
  EXPECT_TRUE(reports(findingsOfXml(R"(<Alias name="gravity"/>)", R"(<Alias name="offset"/>)"), "unique-names",
                      Severity::Error, "2.4.7.3"));
}

TEST(Fmi3Rules, RejectASharedValueReference) {
  // FMI 3.0 aliases are <Alias> children, so two variables never share a value reference.
  EXPECT_TRUE(reports(findingsOfXml(R"(name="k" valueReference="12")", R"(name="k" valueReference="11")"),
                      "unique-value-references", Severity::Error, "2.4.7.4"));
}

TEST(Fmi3Rules, RequireExactlyOneFloatIndependentVariable) {
  EXPECT_TRUE(reports(findingsAfter([](auto& d) { d.modelVariables.erase(d.modelVariables.begin()); }), "independent",
                      Severity::Error, "2.4.7.4"));
  EXPECT_TRUE(reports(findingsAfter([](auto& d) {
                        Fmi3Variable second = d.modelVariables.front();
                        second.name = "angleTime";
                        second.valueReference = 100;
                        d.modelVariables.push_back(second);
                      }),
                      "independent", Severity::Error, "2.4.7.4"));
  EXPECT_TRUE(reports(findingsAfter([](auto& d) {
                        named(d, "time").type = Fmi3Type::Int32;
                        named(d, "time").variability = Variability::Continuous;
                      }),
                      "independent", Severity::Error, "2.4.7.4"));
}

TEST(Fmi3Rules, RejectEachCombinationTheTableForbids) {
  // (a) constant parameter, (b) discrete parameter, (c) discrete independent, (d) fixed input,
  // (e) tunable output (the table of 2.4.7.4).
  EXPECT_TRUE(reports(findingsOfXml(R"(causality="parameter" variability="fixed" start="1")",
                                    R"(causality="parameter" variability="constant" start="1")"),
                      "causality-variability", Severity::Error, "2.4.7.4"));
  EXPECT_TRUE(reports(findingsOfXml(R"(causality="parameter" variability="fixed" start="1")",
                                    R"(causality="parameter" variability="discrete" start="1")"),
                      "causality-variability", Severity::Error, "2.4.7.4"));
  EXPECT_TRUE(reports(findingsOfXml(R"(causality="independent" variability="continuous")",
                                    R"(causality="independent" variability="discrete")"),
                      "causality-variability", Severity::Error, "2.4.7.4"));
  EXPECT_TRUE(reports(
      findingsOfXml(R"(causality="input" start="true")", R"(causality="input" variability="fixed" start="true")"),
      "causality-variability", Severity::Error, "2.4.7.4"));
  EXPECT_TRUE(reports(findingsOfXml(R"(causality="output" initial="exact")",
                                    R"(causality="output" variability="tunable" initial="exact")"),
                      "causality-variability", Severity::Error, "2.4.7.4"));
  // (b) also for a parameter that states variability="continuous" (an absent one is fixed).
  EXPECT_TRUE(reports(findingsOfXml(R"(causality="parameter" variability="fixed" start="1")",
                                    R"(causality="parameter" variability="continuous" start="1")"),
                      "causality-variability", Severity::Error, "2.4.7.4"));
  EXPECT_FALSE(reports(findingsOfXml(R"(causality="parameter" variability="fixed" start="1")",
                                     R"(causality="parameter" start="1")"),
                       "causality-variability", Severity::Error, "2.4.7.4"));
  // A structural parameter is fixed or tunable; a constant one is (a).
  EXPECT_TRUE(reports(findingsOfXml(R"(causality="structuralParameter" variability="fixed")",
                                    R"(causality="structuralParameter" variability="constant")"),
                      "causality-variability", Severity::Error, "2.4.7.4"));
}

TEST(Fmi3Rules, AllowContinuousOnlyForFloats) {
  EXPECT_TRUE(
      reports(findingsOfXml(R"(<Int32 name="count" valueReference="8" causality="output")",
                            R"(<Int32 name="count" valueReference="8" causality="output" variability="continuous")"),
              "continuous-non-float", Severity::Error, "2.4.7.4"));
}

TEST(Fmi3Rules, AllowOnlyTheInitialOfTheTable) {
  EXPECT_TRUE(reports(findingsOfXml(R"(variability="fixed" start="1" min="0")",
                                    R"(variability="fixed" initial="calculated" start="1" min="0")"),
                      "initial-allowed", Severity::Error, "2.4.7.5"));
  EXPECT_TRUE(reports(findingsOfXml(R"(causality="independent" variability="continuous")",
                                    R"(causality="independent" variability="continuous" initial="exact")"),
                      "initial-allowed", Severity::Error, "2.4.7.5"));
  EXPECT_TRUE(
      reports(findingsOfXml(R"(causality="input" start="true")", R"(causality="input" initial="approx" start="true")"),
              "initial-allowed", Severity::Error, "2.4.7.5"));
  // FMI 3.0 lists exact for inputs (FMI 2.0 forbade initial on an input).
  const auto exactInput =
      findingsOfXml(R"(causality="input" start="true")", R"(causality="input" initial="exact" start="true")");
  EXPECT_TRUE(exactInput.empty()) << formatFindings(exactInput);
}

TEST(Fmi3Rules, RequireAStartForInputsParametersConstantsAndExactValues) {
  EXPECT_TRUE(reports(findingsOfXml(R"(causality="input" start="true")", R"(causality="input")"), "start-required",
                      Severity::Error, "2.4.7.5"));
  EXPECT_TRUE(reports(
      findingsOfXml(R"(variability="fixed" start="2" min="1" max="4")", R"(variability="fixed" min="1" max="4")"),
      "start-required", Severity::Error, "2.4.7.5"));
  EXPECT_TRUE(reports(findingsOfXml(R"(variability="constant" start="9.81")", R"(variability="constant")"),
                      "start-required", Severity::Error, "2.4.7.5"));
  EXPECT_TRUE(reports(findingsOfXml(R"(initial="exact" unit="rad" displayUnit="deg" start="0")",
                                    R"(initial="exact" unit="rad" displayUnit="deg")"),
                      "start-required", Severity::Error, "2.4.7.5"));
}

TEST(Fmi3Rules, ForbidAStartForCalculatedAndIndependentVariables) {
  EXPECT_TRUE(reports(findingsOfXml(R"(derivative="3")", R"(derivative="3" start="0")"), "start-forbidden",
                      Severity::Error, "2.4.7.5"));
  EXPECT_TRUE(reports(findingsOfXml(R"(causality="independent" variability="continuous")",
                                    R"(causality="independent" variability="continuous" start="0")"),
                      "start-forbidden", Severity::Error, "2.4.7.5"));
}

TEST(Fmi3Rules, RequireOneStartValueOrOnePerElement) {
  // torque has n = 2 elements (n's start), matrix 2 x 2 = 4.
  EXPECT_TRUE(reports(findingsOfXml(R"(start="0 0")", R"(start="0 0 0")"), "start-count", Severity::Error, "2.4.7.5"));
  EXPECT_TRUE(
      reports(findingsOfXml(R"(start="1 0 0 1")", R"(start="1 0 0")"), "start-count", Severity::Error, "2.4.7.5"));
  EXPECT_TRUE(reports(findingsOfXml(R"(start="1" min="0" max="10")", R"(start="1 2" min="0" max="10")"), "start-count",
                      Severity::Error, "2.4.7.5"));
  // "If only a single value is given for a multi-dimensional array, all values ... are equal to this value."
  const auto single = findingsOfXml(R"(start="1 0 0 1")", R"(start="1")");
  EXPECT_TRUE(single.empty()) << formatFindings(single);
}

TEST(Fmi3Rules, RequireStartWithinMinAndMax) {
  EXPECT_TRUE(reports(findingsOfXml(R"(start="1" min="0" max="10")", R"(start="11" min="0" max="10")"), "bounds",
                      Severity::Error, "2.4.4"));
  EXPECT_TRUE(reports(findingsOfXml(R"(start="1" min="0" max="10")", R"(start="1" min="10" max="0")"), "bounds",
                      Severity::Error, "2.4.4"));
  EXPECT_TRUE(reports(findingsOfXml(R"(start="2" min="1" max="4")", R"(start="5" min="1" max="4")"), "bounds",
                      Severity::Error, "2.4.4"));
}

TEST(Fmi3Rules, RequireDimensionsOfPositiveSizeFromUInt64StructuralParameters) {
  EXPECT_TRUE(reports(findingsOfXml(R"(<Dimension start="2"/><Dimension start="2"/>)",
                                    R"(<Dimension start="2"/><Dimension start="0"/>)"),
                      "dimension", Severity::Error, "2.4.7.2"));
  EXPECT_TRUE(reports(findingsOfXml(R"(<Dimension valueReference="1"/>)", R"(<Dimension valueReference="99"/>)"),
                      "dimension", Severity::Error, "2.4.7.2"));
  // gain is a Float64 parameter: neither UInt64 nor structural.
  EXPECT_TRUE(reports(findingsOfXml(R"(<Dimension valueReference="1"/>)", R"(<Dimension valueReference="5"/>)"),
                      "dimension", Severity::Error, "2.4.7.2"));
  EXPECT_TRUE(reports(findingsOfXml(R"(causality="structuralParameter" variability="fixed")",
                                    R"(causality="parameter" variability="fixed")"),
                      "dimension", Severity::Error, "2.4.7.2"));
  EXPECT_TRUE(reports(findingsOfXml(R"(start="2" min="1" max="4")", R"(start="0" min="0" max="4")"), "dimension",
                      Severity::Error, "2.4.7.2"));
}

TEST(Fmi3Rules, KeepStructuralParametersAndClocksScalar) {
  EXPECT_TRUE(reports(
      findingsOfXml(R"(start="2" min="1" max="4"/>)", R"(start="2" min="1" max="4"><Dimension start="1"/></UInt64>)"),
      "structural-parameter", Severity::Error, "2.4.7.4"));
  EXPECT_TRUE(reports(findingsOfXml(R"(shiftDecimal="0"/>)", R"(shiftDecimal="0"><Dimension start="2"/></Clock>)"),
                      "clock-scalar", Severity::Error, "2.2.8.2"));
}

TEST(Fmi3Rules, RequireTheDerivativeToNameAFloatVariable) {
  EXPECT_TRUE(
      reports(findingsOfXml(R"(derivative="3")", R"(derivative="99")"), "derivative", Severity::Error, "2.4.7.5"));
  EXPECT_TRUE(
      reports(findingsOfXml(R"(derivative="3")", R"(derivative="8")"), "derivative", Severity::Error, "2.4.7.5"));
  EXPECT_TRUE(
      reports(findingsOfXml(R"(derivative="3")", R"(derivative="4")"), "derivative", Severity::Error, "2.4.7.5"));
  EXPECT_TRUE(
      reports(findingsOfXml(R"(causality="output" clocks="7")", R"(causality="output" clocks="7" derivative="3")"),
              "derivative", Severity::Error, "2.4.7.5"));
}

TEST(Fmi3Rules, RequireClocksToNameClocksOfDiscreteOrTunableVariables) {
  EXPECT_TRUE(
      reports(findingsOfXml(R"(clocks="7")", R"(clocks="99")"), "clocks-attribute", Severity::Error, "2.4.7.4"));
  EXPECT_TRUE(reports(findingsOfXml(R"(clocks="7")", R"(clocks="5")"), "clocks-attribute", Severity::Error, "2.4.7.4"));
  EXPECT_TRUE(reports(findingsOfXml(R"(derivative="3")", R"(derivative="3" clocks="7")"), "clocks-attribute",
                      Severity::Error, "2.4.7.4"));
}

TEST(Fmi3Rules, RequireClockCausalityVariabilityAndIntervalVariability) {
  EXPECT_TRUE(reports(findingsOfXml(R"(name="sampleClock" valueReference="7" causality="input")",
                                    R"(name="sampleClock" valueReference="7" causality="parameter")"),
                      "clock-causality", Severity::Error, "2.4.7.4"));
  EXPECT_TRUE(reports(findingsOfXml(R"(name="sampleClock" valueReference="7" causality="input")",
                                    R"(name="sampleClock" valueReference="7" causality="input" variability="fixed")"),
                      "clock-variability", Severity::Error, "2.4.7.4"));
  // "The attribute intervalVariability must be triggered for output Clocks"; a local Clock is
  // triggered (the table of Clock types).
  EXPECT_TRUE(reports(findingsOfXml(R"(name="sampleClock" valueReference="7" causality="input")",
                                    R"(name="sampleClock" valueReference="7" causality="output")"),
                      "clock-interval-variability", Severity::Error, "2.2.8.2"));
  EXPECT_TRUE(reports(findingsOfXml(R"(name="sampleClock" valueReference="7" causality="input")",
                                    R"(name="sampleClock" valueReference="7" causality="local")"),
                      "clock-interval-variability", Severity::Error, "2.2.8.2"));
  EXPECT_TRUE(reports(findingsAfter([](auto& d) { named(d, "sampleClock").intervalVariability.clear(); }),
                      "clock-interval-variability", Severity::Error, "2.2.8.2"));
}

TEST(Fmi3Rules, RequireANonNegativeShiftOnlyForPeriodicClocks) {
  EXPECT_TRUE(
      reports(findingsOfXml(R"(shiftDecimal="0")", R"(shiftDecimal="-1")"), "clock-shift", Severity::Error, "2.4.4"));
  EXPECT_TRUE(reports(
      findingsOfXml(R"(intervalVariability="fixed" intervalDecimal="0.01")", R"(intervalVariability="triggered")"),
      "clock-shift", Severity::Error, "2.4.4"));
  EXPECT_TRUE(reports(
      findingsOfXml(R"(intervalVariability="fixed" intervalDecimal="0.01")", R"(intervalVariability="countdown")"),
      "clock-shift", Severity::Error, "2.4.4"));
}

TEST(Fmi3Rules, AllowIntermediateUpdateOnlyOnContinuousNonClockVariables) {
  EXPECT_TRUE(reports(findingsOfXml(R"(clocks="7")", R"(clocks="7" intermediateUpdate="true")"), "intermediate-update",
                      Severity::Error, "2.4.7.4"));
  EXPECT_TRUE(reports(findingsOfXml(R"(shiftDecimal="0")", R"(shiftDecimal="0" intermediateUpdate="true")"),
                      "intermediate-update", Severity::Error, "2.4.7.4"));
  EXPECT_TRUE(
      checkFmi3Rules(parseFmi3ModelDescription(validXmlWith(R"(initial="exact" unit="rad")",
                                                            R"(initial="exact" intermediateUpdate="true" unit="rad")")))
          .empty());
}

TEST(Fmi3Rules, AllowReinitOnlyOnAContinuousState) {
  // With ModelExchange every state is listed (2.4.8): a reinit elsewhere is an error.
  EXPECT_TRUE(reports(findingsAfter([](auto& d) {
                        d.modelExchange = ModelExchangeInterface{"Valid"};
                        named(d, "gain").reinit = true;
                      }),
                      "reinit", Severity::Error, "2.4.7.5"));
  // Without it reinit is "ignored" and the list of states may be incomplete: a warning.
  const auto coSimulationOnly =
      findingsOfXml(R"(start="1" min="0" max="10")", R"(start="1" min="0" max="10" reinit="true")");
  EXPECT_TRUE(reports(coSimulationOnly, "reinit", Severity::Warning, "2.4.7.5"));
  EXPECT_TRUE(passes(coSimulationOnly));
  EXPECT_TRUE(findingsOfXml(R"(initial="exact" unit="rad")", R"(initial="exact" reinit="true" unit="rad")").empty());
}

TEST(Fmi3Rules, RequireStatesAndEventIndicatorsToBeLocalOrOutput) {
  // der(angle) made the derivative of the input torque: a continuous state that is an input.
  EXPECT_TRUE(
      reports(findingsOfXml(R"(derivative="3")", R"(derivative="2")"), "state-causality", Severity::Error, "2.4.7.4"));
  EXPECT_TRUE(reports(findingsAfter([](auto& d) { d.modelStructure.eventIndicators.front().valueReference = 2; }),
                      "state-causality", Severity::Error, "2.4.7.4"));
}

TEST(Fmi3Rules, RequireUnitsAndDisplayUnitsToBeDeclared) {
  EXPECT_TRUE(reports(findingsOfXml(R"(unit="N.m" start)", R"(unit="kN.m" start)"), "unit-declared", Severity::Error,
                      "2.4.7.5"));
  // FMI 3.0 says the displayUnit "must exist" (FMI 2.0 ignored an unknown one).
  EXPECT_TRUE(reports(findingsOfXml(R"(displayUnit="deg")", R"(displayUnit="rpm")"), "display-unit-declared",
                      Severity::Error, "2.4.7.5"));
  EXPECT_TRUE(reports(findingsOfXml(R"(unit="rad" displayUnit="deg")", R"(displayUnit="deg")"), "display-unit-declared",
                      Severity::Error, "2.4.7.5"));
  // With a declaredType the unit may come from the type, which the data model does not keep.
  const auto typed = findingsOfXml(R"(unit="rad" displayUnit="deg")", R"(declaredType="Angle" displayUnit="deg")");
  EXPECT_TRUE(typed.empty()) << formatFindings(typed);
}

// --- ModelStructure (2.4.8) -------------------------------------------------------------------------

TEST(Fmi3Rules, RequireEveryOutputAndOnlyOutputsInOutput) {
  EXPECT_TRUE(reports(findingsOfXml(R"(<Output valueReference="8" dependencies="7"/>)", ""), "outputs-complete",
                      Severity::Error, "2.4.8"));
  EXPECT_TRUE(reports(findingsOfXml(R"(<Output valueReference="8" dependencies="7"/>)",
                                    R"(<Output valueReference="8" dependencies="7"/><Output valueReference="5"/>)"),
                      "outputs-only-outputs", Severity::Error, "2.4.8"));
  EXPECT_TRUE(reports(findingsOfXml(R"(<Output valueReference="8" dependencies="7"/>)",
                                    R"(<Output valueReference="8" dependencies="7"/><Output valueReference="99"/>)"),
                      "unknown-reference", Severity::Error, "2.4.8"));
  const auto twice = findingsOfXml(R"(<Output valueReference="8" dependencies="7"/>)",
                                   R"(<Output valueReference="8" dependencies="7"/><Output valueReference="8"/>)");
  EXPECT_TRUE(reports(twice, "duplicate-unknown", Severity::Warning, "2.4.8"));
  EXPECT_TRUE(passes(twice));
  // "Ordered list": the order is the list's own.
  const auto reordered = findingsOfXml(R"(<Output valueReference="3" dependencies=""/>
    <Output valueReference="8" dependencies="7"/>)",
                                       R"(<Output valueReference="8" dependencies="7"/>
    <Output valueReference="3" dependencies=""/>)");
  EXPECT_TRUE(reports(reordered, "outputs-order", Severity::Info, "2.4.8"));
  EXPECT_TRUE(passes(reordered));
}

TEST(Fmi3Rules, RequireStateDerivativesToBeContinuousFloatsWithDerivative) {
  EXPECT_TRUE(reports(findingsOfXml(R"(<ContinuousStateDerivative valueReference="4")",
                                    R"(<ContinuousStateDerivative valueReference="3")"),
                      "continuous-state-derivative", Severity::Error, "2.4.8"));
}

TEST(Fmi3Rules, RequireClockedStatesToBeDiscreteClockedNonClocks) {
  EXPECT_TRUE(reports(findingsOfXml(R"(<InitialUnknown valueReference="6")",
                                    R"(<ClockedState valueReference="3"/><InitialUnknown valueReference="6")"),
                      "clocked-state", Severity::Error, "2.4.8"));
  const auto clocked = findingsOfXml(R"(<InitialUnknown valueReference="6")",
                                     R"(<ClockedState valueReference="8"/><InitialUnknown valueReference="6")");
  EXPECT_TRUE(clocked.empty()) << formatFindings(clocked);
}

TEST(Fmi3Rules, RequireEventIndicatorsToBeContinuousFloats) {
  EXPECT_TRUE(
      reports(findingsOfXml(R"(<EventIndicator valueReference="3"/>)", R"(<EventIndicator valueReference="8"/>)"),
              "event-indicator", Severity::Error, "2.4.8"));
}

TEST(Fmi3Rules, RequireExactlyTheInitialUnknownsOnce) {
  EXPECT_TRUE(reports(findingsOfXml(R"(<InitialUnknown valueReference="6" dependencies="5"/>)", ""), "initial-unknowns",
                      Severity::Error, "2.4.8"));
  // gain is a parameter with initial exact: a Known, not an unknown.
  EXPECT_TRUE(reports(
      findingsOfXml(R"(<InitialUnknown valueReference="6" dependencies="5"/>)",
                    R"(<InitialUnknown valueReference="6" dependencies="5"/><InitialUnknown valueReference="5"/>)"),
      "initial-unknowns", Severity::Error, "2.4.8"));
  EXPECT_TRUE(reports(
      findingsOfXml(R"(<InitialUnknown valueReference="6" dependencies="5"/>)",
                    R"(<InitialUnknown valueReference="6" dependencies="5"/><InitialUnknown valueReference="6"/>)"),
      "initial-unknowns", Severity::Error, "2.4.8"));
  // count is clocked: "clocked variables that the FMU wishes to initialize" may be listed.
  const auto clocked =
      findingsOfXml(R"(<InitialUnknown valueReference="6" dependencies="5"/>)",
                    R"(<InitialUnknown valueReference="6" dependencies="5"/><InitialUnknown valueReference="8"/>)");
  EXPECT_TRUE(clocked.empty()) << formatFindings(clocked);
}

TEST(Fmi3Rules, RequireDependenciesToNameVariablesAndWarnOfNonKnowns) {
  EXPECT_TRUE(reports(findingsOfXml(R"(dependencies="7")", R"(dependencies="7 99")"), "dependencies-reference",
                      Severity::Error, "2.4.8"));
  // offset is a calculated parameter: not a Known of an Output.
  const auto nonKnown = findingsOfXml(R"(dependencies="7")", R"(dependencies="6 7")");
  EXPECT_TRUE(reports(nonKnown, "dependencies-causality", Severity::Warning, "2.4.8"));
  EXPECT_TRUE(passes(nonKnown));
  // In Initialization Mode the knowns are inputs, initial exact and independent: offset (calculated) is not.
  EXPECT_TRUE(reports(findingsOfXml(R"(<InitialUnknown valueReference="6" dependencies="5"/>)",
                                    R"(<InitialUnknown valueReference="6" dependencies="4 5"/>)"),
                      "dependencies-causality", Severity::Warning, "2.4.8"));
}

TEST(Fmi3Rules, RequireDependenciesKindToMatchDependencies) {
  EXPECT_TRUE(reports(findingsOfXml(R"(dependencies="2 3 5" dependenciesKind="dependent constant fixed")",
                                    R"(dependencies="2 3 5" dependenciesKind="dependent constant")"),
                      "dependencies-kind", Severity::Error, "2.4.8"));
  EXPECT_TRUE(reports(findingsOfXml(R"(dependencies="2 3 5" dependenciesKind="dependent constant fixed")",
                                    R"(dependenciesKind="dependent constant fixed")"),
                      "dependencies-kind", Severity::Error, "2.4.8"));
  // fixed, tunable and discrete are "not for InitialUnknown".
  EXPECT_TRUE(reports(findingsOfXml(R"(dependenciesKind="dependent constant constant")",
                                    R"(dependenciesKind="dependent constant tunable")"),
                      "dependencies-kind", Severity::Error, "2.4.8"));
  // A factor on a non-float unknown: the standard allows it "only for floating point" ones; the
  // Reference FMU Feedthrough does it, and no importer reads it.
  const auto integer = findingsOfXml(R"(dependencies="7")", R"(dependencies="7" dependenciesKind="constant")");
  EXPECT_TRUE(reports(integer, "dependencies-kind", Severity::Warning, "2.4.8"));
  EXPECT_TRUE(passes(integer));
}

// --- whole descriptions ---------------------------------------------------------------------------

namespace {

// modelDescription.xml out of an .fmu (a zip), or "" when it has none.
std::string modelDescriptionOf(const fs::path& fmu) {
  int error = 0;
  const std::unique_ptr<zip_t, void (*)(zip_t*)> archive(zip_open(fmu.c_str(), ZIP_RDONLY, &error),
                                                         [](zip_t* z) { zip_discard(z); });
  if (!archive) return "";
  zip_stat_t stat;
  if (zip_stat(archive.get(), "modelDescription.xml", 0, &stat) != 0) return "";
  const std::unique_ptr<zip_file_t, int (*)(zip_file_t*)> entry(zip_fopen(archive.get(), "modelDescription.xml", 0),
                                                                zip_fclose);
  if (!entry) return "";
  std::string text(stat.size, '\0');
  if (zip_fread(entry.get(), text.data(), stat.size) != static_cast<zip_int64_t>(stat.size)) return "";
  return text;
}

std::vector<std::string> splitIds(const std::string& list) {
  std::vector<std::string> ids;
  std::stringstream in(list);
  for (std::string id; std::getline(in, id, ',');)
    if (!id.empty()) ids.push_back(id);
  return ids;
}

}  // namespace

TEST(Fmi3Rules, FindNoErrorInTheReferenceFmus) {
  const fs::path folder = FLEXARM_REFERENCE_FMU3_DIR;
  if (!fs::is_directory(folder))
    GTEST_SKIP() << "the Reference FMUs 3.0 are not at " << folder.string() << "; nothing to check";
  int checked = 0;
  for (const char* id : {"BouncingBall", "Clocks", "Dahlquist", "Feedthrough", "Resource", "Roberts", "Stair",
                         "StateSpace", "VanDerPol"}) {
    const fs::path fmu = folder / (std::string(id) + ".fmu");
    const std::string xml = modelDescriptionOf(fmu);
    ASSERT_FALSE(xml.empty()) << "no modelDescription.xml in " << fmu.string();
    const std::vector<Finding> findings = checkFmi3Rules(parseFmi3ModelDescription(xml));
    EXPECT_TRUE(passes(findings)) << id << ":\n" << formatFindings(findings);
    if (std::string(id) == "Feedthrough") {
      // dependenciesKind="constant" on each of the 12 non-float outputs (Int8 .. Enumeration, value
      // references 12, 14, ..., 34) in both Output and InitialUnknown: 24 warnings, nothing else.
      EXPECT_EQ(countOf(findings, Severity::Warning), 24) << formatFindings(findings);
      EXPECT_EQ(findings.size(), 24u) << formatFindings(findings);
    } else {
      EXPECT_TRUE(findings.empty()) << id << ":\n" << formatFindings(findings);
    }
    ++checked;
  }
  EXPECT_EQ(checked, 9);
}

TEST(Fmi3Rules, FindNoErrorInTheProjectsFmi3Descriptions) {
  const std::vector<std::string> ids = splitIds(FLEXARM_FMU_IDS);
  ASSERT_FALSE(ids.empty());
  for (const std::string& id : ids) {
    const fs::path path = fs::path(FLEXARM_FMU_STAGING_DIR) / "fmi3" / id / "modelDescription.xml";
    std::ifstream in(path, std::ios::binary);
    ASSERT_TRUE(in) << "cannot read " << path.string() << " (built by " << id << "_fmi3_fmu)";
    std::stringstream text;
    text << in.rdbuf();
    const std::vector<Finding> findings = checkFmi3Rules(parseFmi3ModelDescription(text.str()));
    EXPECT_TRUE(passes(findings)) << id << ":\n" << formatFindings(findings);
    EXPECT_TRUE(findings.empty()) << id << ":\n" << formatFindings(findings);
  }
}
