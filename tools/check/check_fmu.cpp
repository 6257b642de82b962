#include "tools/check/check_fmu.hpp"

#include <algorithm>
#include <cstdio>

#include "common/error.hpp"
#include "modelDescription/parser.hpp"
#include "tools/check/archive_rules.hpp"
#include "tools/check/platform_binaries.hpp"
#include "tools/check/binary_checks.hpp"
#include "tools/check/call_sequence_probes.hpp"
#include "tools/check/cross_check_files.hpp"
#include "tools/check/description_checks.hpp"
#include "tools/check/experiment.hpp"
#include "tools/check/fmu_session.hpp"
#include "tools/check/isolation.hpp"
#include "tools/check/read_independence.hpp"
#include "tools/check/runtime_checks.hpp"
#include "tools/check/schema_location.hpp"
#include "tools/check/state_round_trip.hpp"
#include "tools/importer/archive.hpp"
#include "tools/importer/resource_uri.hpp"
#include "tools/importer/temporary_folder.hpp"

#ifndef FLEXARM_CHECK_DEFAULT_SCHEMA_DIR
#define FLEXARM_CHECK_DEFAULT_SCHEMA_DIR ""
#endif

namespace flexarm::check {
namespace {

namespace fs = std::filesystem;

constexpr std::uint64_t kMaxDescriptionBytes = 64U << 20;  // the parser's own limit
constexpr std::uint64_t kMaxForeignBinaryBytes = 512U << 20;  // read for its header only

std::string percent(double fraction) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.1f %%", 100.0 * fraction);
  return buffer;
}

bool hasErrors(const std::vector<Finding>& findings) { return countFindings(findings, Severity::Error) > 0; }

// The files of the cross-check set the user gave, or found next to the reference.
struct CrossCheckInputs {
  std::optional<TimeSeries> reference, inputs;
  std::optional<ReferenceOptions> options;
  std::string referenceName, inputName, optionsName;
};

std::optional<fs::path> sibling(const fs::path& reference, const std::string& suffix) {
  const std::string name = reference.filename().string();
  const std::string marker = "_ref.csv";
  if (name.size() <= marker.size() || name.compare(name.size() - marker.size(), marker.size(), marker) != 0)
    return std::nullopt;
  const fs::path candidate = reference.parent_path() / (name.substr(0, name.size() - marker.size()) + suffix);
  std::error_code ignored;
  return fs::is_regular_file(candidate, ignored) ? std::optional<fs::path>(candidate) : std::nullopt;
}

CrossCheckInputs readCrossCheckInputs(const CheckOptions& o, std::vector<std::string>& stages) {
  CrossCheckInputs in;
  std::optional<fs::path> inputFile = o.inputFile, optionsFile = o.optionsFile;
  if (o.referenceFile) {
    in.reference = readCrossCheckCsv(*o.referenceFile);
    in.referenceName = o.referenceFile->filename().string();
    if (!inputFile && (inputFile = sibling(*o.referenceFile, "_in.csv")))
      stages.push_back("cross-check set: using " + inputFile->filename().string() + " next to the reference");
    if (!optionsFile && (optionsFile = sibling(*o.referenceFile, "_ref.opt")))
      stages.push_back("cross-check set: using " + optionsFile->filename().string() + " next to the reference");
  }
  if (inputFile) {
    in.inputs = readCrossCheckCsv(*inputFile);
    in.inputName = inputFile->filename().string();
  }
  if (optionsFile) {
    in.options = readReferenceOptions(*optionsFile);
    in.optionsName = optionsFile->filename().string();
  }
  return in;
}

// Runs a child and folds its outcome into the report; a crash or hang is an error of `rule`.
ChildOutcome runStage(CheckReport& report, const std::string& rule, const std::string& section,
                      const std::string& location, const std::function<void(ChildChannel&)>& body,
                      std::chrono::milliseconds timeout) {
  ChildOutcome outcome = runInChild(body, timeout);
  appendUnique(report.findings, outcome.findings);
  if (outcome.failure) {
    report.findings.push_back(errorFinding(rule, section, location,
                                           "the FMU " + *outcome.failure +
                                               (outcome.lastProgress.empty() ? std::string()
                                                                             : " (in " + outcome.lastProgress + ")")));
  }
  return outcome;
}

// The FMI cross-check comparison of one drive's rows with the reference; the same rule for both
// drives, so that an FMU passes only when FMPy's and fmusim's way of driving it passes too.
void compareRun(CheckReport& report, const RuntimeTarget& target, const ChildOutcome& run, DriveMode drive,
                const CheckOptions& options, const CrossCheckInputs& crossCheck) {
  if (!crossCheck.reference) return;
  TimeSeries result;
  for (const VariableRef& v : target.recorded) result.names.push_back(v.name);
  result.columns.assign(result.names.size(), {});
  for (const std::vector<double>& row : run.rows) {
    if (row.size() != result.names.size() + 1) continue;
    result.time.push_back(row[0]);
    for (std::size_t c = 0; c < result.names.size(); ++c) result.columns[c].push_back(row[c + 1]);
  }
  ComparisonResult comparison =
      compareWithReference(result, *crossCheck.reference, interpolationOf(target.recorded), options.comparison);
  // validate_result(stop_time=...): a run that stopped early fails whatever its samples say.
  const bool reachedStop = !result.time.empty() && result.time.back() >= target.plan.stopTime;
  const std::string section = std::string(kCrossCheckSection) + "9.2";
  const std::string driveName(toString(drive));
  for (const VariableComparison& v : comparison.variables) {
    if (v.passed && reachedStop) continue;
    std::string message = percent(v.fraction) + " of " + std::to_string(v.samples) +
                          " samples are outside the band (fails at " +
                          percent(options.comparison.maxOutsideFraction) + ")";
    if (v.firstOutsideTime) message += "; the first at t = " + formatTime(*v.firstOutsideTime);
    if (!reachedStop) message = "the run did not reach the stop time; " + message;
    report.findings.push_back(errorFinding("result-comparison", section,
                                           crossCheck.referenceName + " '" + v.name + "', " + driveName, message));
  }
  if (comparison.variables.empty())
    report.findings.push_back(errorFinding("result-comparison", section, crossCheck.referenceName + ", " + driveName,
                                           "no variable of the reference was compared"));
  if (!reachedStop) comparison.passed = false;
  (drive == DriveMode::Master ? report.comparison : report.afterStepComparison) = std::move(comparison);
  report.referenceName = crossCheck.referenceName;
}

std::string runSummary(const ChildOutcome& run, const RuntimeTarget& target) {
  return std::to_string(run.rows.size()) + " rows of " + std::to_string(target.recorded.size()) + " variables";
}

// The read-independence rule (read_independence.hpp): both runs over every readable variable;
// when the FMU refuses one of those reads, or a run fails, run 1 over the recorded variables
// against the after-step drive's rows.
void checkReadIndependence(CheckReport& report, const RuntimeTarget& target, const ChildOutcome& afterStep,
                           const CheckOptions& options) {
  RuntimeTarget everything = target;
  everything.recorded = readableVariables(target.description);
  const ChildOutcome extraAll = runInChild([&](ChildChannel& c) { runWithExtraReads(everything, c); }, options.timeout);
  const ChildOutcome afterAll =
      runInChild([&](ChildChannel& c) { runAfterStepExperiment(everything, c); }, options.timeout);
  const auto clean = [](const ChildOutcome& o) {
    return o.finished && !o.failure &&
           std::none_of(o.findings.begin(), o.findings.end(), [](const Finding& f) { return f.severity == Severity::Error; });
  };
  if (clean(extraAll) && clean(afterAll)) {
    const std::optional<Finding> finding = compareAfterStepReads(extraAll.rows, afterAll.rows, everything.recorded);
    if (finding) report.findings.push_back(*finding);
    report.stages.push_back("read independence: the after-step values of all " +
                            std::to_string(everything.recorded.size()) +
                            " variables that are not Strings, with the master's reads before each step, " +
                            (finding ? "differ from" : "are identical to") + " those without (child processes)");
    return;
  }
  const ChildOutcome extra = runStage(report, "call-status", "4.2.4", "the default experiment with extra reads",
                                      [&](ChildChannel& c) { runWithExtraReads(target, c); }, options.timeout);
  if (extra.failure || afterStep.failure || !extra.finished || !afterStep.finished) {
    report.stages.push_back("read independence: not compared: a run did not finish");
    return;
  }
  const std::optional<Finding> finding = compareAfterStepReads(extra.rows, afterStep.rows, target.recorded);
  if (finding) report.findings.push_back(*finding);
  report.stages.push_back("read independence: the FMU does not let every variable be read, so over the " +
                          std::to_string(target.recorded.size()) + " recorded variables: the after-step values " +
                          "with the master's reads before each step " +
                          (finding ? "differ from" : "are identical to") + " those without (child processes)");
}

void runRuntimeStages(CheckReport& report, const RuntimeTarget& target, const CheckOptions& options,
                      const CrossCheckInputs& crossCheck) {
  const ExperimentPlan& plan = target.plan;
  const md::CoSimulationCapabilities& cs = *target.description.coSimulation;

  std::size_t before = report.errors();
  runStage(report, "guid-refused", "2.1.5", "fmi2Instantiate",
           [&](ChildChannel& c) { checkGuidRefused(target, c); }, options.timeout);
  report.stages.push_back(std::string("wrong GUID: fmi2Instantiate with ") + kWrongGuid +
                          (report.errors() == before ? " returns NULL" : " is not refused") + " (child process)");

  const ChildOutcome run = runStage(report, "call-status", "4.2.4", "the default experiment",
                                    [&](ChildChannel& c) { runDefaultExperiment(target, c); }, options.timeout);
  std::string inputs = target.inputs.bindings.empty()
                           ? std::string("no inputs")
                           : std::to_string(target.inputs.bindings.size()) + " input(s) from " +
                                 (crossCheck.inputs ? crossCheck.inputName : std::string("their start values"));
  report.stages.push_back("runtime: " + std::to_string(plan.steps) + " steps of " + formatTime(plan.stepSize) +
                          " s from " + formatTime(plan.startTime) + " to " + formatTime(plan.stopTime) + " s, " +
                          inputs + "; master drive (set the inputs of t_k, read, step): " + runSummary(run, target) +
                          " (child process)");

  const bool instantiable = std::none_of(run.findings.begin(), run.findings.end(),
                                         [](const Finding& f) { return f.rule == "instantiate"; });
  if (!instantiable) {
    compareRun(report, target, run, DriveMode::Master, options, crossCheck);
    report.stages.push_back("after-step drive, read independence, state round trip and call-sequence probes: "
                            "skipped: fmi2Instantiate refuses the description's GUID");
    return;
  }
  const ChildOutcome afterStep =
      runStage(report, "call-status", "4.2.4", "the default experiment in the after-step drive",
               [&](ChildChannel& c) { runAfterStepExperiment(target, c); }, options.timeout);
  report.stages.push_back("runtime: after-step drive (set the inputs of t_k, step, read after the step, as FMPy and "
                          "fmusim): " +
                          runSummary(afterStep, target) + " (child process)");
  compareRun(report, target, run, DriveMode::Master, options, crossCheck);
  compareRun(report, target, afterStep, DriveMode::AfterStep, options, crossCheck);
  checkReadIndependence(report, target, afterStep, options);

  if (cs.canGetAndSetFMUstate) {
    before = report.errors();
    runStage(report, "state-round-trip", "2.1.8", "fmi2GetFMUstate/fmi2SetFMUstate",
             [&](ChildChannel& c) { checkStateRoundTrip(target, c); }, options.timeout);
    report.stages.push_back(std::string("state round trip: saved at t = ") + formatTime(plan.time(plan.steps / 2)) +
                            ", restored and run again" +
                            (cs.canSerializeFMUstate ? ", also serialised into this and a second instance" : "") +
                            (report.errors() == before ? ": identical rows" : ": see the findings") +
                            " (child process)");
  } else {
    report.stages.push_back("state round trip: skipped: canGetAndSetFMUstate is false");
  }

  const std::vector<Probe> probes = forbiddenCallProbes(target.description);
  std::size_t refused = 0;
  appendUnique(report.findings, runProbes(target, probes, options.timeout, refused));
  report.stages.push_back("call-sequence probes: " + std::to_string(probes.size()) +
                          " forbidden calls, each on a fresh instance in its own child process: " +
                          std::to_string(refused) + " refused with fmi2Error");

}

}  // namespace

fs::path defaultSchemaFolder() { return fs::path(FLEXARM_CHECK_DEFAULT_SCHEMA_DIR); }

std::vector<std::string> CheckReport::rules(Severity severity) const {
  std::vector<std::string> names;
  for (const Finding& f : findings)
    if (f.severity == severity && std::find(names.begin(), names.end(), f.rule) == names.end())
      names.push_back(f.rule);
  return names;
}

CheckReport checkFmu(const fs::path& fmu, const CheckOptions& options) {
  std::error_code missing;
  if (!fs::is_regular_file(fmu, missing)) throw Error(ErrorCode::Io, "cannot read '" + fmu.string() + "'");
  CheckReport report;
  report.fmu = fmu;
  report.strict = options.strict;
  auto& findings = report.findings;
  const SchemaLocation schema = locateSchema(processSchemaSearch(options.schemaFolder));
  report.stages.push_back(describeSchemaLocation(schema));
  const CrossCheckInputs crossCheck = readCrossCheckInputs(options, report.stages);

  // 1. Archive (section 2.3).
  std::vector<importer::ArchiveEntry> entries;
  try {
    entries = importer::listEntries(fmu);
  } catch (const Error& e) {
    findings.push_back(errorFinding("archive-readable", "2.3", fmu.filename().string(), e.what()));
    report.stages.push_back("archive: unreadable; nothing else checked");
    return report;
  }
  const std::vector<Finding> archiveFindings = checkArchiveEntries(entries);
  appendUnique(findings, archiveFindings);
  const bool safeArchive = !hasErrors(archiveFindings);
  report.stages.push_back("archive: " + std::to_string(entries.size()) + " entries" +
                          (safeArchive ? ", all inside the FMU's folder" : ", with problems"));
  if (!hasFileEntry(entries, kModelDescriptionEntry)) return report;

  // 2. Description (section 2.2).
  std::string xml;
  try {
    xml = readArchiveEntry(fmu, kModelDescriptionEntry, kMaxDescriptionBytes);
  } catch (const Error& e) {
    findings.push_back(errorFinding("archive-readable", "2.3", kModelDescriptionEntry, e.what()));
    return report;
  }
  if (const auto version = declaredFmiVersion(xml); version && *version != "2.0") {
    findings.push_back(errorFinding("fmi-version", "2.2.1", "fmiModelDescription",
                                    "fmiVersion is '" + *version +
                                        "'; this is not an FMI 2.0 FMU, so none of the FMI 2.0 checks apply"));
    report.stages.push_back("description: FMI " + *version + "; nothing else checked");
    return report;
  }
  if (schema.folder) {
    const std::vector<Finding> violations = checkSchema(xml, *schema.folder);
    appendUnique(findings, violations);
    report.stages.push_back("description: " + std::to_string(violations.size()) + " violations of the XSD");
  }
  md::ModelDescription description;
  try {
    description = md::parseModelDescription(xml);
  } catch (const Error& e) {
    findings.push_back(errorFinding("model-description-parse", "2.2", "modelDescription.xml", e.what()));
    report.stages.push_back("description: unreadable; nothing else checked");
    return report;
  }
  const std::vector<Finding> semantic = md::checkRules(description);
  appendUnique(findings, semantic);
  report.stages.push_back("description: '" + description.modelName + "', " +
                          std::to_string(description.modelVariables.size()) + " variables, " +
                          std::to_string(countFindings(semantic, Severity::Error)) + " semantic errors (section 2.2)");
  appendUnique(findings, checkBinariesPresent(description, entries));
  const PlatformSummary platforms = checkPlatformBinaries(
      description, entries, [&](const std::string& name) { return readArchiveEntry(fmu, name, kMaxForeignBinaryBytes); });
  appendUnique(findings, platforms.findings);
  report.stages.push_back(platforms.stage);
  if (!description.coSimulation) {
    report.stages.push_back("binary and runtime: skipped: the FMU does not implement co-simulation");
    return report;
  }
  if (!safeArchive) {
    report.stages.push_back("binary and runtime: skipped: the archive is not safe to extract");
    return report;
  }
  const std::string binaryEntry = binaryEntryName(description.coSimulation->modelIdentifier);
  if (!hasFileEntry(entries, binaryEntry)) {
    report.stages.push_back("binary and runtime: skipped: no " + binaryEntry);
    return report;
  }

  // 3. Binary (sections 2.1.4, 2.3), in a child.
  importer::TemporaryFolder folder("flexarm-check-");
  try {
    importer::extractArchive(fmu, folder.path());
  } catch (const Error& e) {
    findings.push_back(errorFinding("archive-extract", "2.3", fmu.filename().string(), e.what()));
    report.stages.push_back("binary and runtime: skipped: the archive cannot be extracted");
    return report;
  }
  const std::size_t errorsBefore = report.errors();
  runStage(report, "binary-loadable", "2.3", binaryEntry,
           [&](ChildChannel& c) { checkBinary(folder.path() / binaryEntry, binaryEntry, c); }, options.timeout);
  if (report.errors() > errorsBefore) {
    report.stages.push_back("binary: " + binaryEntry + " is not usable; runtime checks skipped");
    return report;
  }
  report.stages.push_back("binary: " + binaryEntry + " loads, exports every FMI 2.0 co-simulation function, " +
                          "version \"2.0\", platform \"default\" (child process)");

  // 4. Runtime (sections 2.1.5-2.1.8, 4.2), every part in a child of its own.
  RuntimeTarget target;
  target.binary = folder.path() / binaryEntry;
  target.resourceUri = importer::fileUriFromPath(folder.path() / "resources") + "/";
  target.description = description;
  try {
    target.plan = planExperiment(description.defaultExperiment, crossCheck.options);
  } catch (const Error& e) {
    findings.push_back(errorFinding("default-experiment", "2.2.5", "DefaultExperiment", e.what()));
    return report;
  }
  target.inputs = bindInputs(description, crossCheck.inputs, crossCheck.inputName, findings);
  target.recorded = recordedVariables(description, crossCheck.reference, crossCheck.referenceName, findings);
  runRuntimeStages(report, target, options, crossCheck);
  return report;
}

std::string formatCheckReport(const CheckReport& report) {
  std::string text = "flexarm check " + report.fmu.string() + "\n";
  for (const std::string& stage : report.stages) text += "  " + stage + "\n";
  if (!report.findings.empty()) {
    text += "findings:\n";
    for (const Finding& f : report.findings) text += "  " + formatFinding(f) + "\n";
  }
  const auto table = [&](const ComparisonResult& c, const char* drive) {
    text += std::string("result comparison (") + drive + ") with " + report.referenceName +
            " (FMI cross-check rule as FMPy applies it: band of 10 % of the reference's range, widened over "
            "20 of 1000 resampled points; a variable fails with 10 % of its samples outside):\n";
    for (const VariableComparison& v : c.variables) {
      char line[320];
      std::snprintf(line, sizeof line, "  %-28s %6zu of %6zu samples outside (%s)  largest deviation %.3g (range %.3g)  %s\n",
                    v.name.c_str(), v.outside, v.samples, percent(v.fraction).c_str(), v.largestDeviation, v.range,
                    v.passed ? "passed" : "FAILED");
      text += line;
    }
    for (const std::string& name : c.notInResult) text += "  " + name + ": not recorded, not compared\n";
  };
  if (report.comparison) table(*report.comparison, "master drive");
  if (report.afterStepComparison) table(*report.afterStepComparison, "after-step drive, as FMPy and fmusim");
  const std::string verdict = std::string(report.passed() ? "passed" : "FAILED") + (report.strict ? " (strict)" : "");
  text += "flexarm check: " + report.fmu.filename().string() + ": " + verdict + ": " + std::to_string(report.errors()) +
          " errors, " + std::to_string(report.warnings()) + " warnings, " + std::to_string(report.infos()) + " infos";
  if (report.comparison || report.afterStepComparison) {
    const auto verdictOf = [](const std::optional<ComparisonResult>& c) {
      return !c ? std::string("not run") : c->passed ? std::string("passed") : std::string("FAILED");
    };
    const std::string master = verdictOf(report.comparison), afterStep = verdictOf(report.afterStepComparison);
    text += "; result comparison " +
            (master == afterStep ? master + " in both drives"
                                 : master + " (master drive), " + afterStep + " (after-step drive)");
  }
  return text + "\n";
}

}  // namespace flexarm::check
