// The common content of SSP 1.0 (section 4): unit and enumeration definitions, the type choice
// and the transformation choice, read from small documents.
#include "tools/ssp/common_content_reader.hpp"

#include <gtest/gtest.h>

#include "common/error.hpp"
#include "tools/ssp/hardened_xml.hpp"

namespace flexarm::ssp {
namespace {

// The first element child of the parsed document's root.
class Document {
 public:
  explicit Document(const std::string& inner)
      : document_(xml::parse("<r xmlns:ssc='http://ssp-standard.org/SSP1/SystemStructureCommon' "
                             "xmlns:ssd='http://ssp-standard.org/SSP1/SystemStructureDescription'>" +
                                 inner + "</r>",
                             "doc.xml")) {}
  const xmlNode* root() const { return xmlDocGetRootElement(document_.get()); }
  const ElementReader& reader() const { return reader_; }

 private:
  xml::Document document_;
  ElementReader reader_{"doc.xml"};
};

std::string parseError(const std::string& inner) {
  const Document document(inner);
  try {
    readFileDefinitions(document.root(), kSsdNamespace, document.reader());
    readTransformation(document.root(), "connection 'x'", document.reader());
  } catch (const Error& error) {
    return error.what();
  }
  ADD_FAILURE() << "accepted";
  return {};
}

TEST(CommonContentReader, UnitsHaveTheirBaseUnitExponentsFactorAndOffset) {
  const Document document(
      "<ssd:Units><ssc:Unit name='degC'><ssc:BaseUnit K='1' offset='273.15'/></ssc:Unit>"
      "<ssc:Unit name='N.m'><ssc:BaseUnit kg='1' m='2' s='-2'/></ssc:Unit>"
      "<ssc:Unit name='mm'><ssc:BaseUnit m='1' factor='0.001'/></ssc:Unit></ssd:Units>");
  const FileDefinitions definitions = readFileDefinitions(document.root(), kSsdNamespace, document.reader());
  ASSERT_EQ(definitions.units.size(), 3u);
  EXPECT_EQ(definitions.findUnit("degC")->base, (md::BaseUnit{0, 0, 0, 0, 1, 0, 0, 0, 1.0, 273.15}));
  EXPECT_EQ(definitions.findUnit("N.m")->base, (md::BaseUnit{1, 2, -2, 0, 0, 0, 0, 0, 1.0, 0.0}));
  EXPECT_EQ(definitions.findUnit("mm")->base.factor, 0.001);
  EXPECT_EQ(definitions.findUnit("rad"), nullptr);
}

TEST(CommonContentReader, EnumerationsHaveTheirItems) {
  const Document document(
      "<ssd:Enumerations><ssc:Enumeration name='Gear'><ssc:Item name='low' value='1'/>"
      "<ssc:Item name='high' value='7'/></ssc:Enumeration></ssd:Enumerations>");
  const FileDefinitions definitions = readFileDefinitions(document.root(), kSsdNamespace, document.reader());
  const EnumerationDefinition* gear = definitions.findEnumeration("Gear");
  ASSERT_NE(gear, nullptr);
  EXPECT_EQ(*gear->valueOf("high"), 7);
  EXPECT_EQ(*gear->itemOf(1), "low");
  EXPECT_EQ(gear->valueOf("reverse"), nullptr);
}

TEST(CommonContentReader, TheTypeChoiceKeepsTheUnitWithItsDefinition) {
  const Document document("<ssd:Units><ssc:Unit name='mm'><ssc:BaseUnit m='1' factor='0.001'/></ssc:Unit>"
                          "</ssd:Units><ssc:Real unit='mm'/>");
  const FileDefinitions definitions = readFileDefinitions(document.root(), kSsdNamespace, document.reader());
  Connector connector;
  readTypeChoice(document.root(), "connector 'x'", connector, definitions, document.reader());
  EXPECT_EQ(connector.type, ConnectorType::Real);
  EXPECT_EQ(connector.unit, "mm");
  ASSERT_TRUE(connector.unitDefinition);
  EXPECT_EQ(connector.unitDefinition->factor, 0.001);
}

TEST(CommonContentReader, EachTransformationIsReadWithItsEntries) {
  const auto read = [](const std::string& inner) {
    const Document document(inner);
    return readTransformation(document.root(), "connection 'x'", document.reader());
  };
  EXPECT_FALSE(read(""));
  EXPECT_EQ(std::get<LinearTransformation>(*read("<ssc:LinearTransformation factor='2.5' offset='-1'/>")),
            (LinearTransformation{2.5, -1.0}));
  EXPECT_EQ(std::get<LinearTransformation>(*read("<ssc:LinearTransformation/>")), (LinearTransformation{1.0, 0.0}));
  EXPECT_EQ(std::get<BooleanMappingTransformation>(*read(
                "<ssc:BooleanMappingTransformation><ssc:MapEntry source='true' target='false'/>"
                "</ssc:BooleanMappingTransformation>")).entries,
            (std::vector<std::pair<bool, bool>>{{true, false}}));
  EXPECT_EQ(std::get<IntegerMappingTransformation>(*read(
                "<ssc:IntegerMappingTransformation><ssc:MapEntry source='1' target='-3'/>"
                "<ssc:MapEntry source='2' target='4'/></ssc:IntegerMappingTransformation>")).entries,
            (std::vector<std::pair<int, int>>{{1, -3}, {2, 4}}));
  EXPECT_EQ(std::get<EnumerationMappingTransformation>(*read(
                "<ssc:EnumerationMappingTransformation><ssc:MapEntry source='a b' target='c'/>"
                "</ssc:EnumerationMappingTransformation>")).entries,
            (std::vector<std::pair<std::string, std::string>>{{"a b", "c"}}));
}

TEST(CommonContentReader, MalformedDefinitionsAndTransformationsAreRefusedWithTheirLine) {
  EXPECT_NE(parseError("<ssd:Units><ssc:Unit name='m'/></ssd:Units>").find("doc.xml: line 1: unit 'm' has no ssc:BaseUnit"),
            std::string::npos);
  EXPECT_NE(parseError("<ssd:Units><ssc:Unit name='m'><ssc:BaseUnit/></ssc:Unit><ssc:Unit name='m'>"
                       "<ssc:BaseUnit/></ssc:Unit></ssd:Units>").find("unit 'm' is defined twice"),
            std::string::npos);
  EXPECT_NE(parseError("<ssd:Units><ssc:Unit name='z'><ssc:BaseUnit factor='0'/></ssc:Unit></ssd:Units>")
                .find("has factor 0"),
            std::string::npos);
  EXPECT_NE(parseError("<ssc:LinearTransformation/><ssc:LinearTransformation/>").find("more than one transformation"),
            std::string::npos);
  EXPECT_NE(parseError("<ssc:IntegerMappingTransformation><ssc:MapEntry source='1' target='2'/>"
                       "<ssc:MapEntry source='1' target='3'/></ssc:IntegerMappingTransformation>")
                .find("maps the same source value twice"),
            std::string::npos);
  EXPECT_NE(parseError("<ssc:BooleanMappingTransformation/>").find("has no ssc:MapEntry"), std::string::npos);
  EXPECT_NE(parseError("<ssc:LinearTransformation factor='two'/>").find("expected a number"), std::string::npos);
  EXPECT_NE(parseError("<ssc:SquareTransformation/>").find("which SSP 1.0 does not define"), std::string::npos);
}

}  // namespace
}  // namespace flexarm::ssp
