#include "tools/ssp/flatten.hpp"

#include <algorithm>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "tools/ssp/parameter_mapping.hpp"

namespace flexarm::ssp {

std::string Location::text() const { return file.string() + ": line " + std::to_string(line); }

const DictionaryEntry* SignalDictionary::findEntry(std::string_view entryName) const {
  for (const DictionaryEntry& entry : entries) {
    if (entry.name == entryName) {
      return &entry;
    }
  }
  return nullptr;
}

namespace {

[[noreturn]] void fail(const Location& location, const std::string& what) {
  throw Error(ErrorCode::InvalidArgument, location.text() + ": " + what);
}

const Connector* findConnector(const std::vector<Connector>& connectors, std::string_view name) {
  for (const Connector& connector : connectors) {
    if (connector.name == name) {
      return &connector;
    }
  }
  return nullptr;
}

// Which way a value passes an end of a connection (SSP 1.0 section 5.3.2).
enum class Side { Gives, Takes, Either };

// One connector in the flat graph of connections: a component's, a system's (seen from inside
// and outside alike), or an entry of a signal dictionary (shared by every reference to it).
struct Node {
  enum class Kind { Component, System, Dictionary } kind = Kind::Component;
  std::string component;  // Kind::Component: the component's path
  std::string connector;  // the connector's (or entry's) name
  std::string display;    // "sub.a.y", "sub.u", "u" (root), "signal dictionary 'bus' entry 'v'"
  bool root = false;      // a connector of the root system
  ConnectorKind connectorKind = ConnectorKind::Input;
  std::optional<std::size_t> incoming;  // the edge that feeds it
  std::vector<std::size_t> outgoing;
  std::string fedBy;                    // the connection that feeds it, for messages
};

struct Edge {
  std::size_t from = 0;
  std::size_t to = 0;
  ValueStep step;
};

// One end of a connection resolved in its system.
struct ResolvedEnd {
  std::size_t node = 0;
  Side side = Side::Gives;
  DeclaredType declared;
  std::string kindText;  // "output 'a.y'", for messages
};

class Flattener {
 public:
  explicit Flattener(const SystemTree& tree) : tree_(tree) {}

  SystemStructure run() {
    result_.file = tree_.file;
    result_.name = tree_.name;
    result_.version = tree_.version;
    result_.systemName = tree_.root.name;
    result_.systemConnectors = tree_.root.connectors;
    result_.defaultExperiment = tree_.defaultExperiment;
    result_.sources = tree_.sources;
    std::vector<const SystemNode*> ancestors;
    collect(tree_.root, "", ancestors);
    connectAll();
    bindAll(tree_.root, "");
    return std::move(result_);
  }

 private:
  // ---- components, connectors and connections ----

  static std::string owner(const SystemNode& system, const std::string& path) {
    return "system '" + (path.empty() ? system.name : path.substr(0, path.size() - 1)) + "'";
  }

  std::size_t nodeFor(const std::string& key, Node node) {
    const auto [found, inserted] = nodeIndex_.emplace(key, nodes_.size());
    if (inserted) {
      nodes_.push_back(std::move(node));
    }
    return found->second;
  }

  static std::string systemKey(const std::string& path, const std::string& connector) {
    return "S\n" + path + "\n" + connector;
  }
  static std::string componentKey(const std::string& component, const std::string& connector) {
    return "C\n" + component + "\n" + connector;
  }

  void checkUniqueNames(const SystemNode& system, const std::string& path) const {
    std::map<std::string, SystemNode::ElementKind> seen;
    const auto nameOf = [&](const SystemNode::ElementRef& ref) -> const std::string& {
      switch (ref.kind) {
        case SystemNode::ElementKind::Component:
          return system.components[ref.index].name;
        case SystemNode::ElementKind::System:
          return system.systems[ref.index].name;
        default:
          return system.references[ref.index].name;
      }
    };
    for (const SystemNode::ElementRef& ref : system.elements) {
      const std::string& name = nameOf(ref);
      const Location& location = ref.kind == SystemNode::ElementKind::Component
                                     ? system.components[ref.index].location
                                 : ref.kind == SystemNode::ElementKind::System
                                     ? system.systems[ref.index].location
                                     : system.references[ref.index].location;
      if (name.empty()) {
        fail(location, owner(system, path) + ": an element has an empty name");
      }
      const auto [previous, inserted] = seen.emplace(name, ref.kind);
      if (!inserted) {
        // Two components of one name stay for the flat check, whose message says so.
        if (previous->second == SystemNode::ElementKind::Component &&
            ref.kind == SystemNode::ElementKind::Component) {
          continue;
        }
        fail(location, owner(system, path) + ": element name '" + name + "' is used twice");
      }
    }
    std::set<std::string> connectors;
    for (const Connector& connector : system.connectors) {
      if (!connectors.insert(connector.name).second) {
        fail(system.location, owner(system, path) + " declares connector '" + connector.name + "' twice");
      }
    }
  }

  // Registers every component and connector of `system` and below, depth first in file order.
  void collect(const SystemNode& system, const std::string& path,
               std::vector<const SystemNode*>& ancestors) {
    checkUniqueNames(system, path);
    for (const Connector& connector : system.connectors) {
      Node node;
      node.kind = Node::Kind::System;
      node.connector = connector.name;
      node.display = path + connector.name;
      node.root = path.empty();
      node.connectorKind = connector.kind;
      nodeFor(systemKey(path, connector.name), std::move(node));
    }
    ancestors.push_back(&system);
    for (const SystemNode::ElementRef& ref : system.elements) {
      if (ref.kind == SystemNode::ElementKind::Component) {
        addComponent(system.components[ref.index], path);
      } else if (ref.kind == SystemNode::ElementKind::System) {
        const SystemNode& inner = system.systems[ref.index];
        collect(inner, path + inner.name + ".", ancestors);
      }
    }
    systems_.push_back({&system, path, ancestors});
    ancestors.pop_back();
  }

  void addComponent(const ComponentNode& node, const std::string& path) {
    Component component;
    component.name = path + node.name;
    component.sourceText = node.sourceText;
    component.source = node.source;
    component.connectors = node.connectors;
    for (const Connector& connector : node.connectors) {
      Node graphNode;
      graphNode.kind = Node::Kind::Component;
      graphNode.component = component.name;
      graphNode.connector = connector.name;
      graphNode.display = component.name + "." + connector.name;
      graphNode.connectorKind = connector.kind;
      nodeFor(componentKey(component.name, connector.name), std::move(graphNode));
    }
    componentIndex_.emplace(component.name, result_.components.size());
    result_.components.push_back(std::move(component));
  }

  struct SystemVisit {
    const SystemNode* system;
    std::string path;
    std::vector<const SystemNode*> ancestors;  // root first, ending with the system itself
  };

  // The dictionary a reference in `visit` names: SSP 1.0 section 5.3.3, looked up in the system
  // that holds the reference, then in each enclosing one.
  std::pair<const SignalDictionary*, std::string> findDictionary(
      const SystemVisit& visit, const DictionaryReferenceNode& reference) const {
    std::string path = visit.path;
    for (auto it = visit.ancestors.rbegin(); it != visit.ancestors.rend(); ++it) {
      for (const SignalDictionary& dictionary : (*it)->dictionaries) {
        if (dictionary.name == reference.dictionary) {
          return {&dictionary, path};
        }
      }
      // One level up: drop the last "name." of the path.
      if (!path.empty()) {
        const std::size_t dot = path.find_last_of('.', path.size() - 2);
        path = dot == std::string::npos ? std::string() : path.substr(0, dot + 1);
      }
    }
    fail(reference.location, "signal dictionary reference '" + reference.name +
                                 "' names dictionary '" + reference.dictionary +
                                 "', which neither its system nor any enclosing one defines");
  }

  static Side sideOfElement(ConnectorKind kind) {
    switch (kind) {
      case ConnectorKind::Output:
      case ConnectorKind::CalculatedParameter:
        return Side::Gives;
      case ConnectorKind::Inout:
        return Side::Either;
      default:
        return Side::Takes;
    }
  }

  ResolvedEnd resolveEnd(const SystemVisit& visit, const ConnectionNode& connection,
                         const ConnectionEnd& end, const std::string& text) {
    const SystemNode& system = *visit.system;
    const std::string& path = visit.path;
    const auto missing = [&](const std::string& what) -> ResolvedEnd {
      fail(connection.location, owner(system, path) + ": connection '" + text + "': " + what);
    };
    if (end.isSystem()) {
      const Connector* connector = findConnector(system.connectors, end.connector);
      if (connector == nullptr) {
        missing("the system has no connector '" + end.connector + "'");
      }
      if (connector->kind == ConnectorKind::Inout) {
        missing("connector '" + end.connector + "' of the system has kind inout");
      }
      // Seen from inside, the system's inputs and parameters give values to its elements.
      const Side side = sideOfElement(connector->kind) == Side::Gives ? Side::Takes : Side::Gives;
      return {nodeIndex_.at(systemKey(path, end.connector)), side, declaredType(*connector),
              std::string(toString(connector->kind)) + " '" + end.connector + "' of the system"};
    }
    for (const SystemNode::ElementRef& ref : system.elements) {
      if (ref.kind == SystemNode::ElementKind::Component) {
        const ComponentNode& component = system.components[ref.index];
        if (component.name != end.element) continue;
        const Connector* connector = findConnector(component.connectors, end.connector);
        if (connector == nullptr) {
          missing("component '" + path + end.element + "' has no connector '" + end.connector + "'");
        }
        return {nodeIndex_.at(componentKey(path + end.element, end.connector)),
                sideOfElement(connector->kind), declaredType(*connector),
                std::string(toString(connector->kind)) + " '" + path + end.element + "." +
                    end.connector + "'"};
      }
      if (ref.kind == SystemNode::ElementKind::System) {
        const SystemNode& inner = system.systems[ref.index];
        if (inner.name != end.element) continue;
        const Connector* connector = findConnector(inner.connectors, end.connector);
        if (connector == nullptr) {
          missing("system '" + path + end.element + "' has no connector '" + end.connector + "'");
        }
        return {nodeIndex_.at(systemKey(path + end.element + ".", end.connector)),
                sideOfElement(connector->kind), declaredType(*connector),
                std::string(toString(connector->kind)) + " '" + path + end.element + "." +
                    end.connector + "'"};
      }
      const DictionaryReferenceNode& reference = system.references[ref.index];
      if (reference.name != end.element) continue;
      const Connector* connector = findConnector(reference.connectors, end.connector);
      if (connector == nullptr) {
        missing("signal dictionary reference '" + path + end.element + "' has no connector '" +
                end.connector + "'");
      }
      const auto [dictionary, dictionaryPath] = findDictionary(visit, reference);
      const DictionaryEntry* entry = dictionary->findEntry(end.connector);
      if (entry == nullptr) {
        missing("signal dictionary '" + dictionary->name + "' has no entry '" + end.connector +
                "' (a reference's connectors name entries of its dictionary)");
      }
      Node node;
      node.kind = Node::Kind::Dictionary;
      node.connector = entry->name;
      node.display = "signal dictionary '" + dictionaryPath + dictionary->name + "' entry '" +
                     entry->name + "'";
      const std::size_t index =
          nodeFor("D\n" + dictionaryPath + dictionary->name + "\n" + entry->name, std::move(node));
      DeclaredType declared = declaredType(*connector);
      if (!declared.type) {
        declared = declaredType(entry->declared);
      }
      if (connector->type && entry->declared.type && !typesFit(*connector->type, *entry->declared.type)) {
        missing("connector '" + end.connector + "' of reference '" + reference.name + "' is " +
                std::string(toString(*connector->type)) + " but the dictionary entry is " +
                std::string(toString(*entry->declared.type)));
      }
      return {index, sideOfElement(connector->kind), declared,
              std::string(toString(connector->kind)) + " '" + path + end.element + "." +
                  end.connector + "'"};
    }
    return missing("names unknown element '" + end.element + "'");
  }

  void connectAll() {
    for (const SystemVisit& visit : systems_) {
      for (const ConnectionNode& connection : visit.system->connections) {
        addEdge(visit, connection);
      }
    }
    // Edges in file order of their systems (depth first, inner systems before their parents);
    // flat connections in the order of the edges that end them.
    for (std::size_t e = 0; e < edges_.size(); ++e) {
      const Node& sink = nodes_[edges_[e].to];
      const bool terminal = sink.kind == Node::Kind::Component || sink.root;
      if (terminal) {
        traceBack(e);
      }
    }
  }

  static std::string qualify(const std::string& path, const ConnectionEnd& end) {
    return end.isSystem() ? (path.empty() ? end.connector : path + end.connector)
                          : path + end.element + "." + end.connector;
  }

  void addEdge(const SystemVisit& visit, const ConnectionNode& connection) {
    const std::string text = qualify(visit.path, connection.start) + " -> " +
                             qualify(visit.path, connection.end);
    ResolvedEnd start = resolveEnd(visit, connection, connection.start, text);
    ResolvedEnd end = resolveEnd(visit, connection, connection.end, text);
    if (start.side == Side::Either && end.side == Side::Either) {
      fail(connection.location, owner(*visit.system, visit.path) + ": connection '" + text +
                                    "' joins two inout connectors of signal dictionary "
                                    "references; one end must give the value");
    }
    if (start.side == Side::Either) start.side = end.side == Side::Gives ? Side::Takes : Side::Gives;
    if (end.side == Side::Either) end.side = start.side == Side::Gives ? Side::Takes : Side::Gives;
    if (start.side == end.side) {
      fail(connection.location,
           owner(*visit.system, visit.path) + ": connection '" + text + "' joins " + start.kindText +
               " to " + end.kindText + ", which both " +
               (start.side == Side::Gives ? "give" : "take") +
               " a value; a connection joins an output or calculatedParameter of an element, or "
               "an input or parameter of the system, to an input or parameter of an element, or "
               "an output of the system (SSP 1.0 section 5.3.2)");
    }
    // The values flow from the end that gives to the one that takes (start and end "do not
    // denote directionality", section 5.3.2).
    const ResolvedEnd& source = start.side == Side::Gives ? start : end;
    const ResolvedEnd& sink = start.side == Side::Gives ? end : start;
    if (source.declared.type && sink.declared.type &&
        !typesFit(*source.declared.type, *sink.declared.type)) {
      fail(connection.location, owner(*visit.system, visit.path) + ": connection '" + text +
                                    "' connects " + std::string(toString(*source.declared.type)) +
                                    " to " + std::string(toString(*sink.declared.type)));
    }
    Node& target = nodes_[sink.node];
    if (target.incoming) {
      fail(connection.location, "'" + target.display + "' is connected twice ('" + target.fedBy +
                                    "' and '" + text + "'); it takes its value from one connection");
    }
    Edge edge;
    edge.from = source.node;
    edge.to = sink.node;
    edge.step.what = connection.location.text() + ": connection '" + text + "'";
    edge.step.from = source.declared;
    edge.step.to = sink.declared;
    edge.step.suppressUnitConversion = connection.suppressUnitConversion;
    edge.step.transformation = connection.transformation;
    target.incoming = edges_.size();
    target.fedBy = text;
    nodes_[source.node].outgoing.push_back(edges_.size());
    edges_.push_back(std::move(edge));
  }

  ConnectionEnd flatEnd(const Node& node) const {
    return node.kind == Node::Kind::Component ? ConnectionEnd{node.component, node.connector}
                                              : ConnectionEnd{"", node.connector};
  }

  // The chain of connections that ends with edge `last`, back to where its value comes from.
  void traceBack(std::size_t last) {
    std::vector<ValueStep> steps;
    std::set<std::size_t> seen;
    std::size_t edge = last;
    while (true) {
      steps.insert(steps.begin(), edges_[edge].step);
      const Node& from = nodes_[edges_[edge].from];
      if (from.kind == Node::Kind::Component || from.root) {
        Connection connection;
        connection.start = flatEnd(from);
        connection.end = flatEnd(nodes_[edges_[last].to]);
        connection.path = std::move(steps);
        result_.connections.push_back(std::move(connection));
        return;
      }
      if (!from.incoming) {
        return;  // a connector of a nested system that nothing feeds: no value arrives
      }
      if (!seen.insert(edges_[edge].from).second) {
        throw Error(ErrorCode::InvalidArgument,
                    edges_[edge].step.what + ": the connections through '" + from.display +
                        "' form a cycle of pass-through connectors, so no value enters it");
      }
      edge = *from.incoming;
    }
  }

  // Every component variable a value given to `start` reaches, with the stages on the way.
  void reachFrom(std::size_t start, std::vector<ValueStep> steps,
                 std::vector<std::pair<const Node*, std::vector<ValueStep>>>& reached,
                 std::set<std::size_t>& seen) const {
    if (!seen.insert(start).second) {
      return;
    }
    for (const std::size_t edge : nodes_[start].outgoing) {
      std::vector<ValueStep> next = steps;
      next.push_back(edges_[edge].step);
      const Node& to = nodes_[edges_[edge].to];
      if (to.kind == Node::Kind::Component) {
        reached.emplace_back(&to, std::move(next));
      } else {
        reachFrom(edges_[edge].to, std::move(next), reached, seen);
      }
    }
  }

  // ---- parameter bindings ----

  // A place a hierarchical name leads to: a component variable or a connector of a system.
  struct Target {
    std::optional<std::size_t> component;  // the flat component, with `variable`
    std::string variable;
    std::optional<std::size_t> systemNode;  // or a system connector's node
  };

  void resolveName(const SystemNode& system, const std::string& path, const std::string& name,
                   std::vector<Target>& targets) const {
    if (findConnector(system.connectors, name) != nullptr) {
      targets.push_back({std::nullopt, {}, nodeIndex_.at(systemKey(path, name))});
    }
    for (const ComponentNode& component : system.components) {
      if (name.size() > component.name.size() + 1 && name.starts_with(component.name) &&
          name[component.name.size()] == '.') {
        targets.push_back({componentIndex_.at(path + component.name),
                           name.substr(component.name.size() + 1), std::nullopt});
      }
    }
    for (const SystemNode& inner : system.systems) {
      if (name.size() > inner.name.size() + 1 && name.starts_with(inner.name) &&
          name[inner.name.size()] == '.') {
        resolveName(inner, path + inner.name + ".", name.substr(inner.name.size() + 1), targets);
      }
    }
  }

  static ParameterBinding bindingFor(const BindingNode& node, const std::string& origin) {
    ParameterBinding binding;
    binding.parameterSetName = node.set.name;
    binding.sourceText = node.sourceText;
    binding.source = node.source;
    binding.origin = origin;
    return binding;
  }

  void bindComponent(const ComponentNode& node, const std::string& path) {
    Component& component = result_.components[componentIndex_.at(path + node.name)];
    for (const BindingNode& bindingNode : node.bindings) {
      ParameterBinding binding =
          bindingFor(bindingNode, bindingNode.location.text() + ": parameter binding of component '" +
                                      component.name + "'");
      binding.prefix = bindingNode.prefix;
      binding.sourceBase = bindingNode.sourceBase;
      const bool deferred = bindingNode.sourceBase == SourceBase::Component ||
                            (bindingNode.mapping && !bindingNode.mapping->mapping);
      if (deferred) {
        // The set or the mapping lies in the FMU: applied when it is opened.
        binding.values = bindingNode.set.values;
        binding.mapping = bindingNode.mapping;
      } else if (bindingNode.mapping) {
        binding.values = applyMapping(bindingNode.set.values, bindingNode.prefix,
                                      &*bindingNode.mapping->mapping, binding.origin);
        binding.prefix.clear();
      } else {
        binding.values = bindingNode.set.values;
      }
      component.parameterBindings.push_back(std::move(binding));
    }
  }

  void bindSystem(const SystemNode& system, const std::string& path) {
    for (const BindingNode& node : system.bindings) {
      const std::string origin =
          node.location.text() + ": parameter binding of " + owner(system, path);
      const ParameterMapping* mapping =
          node.mapping && node.mapping->mapping ? &*node.mapping->mapping : nullptr;
      const std::vector<ParameterValue> values =
          applyMapping(node.set.values, node.prefix, mapping, origin);
      // One binding per component reached, in the order first reached; a variable that two
      // values of the set reach (by its name and through a system connector) starts another
      // binding, so that each binding sets a variable once and the later value wins.
      std::vector<std::pair<std::size_t, ParameterBinding>> perComponent;
      const auto add = [&](std::size_t component, ParameterValue value) {
        for (auto it = perComponent.rbegin(); it != perComponent.rend(); ++it) {
          if (it->first != component) continue;
          const bool repeated = std::any_of(it->second.values.begin(), it->second.values.end(),
                                            [&](const ParameterValue& known) { return known.name == value.name; });
          if (!repeated) {
            it->second.values.push_back(std::move(value));
            return;
          }
          break;
        }
        perComponent.emplace_back(component, bindingFor(node, origin));
        perComponent.back().second.values.push_back(std::move(value));
      };
      for (const ParameterValue& value : values) {
        std::vector<Target> targets;
        resolveName(system, path, value.name, targets);
        if (targets.empty()) {
          throw Error(ErrorCode::InvalidArgument,
                      origin + ": parameter '" + value.name + "' names no connector of the "
                               "system and no variable of an element in it (a system's "
                               "parameter names are hierarchical: element.variable)");
        }
        for (const Target& target : targets) {
          if (target.component) {
            ParameterValue bound = value;
            bound.name = target.variable;
            add(*target.component, std::move(bound));
            continue;
          }
          std::vector<std::pair<const Node*, std::vector<ValueStep>>> reached;
          std::set<std::size_t> seen;
          reachFrom(*target.systemNode, value.path, reached, seen);
          for (auto& [sink, steps] : reached) {
            ParameterValue bound = value;
            bound.name = sink->connector;
            bound.path = std::move(steps);
            add(componentIndex_.at(sink->component), std::move(bound));
          }
        }
      }
      for (auto& [index, binding] : perComponent) {
        result_.components[index].parameterBindings.push_back(std::move(binding));
      }
    }
  }

  // Post-order: the elements' own bindings before their system's, so that higher levels win.
  void bindAll(const SystemNode& system, const std::string& path) {
    for (const SystemNode::ElementRef& ref : system.elements) {
      if (ref.kind == SystemNode::ElementKind::Component) {
        bindComponent(system.components[ref.index], path);
      } else if (ref.kind == SystemNode::ElementKind::System) {
        const SystemNode& inner = system.systems[ref.index];
        bindAll(inner, path + inner.name + ".");
      }
    }
    bindSystem(system, path);
  }

  const SystemTree& tree_;
  SystemStructure result_;
  std::vector<Node> nodes_;
  std::map<std::string, std::size_t> nodeIndex_;
  std::vector<Edge> edges_;
  std::map<std::string, std::size_t> componentIndex_;
  std::vector<SystemVisit> systems_;  // every system, inner ones before their parents
};

}  // namespace

SystemStructure flattenSystem(const SystemTree& tree) { return Flattener(tree).run(); }

}  // namespace flexarm::ssp
