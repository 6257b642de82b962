// The flexarm annotations of an .ssd, read from text.
#include "tools/master/flexarm_annotations.hpp"

#include <gtest/gtest.h>

#include <map>

#include "common/error.hpp"

namespace flexarm::master {
namespace {

std::string ssd(const std::string& componentAnnotations, const std::string& experimentBody) {
  return R"(<?xml version="1.0"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" version="1.0" name="x">
  <ssd:System name="s"><ssd:Elements>
    <ssd:Component name="fast" source="a.fmu"/>
    <ssd:Component name="slow" source="b.fmu">)" +
         componentAnnotations + R"(</ssd:Component>
  </ssd:Elements></ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="1">)" +
         experimentBody + R"(</ssd:DefaultExperiment>
</ssd:SystemStructureDescription>)";
}

std::string componentSettings(const std::string& attributes) {
  return R"(<ssd:Annotations><ssc:Annotation type="org.flexarm.component">
      <flexarm:Settings xmlns:flexarm="urn:flexarm" )" +
         attributes + R"(/></ssc:Annotation></ssd:Annotations>)";
}

std::string experimentSettings(const std::string& attributes) {
  return R"(<ssd:Annotations><ssc:Annotation type="org.flexarm.experiment">
      <flexarm:Settings xmlns:flexarm="urn:flexarm" )" +
         attributes + R"(/></ssc:Annotation></ssd:Annotations>)";
}

std::string errorOf(const std::string& text) {
  try {
    parseFlexarmAnnotations(text, "sys.ssd");
  } catch (const Error& error) {
    EXPECT_EQ(error.code(), ErrorCode::Parse);
    return error.what();
  }
  ADD_FAILURE() << "expected a refusal";
  return {};
}

TEST(FlexarmAnnotations, StepMultipleOfAComponentIsRead) {
  const auto a = parseFlexarmAnnotations(ssd(componentSettings("stepMultiple=\"10\""), ""), "sys.ssd");
  ASSERT_EQ(a.stepMultiples.size(), 1u);
  EXPECT_EQ(a.stepMultiples.at("slow"), 10);
  EXPECT_FALSE(a.stepSize);
  EXPECT_FALSE(a.algorithm);
}

TEST(FlexarmAnnotations, StepSizeAndAlgorithmOfTheExperimentAreRead) {
  const auto a = parseFlexarmAnnotations(
      ssd("", experimentSettings("stepSize=\"2.5e-4\" algorithm=\"jacobi\"")), "sys.ssd");
  EXPECT_EQ(a.stepSize, 2.5e-4);
  EXPECT_EQ(a.algorithm, Algorithm::Jacobi);
  EXPECT_TRUE(a.stepMultiples.empty());
}

TEST(FlexarmAnnotations, AnnotationsOfOtherToolsAreSkipped) {
  const std::string other = R"(<ssd:Annotations><ssc:Annotation type="com.example.tool">
      <whatever xmlns="urn:x" stepMultiple="nonsense"/></ssc:Annotation></ssd:Annotations>)";
  const auto a = parseFlexarmAnnotations(ssd(other, other), "sys.ssd");
  EXPECT_TRUE(a.stepMultiples.empty());
  EXPECT_FALSE(a.stepSize);
}

TEST(FlexarmAnnotations, AStepMultipleThatIsNotAWholeNumberOfAtLeastOneIsRefusedWithItsLine) {
  for (const char* bad : {"0", "-2", "1.5", "ten", ""}) {
    const std::string message =
        errorOf(ssd(componentSettings("stepMultiple=\"" + std::string(bad) + "\""), ""));
    EXPECT_NE(message.find("sys.ssd: line "), std::string::npos) << message;
    EXPECT_NE(message.find("component 'slow': stepMultiple '" + std::string(bad) + "'"),
              std::string::npos)
        << message;
  }
}

TEST(FlexarmAnnotations, ABadStepSizeOrAlgorithmIsRefused) {
  EXPECT_NE(errorOf(ssd("", experimentSettings("stepSize=\"0\""))).find("stepSize '0'"),
            std::string::npos);
  EXPECT_NE(errorOf(ssd("", experimentSettings("stepSize=\"fast\""))).find("stepSize 'fast'"),
            std::string::npos);
  EXPECT_NE(errorOf(ssd("", experimentSettings("algorithm=\"rk4\""))).find("unknown algorithm 'rk4'"),
            std::string::npos);
}

TEST(FlexarmAnnotations, AMisspelledAttributeIsRefusedNotIgnored) {
  const std::string message = errorOf(ssd(componentSettings("stepmultiple=\"10\""), ""));
  EXPECT_NE(message.find("unknown attribute 'stepmultiple'; allowed here: stepMultiple"),
            std::string::npos)
      << message;
}

TEST(FlexarmAnnotations, AForeignElementInsideAFlexarmAnnotationIsRefused) {
  const std::string wrong = R"(<ssd:Annotations><ssc:Annotation type="org.flexarm.component">
      <Settings stepMultiple="2"/></ssc:Annotation></ssd:Annotations>)";
  EXPECT_NE(errorOf(ssd(wrong, "")).find("expected Settings in namespace 'urn:flexarm'"),
            std::string::npos);
}

// A system whose annotation names its components' step multiples, with a nested system that
// names one of its own and a component of the old form inside it.
std::string systemWithAnnotations(const std::string& rootSettings, const std::string& innerSettings) {
  return R"(<?xml version="1.0"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" version="1.0" name="x">
  <ssd:System name="s"><ssd:Elements>
    <ssd:Component name="fast" source="a.fmu"/>
    <ssd:System name="sub"><ssd:Elements>
      <ssd:Component name="slow" source="b.fmu"/>
      <ssd:Component name="old" source="c.fmu">)" + componentSettings("stepMultiple=\"3\"") + R"(</ssd:Component>
    </ssd:Elements><ssd:Annotations><ssc:Annotation type="org.flexarm.system">)" + innerSettings +
         R"(</ssc:Annotation></ssd:Annotations></ssd:System>
  </ssd:Elements><ssd:Annotations><ssc:Annotation type="org.openmodelica"><x/></ssc:Annotation>
  <ssc:Annotation type="org.flexarm.system">)" + rootSettings + R"(</ssc:Annotation></ssd:Annotations></ssd:System>
</ssd:SystemStructureDescription>)";
}

std::string keyed(const std::string& component, const std::string& multiple) {
  return "<flexarm:Settings xmlns:flexarm=\"urn:flexarm\" component=\"" + component +
         "\" stepMultiple=\"" + multiple + "\"/>";
}

TEST(FlexarmAnnotations, ASystemNamesTheStepMultiplesOfItsComponentsByPath) {
  const auto a = parseFlexarmAnnotations(
      systemWithAnnotations(keyed("fast", "2"), keyed("slow", "5")), "sys.ssd");
  EXPECT_EQ(a.stepMultiples, (std::map<std::string, int, std::less<>>{{"fast", 2}, {"sub.slow", 5}, {"sub.old", 3}}));
  // A name relative to the system may reach into a nested one.
  const auto b = parseFlexarmAnnotations(systemWithAnnotations(keyed("sub.slow", "4"), ""), "sys.ssd");
  EXPECT_EQ(b.stepMultiples.at("sub.slow"), 4);
}

TEST(FlexarmAnnotations, TwoDifferentStepMultiplesForOneComponentAreRefused) {
  EXPECT_NE(errorOf(systemWithAnnotations(keyed("sub.old", "7"), "")).find("component 'sub.old' has two step multiples, 3 and 7"),
            std::string::npos);
  EXPECT_NE(errorOf(systemWithAnnotations("<flexarm:Settings xmlns:flexarm=\"urn:flexarm\" stepMultiple=\"2\"/>", ""))
                .find("org.flexarm.system needs the attribute 'component'"),
            std::string::npos);
}

}  // namespace
}  // namespace flexarm::master
