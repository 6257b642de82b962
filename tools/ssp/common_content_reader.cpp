#include "tools/ssp/common_content_reader.hpp"

#include "tools/ssp/hardened_xml.hpp"

namespace flexarm::ssp {
namespace {

int optionalInt(const xmlNode* node, const char* name, const ElementReader& reader) {
  const auto text = xml::attribute(node, name);
  return text ? reader.toInt(node, name, *text) : 0;
}

UnitDefinition readUnit(const xmlNode* node, const ElementReader& reader) {
  UnitDefinition unit;
  unit.name = reader.required(node, "name");
  const xmlNode* base = nullptr;
  for (const xmlNode* child = node->children; child != nullptr; child = child->next) {
    if (xml::isElement(child, kSscNamespace, "BaseUnit")) {
      base = child;
    }
  }
  if (base == nullptr) {
    reader.fail(node, "unit '" + unit.name + "' has no ssc:BaseUnit");
  }
  unit.base.kg = optionalInt(base, "kg", reader);
  unit.base.m = optionalInt(base, "m", reader);
  unit.base.s = optionalInt(base, "s", reader);
  unit.base.A = optionalInt(base, "A", reader);
  unit.base.K = optionalInt(base, "K", reader);
  unit.base.mol = optionalInt(base, "mol", reader);
  unit.base.cd = optionalInt(base, "cd", reader);
  unit.base.rad = optionalInt(base, "rad", reader);
  unit.base.factor = reader.optionalDouble(base, "factor").value_or(1.0);
  unit.base.offset = reader.optionalDouble(base, "offset").value_or(0.0);
  if (!(unit.base.factor != 0.0)) {
    reader.fail(base, "unit '" + unit.name + "' has factor 0; a unit's factor must not be zero");
  }
  return unit;
}

EnumerationDefinition readEnumeration(const xmlNode* node, const ElementReader& reader) {
  EnumerationDefinition enumeration;
  enumeration.name = reader.required(node, "name");
  for (const xmlNode* child = node->children; child != nullptr; child = child->next) {
    if (xml::isElement(child, kSscNamespace, "Item")) {
      std::string item = reader.required(child, "name");
      if (enumeration.valueOf(item) != nullptr) {
        reader.fail(child, "enumeration '" + enumeration.name + "' has item '" + item + "' twice");
      }
      const int value = reader.toInt(child, "value", reader.required(child, "value"));
      enumeration.items.emplace_back(std::move(item), value);
    }
  }
  if (enumeration.items.empty()) {
    reader.fail(node, "enumeration '" + enumeration.name + "' has no ssc:Item");
  }
  return enumeration;
}

template <typename Entry, typename ReadValue>
std::vector<std::pair<Entry, Entry>> readMapEntries(const xmlNode* node,
                                                     const std::string& ownerText,
                                                     const ElementReader& reader,
                                                     ReadValue readValue) {
  std::vector<std::pair<Entry, Entry>> entries;
  for (const xmlNode* child = node->children; child != nullptr; child = child->next) {
    if (!xml::isElement(child, kSscNamespace, "MapEntry")) {
      continue;
    }
    Entry source = readValue(child, "source", reader.required(child, "source"));
    Entry target = readValue(child, "target", reader.required(child, "target"));
    for (const auto& [known, ignored] : entries) {
      if (known == source) {
        reader.fail(child, ownerText + ": " + xml::displayName(node) +
                               " maps the same source value twice; SSP 1.0 section 4.5.2 asks "
                               "for unambiguous entries");
      }
    }
    entries.emplace_back(std::move(source), std::move(target));
  }
  if (entries.empty()) {
    reader.fail(node, ownerText + ": " + xml::displayName(node) + " has no ssc:MapEntry");
  }
  return entries;
}

}  // namespace

FileDefinitions readFileDefinitions(const xmlNode* topElement, std::string_view fileNamespace,
                                    const ElementReader& reader) {
  FileDefinitions definitions;
  for (const xmlNode* child = topElement->children; child != nullptr; child = child->next) {
    if (xml::isElement(child, fileNamespace, "Units")) {
      for (const xmlNode* unit = child->children; unit != nullptr; unit = unit->next) {
        if (xml::isElement(unit, kSscNamespace, "Unit")) {
          UnitDefinition read = readUnit(unit, reader);
          if (definitions.findUnit(read.name) != nullptr) {
            reader.fail(unit, "unit '" + read.name + "' is defined twice");
          }
          definitions.units.push_back(std::move(read));
        }
      }
    } else if (xml::isElement(child, fileNamespace, "Enumerations")) {
      for (const xmlNode* type = child->children; type != nullptr; type = type->next) {
        if (xml::isElement(type, kSscNamespace, "Enumeration")) {
          EnumerationDefinition read = readEnumeration(type, reader);
          if (definitions.findEnumeration(read.name) != nullptr) {
            reader.fail(type, "enumeration '" + read.name + "' is defined twice");
          }
          definitions.enumerations.push_back(std::move(read));
        }
      }
    }
  }
  return definitions;
}

void readTypeChoice(const xmlNode* owner, const std::string& ownerText, Connector& declared,
                    const FileDefinitions& definitions, const ElementReader& reader) {
  for (const xmlNode* child = owner->children; child != nullptr; child = child->next) {
    if (!xml::inNamespace(child, kSscNamespace)) {
      continue;
    }
    const std::string typeName = xml::localName(child);
    if (typeName == "Real") {
      declared.type = ConnectorType::Real;
      declared.unit = xml::attribute(child, "unit").value_or("");
      if (const UnitDefinition* unit = definitions.findUnit(declared.unit)) {
        declared.unitDefinition = unit->base;
      }
    } else if (typeName == "Integer") {
      declared.type = ConnectorType::Integer;
    } else if (typeName == "Boolean") {
      declared.type = ConnectorType::Boolean;
    } else if (typeName == "String") {
      declared.type = ConnectorType::String;
    } else if (typeName == "Enumeration") {
      declared.type = ConnectorType::Enumeration;
      declared.enumeration = reader.required(child, "name");
      if (const EnumerationDefinition* type = definitions.findEnumeration(declared.enumeration)) {
        declared.enumerationDefinition = *type;
      }
    } else if (typeName == "Binary") {
      reader.unsupported(child, ownerText + " has type ssc:Binary; supported are Real, Integer, "
                                            "Boolean, String and Enumeration");
    }
  }
}

std::optional<Transformation> readTransformation(const xmlNode* owner, const std::string& ownerText,
                                                 const ElementReader& reader) {
  std::optional<Transformation> result;
  const auto intValue = [&](const xmlNode* node, const char* name, const std::string& text) {
    return reader.toInt(node, name, text);
  };
  const auto boolValue = [&](const xmlNode* node, const char* name, const std::string& text) {
    return reader.toBool(node, name, text);
  };
  const auto textValue = [](const xmlNode*, const char*, const std::string& text) { return text; };
  for (const xmlNode* child = owner->children; child != nullptr; child = child->next) {
    if (!xml::inNamespace(child, kSscNamespace) || !xml::localName(child).ends_with("Transformation")) {
      continue;
    }
    if (result) {
      reader.fail(child, ownerText + " has more than one transformation; SSP 1.0 section 4.5.2 "
                                     "allows one");
    }
    const std::string kind = xml::localName(child);
    if (kind == "LinearTransformation") {
      result = LinearTransformation{reader.optionalDouble(child, "factor").value_or(1.0),
                                    reader.optionalDouble(child, "offset").value_or(0.0)};
    } else if (kind == "BooleanMappingTransformation") {
      result = BooleanMappingTransformation{readMapEntries<bool>(child, ownerText, reader, boolValue)};
    } else if (kind == "IntegerMappingTransformation") {
      result = IntegerMappingTransformation{readMapEntries<int>(child, ownerText, reader, intValue)};
    } else if (kind == "EnumerationMappingTransformation") {
      result = EnumerationMappingTransformation{
          readMapEntries<std::string>(child, ownerText, reader, textValue)};
    } else {
      reader.fail(child, ownerText + " has " + xml::displayName(child) +
                             ", which SSP 1.0 does not define; the transformations are "
                             "LinearTransformation, BooleanMappingTransformation, "
                             "IntegerMappingTransformation and EnumerationMappingTransformation");
    }
  }
  return result;
}

}  // namespace flexarm::ssp
