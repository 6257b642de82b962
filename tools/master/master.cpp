#include "tools/master/master.hpp"

#include <cmath>
#include <cstdio>

#include "tools/importer/fmi2_status.hpp"
#include "tools/master/component_order.hpp"
#include "common/number_text.hpp"

namespace flexarm::master {
namespace {

[[noreturn]] void invalid(const std::string& message) {
  throw Error(ErrorCode::InvalidArgument, message);
}

long wholeStepCount(const MasterSettings& s) {
  if (!std::isfinite(s.startTime) || !std::isfinite(s.stopTime) || !(s.stopTime > s.startTime)) {
    invalid("the stop time " + secondsText(s.stopTime) + " must be finite and after the start time " +
            secondsText(s.startTime));
  }
  if (!std::isfinite(s.stepSize) || !(s.stepSize > 0.0)) {
    invalid("the step size " + secondsText(s.stepSize) + " must be positive and finite");
  }
  const double span = s.stopTime - s.startTime;
  const double steps = std::round(span / s.stepSize);
  if (steps < 1.0 || std::abs(steps * s.stepSize - span) > 1e-9 * span || steps > 1e15) {
    invalid("the run from " + secondsText(s.startTime) + " to " + secondsText(s.stopTime) +
            " is not a whole number of steps of " + secondsText(s.stepSize));
  }
  return static_cast<long>(steps);
}

std::vector<int> resolveMultiples(const LoadedSystem& system, const MasterSettings& settings,
                                  long stepCount) {
  std::vector<int> multiples;
  for (const SystemComponent& component : system.components) {
    multiples.push_back(component.stepMultiple);
  }
  for (const auto& [name, multiple] : settings.stepMultiples) {
    const auto index = system.findComponent(name);
    if (!index) {
      invalid("--step-multiple " + name + "=" + std::to_string(multiple) +
              ": the system has no component '" + name + "'");
    }
    if (multiple < 1) {
      invalid("--step-multiple " + name + "=" + std::to_string(multiple) +
              ": the multiple must be a whole number >= 1");
    }
    multiples[*index] = multiple;
  }
  for (std::size_t c = 0; c < multiples.size(); ++c) {
    if (stepCount % multiples[c] != 0) {
      invalid("component '" + system.components[c].name + "' steps every " +
              std::to_string(multiples[c]) + " base steps (" +
              secondsText(multiples[c] * settings.stepSize) + "), which does not divide the run of " +
              std::to_string(stepCount) + " steps: the stop time must be a multiple of every "
              "component's step");
    }
  }
  return multiples;
}

}  // namespace

Master::Master(const LoadedSystem& system, MasterSettings settings)
    : system_(system),
      settings_(std::move(settings)),
      graph_(system),
      order_(master::gaussSeidelOrder(system)),
      stepCount_(wholeStepCount(settings_)),
      propagator_(system, graph_, settings_.loopSolver) {
  multiples_ = resolveMultiples(system, settings_, stepCount_);
  if (!settings_.loopSolving && graph_.hasLoops()) {
    invalid(graph_.firstLoopMessage() + " (loop solving is off: --no-loop-solving)");
  }
}

double Master::timeAt(long k) const {
  if (k >= stepCount_) {
    return settings_.stopTime;
  }
  return settings_.startTime + static_cast<double>(k) * settings_.stepSize;
}

std::vector<bool> Master::dueAt(long k) const {
  std::vector<bool> due(multiples_.size());
  fillDue(k, due);
  return due;
}

void Master::fillDue(long k, std::vector<bool>& due) const {
  for (std::size_t c = 0; c < due.size(); ++c) {
    due[c] = k % multiples_[c] == 0;
  }
}

importer::FmuInstance& Master::instance(std::size_t component) { return instances_.at(component); }

Value Master::read(const VariableRef& ref) {
  return readValue(instance(ref.component), system_.variable(ref));
}

importer::FmuInstance Master::instantiate(std::size_t component) const {
  importer::InstanceSettings instanceSettings;
  instanceSettings.instanceName = system_.components[component].name;
  instanceSettings.sink = settings_.fmuLog;
  return system_.components[component].package->open(std::move(instanceSettings));
}

void Master::initialize() {
  if (initialized_) {
    throw Error(ErrorCode::InvalidState, "the master is already initialised");
  }
  instances_.reserve(system_.components.size());
  for (std::size_t c = 0; c < system_.components.size(); ++c) instances_.push_back(instantiate(c));
  initialized_ = true;
  initializeInstances();
}

void Master::restart(std::vector<Assignment> assignments) {
  if (!initialized_) {
    throw Error(ErrorCode::InvalidState, "restart() before initialize()");
  }
  settings_.assignments = std::move(assignments);
  resetsRefused_ = 0;
  for (std::size_t c = 0; c < instances_.size(); ++c) {
    try {
      instances_[c].reset();  // back to the freshly instantiated state (FMI 2.0 section 2.1.6)
    } catch (const Error& refused) {
      const auto& cs = system_.components[c].description().coSimulation;
      if (cs && cs->canBeInstantiatedOnlyOncePerProcess) {
        cannotRestart_ = true;
        throw Error(ErrorCode::Unsupported, system_.components[c].name + " refused fmi2Reset (" + refused.what() +
                                                ") and can be instantiated only once per process");
      }
      instances_[c] = instantiate(c);  // an FMU that refuses fmi2Reset gets a fresh instance
      ++resetsRefused_;
    }
  }
  propagator_.reset();
  endedBy_.reset();
  endAfterStep_.reset();
  initializeInstances();
}

void Master::initializeInstances() {
  for (importer::FmuInstance& instance : instances_) {
    instance.setupExperiment(settings_.tolerance, settings_.startTime, settings_.stopTime);
  }
  for (importer::FmuInstance& instance : instances_) {
    instance.enterInitializationMode();
  }
  const auto assign = [&](const VariableRef& target, const Value& value, const char* origin) {
    try {
      writeValue(instances_[target.component], system_.variable(target), value);
    } catch (const Error& error) {
      throw Error(error.code(), "setting " + system_.nameOf(target) + " = " +
                                    describeValue(value) + " (" + origin + "): " + error.what());
    }
  };
  for (std::size_t c = 0; c < system_.components.size(); ++c) {
    for (const auto& [index, value] : system_.components[c].bindings) {
      assign({c, index}, value, "parameter binding");
    }
  }
  for (const Assignment& assignment : settings_.assignments) {
    assign(assignment.target, assignment.value, "--set");
  }
  const std::vector<bool> all(system_.components.size(), true);
  propagator_.propagate(instances_, all, settings_.startTime);
  for (importer::FmuInstance& instance : instances_) {
    instance.exitInitializationMode();
  }
  propagator_.propagate(instances_, all, settings_.startTime);
  step_ = 0;
  due_.assign(system_.components.size(), false);
}

bool Master::stepComponent(std::size_t component) {
  importer::FmuInstance& instance = instances_[component];
  const double time = timeAt(step_);
  const double size = multiples_[component] * settings_.stepSize;
  const std::string& name = system_.components[component].name;
  const auto lastMessage = [&] {
    const std::string line = instance.lastLogLine();
    return line.empty() ? std::string("; the FMU logged no message")
                        : "; last FMU message: " + line;
  };
  importer::StepResult result = importer::StepResult::Completed;
  try {
    result = instance.doStep(time, size);
  } catch (const importer::FmuCallError& error) {
    throw StepFailure(name, time, error.status(),
                      "component '" + name + "' failed the step from t = " + secondsText(time) +
                          " (" + error.statusName() + ")" + lastMessage());
  }
  if (result == importer::StepResult::Discarded) {
    if (instance.terminatedAfterDiscard()) {
      endedBy_ = EndRequest{name, time};
      return false;
    }
    throw StepFailure(name, time, fmi2Discard,
                      "component '" + name + "' discarded the step from t = " + secondsText(time) +
                          " (" + instance.statusName(fmi2Discard) + ")" + lastMessage());
  }
  if (instance.endsSimulation() && !endAfterStep_) {
    // FMI 3.0: the step (and its event iteration) completed, and the FMU asks to end here.
    endAfterStep_ = EndRequest{name, timeAt(step_ + 1), true};
  }
  return true;
}

void Master::advance() {
  if (!initialized_) {
    throw Error(ErrorCode::InvalidState, "advance() before initialize()");
  }
  if (finished()) {
    throw Error(ErrorCode::InvalidState, "advance() after the stop time");
  }
  std::vector<bool>& due = due_;  // sized at initialisation: nothing is allocated per step
  fillDue(step_, due);
  if (settings_.algorithm == Algorithm::Jacobi) {
    for (std::size_t c = 0; c < instances_.size(); ++c) {
      if (due[c] && !stepComponent(c)) {
        return;  // a component ended the simulation at t_k
      }
    }
  } else {
    for (const std::size_t c : order_) {
      if (due[c]) {
        propagator_.refreshInputs(instances_, c);
        if (!stepComponent(c)) {
          return;  // a component ended the simulation at t_k
        }
      }
    }
  }
  ++step_;
  fillDue(step_, due);
  propagator_.propagate(instances_, due, timeAt(step_));
  if (endAfterStep_) {
    endedBy_ = std::move(endAfterStep_);  // the run ends at t_{k+1}, after its propagation
    endAfterStep_.reset();
  }
}

void Master::terminate() {
  for (importer::FmuInstance& instance : instances_) {
    instance.terminate();
  }
}

}  // namespace flexarm::master
