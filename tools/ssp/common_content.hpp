#pragma once
// The common content of the SSP 1.0 file formats (SSP 1.0 section 4, namespace ssc) as plain data:
// unit definitions (ssc:Unit with its ssc:BaseUnit), enumeration definitions (ssc:Enumeration with
// its items), and the transformation choice of connections and parameter mappings
// (ssc:LinearTransformation, ssc:BooleanMappingTransformation, ssc:IntegerMappingTransformation,
// ssc:EnumerationMappingTransformation). Units and enumerations are file-scoped (section 4.4): the
// readers attach a definition to whatever names it in the same file.
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "modelDescription/model_description.hpp"

namespace flexarm::ssp {

// SSP 1.0 section 4.4.2: "completely aligned with the specification of base units in section
// 2.2.2 of the FMI 2.0 standard": exponents of kg, m, s, A, K, mol, cd, rad and
// value_SI = factor * value + offset.
struct UnitDefinition {
  std::string name;
  md::BaseUnit base;

  bool operator==(const UnitDefinition&) const = default;
};

// SSP 1.0 section 4.4.1: an enumeration type and its items (name, value).
struct EnumerationDefinition {
  std::string name;
  std::vector<std::pair<std::string, int>> items;

  const int* valueOf(std::string_view item) const;
  const std::string* itemOf(int value) const;
  bool operator==(const EnumerationDefinition&) const = default;
};

// The ssd:Units / ssv:Units / ssb:Units and ...:Enumerations of one file.
struct FileDefinitions {
  std::vector<UnitDefinition> units;
  std::vector<EnumerationDefinition> enumerations;

  const UnitDefinition* findUnit(std::string_view name) const;
  const EnumerationDefinition* findEnumeration(std::string_view name) const;
};

// SSP 1.0 section 4.5.2, the transformation choice. "target = factor * source + offset"; the
// mappings are partial tables, values they do not list pass unchanged.
struct LinearTransformation {
  double factor = 1.0;
  double offset = 0.0;
  bool operator==(const LinearTransformation&) const = default;
};
struct BooleanMappingTransformation {
  std::vector<std::pair<bool, bool>> entries;
  bool operator==(const BooleanMappingTransformation&) const = default;
};
struct IntegerMappingTransformation {
  std::vector<std::pair<int, int>> entries;
  bool operator==(const IntegerMappingTransformation&) const = default;
};
struct EnumerationMappingTransformation {
  std::vector<std::pair<std::string, std::string>> entries;  // item names
  bool operator==(const EnumerationMappingTransformation&) const = default;
};
using Transformation = std::variant<LinearTransformation, BooleanMappingTransformation,
                                    IntegerMappingTransformation, EnumerationMappingTransformation>;

// "ssc:LinearTransformation", ... for messages.
std::string_view elementName(const Transformation& transformation);

}  // namespace flexarm::ssp
