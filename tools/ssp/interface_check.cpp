#include "tools/ssp/interface_check.hpp"

#include "common/error.hpp"

namespace flexarm::ssp {
namespace {

// FMI 2.0 Enumeration variables are exchanged as fmi2Integer, so an Integer connector or value
// fits them too.
bool typesAgree(ConnectorType connector, md::VariableType variable) {
  switch (connector) {
    case ConnectorType::Real:
      return variable == md::VariableType::Real;
    case ConnectorType::Integer:
      return variable == md::VariableType::Integer || variable == md::VariableType::Enumeration;
    case ConnectorType::Boolean:
      return variable == md::VariableType::Boolean;
    case ConnectorType::String:
      return variable == md::VariableType::String;
    case ConnectorType::Enumeration:
      // An ssc:Enumeration connector or an ssv:Enumeration value: an item of the variable's
      // enumeration type, or of the value's own type for an Integer variable.
      return variable == md::VariableType::Enumeration || variable == md::VariableType::Integer;
  }
  return false;
}

// SSP 1.0 connector kinds mirror the FMI 2.0 causalities of the same names.
md::Causality causalityOf(ConnectorKind kind) {
  switch (kind) {
    case ConnectorKind::Input:
      return md::Causality::Input;
    case ConnectorKind::Output:
      return md::Causality::Output;
    case ConnectorKind::Parameter:
      return md::Causality::Parameter;
    case ConnectorKind::CalculatedParameter:
      return md::Causality::CalculatedParameter;
    case ConnectorKind::Inout:
      break;  // only on signal dictionary references, never on a component
  }
  return md::Causality::Local;
}

void checkConnectors(const Component& component, const md::ModelDescription& description,
                     const std::string& prefix, std::vector<std::string>& problems) {
  for (const Connector& connector : component.connectors) {
    const md::ScalarVariable* variable = description.findVariable(connector.name);
    if (variable == nullptr) {
      problems.push_back(prefix + "connector '" + connector.name + "' is not a variable of " +
                         component.sourceText);
      continue;
    }
    if (connector.type && !typesAgree(*connector.type, variable->type)) {
      problems.push_back(prefix + "connector '" + connector.name + "' is " +
                         std::string(toString(*connector.type)) + " but the FMU's variable is " +
                         std::string(md::toString(variable->type)));
    }
    if (causalityOf(connector.kind) != variable->causality) {
      problems.push_back(prefix + "connector '" + connector.name + "' has kind " +
                         std::string(toString(connector.kind)) +
                         " but the FMU's variable has causality " +
                         std::string(md::toString(variable->causality)));
    }
  }
}

void checkBindings(const Component& component, const md::ModelDescription& description,
                   const std::string& prefix, std::vector<std::string>& problems) {
  for (const ParameterBinding& binding : component.parameterBindings) {
    for (const ParameterValue& value : binding.values) {
      const std::string name = binding.boundName(value);
      const md::ScalarVariable* variable = description.findVariable(name);
      if (variable == nullptr) {
        problems.push_back(prefix + "parameter value '" + name + "' names no variable of " +
                           component.sourceText);
        continue;
      }
      // SSP bindings set start values: of parameters, and (as SSP tools commonly do) of inputs,
      // which a connection then overrides.
      if (variable->causality != md::Causality::Parameter && variable->causality != md::Causality::Input) {
        problems.push_back(prefix + "parameter value '" + name +
                           "' is bound to a variable with causality " +
                           std::string(md::toString(variable->causality)) +
                           "; only parameters and inputs can be bound");
      }
      if (!typesAgree(value.type(), variable->type)) {
        problems.push_back(prefix + "parameter value '" + name + "' is " +
                           std::string(toString(value.type())) + " but the FMU's variable is " +
                           std::string(md::toString(variable->type)));
      }
    }
  }
}

}  // namespace

std::vector<std::string> findInterfaceProblems(const SystemStructure& structure,
                                               const ComponentDescriptions& descriptions) {
  std::vector<std::string> problems;
  for (const Component& component : structure.components) {
    const std::string prefix = "component '" + component.name + "': ";
    const auto found = descriptions.find(component.name);
    if (found == descriptions.end() || found->second == nullptr) {
      problems.push_back(prefix + "no FMU description was loaded for it");
      continue;
    }
    checkConnectors(component, *found->second, prefix, problems);
    checkBindings(component, *found->second, prefix, problems);
  }
  return problems;
}

void checkInterfaces(const SystemStructure& structure, const ComponentDescriptions& descriptions) {
  const std::vector<std::string> problems = findInterfaceProblems(structure, descriptions);
  if (problems.empty()) {
    return;
  }
  std::string message = structure.file.empty() ? std::string() : structure.file.string() + ": ";
  message += problems.front();
  if (problems.size() > 1) {
    message += " (and " + std::to_string(problems.size() - 1) + " more problem" +
               (problems.size() > 2 ? "s" : "") + ")";
  }
  throw Error(ErrorCode::InvalidArgument, message);
}

}  // namespace flexarm::ssp
