#pragma once
// The experiment of a project FMU's own cross-check set (tools/crosscheck/): its start, stop and
// step, and its input signals by FMI 2.0 variable, as the tests that drive the packaged FMUs apply
// them (read_independence_test, fmi3_results_test).
#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "modelDescription/model_description.hpp"
#include "tools/check/cross_check_files.hpp"
#include "tools/check/input_signals.hpp"

namespace flexarm::test {

inline std::filesystem::path crossCheckFile(const std::string& model, const std::string& suffix) {
  return std::filesystem::path(FLEXARM_CROSSCHECK_DIR) / model / (model + suffix);
}

struct Experiment {
  check::ReferenceOptions options;
  check::InputSignals signals;
  std::vector<const md::ScalarVariable*> inputs;  // in the order of the signals' columns
  long steps = 0;
  double time(long k) const { return options.startTime + static_cast<double>(k) * options.stepSize; }
};

inline Experiment experimentOf(const md::ModelDescription& d, const std::string& model) {
  Experiment e;
  e.options = check::readReferenceOptions(crossCheckFile(model, "_ref.opt"));
  e.steps = std::lround((e.options.stopTime - e.options.startTime) / e.options.stepSize);
  const std::filesystem::path inputFile = crossCheckFile(model, "_in.csv");
  if (!std::filesystem::exists(inputFile)) return e;
  const check::TimeSeries in = check::readCrossCheckCsv(inputFile);
  std::vector<check::InputColumn> columns;
  for (std::size_t c = 0; c < in.names.size(); ++c) {
    const md::ScalarVariable* v = d.findVariable(in.names[c]);
    if (v == nullptr) throw std::runtime_error(model + ": input file names unknown variable " + in.names[c]);
    e.inputs.push_back(v);
    const bool discrete = v->type != md::VariableType::Real || v->variability != md::Variability::Continuous;
    columns.push_back({in.names[c], discrete, in.columns[c]});
  }
  e.signals = check::InputSignals(in.time, std::move(columns));
  return e;
}

}  // namespace flexarm::test
