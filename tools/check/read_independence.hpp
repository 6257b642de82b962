#pragma once
// The rule "read-independence": reading values must not change what an FMU computes. FMI 2.0
// section 2.1.7 defines fmi2GetXXX as getting the values of variables, and the footnote to
// section 2.1.3 lets an FMU do its calculation inside fmi2GetXXX; section 4.1.2 writes a
// communication step as set u(t_i), fmi2DoStep, get y(t_i+1). The standard has no sentence
// saying that the result must not depend on when or how often the importer reads, but an FMU
// whose result does depends on its importer: flexarm's master reads before every step, FMPy and
// fmusim only after. So the experiment runs twice, each in a child process of its own:
//   1. set the inputs of t_k, read, fmi2DoStep, and read again right after every step (and after
//      initialisation), before the next inputs are set: the master's reads plus the after-step ones;
//   2. set the inputs of t_k, fmi2DoStep, read after every step only (the after-step drive);
// and the after-step reads of both must be identical, bit for bit (NaN equal to NaN). Both runs
// read every variable that is not a String (readableVariables), not only the recorded ones: a
// read that changes a local or a calculated parameter changes what the FMU computes as much. When
// the FMU refuses to read one of them, or a run fails, the rule falls back to the recorded
// variables (run 1 of those against the after-step drive's rows). A difference is an error naming
// the first variable and time that differ. The two runs go at the same time and their rows are
// compared as they come (isolation.hpp, runChildPair), so no run is ever held whole.
#include <optional>
#include <span>

#include "tools/check/fmu_session.hpp"
#include "tools/check/isolation.hpp"
#include "tools/check/row_difference.hpp"

namespace flexarm::check {

inline constexpr const char* kExtraReadsInstanceName = "flexarm-check-reads";

// Every variable that is not a String, in description order: what the two runs read.
std::vector<VariableRef> readableVariables(const md::ModelDescription& description);

// Run 1 in a child: reports only the after-step rows (the master reads are made, not reported).
void runWithExtraReads(const RuntimeTarget& target, ChildChannel& channel);

// The comparison of run 1's rows with run 2's (runAfterStepExperiment), pair by pair, for
// runChildPair: it asks to stop at the first difference.
class ReadComparison {
 public:
  explicit ReadComparison(const std::vector<VariableRef>& compared);
  bool operator()(std::span<const double> withExtraReads, std::span<const double> afterStepOnly);
  // The finding, or nothing when every pair was identical and both runs gave as many rows.
  std::optional<Finding> finding(const PairOutcome& pair) const;

 private:
  const std::vector<VariableRef>& compared_;
  std::optional<RowDifference> difference_;
};

// The error for a difference between run 1 and run 2.
Finding readIndependenceFinding(const RowDifference& difference);

}  // namespace flexarm::check
