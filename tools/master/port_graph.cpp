#include "tools/master/port_graph.hpp"

#include <algorithm>
#include <map>

#include "tools/master/dependencies.hpp"

namespace flexarm::master {

PortGraph::PortGraph(const LoadedSystem& system) : system_(system) {
  // Nodes in .ssd order: by component, then by variable index, so that ties in every order
  // derived from node numbers follow the file.
  std::map<VariableRef, bool> ports;  // port -> is an input
  for (const Link& link : system.links) {
    ports.emplace(link.source, false);
    ports.emplace(link.target, true);
  }
  std::map<VariableRef, std::size_t> numberOf;
  for (const auto& [port, isInput] : ports) {
    numberOf.emplace(port, nodes_.size());
    nodes_.push_back({port, isInput, 0});
  }
  graph_ = Digraph(nodes_.size());
  for (const Link& link : system.links) {
    const std::size_t from = numberOf.at(link.source), to = numberOf.at(link.target);
    graph_.addEdge(from, to);
    nodes_[to].source = from;
    nodes_[to].conversion = link.conversion.isIdentity() ? nullptr : &link.conversion;
  }
  for (std::size_t node = 0; node < nodes_.size(); ++node) {
    const VariableRef& output = nodes_[node].port;
    if (nodes_[node].isInput) {
      continue;
    }
    const md::ModelDescription& description = system.components[output.component].description();
    if (description.variableAt(output.index).causality != md::Causality::Output) {
      continue;  // a calculated parameter depends on no input at a communication point
    }
    for (const std::uint32_t input : inputsAffecting(description, output.index)) {
      const auto found = numberOf.find(VariableRef{output.component, input});
      if (found != numberOf.end()) {
        graph_.addEdge(found->second, node);
      }
    }
  }
  for (std::vector<std::size_t>& members : orderedComponents(graph_)) {
    PropagationGroup group;
    group.isLoop = isCycle(graph_, members);
    if (group.isLoop) {
      const auto firstOutput = std::find_if(members.begin(), members.end(), [&](std::size_t n) {
        return !nodes_[n].isInput;
      });
      group.cycle = shortestCycleThrough(graph_, *firstOutput);
    }
    group.nodes = std::move(members);
    groups_.push_back(std::move(group));
  }
}

bool PortGraph::hasLoops() const {
  return std::any_of(groups_.begin(), groups_.end(),
                     [](const PropagationGroup& group) { return group.isLoop; });
}

std::string PortGraph::describeLoop(const PropagationGroup& group) const {
  std::string text;
  for (const std::size_t node : group.cycle) {
    text += (text.empty() ? "" : " -> ") + system_.nameOf(nodes_[node].port);
  }
  return text;
}

std::string PortGraph::firstLoopMessage() const {
  for (const PropagationGroup& group : groups_) {
    if (group.isLoop) {
      return "algebraic loop: " + describeLoop(group);
    }
  }
  return {};
}

std::string PortGraph::describeOrder() const {
  std::string text;
  for (const PropagationGroup& group : groups_) {
    text += text.empty() ? "" : ", ";
    text += group.isLoop ? "[loop: " + describeLoop(group) + "]"
                         : system_.nameOf(nodes_[group.nodes.front()].port);
  }
  return text.empty() ? "(no connections)" : text;
}

}  // namespace flexarm::master
