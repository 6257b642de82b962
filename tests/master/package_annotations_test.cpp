// The annotations `flexarm pack` makes portable (tools/master/package_annotations.hpp), on small
// documents: what OMSimulator 2.1's importer needs, and flexarm reading the same settings.
#include "tools/master/package_annotations.hpp"

#include <gtest/gtest.h>

#include "tests/support/ssp_schema.hpp"
#include "tools/master/flexarm_annotations.hpp"
#include "tools/ssp/hardened_xml.hpp"
#include "tools/ssp/source_rewrite.hpp"

namespace flexarm::master {
namespace {

const std::string kSystem = R"(<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" version="1.0" name="x">
  <ssd:System name="s">
    <ssd:Elements>
      <ssd:Component name="ctrl" source="c.fmu">
        <ssd:Annotations>
          <ssc:Annotation type="org.flexarm.component"><flexarm:Settings xmlns:flexarm="urn:flexarm" stepMultiple="10"/></ssc:Annotation>
          <ssc:Annotation type="com.example.layout"><layout xmlns="urn:example"/></ssc:Annotation>
        </ssd:Annotations>
      </ssd:Component>
      <ssd:System name="sub">
        <ssd:Elements>
          <ssd:Component name="inner" source="i.fmu">
            <ssd:Annotations>
              <ssc:Annotation type="org.flexarm.component"><flexarm:Settings xmlns:flexarm="urn:flexarm" stepMultiple="4"/></ssc:Annotation>
            </ssd:Annotations>
          </ssd:Component>
        </ssd:Elements>
      </ssd:System>
      <ssd:Component name="plain" source="p.fmu"/>
    </ssd:Elements>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="2"/>
</ssd:SystemStructureDescription>
)";

// The document made portable, as text.
std::string portable(const std::string& text, double stepSize = 2.5e-4) {
  const ssp::xml::Document document = ssp::xml::parse(text, "x.ssd");
  makeAnnotationsPortable(document.get(), PortableSettings{stepSize, 1e-4}, "x.ssd");
  return ssp::serialiseDocument(document.get(), "x.ssd");
}

TEST(PackageAnnotations, StepMultiplesMoveToTheirSystemAndComponentsKeepNoAnnotations) {
  const std::string text = portable(kSystem);
  EXPECT_EQ(text.find("org.flexarm.component"), std::string::npos) << text;
  EXPECT_EQ(text.find("com.example.layout"), std::string::npos) << text;
  const FlexarmAnnotations before = parseFlexarmAnnotations(kSystem, "x.ssd");
  const FlexarmAnnotations after = parseFlexarmAnnotations(text, "x.ssd");
  EXPECT_EQ(after.stepMultiples, before.stepMultiples);
  EXPECT_EQ(after.stepMultiples.at("sub.inner"), 4);
  EXPECT_NE(text.find("component=\"inner\" stepMultiple=\"4\""), std::string::npos) << text;
}

TEST(PackageAnnotations, TheRootSystemsFirstAnnotationIsOpenModelicasWithTheBaseStep) {
  const std::string text = portable(kSystem);
  const std::size_t oms = text.find("<ssc:Annotation type=\"org.openmodelica\"><oms:Annotations xmlns:oms=\"https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd\"><oms:SimulationInformation><oms:FixedStepMaster description=\"oms-ma\" stepSize=\"0.00025\" relativeTolerance=\"1e-04\"/>");
  ASSERT_NE(oms, std::string::npos) << text;
  EXPECT_LT(oms, text.find("org.flexarm.system\"><flexarm:Settings xmlns:flexarm=\"urn:flexarm\" component=\"ctrl\""));
  // Once only: the nested system gets no master of its own, and a second pass adds nothing.
  EXPECT_EQ(text.find("org.openmodelica", oms + 40), std::string::npos);
  EXPECT_EQ(portable(text), text);
  if (flexarm::testing::haveSspSchemas()) {
    EXPECT_EQ(flexarm::testing::sspSchemaProblems(text, flexarm::testing::sspSchemaFolder() /
                                                            "SystemStructureDescription.xsd"),
              "");
  }
}

TEST(PackageAnnotations, AnOpenModelicaAnnotationOfTheSystemIsKept) {
  std::string text = kSystem;
  text.replace(text.find("  </ssd:System>\n  <ssd:DefaultExperiment"), 0,
               "    <ssd:Annotations><ssc:Annotation type=\"org.openmodelica\"><oms:Annotations "
               "xmlns:oms=\"urn:oms\"><oms:SimulationInformation><oms:FixedStepMaster description=\"oms-ma\" "
               "stepSize=\"0.5\"/></oms:SimulationInformation></oms:Annotations></ssc:Annotation></ssd:Annotations>\n");
  const std::string result = portable(text);
  EXPECT_NE(result.find("stepSize=\"0.5\""), std::string::npos);
  EXPECT_EQ(result.find("stepSize=\"0.00025\""), std::string::npos);
}

}  // namespace
}  // namespace flexarm::master
