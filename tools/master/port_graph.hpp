#pragma once
// The port-level graph of a system: one node per variable that takes part in a connection (the
// inputs that are fed, the outputs that feed), with
//   - a connection edge  source output -> target input, for every link;
//   - an internal edge   input -> output of the same component, where the output depends directly
//     on that input (ModelStructure Outputs, dependencies.hpp).
// A cycle in it is an algebraic loop: at one instant, a value depends on itself. The master
// propagates values in the order of its strongly connected components (digraph.hpp): a
// single-node group is one get or one set, a larger group is a loop that is solved by fixed-point
// iteration (propagation.hpp) or refused.
#include <cstddef>
#include <string>
#include <vector>

#include "tools/master/digraph.hpp"
#include "tools/master/loaded_system.hpp"

namespace flexarm::master {

struct PortNode {
  VariableRef port;
  bool isInput = false;
  std::size_t source = 0;  // for an input: the node of the output that feeds it
  // For an input: what its connection does to the values on their way (units, transformations);
  // nullptr for the identity. Points into the system's links.
  const ssp::ValueConversion* conversion = nullptr;
};

// One step of propagation: a single port, or the ports of one algebraic loop.
struct PropagationGroup {
  std::vector<std::size_t> nodes;  // ascending node numbers
  bool isLoop = false;
  std::vector<std::size_t> cycle;  // for a loop: one shortest cycle, from its first output on
};

class PortGraph {
 public:
  explicit PortGraph(const LoadedSystem& system);

  const std::vector<PortNode>& nodes() const noexcept { return nodes_; }
  const Digraph& graph() const noexcept { return graph_; }
  // Topological order of the strongly connected components; ties keep the .ssd order
  // (components in file order, then variables in description order).
  const std::vector<PropagationGroup>& groups() const noexcept { return groups_; }
  bool hasLoops() const;
  // "a.y -> b.u -> b.y -> a.u" for a loop group.
  std::string describeLoop(const PropagationGroup& group) const;
  // "algebraic loop: a.y -> b.u -> b.y -> a.u" for the first loop (empty when there is none).
  std::string firstLoopMessage() const;
  // The propagation order, one port or "[loop: ...]" per entry, for --verbose.
  std::string describeOrder() const;

 private:
  const LoadedSystem& system_;
  std::vector<PortNode> nodes_;
  Digraph graph_;
  std::vector<PropagationGroup> groups_;
};

}  // namespace flexarm::master
