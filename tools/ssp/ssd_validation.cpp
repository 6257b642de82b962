#include "tools/ssp/ssd_validation.hpp"

#include <map>
#include <set>
#include <utility>

#include "common/error.hpp"

namespace flexarm::ssp {
namespace {

// SSP 1.0 connections carry values from a source to a sink. A component's outputs and
// calculated parameters are sources, its inputs and parameters sinks; the system's own
// connectors are seen from inside, so there its inputs and parameters are the sources.
bool canStart(const ConnectionEnd& end, ConnectorKind kind) {
  const bool producesValue =
      kind == ConnectorKind::Output || kind == ConnectorKind::CalculatedParameter;
  return end.isSystem() ? !producesValue : producesValue;
}

bool canEnd(const ConnectionEnd& end, ConnectorKind kind) { return !canStart(end, kind); }

std::string describeOwner(const ConnectionEnd& end) {
  return end.isSystem() ? std::string("the system") : "component '" + end.element + "'";
}

class ProblemList {
 public:
  explicit ProblemList(const SystemStructure& structure)
      : prefix_("system '" + structure.systemName + "': ") {}

  void add(const std::string& problem) { problems_.push_back(prefix_ + problem); }
  std::vector<std::string> take() { return std::move(problems_); }

 private:
  std::string prefix_;
  std::vector<std::string> problems_;
};

void checkUniqueConnectorNames(const std::vector<Connector>& connectors, const std::string& owner,
                               ProblemList& problems) {
  std::set<std::string> seen;
  for (const Connector& connector : connectors) {
    if (!seen.insert(connector.name).second) {
      problems.add(owner + " declares connector '" + connector.name + "' twice");
    }
  }
}

void checkUniqueParameterNames(const std::vector<ParameterBinding>& bindings,
                               const std::string& owner, ProblemList& problems) {
  for (const ParameterBinding& binding : bindings) {
    std::set<std::string> seen;
    for (const ParameterValue& value : binding.values) {
      if (!seen.insert(value.name).second) {
        problems.add(owner + " sets parameter '" + value.name + "' twice in parameter set '" +
                     binding.parameterSetName + "'");
      }
    }
  }
}

void checkComponents(const SystemStructure& structure, ProblemList& problems) {
  std::set<std::string> names;
  for (const Component& component : structure.components) {
    if (component.name.empty()) {
      problems.add("a component has an empty name");
    } else if (!names.insert(component.name).second) {
      problems.add("component name '" + component.name + "' is used twice");
    }
  }
  checkUniqueConnectorNames(structure.systemConnectors, "the system", problems);
  for (const Component& component : structure.components) {
    const std::string owner = "component '" + component.name + "'";
    checkUniqueConnectorNames(component.connectors, owner, problems);
    checkUniqueParameterNames(component.parameterBindings, owner, problems);
  }
}

// The connector an end names; reports and returns nullptr when it does not exist.
const Connector* resolveEnd(const SystemStructure& structure, const Connection& connection,
                            const ConnectionEnd& end, ProblemList& problems) {
  if (!end.isSystem() && structure.findComponent(end.element) == nullptr) {
    problems.add("connection '" + toString(connection) + "' names unknown component '" +
                 end.element + "'");
    return nullptr;
  }
  const Connector* connector = structure.findConnector(end);
  if (connector == nullptr) {
    problems.add("connection '" + toString(connection) + "': " + describeOwner(end) +
                 " has no connector '" + end.connector + "'");
  }
  return connector;
}

void checkConnections(const SystemStructure& structure, ProblemList& problems) {
  // Sink -> the first connection feeding it, to report an input that is fed twice.
  std::map<std::pair<std::string, std::string>, std::string> feeders;
  for (const Connection& connection : structure.connections) {
    const Connector* start = resolveEnd(structure, connection, connection.start, problems);
    const Connector* end = resolveEnd(structure, connection, connection.end, problems);
    if (start != nullptr && !canStart(connection.start, start->kind)) {
      problems.add("connection '" + toString(connection) + "' starts at " +
                   std::string(toString(start->kind)) + " '" + toString(connection.start) +
                   "'; a connection starts at an output or calculatedParameter of a component, "
                   "or at an input or parameter of the system");
    }
    if (end != nullptr && !canEnd(connection.end, end->kind)) {
      problems.add("connection '" + toString(connection) + "' ends at " +
                   std::string(toString(end->kind)) + " '" + toString(connection.end) +
                   "'; a connection ends at an input or parameter of a component, or at an "
                   "output of the system");
    }
    if (start != nullptr && end != nullptr && start->type && end->type &&
        !typesFit(*start->type, *end->type)) {
      problems.add("connection '" + toString(connection) + "' connects " +
                   std::string(toString(*start->type)) + " to " +
                   std::string(toString(*end->type)));
    }
    const auto sink = std::make_pair(connection.end.element, connection.end.connector);
    const auto [previous, inserted] = feeders.emplace(sink, toString(connection));
    if (!inserted) {
      problems.add("'" + toString(connection.end) + "' is connected twice ('" + previous->second +
                   "' and '" + toString(connection) + "'); an input takes its value from one "
                   "connection");
    }
  }
}

}  // namespace

std::vector<std::string> findStructuralProblems(const SystemStructure& structure) {
  ProblemList problems(structure);
  checkComponents(structure, problems);
  checkConnections(structure, problems);
  return problems.take();
}

void validateStructure(const SystemStructure& structure) {
  const std::vector<std::string> problems = findStructuralProblems(structure);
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
