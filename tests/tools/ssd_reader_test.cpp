#include "tools/ssp/ssd_reader.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "common/error.hpp"
#include "test_fmu_paths.hpp"
#include "tools/importer/temporary_folder.hpp"

namespace flexarm::ssp {
namespace {

namespace fs = std::filesystem;

const fs::path kExample = testing::testDataSource("ssd/two_components.ssd");

// Wraps a System body in the SSP 1.0 root with the three namespaces.
std::string ssd(const std::string& systemBody, const std::string& rootExtra = "") {
  return R"(<?xml version="1.0"?>
<ssd:SystemStructureDescription
    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues"
    version="1.0" name="test">
  <ssd:System name="sys">)" +
         systemBody + "</ssd:System>" + rootExtra + "</ssd:SystemStructureDescription>";
}

std::string component(const std::string& name, const std::string& inner = "") {
  return "<ssd:Component name='" + name + "' source='" + name + ".fmu'>" + inner +
         "</ssd:Component>";
}

// The error reading `text` throws, with its code checked.
std::string readingError(const std::string& text, ErrorCode expectedCode) {
  try {
    parseSystemStructure(text, "/work/systems/test.ssd");
  } catch (const flexarm::Error& error) {
    EXPECT_EQ(error.code(), expectedCode) << error.what();
    return error.what();
  }
  ADD_FAILURE() << "expected an error";
  return {};
}

TEST(SsdReader, exampleSystemHasItsNamesAndDefaultExperiment) {
  const SystemStructure s = readSystemStructure(kExample);
  EXPECT_EQ(s.file, kExample);
  EXPECT_EQ(s.name, "armLoop");
  EXPECT_EQ(s.version, "1.0");
  EXPECT_EQ(s.systemName, "rig");
  ASSERT_TRUE(s.defaultExperiment);
  EXPECT_EQ(s.defaultExperiment->startTime, 0.0);
  EXPECT_EQ(s.defaultExperiment->stopTime, 10.5);
}

TEST(SsdReader, exampleSystemHasTwoComponentsWithResolvedSources) {
  const SystemStructure s = readSystemStructure(kExample);
  ASSERT_EQ(s.components.size(), 2u);
  const Component& plant = s.components[0];
  EXPECT_EQ(plant.name, "plant");
  EXPECT_EQ(plant.sourceText, "fmus/flexible%20arm.fmu");
  // Relative to the .ssd's folder, percent-decoded.
  EXPECT_EQ(plant.source, fs::absolute(kExample).parent_path() / "fmus" / "flexible arm.fmu");
  EXPECT_EQ(s.components[1].name, "controller");
  EXPECT_EQ(s.components[1].source, fs::path("/opt/fmus/lqr.fmu"));
}

TEST(SsdReader, exampleConnectorsHaveKindsTypesAndUnits) {
  const SystemStructure s = readSystemStructure(kExample);
  const std::vector<Connector> expectedPlant = {
      {"torque", ConnectorKind::Input, ConnectorType::Real, "N.m"},
      {"hubAngle", ConnectorKind::Output, ConnectorType::Real, "rad"},
      {"payloadMass", ConnectorKind::Parameter, ConnectorType::Real, "kg"},
      {"firstFrequency", ConnectorKind::CalculatedParameter, ConnectorType::Real, ""}};
  EXPECT_EQ(s.components[0].connectors, expectedPlant);
  const Connector* mode = s.components[1].findConnector("mode");
  ASSERT_NE(mode, nullptr);
  EXPECT_EQ(mode->kind, ConnectorKind::Parameter);
  EXPECT_FALSE(mode->type);  // no type element
  const std::vector<Connector> expectedSystem = {
      {"setpoint", ConnectorKind::Input, ConnectorType::Real, "rad"},
      {"angle", ConnectorKind::Output, ConnectorType::Real, "rad"}};
  EXPECT_EQ(s.systemConnectors, expectedSystem);
}

TEST(SsdReader, exampleConnectionsKeepEmptyElementsForTheSystem) {
  const SystemStructure s = readSystemStructure(kExample);
  const std::vector<std::pair<ConnectionEnd, ConnectionEnd>> expected = {
      {{"plant", "hubAngle"}, {"controller", "measuredAngle"}},
      {{"controller", "torque"}, {"plant", "torque"}},
      {{"", "setpoint"}, {"controller", "reference"}},
      {{"plant", "hubAngle"}, {"", "angle"}}};
  std::vector<std::pair<ConnectionEnd, ConnectionEnd>> ends;
  for (const Connection& connection : s.connections) {
    ends.emplace_back(connection.start, connection.end);
    // A connection within one system has one stage, without a transformation.
    ASSERT_EQ(connection.path.size(), 1u) << toString(connection);
    EXPECT_FALSE(connection.path[0].transformation);
  }
  EXPECT_EQ(ends, expected);
}

TEST(SsdReader, exampleParameterBindingHasValuesOfAllFourTypes) {
  const SystemStructure s = readSystemStructure(kExample);
  ASSERT_EQ(s.components[0].parameterBindings.size(), 1u);
  const ParameterBinding& binding = s.components[0].parameterBindings[0];
  EXPECT_EQ(binding.parameterSetName, "plantParameters");
  EXPECT_EQ(binding.prefix, "");
  const std::vector<ParameterValue> expected = {
      {"payloadMass", 0.25, "kg"},
      {"elementCount", 4, ""},
      {"useCvode", true, ""},
      {"stepper", std::string("zoh & exact"), ""}};
  EXPECT_EQ(binding.values, expected);
  EXPECT_TRUE(s.components[1].parameterBindings.empty());
}

TEST(SsdReader, fileUriSourceIsDecoded) {
  const SystemStructure s = parseSystemStructure(
      ssd("<ssd:Elements><ssd:Component name='a' source='file:///opt/my%20fmus/a.fmu'/>"
          "</ssd:Elements>"),
      "/work/systems/test.ssd");
  EXPECT_EQ(s.components[0].source, fs::path("/opt/my fmus/a.fmu"));
}

TEST(SsdReader, rootInAnotherNamespaceIsRefused) {
  const std::string message = readingError(
      "<SystemStructureDescription version='1.0' name='x'/>", ErrorCode::Parse);
  EXPECT_EQ(message,
            "/work/systems/test.ssd: line 1: the root element is SystemStructureDescription in "
            "no namespace; expected SystemStructureDescription in namespace "
            "'http://ssp-standard.org/SSP1/SystemStructureDescription'");
}

TEST(SsdReader, otherSspVersionIsRefused) {
  const std::string message = readingError(
      "<ssd:SystemStructureDescription xmlns:ssd='http://ssp-standard.org/SSP1/"
      "SystemStructureDescription' version='2.0' name='x'><ssd:System name='s'/>"
      "</ssd:SystemStructureDescription>",
      ErrorCode::Unsupported);
  EXPECT_NE(message.find("SSP version 2.0 is not supported: only 1.x"), std::string::npos);
}

TEST(SsdReader, missingSystemIsRefused) {
  const std::string message = readingError(
      "<ssd:SystemStructureDescription xmlns:ssd='http://ssp-standard.org/SSP1/"
      "SystemStructureDescription' version='1.0' name='x'/>",
      ErrorCode::Parse);
  EXPECT_NE(message.find("has no ssd:System"), std::string::npos) << message;
}

TEST(SsdReader, missingRequiredAttributeNamesElementAndAttribute) {
  const std::string message = readingError(
      ssd("<ssd:Elements><ssd:Component name='a'/></ssd:Elements>"), ErrorCode::Parse);
  EXPECT_NE(message.find("ssd:Component lacks the required attribute 'source'"), std::string::npos)
      << message;
}

TEST(SsdReader, malformedNumberNamesTheAttributeAndTheText) {
  const std::string message = readingError(
      ssd("", "<ssd:DefaultExperiment stopTime='ten'/>"), ErrorCode::Parse);
  EXPECT_NE(message.find("attribute 'stopTime' of ssd:DefaultExperiment is 'ten'; expected a "
                         "number (xs:double)"),
            std::string::npos)
      << message;
}

TEST(SsdReader, unknownConnectorKindListsTheAllowedOnes) {
  const std::string message = readingError(
      ssd("<ssd:Elements>" +
          component("a", "<ssd:Connectors><ssd:Connector name='y' kind='sideways'/>"
                         "</ssd:Connectors>") +
          "</ssd:Elements>"),
      ErrorCode::Parse);
  EXPECT_NE(message.find("connector 'y' has kind 'sideways'; allowed are input, output, "
                         "parameter, calculatedParameter"),
            std::string::npos)
      << message;
}

TEST(SsdReader, unsupportedFeaturesAreRefusedNamingTheConstructAndTheLine) {
  // Each refusal is one line: the file, the element's line, and the construct.
  const auto refused = [](const std::string& body, const std::string& construct) {
    const std::string message = readingError(ssd(body), ErrorCode::Unsupported);
    EXPECT_NE(message.find("/work/systems/test.ssd: line "), std::string::npos) << message;
    EXPECT_NE(message.find(construct), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  };
  const auto binding = [](const std::string& attributes) {
    return "<ssd:Elements>" +
           component("a", "<ssd:ParameterBindings><ssd:ParameterBinding " + attributes +
                              "/></ssd:ParameterBindings>") +
           "</ssd:Elements>";
  };
  refused(binding("type='application/x-cdf' source='values.cdf'"),
          "ssd:ParameterBinding has type 'application/x-cdf'");
  refused("<ssd:ParameterBindings><ssd:ParameterBinding source='v.ssv' sourceBase='component'/>"
          "</ssd:ParameterBindings>",
          "has sourceBase='component', but it belongs to a system");
  refused("<ssd:Elements>" +
              component("a", "<ssd:Connectors><ssd:Connector name='p' kind='inout'/></ssd:Connectors>") +
              "</ssd:Elements>",
          "connector 'p' has kind 'inout'");
  refused("<ssd:Elements>" +
              component("a", "<ssd:Connectors><ssd:Connector name='p' kind='input'><ssc:Binary/>"
                             "</ssd:Connector></ssd:Connectors>") +
              "</ssd:Elements>",
          "connector 'p' has type ssc:Binary");
  refused("<ssd:Elements><ssd:Component name='a' source='a.ssp' type='application/x-ssp-package'/>"
          "</ssd:Elements>",
          "component 'a' has type 'application/x-ssp-package'; only application/x-fmu-sharedlibrary");
  refused("<ssd:Elements><ssd:Component name='a' source='a.ssd' type='application/x-ssp-definition'/>"
          "</ssd:Elements>",
          "component 'a' has type 'application/x-ssp-definition'");
  refused("<ssd:Elements><ssd:Component name='a' source='a.fmu' implementation='ModelExchange'/>"
          "</ssd:Elements>",
          "component 'a' asks for implementation='ModelExchange'");
  refused("<ssd:Elements><ssd:Component name='a' source='http://example.com/a.fmu'/></ssd:Elements>",
          "only local files are supported");
  refused("<ssd:SignalDictionaries><ssd:SignalDictionary name='bus' type='application/x-dbc' "
          "source='bus.dbc'/></ssd:SignalDictionaries>",
          "ssd:SignalDictionary 'bus' has type 'application/x-dbc'");
}

TEST(SsdReader, aNestedComponentIsNamedByItsPath) {
  const SystemStructure s = parseSystemStructure(
      ssd("<ssd:Elements><ssd:System name='outer'><ssd:Elements><ssd:System name='inner'>"
          "<ssd:Elements>" + component("c") + "</ssd:Elements></ssd:System></ssd:Elements>"
          "</ssd:System>" + component("d") + "</ssd:Elements>"),
      "/work/systems/test.ssd");
  ASSERT_EQ(s.components.size(), 2u);
  EXPECT_EQ(s.components[0].name, "outer.inner.c");
  EXPECT_EQ(s.components[0].source, "/work/systems/c.fmu");
  EXPECT_EQ(s.components[1].name, "d");
}

TEST(SsdReader, AnnotationsOfAnyVendorAndADefaultExperimentInsideANestedSystemAreSkipped) {
  const SystemStructure s = parseSystemStructure(
      ssd("<ssd:Elements><ssd:System name='sub'><ssd:Elements>" + component("c") +
              "</ssd:Elements><ssd:DefaultExperiment startTime='5' stopTime='9'/><ssd:Annotations>"
              "<ssc:Annotation type='org.openmodelica'><oms:Annotations xmlns:oms='urn:oms'/></ssc:Annotation>"
              "</ssd:Annotations></ssd:System></ssd:Elements>",
          "<ssd:DefaultExperiment startTime='0' stopTime='2'/>"),
      "/work/systems/test.ssd");
  ASSERT_EQ(s.components.size(), 1u);
  EXPECT_EQ(s.components[0].name, "sub.c");
  ASSERT_TRUE(s.defaultExperiment);
  EXPECT_EQ(s.defaultExperiment->startTime, 0.0);  // the root's: SSP 1.0 has no other
  EXPECT_EQ(s.defaultExperiment->stopTime, 2.0);
}

TEST(SsdReader, aConnectionKeepsItsTransformationInItsStage) {
  const std::string body =
      "<ssd:Elements>" +
      component("a", "<ssd:Connectors><ssd:Connector name='y' kind='output'/></ssd:Connectors>") +
      component("b", "<ssd:Connectors><ssd:Connector name='u' kind='input'/></ssd:Connectors>") +
      "</ssd:Elements><ssd:Connections><ssd:Connection startElement='a' startConnector='y' "
      "endElement='b' endConnector='u' suppressUnitConversion='true'>"
      "<ssc:LinearTransformation factor='2' offset='-1.5'/></ssd:Connection></ssd:Connections>";
  const SystemStructure s = parseSystemStructure(ssd(body), "/work/systems/test.ssd");
  ASSERT_EQ(s.connections.size(), 1u);
  ASSERT_EQ(s.connections[0].path.size(), 1u);
  const ValueStep& step = s.connections[0].path[0];
  EXPECT_TRUE(step.suppressUnitConversion);
  ASSERT_TRUE(step.transformation);
  EXPECT_EQ(std::get<LinearTransformation>(*step.transformation), (LinearTransformation{2.0, -1.5}));
  EXPECT_NE(step.what.find("test.ssd: line 7: connection 'a.y -> b.u'"), std::string::npos) << step.what;
}

TEST(SsdReader, twoTransformationsOnOneConnectionAreRefused) {
  const std::string body =
      "<ssd:Elements>" +
      component("a", "<ssd:Connectors><ssd:Connector name='y' kind='output'/></ssd:Connectors>") +
      component("b", "<ssd:Connectors><ssd:Connector name='u' kind='input'/></ssd:Connectors>") +
      "</ssd:Elements><ssd:Connections><ssd:Connection startElement='a' startConnector='y' "
      "endElement='b' endConnector='u'><ssc:LinearTransformation/><ssc:LinearTransformation/>"
      "</ssd:Connection></ssd:Connections>";
  EXPECT_NE(readingError(ssd(body), ErrorCode::Parse).find("has more than one transformation"),
            std::string::npos);
}

TEST(SsdReader, structuralErrorsAreReportedWithTheFile) {
  const std::string message = readingError(
      ssd("<ssd:Elements>" + component("a") + component("a") + "</ssd:Elements>"),
      ErrorCode::InvalidArgument);
  EXPECT_EQ(message,
            "/work/systems/test.ssd: system 'sys': component name 'a' is used twice");
}

TEST(SsdReader, doctypeIsRefused) {
  const std::string message =
      readingError("<!DOCTYPE x [<!ENTITY e 'v'>]>" + ssd(""), ErrorCode::Parse);
  EXPECT_NE(message.find("DOCTYPE"), std::string::npos);
}

// ---- parameter sets in .ssv files, and sources inside a package ----

const std::string kSetBody =
    "<ssv:Parameters><ssv:Parameter name='payloadMass'><ssv:Real value='0.06' unit='kg'/></ssv:Parameter>"
    "<ssv:Parameter name='elementCount'><ssv:Integer value='16'/></ssv:Parameter></ssv:Parameters>";

std::string bindings(const std::string& binding) {
  return "<ssd:ParameterBindings>" + binding + "</ssd:ParameterBindings>";
}

class SsdReaderFilesTest : public ::testing::Test {
 protected:
  fs::path write(const fs::path& relative, const std::string& text) {
    const fs::path file = folder_.path() / relative;
    fs::create_directories(file.parent_path());
    std::ofstream(file, std::ios::binary) << text;
    return file;
  }
  fs::path writeSet(const fs::path& relative) {
    return write(relative, "<?xml version='1.0'?><ssv:ParameterSet "
                           "xmlns:ssv='http://ssp-standard.org/SSP1/SystemStructureParameterValues' "
                           "version='1.0' name='rig'>" + kSetBody + "</ssv:ParameterSet>");
  }
  // The system of one component 'a' with this binding, as system/test.ssd.
  fs::path systemWith(const std::string& binding) {
    return write("system/test.ssd", ssd("<ssd:Elements>" + component("a", bindings(binding)) + "</ssd:Elements>"));
  }
  std::string error(const fs::path& ssdFile, ErrorCode expectedCode, const fs::path& packageRoot = {}) {
    try {
      readSystemStructure(ssdFile, {}, packageRoot);
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), expectedCode) << e.what();
      return e.what();
    }
    ADD_FAILURE() << "accepted";
    return {};
  }
  importer::TemporaryFolder folder_{"flexarm-ssd-reader-test-"};
};

TEST_F(SsdReaderFilesTest, ABindingSourceReadsTheSetThatInlineValuesWouldHold) {
  const fs::path ssv = writeSet("system/params/rig.ssv");
  const SystemStructure fromFile = readSystemStructure(systemWith("<ssd:ParameterBinding source='params/rig.ssv'/>"));
  const SystemStructure inlined = readSystemStructure(systemWith(
      "<ssd:ParameterBinding><ssd:ParameterValues><ssv:ParameterSet version='1.0' name='rig'>" + kSetBody +
      "</ssv:ParameterSet></ssd:ParameterValues></ssd:ParameterBinding>"));
  const ParameterBinding& binding = fromFile.components.at(0).parameterBindings.at(0);
  EXPECT_EQ(binding.sourceText, "params/rig.ssv");
  EXPECT_EQ(binding.source, ssv.lexically_normal());
  const ParameterBinding& expected = inlined.components.at(0).parameterBindings.at(0);
  EXPECT_EQ(binding.parameterSetName, expected.parameterSetName);
  EXPECT_EQ(binding.values, expected.values);
  EXPECT_EQ(binding.values, (std::vector<ParameterValue>{{"payloadMass", 0.06, "kg"}, {"elementCount", 16, ""}}));
}

TEST_F(SsdReaderFilesTest, ThePrefixIsKeptAndPrependedToEveryBoundName) {
  writeSet("system/rig.ssv");
  const SystemStructure s = readSystemStructure(systemWith("<ssd:ParameterBinding source='rig.ssv' prefix='arm.'/>"));
  const ParameterBinding& binding = s.components.at(0).parameterBindings.at(0);
  EXPECT_EQ(binding.prefix, "arm.");
  EXPECT_EQ(binding.boundName(binding.values.at(0)), "arm.payloadMass");
}

TEST_F(SsdReaderFilesTest, ABindingNeedsExactlyOneOfSourceAndInlineValues) {
  writeSet("system/rig.ssv");
  EXPECT_NE(error(systemWith("<ssd:ParameterBinding source='rig.ssv'><ssd:ParameterValues/></ssd:ParameterBinding>"),
                  ErrorCode::Parse)
                .find("has both source='rig.ssv' and ssd:ParameterValues"),
            std::string::npos);
  EXPECT_NE(error(systemWith("<ssd:ParameterBinding/>"), ErrorCode::Parse).find("neither a source nor ssd:ParameterValues"),
            std::string::npos);
}

TEST_F(SsdReaderFilesTest, AMissingOrBrokenSetNamesTheBindingLineAndTheSetFile) {
  const std::string missing = error(systemWith("<ssd:ParameterBinding source='absent.ssv'/>"), ErrorCode::Io);
  EXPECT_NE(missing.find("test.ssd: line 7: parameter binding source 'absent.ssv': "), std::string::npos) << missing;
  EXPECT_NE(missing.find("system/absent.ssv"), std::string::npos) << missing;
  write("system/broken.ssv", "<ssv:ParameterSet xmlns:ssv='http://ssp-standard.org/SSP1/SystemStructureParameterValues'>\n"
                             "<ssv:Parameters><ssv:Parameter name='k'/></ssv:Parameters></ssv:ParameterSet>");
  const std::string broken = error(systemWith("<ssd:ParameterBinding source='broken.ssv'/>"), ErrorCode::Parse);
  EXPECT_NE(broken.find("broken.ssv: line 2: parameter 'k' has no value"), std::string::npos) << broken;
}

TEST_F(SsdReaderFilesTest, InsideAPackageEverySourceMustStayInIt) {
  writeSet("package/resources/rig.ssv");
  write("package/resources/a.fmu", "");
  write("outside.ssv", "");
  const std::string inside = ssd("<ssd:Elements><ssd:Component name='a' source='resources/a.fmu'>" +
                                 bindings("<ssd:ParameterBinding source='resources/rig.ssv'/>") +
                                 "</ssd:Component></ssd:Elements>");
  const fs::path root = folder_.path() / "package";
  const SystemStructure s = readSystemStructure(write("package/SystemStructure.ssd", inside), {}, root);
  EXPECT_EQ(s.components.at(0).source, root / "resources/a.fmu");

  const auto refused = [&](const std::string& componentSource, const std::string& bindingSource) {
    const std::string text = ssd("<ssd:Elements><ssd:Component name='a' source='" + componentSource + "'>" +
                                 (bindingSource.empty() ? "" : bindings("<ssd:ParameterBinding source='" + bindingSource + "'/>")) +
                                 "</ssd:Component></ssd:Elements>");
    return error(write("package/SystemStructure.ssd", text), ErrorCode::Parse, root);
  };
  EXPECT_NE(refused("../a.fmu", "").find("component 'a' has source '../a.fmu', which lies outside the SSP package"),
            std::string::npos);
  EXPECT_NE(refused("resources/../../a.fmu", "").find("lies outside the SSP package"), std::string::npos);
  EXPECT_NE(refused("/usr/lib/a.fmu", "").find("source '/usr/lib/a.fmu', which lies outside"), std::string::npos);
  EXPECT_NE(refused("file:///usr/lib/a.fmu", "").find("lies outside the SSP package"), std::string::npos);
  EXPECT_NE(refused("resources/a.fmu", "../outside.ssv")
                .find("ssd:ParameterBinding has source '../outside.ssv', which lies outside the SSP package"),
            std::string::npos);
}

}  // namespace
}  // namespace flexarm::ssp
