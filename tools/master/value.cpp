#include "tools/master/value.hpp"

#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <type_traits>

#include "common/error.hpp"
#include "tools/ssp/value_resolution.hpp"
#include "common/number_text.hpp"

namespace flexarm::master {
namespace {

[[noreturn]] void notA(std::string_view text, const char* what) {
  throw Error(ErrorCode::InvalidArgument, "'" + std::string(text) + "' is not " + what);
}

double parseReal(std::string_view text) {
  // strtod needs a terminated string; it accepts what a user types (1e-3, .5, -2, 0x1p-3).
  const std::string copy(text);
  if (copy.empty() || std::isspace(static_cast<unsigned char>(copy.front())) != 0) {
    notA(text, "a finite number");
  }
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(copy.c_str(), &end);
  if (end != copy.c_str() + copy.size() || !std::isfinite(value) || errno == ERANGE) {
    notA(text, "a finite number");
  }
  return value;
}

int parseInteger(std::string_view text) {
  std::string_view view = text;
  if (!view.empty() && view.front() == '+') {
    view.remove_prefix(1);
  }
  int value = 0;
  const auto [end, error] = std::from_chars(view.data(), view.data() + view.size(), value);
  if (view.empty() || error != std::errc() || end != view.data() + view.size()) {
    notA(text, "a 32-bit integer");
  }
  return value;
}

bool parseBoolean(std::string_view text) {
  if (text == "true" || text == "1") {
    return true;
  }
  if (text == "false" || text == "0") {
    return false;
  }
  notA(text, "a Boolean (true, false, 1 or 0)");
}

}  // namespace

Value zeroValue(md::VariableType type) {
  switch (type) {
    case md::VariableType::Real:
      return 0.0;
    case md::VariableType::Integer:
    case md::VariableType::Enumeration:
      return 0;
    case md::VariableType::Boolean:
      return false;
    case md::VariableType::String:
      return std::string();
  }
  return 0.0;
}

bool holdsType(const Value& value, md::VariableType type) {
  return value.index() == zeroValue(type).index();
}

Value parameterValue(const ssp::ParameterValue& parameter, const md::ScalarVariable& variable) {
  if (std::holds_alternative<ssp::EnumerationItemValue>(parameter.value)) {
    throw Error(ErrorCode::InvalidArgument,
                "parameter value '" + parameter.name + "' is the enumeration item '" +
                    std::get<ssp::EnumerationItemValue>(parameter.value).item +
                    "', which only its variable's enumeration type turns into a value");
  }
  Value value = std::visit(
      [](const auto& data) -> Value {
        if constexpr (std::is_same_v<std::decay_t<decltype(data)>, ssp::EnumerationItemValue>) {
          return 0;  // refused above
        } else {
          return data;
        }
      },
      parameter.value);
  if (!holdsType(value, variable.type)) {
    throw Error(ErrorCode::InvalidArgument, "parameter value '" + parameter.name +
                                                "' does not fit the FMU's variable type " +
                                                std::string(md::toString(variable.type)));
  }
  return value;
}

Value resolvedParameterValue(const ssp::ParameterValue& parameter,
                             const md::ModelDescription& description,
                             const md::ScalarVariable& variable, const std::string& qualifiedName) {
  ssp::ParameterValue resolved = parameter;
  resolved.value = ssp::resolveParameter(parameter, ssp::variableEnd(description, variable, qualifiedName));
  return parameterValue(resolved, variable);
}

Value parseValue(md::VariableType type, std::string_view text) {
  switch (type) {
    case md::VariableType::Real:
      return parseReal(text);
    case md::VariableType::Integer:
    case md::VariableType::Enumeration:
      return parseInteger(text);
    case md::VariableType::Boolean:
      return parseBoolean(text);
    case md::VariableType::String:
      return std::string(text);
  }
  return 0.0;
}

Value startValue(const md::ScalarVariable& variable) {
  if (!variable.start) {
    return zeroValue(variable.type);
  }
  try {
    return parseValue(variable.type, *variable.start);
  } catch (const Error&) {
    // A description whose start value does not parse (the parser keeps the lexical form): the
    // master only uses it as a first guess, so fall back to zero rather than refuse the FMU.
    return zeroValue(variable.type);
  }
}

Value readValue(importer::FmuInstance& instance, const md::ScalarVariable& variable) {
  const std::uint32_t reference = variable.valueReference;
  switch (variable.type) {
    case md::VariableType::Real:
      return instance.getReal(reference);
    case md::VariableType::Integer:
    case md::VariableType::Enumeration:
      return instance.getInteger(reference);
    case md::VariableType::Boolean:
      return instance.getBoolean(reference);
    case md::VariableType::String:
      return instance.getString(reference);
  }
  return 0.0;
}

void writeValue(importer::FmuInstance& instance, const md::ScalarVariable& variable, const Value& value) {
  if (!holdsType(value, variable.type)) {
    throw Error(ErrorCode::InvalidArgument, "value " + describeValue(value) +
                                                " does not fit variable '" + variable.name +
                                                "' of type " +
                                                std::string(md::toString(variable.type)));
  }
  const std::uint32_t reference = variable.valueReference;
  std::visit(
      [&](const auto& held) {
        using T = std::decay_t<decltype(held)>;
        if constexpr (std::is_same_v<T, double>) {
          instance.setReal(reference, held);
        } else if constexpr (std::is_same_v<T, int>) {
          instance.setInteger(reference, held);
        } else if constexpr (std::is_same_v<T, bool>) {
          instance.setBoolean(reference, held);
        } else {
          instance.setString(reference, held);
        }
      },
      value);
}

std::string formatValue(const Value& value) {
  return std::visit(
      [](const auto& held) -> std::string {
        using T = std::decay_t<decltype(held)>;
        if constexpr (std::is_same_v<T, double>) {
          return shortestNumber(held);  // reads back to the same double
        } else if constexpr (std::is_same_v<T, int>) {
          return std::to_string(held);
        } else if constexpr (std::is_same_v<T, bool>) {
          return held ? "1" : "0";
        } else {
          return held;
        }
      },
      value);
}

std::string describeValue(const Value& value) {
  if (const auto* flag = std::get_if<bool>(&value)) {
    return *flag ? "true" : "false";
  }
  if (const auto* text = std::get_if<std::string>(&value)) {
    return "'" + *text + "'";
  }
  if (const auto* real = std::get_if<double>(&value)) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.10g", *real);
    return buffer;
  }
  return formatValue(value);
}

}  // namespace flexarm::master
