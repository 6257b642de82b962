#include "tools/master/cli_arguments.hpp"

#include "tools/master/value.hpp"

namespace flexarm::master::cli_detail {

Option splitOption(const std::string& argument) {
  const std::size_t equals = argument.find('=');
  if (argument.rfind("--", 0) == 0 && equals != std::string::npos) {
    return {argument.substr(0, equals), argument.substr(equals + 1)};
  }
  return {argument, std::nullopt};
}

double number(const std::string& option, const std::string& text) {
  try {
    return std::get<double>(parseValue(md::VariableType::Real, text));
  } catch (const Error& error) {
    usageError(option + ": " + error.what());
  }
}

double positiveNumber(const std::string& option, const std::string& text) {
  const double value = number(option, text);
  if (!(value > 0.0)) {
    usageError(option + ": '" + text + "' must be positive");
  }
  return value;
}

double fraction(const std::string& option, const std::string& text) {
  const double value = number(option, text);
  if (!(value > 0.0 && value <= 1.0)) {
    usageError(option + ": '" + text + "' must be a fraction in (0, 1]");
  }
  return value;
}

}  // namespace flexarm::master::cli_detail
