#include "tools/master/propagation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "common/error.hpp"
#include "common/number_text.hpp"

namespace flexarm::master {
namespace {

// Accumulates the convergence measure of one fixed-point iteration.
struct Change {
  double largestDifference = 0.0;
  double largestMagnitude = 0.0;
  bool nonRealDiffers = false;

  void add(const Value& before, const Value& after) {
    const auto* a = std::get_if<double>(&before);
    const auto* b = std::get_if<double>(&after);
    if (a != nullptr && b != nullptr) {
      const double difference = std::abs(*b - *a);
      largestDifference = std::isnan(difference) ? std::numeric_limits<double>::infinity()
                                                 : std::max(largestDifference, difference);
      largestMagnitude = std::max({largestMagnitude, std::abs(*a), std::abs(*b)});
    } else if (before != after) {
      nonRealDiffers = true;
    }
  }
  double residual() const {
    if (nonRealDiffers) {
      return std::numeric_limits<double>::infinity();
    }
    return largestMagnitude > 0.0 ? largestDifference / largestMagnitude : largestDifference;
  }
  bool converged(double tolerance) const {
    return !nonRealDiffers && std::isfinite(largestDifference) &&
           largestDifference <= tolerance * largestMagnitude;
  }
};

}  // namespace

Propagator::Propagator(const LoadedSystem& system, const PortGraph& graph,
                       LoopSolverSettings settings)
    : system_(system), graph_(graph), settings_(settings), inputsOf_(system.components.size()) {
  values_.reserve(graph.nodes().size());
  for (std::size_t node = 0; node < graph.nodes().size(); ++node) {
    const PortNode& port = graph.nodes()[node];
    values_.push_back(startValue(system.variable(port.port)));
    if (port.isInput) {
      inputsOf_[port.port.component].push_back(node);
    }
  }
  buildStages();
}

void Propagator::reset() {
  for (std::size_t node = 0; node < graph_.nodes().size(); ++node)
    values_[node] = startValue(system_.variable(graph_.nodes()[node].port));
  statistics_ = LoopStatistics{};
}

Propagator::RealTransfer& Propagator::transferFor(std::vector<RealTransfer>& transfers, std::size_t component) {
  for (RealTransfer& t : transfers) {
    if (t.component == component) {
      return t;
    }
  }
  transfers.push_back({component, {}, {}, {}});
  return transfers.back();
}

void Propagator::buildStages() {
  const auto& groups = graph_.groups();
  std::vector<std::size_t> groupOf(graph_.nodes().size());
  for (std::size_t g = 0; g < groups.size(); ++g) {
    for (const std::size_t node : groups[g].nodes) {
      groupOf[node] = g;
    }
  }
  // Depth of each group: one more than the deepest group with an edge into it. The groups come
  // in topological order, so one pass in that order settles every depth.
  std::vector<std::size_t> depth(groups.size(), 0);
  for (std::size_t g = 0; g < groups.size(); ++g) {
    for (const std::size_t node : groups[g].nodes) {
      for (const std::size_t next : graph_.graph().successors(node)) {
        if (groupOf[next] != g) {
          depth[groupOf[next]] = std::max(depth[groupOf[next]], depth[g] + 1);
        }
      }
    }
  }
  for (std::size_t g = 0; g < groups.size(); ++g) {
    if (depth[g] >= stages_.size()) {
      stages_.resize(depth[g] + 1);
    }
    Stage& stage = stages_[depth[g]];
    if (groups[g].isLoop) {
      stage.loops.push_back(g);
      continue;
    }
    const std::size_t node = groups[g].nodes.front();
    const PortNode& port = graph_.nodes()[node];
    const md::ScalarVariable& variable = system_.variable(port.port);
    if (variable.type != md::VariableType::Real) {
      (port.isInput ? stage.otherWrites : stage.otherReads).push_back(node);
      continue;
    }
    RealTransfer& t = transferFor(port.isInput ? stage.writes : stage.reads, port.port.component);
    t.references.push_back(variable.valueReference);
    t.nodes.push_back(node);
    t.values.push_back(0.0);
  }
}

double Propagator::arrivingReal(std::size_t node) const {
  const PortNode& port = graph_.nodes()[node];
  // Connections join variables of one base type (checked when the system was loaded).
  const double value = std::get<double>(values_[port.source]);
  return port.conversion == nullptr ? value : port.conversion->apply(value);
}

Value Propagator::arriving(std::size_t node) const {
  const PortNode& port = graph_.nodes()[node];
  const Value& value = values_[port.source];
  if (port.conversion == nullptr) {
    return value;
  }
  if (const auto* real = std::get_if<double>(&value)) return port.conversion->apply(*real);
  if (const auto* integer = std::get_if<int>(&value)) return port.conversion->apply(*integer);
  if (const auto* boolean = std::get_if<bool>(&value)) return port.conversion->apply(*boolean);
  return value;  // Strings have no transformation
}

void Propagator::readOutput(std::span<importer::FmuInstance> instances, std::size_t node) {
  const VariableRef& port = graph_.nodes()[node].port;
  values_[node] = readValue(instances[port.component], system_.variable(port));
}

void Propagator::writeInput(std::span<importer::FmuInstance> instances, std::size_t node, Value value) {
  const VariableRef& port = graph_.nodes()[node].port;
  writeValue(instances[port.component], system_.variable(port), value);
  values_[node] = std::move(value);
}

void Propagator::propagate(std::span<importer::FmuInstance> instances, const std::vector<bool>& due,
                           double time) {
  for (Stage& stage : stages_) {
    for (RealTransfer& t : stage.reads) {
      instances[t.component].getReal(t.references, t.values);
      for (std::size_t i = 0; i < t.nodes.size(); ++i) {
        values_[t.nodes[i]] = t.values[i];
      }
    }
    for (const std::size_t node : stage.otherReads) {
      readOutput(instances, node);
    }
    for (RealTransfer& t : stage.writes) {
      if (!due[t.component]) {
        continue;  // it holds the inputs of its last step
      }
      for (std::size_t i = 0; i < t.nodes.size(); ++i) {
        t.values[i] = arrivingReal(t.nodes[i]);
      }
      instances[t.component].setReal(t.references, t.values);
      for (std::size_t i = 0; i < t.nodes.size(); ++i) {
        values_[t.nodes[i]] = t.values[i];
      }
    }
    for (const std::size_t node : stage.otherWrites) {
      if (due[graph_.nodes()[node].port.component]) {
        writeInput(instances, node, arriving(node));
      }
    }
    for (const std::size_t g : stage.loops) {
      solveLoop(instances, graph_.groups()[g], due, time);
    }
  }
}

void Propagator::refreshInputs(std::span<importer::FmuInstance> instances, std::size_t component) {
  for (const std::size_t node : inputsOf_.at(component)) {
    readOutput(instances, graph_.nodes()[node].source);
    writeInput(instances, node, arriving(node));
  }
}

void Propagator::solveLoop(std::span<importer::FmuInstance> instances, const PropagationGroup& group,
                           const std::vector<bool>& due, double time) {
  std::vector<std::size_t> inputs, outputs;
  for (const std::size_t node : group.nodes) {
    const PortNode& port = graph_.nodes()[node];
    if (!port.isInput) {
      outputs.push_back(node);
    } else if (due[port.port.component]) {
      inputs.push_back(node);
    }
  }
  const auto readOutputs = [&] {
    for (const std::size_t node : outputs) {
      readOutput(instances, node);
    }
  };
  if (inputs.empty()) {  // every component of the loop holds its inputs at this point
    readOutputs();
    return;
  }
  Change change;
  for (int iteration = 1; iteration <= settings_.maxIterations; ++iteration) {
    for (const std::size_t node : inputs) {
      writeInput(instances, node, values_[node]);
    }
    readOutputs();
    change = Change{};
    for (const std::size_t node : inputs) {
      change.add(values_[node], arriving(node));
    }
    for (const std::size_t node : inputs) {
      values_[node] = arriving(node);
    }
    if (change.converged(settings_.relativeTolerance)) {
      for (const std::size_t node : inputs) {
        writeInput(instances, node, values_[node]);
      }
      readOutputs();
      ++statistics_.solves;
      statistics_.mostIterations = std::max(statistics_.mostIterations, iteration);
      statistics_.lastIterations = iteration;
      statistics_.largestResidual = std::max(statistics_.largestResidual, change.residual());
      return;
    }
  }
  char residual[64];
  std::snprintf(residual, sizeof residual, "%.3g", change.residual());
  char tolerance[32];
  std::snprintf(tolerance, sizeof tolerance, "%g", settings_.relativeTolerance);
  throw Error(ErrorCode::NotConverged,
              "algebraic loop " + graph_.describeLoop(group) + " at t = " + secondsText(time) +
                  " did not converge in " + std::to_string(settings_.maxIterations) +
                  " fixed-point iterations: relative residual " + residual +
                  " > tolerance " + tolerance);
}

}  // namespace flexarm::master
