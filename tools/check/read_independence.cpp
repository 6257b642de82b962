#include "tools/check/read_independence.hpp"

#include "common/number_text.hpp"
#include "tools/importer/shared_library.hpp"

namespace flexarm::check {

std::vector<VariableRef> readableVariables(const md::ModelDescription& description) {
  std::vector<VariableRef> variables;
  for (const md::ScalarVariable& v : description.modelVariables)
    if (v.type != md::VariableType::String) variables.push_back({v.name, v.type, v.valueReference});
  return variables;
}

void runWithExtraReads(const RuntimeTarget& target, ChildChannel& channel) {
  channel.progress("dlopen");
  const importer::SharedLibrary library(target.binary);
  const importer::Fmi2Functions f = importer::resolveFmi2Functions(library);
  CheckerCallbacks callbacks(kExtraReadsInstanceName);
  FmuSession session(f, target, callbacks, channel);
  if (!session.instantiate(kExtraReadsInstanceName, false)) return;
  if (session.initialise()) {
    const FmuSession::RunEnd end = session.run(
        0,
        [&](const std::vector<double>& row, ReadPoint point) {
          if (point == ReadPoint::AfterStep) channel.row(row);
        },
        true, Reads{true, true});
    if (!session.fatal() && end != FmuSession::RunEnd::Failed) session.terminate();
  }
  session.freeInstance();
  channel.fmuMessages(callbacks.log().messages);
}

ReadComparison::ReadComparison(const std::vector<VariableRef>& compared) : compared_(compared) {}

bool ReadComparison::operator()(std::span<const double> withExtraReads, std::span<const double> afterStepOnly) {
  difference_ = firstCellDifference(withExtraReads, afterStepOnly, compared_);
  return !difference_;
}

std::optional<Finding> ReadComparison::finding(const PairOutcome& pair) const {
  std::optional<RowDifference> d = difference_;
  if (!d && pair.first.rows != pair.second.rows) {
    d = RowDifference{};
    d->firstRows = pair.first.rows;
    d->secondRows = pair.second.rows;
  }
  return d ? std::optional<Finding>(readIndependenceFinding(*d)) : std::nullopt;
}

Finding readIndependenceFinding(const RowDifference& difference) {
  const RowDifference* d = &difference;
  const std::string what =
      d->countOnly()
          ? "the run gives " + std::to_string(d->firstRows) + " rows with those reads and " +
                std::to_string(d->secondRows) + " without them"
          : "'" + d->variable + "' at t = " + formatTime(d->time) + " is " + shortestNumber(d->first) +
                " with those reads and " + shortestNumber(d->second) + " without them";
  return errorFinding(
      "read-independence", "2.1.7", "fmi2GetXXX",
      "reading the variables also after the inputs of each point and before the step, as flexarm's master "
      "does, changes what the FMU computes: " +
          what +
          " (FMPy and fmusim read only after steps); fmi2GetXXX gets the values of variables (section 2.1.7), "
          "and a result that depends on when the importer reads is not the model's");
}

}  // namespace flexarm::check
