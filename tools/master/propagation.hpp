#pragma once
// Propagation at one communication point t_k: outputs are read and inputs written along the port
// graph's groups (port_graph.hpp), so that an output is read only after every input it depends on
// directly has its value for t_k; feedthrough outputs are therefore consistent at t_k.
//
// Multi-rate: the inputs of a component that is not due at t_k (it steps every m-th base step and
// k % m != 0) are not written: they hold the values of its last step. Its outputs are still read
// (they hold too, as the component has not stepped).
//
// The transfers are precomputed in stages: a stage holds the ports at one depth of the port graph
// (the longest path to them), between which no edge runs. Its outputs are read first, with one
// fmi2GetReal per component for all its Real outputs of that stage, then its inputs written, one
// fmi2SetReal per due component; then its loops are solved. Nothing is allocated per step.
//
// Every value an input receives from its output passes the connection's conversion (unit
// conversions and SSP transformations, resolved by the loader: loaded_system.hpp); one function,
// arriving(), applies it, and an identity costs one test.
//
// An algebraic loop (a group of several ports) is solved by fixed-point iteration on its due
// inputs u: starting from the values they hold (the start values the first time), each iteration
// writes u, reads the loop's outputs y, and takes as the new u the outputs that feed them,
// u' = G(u) (all loop inputs at once). It stops when
//     max_i |u'_i - u_i| <= relativeTolerance * max_i max(|u'_i|, |u_i|)
// (Real inputs; other types must be equal), then writes u' and reads the outputs once more; after
// maxIterations evaluations of G it throws flexarm::Error(NotConverged) naming the loop, the time
// and the residual. G is a contraction, and the iteration converges, when the loop gain is below
// one (for two gains k1 and k2 in a loop: |k1 k2| < 1).
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "tools/importer/fmu_instance.hpp"
#include "tools/master/loaded_system.hpp"
#include "tools/master/port_graph.hpp"
#include "tools/master/value.hpp"

namespace flexarm::master {

struct LoopSolverSettings {
  double relativeTolerance = 1e-10;
  int maxIterations = 100;
};

struct LoopStatistics {
  std::size_t solves = 0;         // loops solved (one per loop per communication point)
  int mostIterations = 0;         // the most evaluations of G one solve needed
  int lastIterations = 0;         // the evaluations of G the latest solve needed
  double largestResidual = 0.0;   // the largest relative residual a solve ended with
};

class Propagator {
 public:
  Propagator(const LoadedSystem& system, const PortGraph& graph, LoopSolverSettings settings = {});

  // `instances` and `due` are indexed by component. `time` only names the instant in messages.
  void propagate(std::span<importer::FmuInstance> instances, const std::vector<bool>& due, double time);

  // Gauss-Seidel: writes every connected input of `component` from the current value of the
  // output that feeds it (read now, after the components stepped before it).
  void refreshInputs(std::span<importer::FmuInstance> instances, std::size_t component);

  const LoopStatistics& statistics() const noexcept { return statistics_; }
  // Back to the start values and no statistics, as when constructed (for a restarted run).
  void reset();

 private:
  // One batched call: every Real output (or input) of one component in one stage.
  struct RealTransfer {
    std::size_t component = 0;
    std::vector<std::uint32_t> references;
    std::vector<std::size_t> nodes;
    std::vector<double> values;  // the call's buffer, sized once
  };
  struct Stage {
    std::vector<RealTransfer> reads, writes;
    std::vector<std::size_t> otherReads, otherWrites;  // nodes of other types, one call each
    std::vector<std::size_t> loops;                    // indices into graph_.groups()
  };
  void buildStages();
  static RealTransfer& transferFor(std::vector<RealTransfer>& transfers, std::size_t component);

  // The value input `node` receives: its source's, through the connection's conversion.
  Value arriving(std::size_t node) const;
  double arrivingReal(std::size_t node) const;
  void readOutput(std::span<importer::FmuInstance> instances, std::size_t node);
  void writeInput(std::span<importer::FmuInstance> instances, std::size_t node, Value value);
  void solveLoop(std::span<importer::FmuInstance> instances, const PropagationGroup& group,
                 const std::vector<bool>& due, double time);

  const LoadedSystem& system_;
  const PortGraph& graph_;
  LoopSolverSettings settings_;
  std::vector<Value> values_;  // per node: the value last read (outputs) or written (inputs)
  std::vector<std::vector<std::size_t>> inputsOf_;  // per component: its input nodes
  std::vector<Stage> stages_;
  LoopStatistics statistics_;
};

}  // namespace flexarm::master
