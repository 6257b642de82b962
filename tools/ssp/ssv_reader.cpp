#include "tools/ssp/ssv_reader.hpp"

#include "common/error.hpp"
#include "tools/ssp/common_content_reader.hpp"

namespace flexarm::ssp {
namespace {

ParameterValue readParameter(const xmlNode* node, const ElementReader& reader,
                             const FileDefinitions& definitions) {
  ParameterValue parameter;
  parameter.name = reader.required(node, "name");
  const xmlNode* valueNode = nullptr;
  for (const xmlNode* child = node->children; child != nullptr; child = child->next) {
    if (xml::inNamespace(child, kSsvNamespace) && xml::localName(child) != "Annotations") {
      if (valueNode != nullptr) {
        reader.fail(child, "parameter '" + parameter.name + "' has more than one value");
      }
      valueNode = child;
    }
  }
  if (valueNode == nullptr) {
    reader.fail(node, "parameter '" + parameter.name +
                          "' has no value (ssv:Real, ssv:Integer, ssv:Boolean, ssv:String or "
                          "ssv:Enumeration)");
  }
  const std::string typeName = xml::localName(valueNode);
  if (typeName == "Real") {
    parameter.value = reader.toDouble(valueNode, "value", reader.required(valueNode, "value"));
    parameter.unit = xml::attribute(valueNode, "unit").value_or("");
    if (const UnitDefinition* unit = definitions.findUnit(parameter.unit)) {
      parameter.unitDefinition = unit->base;
    }
  } else if (typeName == "Integer") {
    parameter.value = reader.toInt(valueNode, "value", reader.required(valueNode, "value"));
  } else if (typeName == "Boolean") {
    parameter.value = reader.toBool(valueNode, "value", reader.required(valueNode, "value"));
  } else if (typeName == "String") {
    parameter.value = reader.required(valueNode, "value");
  } else if (typeName == "Enumeration") {
    EnumerationItemValue item{reader.required(valueNode, "value"),
                              xml::attribute(valueNode, "name").value_or("")};
    if (const EnumerationDefinition* type = definitions.findEnumeration(item.type)) {
      if (type->valueOf(item.item) == nullptr) {
        reader.fail(valueNode, "parameter '" + parameter.name + "' has the value '" + item.item +
                                   "', which is not an item of enumeration '" + item.type + "'");
      }
      parameter.enumerationDefinition = *type;
    }
    parameter.value = std::move(item);
  } else if (typeName == "Binary") {
    reader.unsupported(valueNode, "parameter '" + parameter.name +
                                      "' has an ssv:Binary value; supported are Real, Integer, "
                                      "Boolean, String and Enumeration");
  } else {
    reader.fail(valueNode, "parameter '" + parameter.name +
                               "' has an unknown value element ssv:" + typeName);
  }
  return parameter;
}

ParameterSet readDocument(const xmlDoc* document, const std::filesystem::path& ssvFile) {
  const xmlNode* root = xmlDocGetRootElement(document);
  const ElementReader reader(ssvFile);
  if (root == nullptr) {
    throw Error(ErrorCode::Parse, ssvFile.string() + ": has no root element");
  }
  if (!xml::isElement(root, kSsvNamespace, "ParameterSet")) {
    reader.fail(root, "the root element is " + xml::displayName(root) + " " +
                          xml::namespaceDescription(root) +
                          "; expected ParameterSet in namespace '" + kSsvNamespace + "'");
  }
  return readParameterSet(root, reader);
}

}  // namespace

ParameterSet readParameterSet(const xmlNode* set, const ElementReader& reader) {
  ParameterSet result;
  result.name = xml::attribute(set, "name").value_or("");
  const FileDefinitions definitions = readFileDefinitions(set, kSsvNamespace, reader);
  for (const xmlNode* parameters = set->children; parameters != nullptr;
       parameters = parameters->next) {
    if (!xml::isElement(parameters, kSsvNamespace, "Parameters")) {
      continue;
    }
    for (const xmlNode* parameter = parameters->children; parameter != nullptr;
         parameter = parameter->next) {
      if (xml::isElement(parameter, kSsvNamespace, "Parameter")) {
        result.values.push_back(readParameter(parameter, reader, definitions));
      }
    }
  }
  return result;
}

ParameterSet readParameterSetFile(const std::filesystem::path& ssvFile,
                                  const xml::Limits& limits) {
  const xml::Document document = xml::readFile(ssvFile, limits);
  return readDocument(document.get(), ssvFile);
}

ParameterSet parseParameterSet(const std::string& text, const std::filesystem::path& ssvFile,
                               const xml::Limits& limits) {
  const xml::Document document = xml::parse(text, ssvFile.string(), limits);
  return readDocument(document.get(), ssvFile);
}

}  // namespace flexarm::ssp
