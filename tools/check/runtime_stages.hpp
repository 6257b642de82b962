#pragma once
// The stages of `flexarm check` that run the FMU, each part in a child process of its own
// (isolation.hpp), all within the check's time budget:
//   co-simulation   the wrong GUID, the master drive, the after-step drive, the result
//                   comparison of both, the read-independence rule, the FMU-state round trip and
//                   the call-sequence probes (runtime_checks.hpp, read_independence.hpp,
//                   state_round_trip.hpp, call_sequence_probes.hpp);
//   Model Exchange  the wrong GUID and the Model Exchange drive (model_exchange_drive.hpp) with its
//                   result comparison; the stage line names what is not checked for this
//                   interface.
// A part that the budget stops, or that no longer fits in it, is not judged: the stage line says
// so and finishBudget() adds one info "check-budget" naming where the budget ran out. A run's rows
// go straight from the pipe into the comparison (StreamingComparison), never into memory.
#include <chrono>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>

#include "tools/check/check_fmu.hpp"
#include "tools/check/fmu_session.hpp"
#include "tools/check/isolation.hpp"

namespace flexarm::check {

// The files of the cross-check set the user gave, or found next to the reference.
struct CrossCheckInputs {
  std::optional<TimeSeries> reference, inputs;
  std::optional<ReferenceOptions> options;
  std::string referenceName, inputName, optionsName;
};

struct StageContext {
  // The budget runs from `start`, the beginning of the check.
  StageContext(CheckReport& report, const CheckOptions& options, std::chrono::steady_clock::time_point start);

  CheckReport& report;
  const CheckOptions& options;
  ChildLimits limits;       // every run
  ChildLimits probeLimits;  // the call-sequence probes
  std::size_t fmuMessages = 0;  // over every child: did the FMU log at all?
  std::optional<std::string> outOfBudgetIn;  // the part during which the budget ran out

  // True once the budget has run out (and the part that was running is recorded).
  bool outOfTime(const std::string& part);
};

// Runs a child and folds its outcome into the report: its findings; a crash, exit or hang as an
// error of `rule` (a section of `standard`) naming where it happened; running out of the budget as nothing (outOfTime
// then says so). `sink` gets the rows as they come.
ChildOutcome runStage(StageContext& context, const std::string& rule, const std::string& section,
                      const std::string& location, const std::function<void(ChildChannel&)>& body,
                      const RowSink& sink = {}, const char* standard = "2.0");

void runCoSimulationStages(StageContext& context, const RuntimeTarget& target, const CrossCheckInputs& crossCheck);
void runModelExchangeStages(StageContext& context, const RuntimeTarget& target, const CrossCheckInputs& crossCheck);

// The closing findings of the runtime: the info "instance-name-copied" when the runtime ran and
// the FMU logged nothing in any child (the name could not be checked), and "check-budget" when
// the budget ran out.
void finishRuntime(StageContext& context, bool runtimeRan);

}  // namespace flexarm::check
