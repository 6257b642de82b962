#pragma once
// One variable value as the master moves it between FMUs (FMI 2.0 section 2.1.7): Real, Integer
// (also Enumeration), Boolean or String, read and written through the importer's typed calls by
// the variable's declared type. Also the strict text forms used by --set and the CSV writer.
#include <string>
#include <string_view>
#include <variant>

#include "modelDescription/model_description.hpp"
#include "tools/importer/fmu_instance.hpp"
#include "tools/ssp/system_structure.hpp"

namespace flexarm::master {

using Value = std::variant<double, int, bool, std::string>;

// The Value alternative that holds a variable of this type (Enumeration travels as int).
Value zeroValue(md::VariableType type);

// True when `value` holds the alternative of `type`.
bool holdsType(const Value& value, md::VariableType type);

// Parses text for a variable of `type`: Real a finite number (strtod syntax, nothing after it),
// Integer and Enumeration a 32-bit integer, Boolean true/false/1/0, String the text itself.
// Throws flexarm::Error(InvalidArgument) "'<text>' is not a <what>" otherwise.
Value parseValue(md::VariableType type, std::string_view text);

// The value of an SSP parameter (of an .ssd binding or an .ssv file) for `variable`, taken as it
// is: the set's types match the master's one to one (an Integer value also fits an Enumeration
// variable). Throws flexarm::Error(InvalidArgument) "parameter value '<name>' does not fit ..."
// otherwise, and for an ssv:Enumeration item (resolvedParameterValue knows its type).
Value parameterValue(const ssp::ParameterValue& parameter, const md::ScalarVariable& variable);

// The same after the parameter's way to the variable (tools/ssp/value_resolution.hpp): its unit
// converted to the variable's, its mapping and connection transformations applied, an enumeration
// item turned into its value in the variable's type. `qualifiedName` ("plant.torque") is for
// messages.
Value resolvedParameterValue(const ssp::ParameterValue& parameter,
                             const md::ModelDescription& description,
                             const md::ScalarVariable& variable, const std::string& qualifiedName);

// The value's start attribute of the description (its XML lexical form), or zeroValue when the
// variable has none.
Value startValue(const md::ScalarVariable& variable);

// fmi2GetXXX / fmi2SetXXX of one variable by its type and value reference.
Value readValue(importer::FmuInstance& instance, const md::ScalarVariable& variable);
void writeValue(importer::FmuInstance& instance, const md::ScalarVariable& variable, const Value& value);

// CSV text: Real in the shortest form that reads back exactly, Integer in decimal, Boolean 1 or 0, String as is (the CSV
// writer quotes it).
std::string formatValue(const Value& value);

// For messages: "1.5", "3", "true", "'text'".
std::string describeValue(const Value& value);

}  // namespace flexarm::master
