#include "tools/master/assignment.hpp"

#include <string>

#include "common/error.hpp"

namespace flexarm::master {
namespace {

// The variable `name` ("component.variable") when it may be set; throws
// flexarm::Error(InvalidArgument) saying why not, without a prefix (the callers add theirs).
VariableRef settableTarget(const LoadedSystem& system, std::string_view name) {
  const VariableRef target = system.resolve(name);
  const md::ScalarVariable& variable = system.variable(target);
  const std::string qualified = system.nameOf(target);
  const bool parameter = variable.causality == md::Causality::Parameter &&
                         variable.variability != md::Variability::Constant;
  const bool input = variable.causality == md::Causality::Input;
  if (!parameter && !input) {
    throw Error(ErrorCode::InvalidArgument,
                "'" + qualified + "' is " +
                    (variable.variability == md::Variability::Constant
                         ? std::string("a constant")
                         : "a variable of causality " +
                               std::string(md::toString(variable.causality))) +
                    "; only parameters and unconnected inputs can be set");
  }
  if (input) {
    if (const Link* link = system.linkInto(target)) {
      throw Error(ErrorCode::InvalidArgument,
                  "input '" + qualified + "' is fed by '" + system.nameOf(link->source) +
                      "'; only unconnected inputs can be set");
    }
  }
  return target;
}

}  // namespace

Assignment parseAssignment(const LoadedSystem& system, std::string_view text) {
  const std::string prefix = "--set '" + std::string(text) + "': ";
  const std::size_t equals = text.find('=');
  if (equals == std::string_view::npos) {
    throw Error(ErrorCode::InvalidArgument, prefix + "expected component.variable=value");
  }
  Assignment assignment;
  try {
    assignment.target = settableTarget(system, text.substr(0, equals));
  } catch (const Error& error) {
    throw Error(ErrorCode::InvalidArgument, prefix + error.what());
  }
  const md::ScalarVariable& variable = system.variable(assignment.target);
  try {
    assignment.value = parseValue(variable.type, text.substr(equals + 1));
  } catch (const Error& error) {
    throw Error(ErrorCode::InvalidArgument, prefix + error.what() + " (" +
                                                system.nameOf(assignment.target) + " is " +
                                                std::string(md::toString(variable.type)) + ")");
  }
  return assignment;
}

Assignment parameterAssignment(const LoadedSystem& system, const ssp::ParameterValue& parameter,
                               const std::filesystem::path& ssvFile) {
  try {
    Assignment assignment;
    assignment.target = settableTarget(system, parameter.name);
    assignment.value = resolvedParameterValue(
        parameter, system.components[assignment.target.component].description(),
        system.variable(assignment.target), system.nameOf(assignment.target));
    return assignment;
  } catch (const Error& error) {
    throw Error(ErrorCode::InvalidArgument, ssvFile.string() + ": parameter '" + parameter.name +
                                                "': " + error.what() +
                                                " (a --parameters file names component.variable)");
  }
}

}  // namespace flexarm::master
