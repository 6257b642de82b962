#pragma once
// `flexarm check FMU`: the compliance check of any FMI 2.0 FMU, co-simulation or Model Exchange
// or both, stage by stage (each stage's rules are listed in its header); an FMI 3.0 FMU goes
// through the same stages with the FMI 3.0 rules after the archive stage (fmi3_check.hpp):
//   0. schema        schema_location.hpp           (which XSD validates the description)
//   1. archive       archive_rules.hpp             (FMI 2.0 section 2.3)
//   2. description   description_checks.hpp        (section 2.2: version, XSD, semantic rules)
//   3. binary        binary_checks.hpp             (sections 2.1.4, 2.3), for each interface
//   4. runtime       runtime_checks.hpp, read_independence.hpp, state_round_trip.hpp,
//                    call_sequence_probes.hpp (sections 2.1.5-2.1.8, 4.2) for co-simulation, each
//                    part in its own child process; the experiment runs in the master drive and
//                    in the after-step drive of FMPy and fmusim (fmu_session.hpp); for Model
//                    Exchange the wrong GUID and the drive of model_exchange_drive.hpp (3.2)
//   5. comparison    result_comparison.hpp         (the FMI cross-check rule), with --reference,
//                    for each drive, row by row as the drive runs
// A stage that cannot run (no safe archive, no loadable binary) says why, and the later stages
// are skipped; so does what is not checked for an interface. An error breaks a "must" of the
// standard; a warning is allowed by it but worth knowing. The check passes when no finding is an
// error, and with `strict` when no finding is an error or a warning.
//
// Bounded in time and memory whatever the FMU does: a call that hangs is stopped after
// `timeout` (a probe's after `probeTimeout`), the whole check ends at `budget` (what is not run
// then is named), and no stage keeps a run's rows (isolation.hpp). A SIGINT, SIGTERM or SIGHUP
// during the check ends it cleanly (termination_guard.hpp): checkFmu throws CheckInterrupted.
#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "tools/check/finding.hpp"
#include "tools/check/result_comparison.hpp"

namespace flexarm::check {

struct CheckOptions {
  // --schema; without it the search of schema_location.hpp.
  std::optional<std::filesystem::path> schemaFolder;
  // --fmi3-schema, for FMI 3.0 FMUs (fmi3_check.hpp); without it the same search for the 3.0 XSD.
  std::optional<std::filesystem::path> fmi3SchemaFolder;
  std::optional<std::filesystem::path> referenceFile;  // <Model>_ref.csv
  std::optional<std::filesystem::path> inputFile;      // <Model>_in.csv (else next to the reference)
  std::optional<std::filesystem::path> optionsFile;    // <Model>_ref.opt (else next to the reference)
  ComparisonSettings comparison;
  // --timeout: a call into the FMU that does not return for this long hangs (in any run).
  std::chrono::milliseconds timeout{std::chrono::seconds(60)};
  // --probe-timeout: the same for the calls of a call-sequence probe, which a guarded FMU refuses at once.
  std::chrono::milliseconds probeTimeout{std::chrono::seconds(5)};
  // --budget: the whole check; what has not run when it ends is not run.
  std::chrono::milliseconds budget{std::chrono::seconds(600)};
  bool strict = false;  // --strict: warnings count as errors
};

// The compile-time default schema folder: ${source}/../shared/fmi2-schema unless configured.
std::filesystem::path defaultSchemaFolder();

struct CheckReport {
  std::filesystem::path fmu;
  std::vector<Finding> findings;
  std::vector<std::string> stages;  // what each stage did, or why it was skipped; the schema first
  std::optional<ComparisonResult> comparison;               // of the master drive's rows
  std::optional<ComparisonResult> afterStepComparison;      // of the after-step drive's rows
  std::optional<ComparisonResult> modelExchangeComparison;  // of the Model Exchange drive's rows
  std::string referenceName;
  bool strict = false;

  std::size_t errors() const { return countFindings(findings, Severity::Error); }
  std::size_t warnings() const { return countFindings(findings, Severity::Warning); }
  std::size_t infos() const { return countFindings(findings, Severity::Info); }
  bool passed() const { return errors() == 0 && (!strict || warnings() == 0); }
  // The rules of the findings with this severity, in order, each once.
  std::vector<std::string> rules(Severity severity = Severity::Error) const;
};

// Problems of the FMU are findings; problems of the checker's own inputs (no such FMU file, an
// unreadable reference or options file, a schema folder given with --schema that has no schema)
// throw flexarm::Error; a termination signal throws CheckInterrupted (termination_guard.hpp).
CheckReport checkFmu(const std::filesystem::path& fmu, const CheckOptions& options = {});

// The stages (the schema line first), the findings (one line each), a comparison table per drive
// and a summary line: "flexarm check: FlexibleArm.fmu: passed: 0 errors, 0 warnings, 0 infos",
// with "(strict)" after the verdict under --strict.
std::string formatCheckReport(const CheckReport& report);

}  // namespace flexarm::check
