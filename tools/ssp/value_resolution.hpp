#pragma once
// Resolves the way of a value (the stages of a flat connection or of a bound parameter,
// system_structure.hpp) against the FMUs at its two ends, once, when the system is loaded:
//
//   Units (SSP 1.0 section 5.3.2, suppressUnitConversion): a stage converts between the units
//   declared at its two ends; an end that declares none takes the unit the value has there (the
//   FMU variable's at the first and last end, the unit it arrived with at a system connector or a
//   dictionary entry). Different names need both definitions (the file's ssd:Units or ssv:Units,
//   else the FMUs' UnitDefinitions) with the same SI base-unit exponents; then
//   value_SI = factor_1 value + offset_1 and value = (value_SI - offset_2) / factor_2.
//   Unit conversion comes before the stage's transformation, which "is performed in addition to
//   any unit conversions" (section 5.3.2).
//   Transformations (section 4.5.2): LinearTransformation on Real values, Boolean- and
//   IntegerMappingTransformation on Boolean and Integer (or Enumeration) values, and
//   EnumerationMappingTransformation by item names, which the enumeration types at the two ends
//   (the file's ssd:Enumerations, else the FMUs' TypeDefinitions) turn into their values.
//   Parameter values (section 5.2.3): the same along their way, and an ssv:Enumeration value
//   becomes the value its item has in the target variable's enumeration type.
#include <optional>
#include <string>
#include <vector>

#include "modelDescription/model_description.hpp"
#include "tools/ssp/system_structure.hpp"
#include "tools/ssp/value_conversion.hpp"

namespace flexarm::ssp {

// An FMU variable at one end of a value's way.
struct VariableEnd {
  std::string name;  // "plant.torque", for messages
  ConnectorType type = ConnectorType::Real;
  std::string unit;
  std::optional<md::BaseUnit> unitDefinition;
  std::optional<EnumerationDefinition> enumeration;  // an Enumeration variable's declared type
  const md::ModelDescription* description = nullptr;  // where further unit names are looked up
};

VariableEnd variableEnd(const md::ModelDescription& description,
                        const md::ScalarVariable& variable, std::string name);

// The conversion a connection's stages make from `from` to `to`. Throws flexarm::Error
// (InvalidArgument) naming the stage: units of different SI dimensions (naming both, with their
// exponents), a unit without a definition where a conversion needs one, a transformation that does
// not fit the type of the values it carries, an enumeration item that its type does not have.
ValueConversion resolveConversion(const VariableEnd& from, const std::vector<ValueStep>& path,
                                  const VariableEnd& to);

// The value a bound parameter gives its variable, after the stages of its way: a Real, Integer,
// Boolean or String (an Enumeration item becomes its Integer value). Throws flexarm::Error
// (InvalidArgument) naming the parameter and the stage, for the problems above and a value whose
// type does not fit the variable.
ParameterData resolveParameter(const ParameterValue& parameter, const VariableEnd& to);

// "kg m2 s-2" for messages ("1" for a dimensionless unit), with a factor and offset if not 1, 0.
std::string describeBaseUnit(const md::BaseUnit& unit);

}  // namespace flexarm::ssp
