#include "tools/ssp/common_content.hpp"

#include "tools/ssp/find_by_name.hpp"

namespace flexarm::ssp {

const int* EnumerationDefinition::valueOf(std::string_view item) const {
  for (const auto& [itemName, value] : items) {
    if (itemName == item) {
      return &value;
    }
  }
  return nullptr;
}

const std::string* EnumerationDefinition::itemOf(int value) const {
  for (const auto& [itemName, itemValue] : items) {
    if (itemValue == value) {
      return &itemName;
    }
  }
  return nullptr;
}

const UnitDefinition* FileDefinitions::findUnit(std::string_view name) const {
  return findByName(units, name);
}

const EnumerationDefinition* FileDefinitions::findEnumeration(std::string_view name) const {
  return findByName(enumerations, name);
}

std::string_view elementName(const Transformation& transformation) {
  switch (transformation.index()) {
    case 0:
      return "ssc:LinearTransformation";
    case 1:
      return "ssc:BooleanMappingTransformation";
    case 2:
      return "ssc:IntegerMappingTransformation";
    default:
      return "ssc:EnumerationMappingTransformation";
  }
}

}  // namespace flexarm::ssp
