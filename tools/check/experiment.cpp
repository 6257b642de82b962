#include "tools/check/experiment.hpp"

#include <cmath>
#include <cstdio>

#include "common/error.hpp"
#include "common/number_text.hpp"

namespace flexarm::check {
namespace {

VariableRef refOf(const md::ScalarVariable& v) { return {v.name, v.type, v.valueReference}; }

}  // namespace

double ExperimentPlan::time(long k) const {
  return k >= steps ? stopTime : startTime + static_cast<double>(k) * stepSize;
}

double ExperimentPlan::stepFrom(long k) const { return k + 1 >= steps ? stopTime - time(k) : stepSize; }

ExperimentPlan planExperiment(const md::DefaultExperiment& defaults, const std::optional<ReferenceOptions>& options) {
  ExperimentPlan plan;
  plan.startTime = options ? options->startTime : defaults.startTime.value_or(0.0);
  plan.stopTime = options ? options->stopTime : defaults.stopTime.value_or(plan.startTime + 1.0);
  const double span = plan.stopTime - plan.startTime;
  if (!std::isfinite(plan.startTime) || !std::isfinite(plan.stopTime) || !(span > 0.0))
    throw Error(ErrorCode::InvalidArgument, "the experiment from " + roundedNumber(plan.startTime) + " s to " +
                                                roundedNumber(plan.stopTime) + " s is empty");
  if (options && options->stepSize > 0.0) {
    plan.stepSize = options->stepSize;
  } else if (defaults.stepSize && *defaults.stepSize > 0.0) {
    plan.stepSize = *defaults.stepSize;
  } else {
    plan.stepSize = span / 500.0;
  }
  if (!(plan.stepSize > 0.0) || !std::isfinite(plan.stepSize))
    throw Error(ErrorCode::InvalidArgument, "the step size " + roundedNumber(plan.stepSize) + " s is not positive");
  if (options) {
    plan.tolerance = options->relTol;
  } else if (defaults.tolerance) {
    plan.tolerance = *defaults.tolerance;
  }
  // A remainder below 1e-9 h is rounding, not a real short step.
  const double steps = std::ceil(span / plan.stepSize - 1e-9);
  if (steps > 1e8) throw Error(ErrorCode::InvalidArgument, "the experiment would take more than 1e8 steps");
  plan.steps = std::max(1L, static_cast<long>(steps));
  return plan;
}

ExperimentInputs bindInputs(const md::ModelDescription& d, const std::optional<TimeSeries>& inputFile,
                            const std::string& fileName, std::vector<Finding>& findings) {
  ExperimentInputs inputs;
  std::vector<InputColumn> columns;
  std::vector<const md::ScalarVariable*> columnVariables;
  if (inputFile) {
    for (std::size_t c = 0; c < inputFile->names.size(); ++c) {
      const std::string& name = inputFile->names[c];
      const md::ScalarVariable* v = d.findVariable(name);
      const std::string location = fileName + " column '" + name + "'";
      if (v == nullptr) {
        findings.push_back(errorFinding("input-file-variables", std::string(kCrossCheckSection) + "9.1.4", location,
                                        "no variable of the FMU has this name"));
        continue;
      }
      const bool tunableParameter =
          v->causality == md::Causality::Parameter && v->variability == md::Variability::Tunable;
      if (v->causality != md::Causality::Input && !tunableParameter) {
        findings.push_back(errorFinding("input-file-variables", std::string(kCrossCheckSection) + "9.1.4", location,
                                        "the variable is not an input (causality " +
                                            std::string(md::toString(v->causality)) + ")"));
        continue;
      }
      if (v->type == md::VariableType::String) {
        findings.push_back(errorFinding("input-file-variables", std::string(kCrossCheckSection) + "10", location,
                                        "a String cannot be given in a CSV of numbers"));
        continue;
      }
      const bool continuous = v->type == md::VariableType::Real && v->variability == md::Variability::Continuous;
      columns.push_back({name, !continuous, inputFile->columns[c]});
      columnVariables.push_back(v);
    }
    inputs.signals = InputSignals(inputFile->time, columns);
  }
  auto columnFor = [&](const md::ScalarVariable& v) -> std::optional<std::size_t> {
    for (std::size_t c = 0; c < columnVariables.size(); ++c)
      if (columnVariables[c]->name == v.name) return c;
    return std::nullopt;
  };
  for (const md::ScalarVariable& v : d.modelVariables) {
    const auto column = columnFor(v);
    const bool continuousTime = v.type == md::VariableType::Real && v.variability == md::Variability::Continuous;
    if (v.causality == md::Causality::Input) {
      if (!column && !v.start) continue;  // the rules report the missing start value
      inputs.bindings.push_back({refOf(v), column, v.start.value_or(""), continuousTime});
    } else if (column) {
      inputs.bindings.push_back({refOf(v), column, {}, continuousTime});
    }
  }
  return inputs;
}

std::vector<VariableRef> recordedVariables(const md::ModelDescription& d, const std::optional<TimeSeries>& reference,
                                           const std::string& fileName, std::vector<Finding>& findings) {
  std::vector<VariableRef> recorded;
  auto has = [&](const std::string& name) {
    for (const VariableRef& r : recorded)
      if (r.name == name) return true;
    return false;
  };
  for (const md::ScalarVariable& v : d.modelVariables)
    if (v.causality == md::Causality::Output && v.type != md::VariableType::String) recorded.push_back(refOf(v));
  if (reference) {
    for (const std::string& name : reference->names) {
      const md::ScalarVariable* v = d.findVariable(name);
      const std::string location = fileName + " column '" + name + "'";
      if (v == nullptr) {
        findings.push_back(errorFinding("reference-file-variables", std::string(kCrossCheckSection) + "10", location,
                                        "no variable of the FMU has this name"));
      } else if (v->type == md::VariableType::String) {
        findings.push_back(errorFinding("reference-file-variables", std::string(kCrossCheckSection) + "10", location,
                                        "a String variable cannot be compared"));
      } else if (!has(name)) {
        recorded.push_back(refOf(*v));
      }
    }
  }
  return recorded;
}

std::map<std::string, Interpolation> interpolationOf(const std::vector<VariableRef>& variables) {
  std::map<std::string, Interpolation> kinds;
  for (const VariableRef& v : variables)
    kinds[v.name] = v.type == md::VariableType::Real ? Interpolation::Linear : Interpolation::ZeroOrderHold;
  return kinds;
}

}  // namespace flexarm::check
