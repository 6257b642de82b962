#pragma once
// One FMI cross-check set of a project FMU (FMI Cross-Check rules 4.1, section 9.1.4): the
// reference result, the input signals when the FMU has inputs, the options of the run and a
// README saying how the reference was computed. Every reference comes from an independent run of
// the model and controller libraries, never from the FMU: the FMU's parameters at their start
// values, driven through the same sequence a co-simulation master uses (inputs of t_k set, the
// variables read, then a step of h; FMI 2.0 section 4.2.4), with the FMU's time after a step being
// t_k + h (section 4.2.2).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "tools/check/cross_check_files.hpp"
#include "tools/check/experiment.hpp"

namespace flexarm::crosscheck {

struct CrossCheckSet {
  std::string model;  // the FMU's modelIdentifier: the folder and file names
  check::ReferenceOptions options;
  check::TimeSeries reference;             // at most 10 variables
  std::optional<check::TimeSeries> inputs;
  std::string readme;                      // how the reference was computed (Markdown)
};

// The experiment the checker and FMPy run for these options.
check::ExperimentPlan planOf(const check::ReferenceOptions& options);

// A series with these column names and no rows yet.
check::TimeSeries emptySeries(const std::vector<std::string>& names);
void appendRow(check::TimeSeries& series, double time, const std::vector<double>& values);

// Writes <folder>/<model>/<model>_ref.csv (12 significant digits), <model>_in.csv (17 digits:
// the FMU must see exactly the values the reference used), <model>_ref.opt and README.md. A
// reference larger than the rules' 1 MB keeps every n-th row (and the last) for the smallest n
// that fits. Throws flexarm::Error(Io) when a file cannot be written, InvalidArgument for more
// than 10 reference variables or an input file over 1 MB.
void writeCrossCheckSet(const CrossCheckSet& set, const std::filesystem::path& folder);

// The sets, one per project FMU (see their .cpp files).
CrossCheckSet bangBangTorqueCrossCheck();
CrossCheckSet flexibleArmCrossCheck();
CrossCheckSet twoLinkArmCrossCheck();
CrossCheckSet rigAdapterCrossCheck();
CrossCheckSet lqrControllerCrossCheck();
CrossCheckSet computedTorqueControllerCrossCheck();
CrossCheckSet twoLinkComputedTorqueCrossCheck();
CrossCheckSet twoLinkLqrCrossCheck();

}  // namespace flexarm::crosscheck
