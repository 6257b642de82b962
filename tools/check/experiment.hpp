#pragma once
// What a runtime check runs: the experiment (times and step), the inputs it sets and the variables
// it records, worked out in the parent from the description and the cross-check files, then used
// unchanged by every child process.
//
// The experiment is the FMU's DefaultExperiment (FMI 2.0 section 2.2.5) unless a _ref.opt says
// otherwise: start (else 0), stop (else start + 1), step (else (stop - start) / 500, FMPy's default
// output interval), tolerance (RelTol, else the DefaultExperiment's, else none). Communication
// points are t_k = t0 + k h from the integer k; when h does not divide the run the last step is
// shortened to land on the stop time.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "modelDescription/model_description.hpp"
#include "tools/check/cross_check_files.hpp"
#include "tools/check/finding.hpp"
#include "tools/check/input_signals.hpp"
#include "tools/check/result_comparison.hpp"

namespace flexarm::check {

struct ExperimentPlan {
  double startTime = 0.0;
  double stopTime = 1.0;
  double stepSize = 1e-3;
  std::optional<double> tolerance;
  long steps = 0;

  double time(long k) const;      // t_k; t_steps is the stop time exactly
  double stepFrom(long k) const;  // t_k+1 - t_k for the last step, h otherwise
};

// Throws flexarm::Error(InvalidArgument) when stop <= start, the step is not positive, or the run
// would take more than 1e8 steps.
ExperimentPlan planExperiment(const md::DefaultExperiment& defaults, const std::optional<ReferenceOptions>& options);

struct VariableRef {
  std::string name;
  md::VariableType type = md::VariableType::Real;
  std::uint32_t valueReference = 0;
};

// One input the run sets at every communication point: from a column of the input file, or its
// start value when the file has none for it.
struct InputBinding {
  VariableRef variable;
  std::optional<std::size_t> column;  // into ExperimentInputs::signals
  std::string startValue;             // lexical, when there is no column
  // A Real of variability continuous: the only kind a Model Exchange FMU takes in Continuous-Time
  // Mode (the others change at events only, FMI 2.0 section 3.2.3).
  bool continuousTime = false;
};

struct ExperimentInputs {
  std::vector<InputBinding> bindings;
  InputSignals signals;
};

// Every input of the FMU (causality input), from the file where it has a column, else from its
// start value; file columns for tunable parameters are applied too, as FMPy does. A column that
// names no variable, or one that is neither an input nor a tunable parameter, or a String, is an
// error finding "input-file-variables" (cross-check rules 9.1.4: "The variables in this file must
// match the input variables defined in the modelDescription.xml").
ExperimentInputs bindInputs(const md::ModelDescription& description, const std::optional<TimeSeries>& inputFile,
                            const std::string& inputFileName, std::vector<Finding>& findings);

// The recorded variables: every output that is not a String, in description order, then every
// other variable the reference names. A reference column that names no variable is an error
// finding "reference-file-variables" (cross-check rules, appendix B: "All variable names are
// exactly the same as defined in the modelDescription.xml").
std::vector<VariableRef> recordedVariables(const md::ModelDescription& description,
                                           const std::optional<TimeSeries>& reference,
                                           const std::string& referenceFileName, std::vector<Finding>& findings);

// Linear for Real variables, a zero-order hold for the others (FMPy's validate_signal).
std::map<std::string, Interpolation> interpolationOf(const std::vector<VariableRef>& variables);

}  // namespace flexarm::check
