#include "tools/ssp/system_structure.hpp"

#include <type_traits>

#include "tools/ssp/find_by_name.hpp"

namespace flexarm::ssp {
std::string_view toString(ConnectorKind kind) {
  switch (kind) {
    case ConnectorKind::Input:
      return "input";
    case ConnectorKind::Output:
      return "output";
    case ConnectorKind::Parameter:
      return "parameter";
    case ConnectorKind::CalculatedParameter:
      return "calculatedParameter";
    case ConnectorKind::Inout:
      return "inout";
  }
  return "unknown";
}

bool typesFit(ConnectorType a, ConnectorType b) {
  const auto integral = [](ConnectorType t) { return t == ConnectorType::Integer || t == ConnectorType::Enumeration; };
  return a == b || (integral(a) && integral(b));
}

std::string_view toString(ConnectorType type) {
  switch (type) {
    case ConnectorType::Real:
      return "Real";
    case ConnectorType::Integer:
      return "Integer";
    case ConnectorType::Boolean:
      return "Boolean";
    case ConnectorType::String:
      return "String";
    case ConnectorType::Enumeration:
      return "Enumeration";
  }
  return "unknown";
}

// ParameterValue::type relies on the variant's alternatives being in the order of ConnectorType.
static_assert(std::is_same_v<std::variant_alternative_t<0, ParameterData>, double>);
static_assert(std::is_same_v<std::variant_alternative_t<1, ParameterData>, int>);
static_assert(std::is_same_v<std::variant_alternative_t<2, ParameterData>, bool>);
static_assert(std::is_same_v<std::variant_alternative_t<3, ParameterData>, std::string>);
static_assert(std::is_same_v<std::variant_alternative_t<4, ParameterData>, EnumerationItemValue>);
static_assert(static_cast<int>(ConnectorType::Real) == 0 &&
              static_cast<int>(ConnectorType::Integer) == 1 &&
              static_cast<int>(ConnectorType::Boolean) == 2 &&
              static_cast<int>(ConnectorType::String) == 3 &&
              static_cast<int>(ConnectorType::Enumeration) == 4);

ConnectorType ParameterValue::type() const { return static_cast<ConnectorType>(value.index()); }

DeclaredType declaredType(const Connector& connector) {
  return {connector.type, connector.unit, connector.unitDefinition,
          connector.enumerationDefinition
              ? connector.enumerationDefinition
              : (connector.enumeration.empty()
                     ? std::nullopt
                     : std::optional<EnumerationDefinition>(EnumerationDefinition{connector.enumeration, {}}))};
}

const Connector* Component::findConnector(std::string_view connectorName) const {
  return findByName(connectors, connectorName);
}

std::string toString(const ConnectionEnd& end) {
  return end.isSystem() ? end.connector : end.element + "." + end.connector;
}

std::string toString(const Connection& connection) {
  return toString(connection.start) + " -> " + toString(connection.end);
}

const Component* SystemStructure::findComponent(std::string_view componentName) const {
  return findByName(components, componentName);
}

const Connector* SystemStructure::findSystemConnector(std::string_view connectorName) const {
  return findByName(systemConnectors, connectorName);
}

const Connector* SystemStructure::findConnector(const ConnectionEnd& end) const {
  if (end.isSystem()) {
    return findSystemConnector(end.connector);
  }
  const Component* component = findComponent(end.element);
  return component != nullptr ? component->findConnector(end.connector) : nullptr;
}

}  // namespace flexarm::ssp
