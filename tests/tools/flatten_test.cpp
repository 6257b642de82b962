// Flattening a system hierarchy (tools/ssp/flatten.hpp) into plain components and connections,
// checked against what SSP 1.0 sections 5.2.3 and 5.3 say of each construct.
#include "tools/ssp/flatten.hpp"

#include <gtest/gtest.h>

#include <string>

#include "common/error.hpp"
#include "tools/ssp/ssd_reader.hpp"

namespace flexarm::ssp {
namespace {

std::string ssd(const std::string& systemBody) {
  return R"(<?xml version="1.0"?>
<ssd:SystemStructureDescription
    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues"
    xmlns:ssb="http://ssp-standard.org/SSP1/SystemStructureSignalDictionary"
    version="1.0" name="test">
  <ssd:System name="root">)" +
         systemBody + "</ssd:System></ssd:SystemStructureDescription>";
}

std::string connectors(const std::string& list) {
  // "y:output u:input" -> the Connectors element
  std::string result = "<ssd:Connectors>";
  std::size_t at = 0;
  while (at < list.size()) {
    const std::size_t space = list.find(' ', at);
    const std::string item = list.substr(at, space == std::string::npos ? std::string::npos : space - at);
    const std::size_t colon = item.find(':');
    result += "<ssd:Connector name='" + item.substr(0, colon) + "' kind='" + item.substr(colon + 1) + "'/>";
    at = space == std::string::npos ? list.size() : space + 1;
  }
  return result + "</ssd:Connectors>";
}

std::string component(const std::string& name, const std::string& connectorList,
                      const std::string& inner = "") {
  return "<ssd:Component name='" + name + "' source='" + name + ".fmu'>" + connectors(connectorList) +
         inner + "</ssd:Component>";
}

std::string connection(const std::string& startElement, const std::string& startConnector,
                       const std::string& endElement, const std::string& endConnector,
                       const std::string& inner = "") {
  std::string text = "<ssd:Connection";
  if (!startElement.empty()) text += " startElement='" + startElement + "'";
  text += " startConnector='" + startConnector + "'";
  if (!endElement.empty()) text += " endElement='" + endElement + "'";
  return text + " endConnector='" + endConnector + "'>" + inner + "</ssd:Connection>";
}

std::string values(const std::string& parameters, const std::string& attributes = "") {
  return "<ssd:ParameterBindings><ssd:ParameterBinding" + attributes +
         "><ssd:ParameterValues><ssv:ParameterSet version='1.0' name='set'><ssv:Parameters>" +
         parameters + "</ssv:Parameters></ssv:ParameterSet></ssd:ParameterValues></ssd:ParameterBinding>"
         "</ssd:ParameterBindings>";
}

std::string real(const std::string& name, const std::string& value) {
  return "<ssv:Parameter name='" + name + "'><ssv:Real value='" + value + "'/></ssv:Parameter>";
}

SystemStructure flat(const std::string& body) { return parseSystemStructure(ssd(body), "/s/test.ssd"); }

std::string error(const std::string& body) {
  try {
    flat(body);
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::InvalidArgument) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "accepted";
  return {};
}

const ParameterValue* boundValue(const Component& component, const std::string& name) {
  const ParameterValue* found = nullptr;
  for (const ParameterBinding& binding : component.parameterBindings) {
    for (const ParameterValue& value : binding.values) {
      if (binding.boundName(value) == name) found = &value;  // the last applies
    }
  }
  return found;
}

TEST(Flatten, AChainThroughTheConnectorsOfNestedSystemsBecomesOneConnectionWithItsStages) {
  const SystemStructure s = flat(
      "<ssd:Elements><ssd:System name='a'>" + connectors("out:output") +
      "<ssd:Elements><ssd:System name='b'>" + connectors("out:output") + "<ssd:Elements>" +
      component("src", "y:output") + "</ssd:Elements><ssd:Connections>" +
      connection("src", "y", "", "out", "<ssc:LinearTransformation factor='2'/>") +
      "</ssd:Connections></ssd:System></ssd:Elements><ssd:Connections>" +
      connection("b", "out", "", "out") + "</ssd:Connections></ssd:System>" +
      component("sink", "u:input") + "</ssd:Elements><ssd:Connections>" +
      connection("a", "out", "sink", "u", "<ssc:LinearTransformation offset='1'/>") +
      "</ssd:Connections>");
  ASSERT_EQ(s.components.size(), 2u);
  EXPECT_EQ(s.components[0].name, "a.b.src");
  ASSERT_EQ(s.connections.size(), 1u);
  const Connection& c = s.connections[0];
  EXPECT_EQ(toString(c), "a.b.src.y -> sink.u");
  ASSERT_EQ(c.path.size(), 3u);  // innermost first, in the order the value passes
  EXPECT_EQ(std::get<LinearTransformation>(*c.path[0].transformation).factor, 2.0);
  EXPECT_FALSE(c.path[1].transformation);
  EXPECT_EQ(std::get<LinearTransformation>(*c.path[2].transformation).offset, 1.0);
  EXPECT_NE(c.path[0].what.find("connection 'a.b.src.y -> a.b.out'"), std::string::npos) << c.path[0].what;
}

TEST(Flatten, AConnectionWrittenFromItsSinkRunsFromTheEndThatGivesTheValue) {
  const SystemStructure s = flat("<ssd:Elements>" + component("a", "y:output") + component("b", "u:input") +
                                 "</ssd:Elements><ssd:Connections>" + connection("b", "u", "a", "y") +
                                 "</ssd:Connections>");
  ASSERT_EQ(s.connections.size(), 1u);
  EXPECT_EQ(toString(s.connections[0]), "a.y -> b.u");
}

TEST(Flatten, AConnectorOfANestedSystemThatNothingFeedsCarriesNothing) {
  const SystemStructure s = flat("<ssd:Elements><ssd:System name='sub'>" + connectors("u:input") +
                                 "<ssd:Elements>" + component("b", "u:input") +
                                 "</ssd:Elements><ssd:Connections>" + connection("", "u", "b", "u") +
                                 "</ssd:Connections></ssd:System></ssd:Elements>");
  EXPECT_TRUE(s.connections.empty());
}

TEST(Flatten, ARootConnectorStaysAConnectionOfTheSystemItself) {
  const SystemStructure s = flat(connectors("u:input") + "<ssd:Elements><ssd:System name='sub'>" +
                                 connectors("u:input") + "<ssd:Elements>" + component("b", "u:input") +
                                 "</ssd:Elements><ssd:Connections>" + connection("", "u", "b", "u") +
                                 "</ssd:Connections></ssd:System></ssd:Elements><ssd:Connections>" +
                                 connection("", "u", "sub", "u") + "</ssd:Connections>");
  ASSERT_EQ(s.connections.size(), 1u);
  EXPECT_TRUE(s.connections[0].start.isSystem());
  EXPECT_EQ(toString(s.connections[0]), "u -> sub.b.u");
}

TEST(Flatten, ASignalDictionaryEntryGivesItsOneWritersValueToEveryReader) {
  const std::string dictionary =
      "<ssd:SignalDictionaries><ssd:SignalDictionary name='bus'><ssb:SignalDictionary version='1.0'>"
      "<ssb:DictionaryEntry name='v'><ssc:Real/></ssb:DictionaryEntry></ssb:SignalDictionary>"
      "</ssd:SignalDictionary></ssd:SignalDictionaries>";
  const auto reference = [](const std::string& name, const std::string& kind) {
    return "<ssd:SignalDictionaryReference name='" + name + "' dictionary='bus'>" +
           connectors("v:" + kind) + "</ssd:SignalDictionaryReference>";
  };
  const SystemStructure s = flat(
      "<ssd:Elements>" + component("a", "y:output") + reference("w", "inout") + reference("r", "output") +
      component("b", "u:input") + "<ssd:System name='sub'><ssd:Elements>" + reference("r2", "inout") +
      component("c", "u:input") + "</ssd:Elements><ssd:Connections>" + connection("r2", "v", "c", "u") +
      "</ssd:Connections></ssd:System></ssd:Elements><ssd:Connections>" + connection("a", "y", "w", "v") +
      connection("r", "v", "b", "u") + "</ssd:Connections>" + dictionary);
  ASSERT_EQ(s.connections.size(), 2u);
  EXPECT_EQ(toString(s.connections[0]), "a.y -> sub.c.u");
  EXPECT_EQ(toString(s.connections[1]), "a.y -> b.u");
  EXPECT_EQ(s.connections[1].path.size(), 2u);
}

TEST(Flatten, ABindingOfASystemReachesItsElementsByHierarchicalNamesAndConnectors) {
  const SystemStructure s = flat(
      values(real("k", "2") + real("inner.c.x", "3"), " prefix='sub.'") +
      "<ssd:Elements><ssd:System name='sub'>" + connectors("k:parameter") +
      "<ssd:Elements><ssd:System name='inner'>" + connectors("k:parameter") + "<ssd:Elements>" +
      component("c", "p:parameter") +
      "</ssd:Elements></ssd:System></ssd:Elements><ssd:Connections>" +
      connection("", "k", "inner", "k") + "</ssd:Connections></ssd:System></ssd:Elements>");
  // "sub.k" is a parameter connector of sub; its connection leads to inner.k, which nothing
  // inside connects: the value reaches no component. "sub.inner.c.x" is a variable of c.
  ASSERT_EQ(s.components.size(), 1u);
  const ParameterValue* x = boundValue(s.components[0], "x");
  ASSERT_NE(x, nullptr);
  EXPECT_EQ(std::get<double>(x->value), 3.0);
}

TEST(Flatten, AValueBoundToASystemConnectorGoesWhereItsConnectionsLeadWithTheirStages) {
  const SystemStructure s = flat(
      values(real("sub.gain", "4")) + "<ssd:Elements><ssd:System name='sub'>" + connectors("gain:parameter") +
      "<ssd:Elements>" + component("c", "k:parameter") + component("d", "k:parameter") +
      "</ssd:Elements><ssd:Connections>" + connection("", "gain", "c", "k") +
      connection("", "gain", "d", "k", "<ssc:LinearTransformation factor='10'/>") +
      "</ssd:Connections></ssd:System></ssd:Elements>");
  const ParameterValue* c = boundValue(s.components[0], "k");
  const ParameterValue* d = boundValue(s.components[1], "k");
  ASSERT_NE(c, nullptr);
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(std::get<double>(c->value), 4.0);
  ASSERT_EQ(d->path.size(), 1u);
  EXPECT_EQ(std::get<LinearTransformation>(*d->path[0].transformation).factor, 10.0);
  // A connection from a system parameter to a component parameter is no run-time connection.
  EXPECT_TRUE(s.connections.empty());
}

TEST(Flatten, AVariableThatTwoValuesOfASetReachIsSetByBothTheLaterWinning) {
  // "k" reaches c.k through the system connector, and "c.k" names it directly.
  const SystemStructure s = flat(values(real("k", "1") + real("c.k", "2")) + connectors("k:parameter") +
                                 "<ssd:Elements>" + component("c", "k:parameter") +
                                 "</ssd:Elements><ssd:Connections>" + connection("", "k", "c", "k") +
                                 "</ssd:Connections>");
  const std::vector<ParameterBinding>& bindings = s.components[0].parameterBindings;
  ASSERT_EQ(bindings.size(), 2u);  // each binding sets a variable once (ssd_validation checks it)
  EXPECT_EQ(std::get<double>(bindings[0].values[0].value), 1.0);
  EXPECT_EQ(std::get<double>(bindings[1].values[0].value), 2.0);
  EXPECT_EQ(std::get<double>(boundValue(s.components[0], "k")->value), 2.0);
}

TEST(Flatten, HigherBindingsComeLaterSoThatTheyWin) {
  const SystemStructure s =
      flat(values(real("sub.c.k", "3")) + "<ssd:Elements><ssd:System name='sub'>" +
           values(real("c.k", "2")) + "<ssd:Elements>" +
           component("c", "k:parameter", values(real("k", "1"))) + "</ssd:Elements></ssd:System></ssd:Elements>");
  const std::vector<ParameterBinding>& bindings = s.components[0].parameterBindings;
  ASSERT_EQ(bindings.size(), 3u);
  EXPECT_EQ(std::get<double>(bindings[0].values[0].value), 1.0);  // the component's own
  EXPECT_EQ(std::get<double>(bindings[1].values[0].value), 2.0);  // its system's
  EXPECT_EQ(std::get<double>(bindings[2].values[0].value), 3.0);  // the root's, applied last
  EXPECT_NE(bindings[2].origin.find("parameter binding of system 'root'"), std::string::npos);
}

TEST(Flatten, ProblemsNameTheFileTheLineAndWhatIsWrong) {
  EXPECT_NE(error("<ssd:Elements>" + component("a", "y:output") + "<ssd:System name='a'/></ssd:Elements>")
                .find("test.ssd: line 8: system 'root': element name 'a' is used twice"),
            std::string::npos);
  EXPECT_NE(error("<ssd:Elements>" + component("a", "y:output") + "</ssd:Elements><ssd:Connections>" +
                  connection("a", "y", "b", "u") + "</ssd:Connections>")
                .find("connection 'a.y -> b.u': names unknown element 'b'"),
            std::string::npos);
  EXPECT_NE(error("<ssd:Elements>" + component("a", "y:output") + component("b", "y:output") +
                  "</ssd:Elements><ssd:Connections>" + connection("a", "y", "b", "y") + "</ssd:Connections>")
                .find("joins output 'a.y' to output 'b.y', which both give a value"),
            std::string::npos);
  EXPECT_NE(error("<ssd:Elements>" + component("a", "y:output") + component("c", "y:output") +
                  component("b", "u:input") + "</ssd:Elements><ssd:Connections>" +
                  connection("a", "y", "b", "u") + connection("c", "y", "b", "u") + "</ssd:Connections>")
                .find("'b.u' is connected twice ('a.y -> b.u' and 'c.y -> b.u')"),
            std::string::npos);
  EXPECT_NE(error("<ssd:Elements>" + component("a", "y:output") +
                  "<ssd:SignalDictionaryReference name='r' dictionary='none'>" + connectors("v:input") +
                  "</ssd:SignalDictionaryReference></ssd:Elements><ssd:Connections>" +
                  connection("a", "y", "r", "v") + "</ssd:Connections>")
                .find("names dictionary 'none', which neither its system nor any enclosing one defines"),
            std::string::npos);
  EXPECT_NE(error(values(real("nothing.k", "1")) + "<ssd:Elements>" + component("a", "y:output") +
                  "</ssd:Elements>")
                .find("parameter 'nothing.k' names no connector of the system and no variable of an element"),
            std::string::npos);
}

}  // namespace
}  // namespace flexarm::ssp
