#include "tools/check/check_fmu.hpp"

#include <algorithm>
#include <cstdio>

#include "common/error.hpp"
#include "modelDescription/parser.hpp"
#include "tools/check/archive_rules.hpp"
#include "tools/check/binary_checks.hpp"
#include "tools/check/cross_check_files.hpp"
#include "tools/check/description_checks.hpp"
#include "tools/check/experiment.hpp"
#include "tools/check/fmi3_check.hpp"
#include "tools/check/fmi2_interfaces.hpp"
#include "tools/check/fmu_session.hpp"
#include "tools/check/platform_binaries.hpp"
#include "tools/check/runtime_stages.hpp"
#include "tools/check/schema_location.hpp"
#include "tools/check/termination_guard.hpp"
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
  const TerminationGuard guard;  // first: a signal from here on ends the check cleanly
  const auto start = std::chrono::steady_clock::now();  // of the time budget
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
  if (const auto version = declaredFmiVersion(xml); version && *version == "3.0") {
    // The archive rules are the same ZIP rules; FMI 3.0 states them in section 2.5.
    for (Finding& f : findings)
      if (f.section == "2.3") f = inFmi3(std::move(f)), f.section = "2.5";
    checkFmi3Fmu(fmu, xml, entries, safeArchive, options, start, report);
    return report;
  } else if (version && *version != "2.0") {
    findings.push_back(errorFinding("fmi-version", "2.2.1", "fmiModelDescription",
                                    "fmiVersion is '" + *version +
                                        "'; flexarm checks FMI 2.0 and 3.0 FMUs, so none of the checks apply"));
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
  const std::vector<DeclaredInterface> interfaces = declaredInterfaces(description);
  if (interfaces.empty()) {
    report.stages.push_back("binary and runtime: skipped: the FMU declares neither interface");
    return report;
  }
  if (!safeArchive) {
    report.stages.push_back("binary and runtime: skipped: the archive is not safe to extract");
    return report;
  }
  std::vector<DeclaredInterface> present;
  std::vector<std::string> missingBinaries;
  for (const DeclaredInterface& i : interfaces) {
    const std::string entry = binaryEntryName(i.modelIdentifier);
    if (hasFileEntry(entries, entry)) {
      present.push_back(i);
    } else if (std::find(missingBinaries.begin(), missingBinaries.end(), entry) == missingBinaries.end()) {
      missingBinaries.push_back(entry);
      const bool oneBinary = interfaces.size() == 1 || interfaces[0].modelIdentifier == interfaces[1].modelIdentifier;
      report.stages.push_back("binary and runtime" +
                              (oneBinary ? std::string() : std::string(" (") + toString(i.interface) + ")") +
                              ": skipped: no " + entry);
    }
  }
  if (present.empty()) return report;

  // 3. Binary (sections 2.1.4, 2.3), in a child for each interface.
  importer::TemporaryFolder folder("flexarm-check-");
  try {
    importer::extractArchive(fmu, folder.path());
  } catch (const Error& e) {
    findings.push_back(errorFinding("archive-extract", "2.3", fmu.filename().string(), e.what()));
    report.stages.push_back("binary and runtime: skipped: the archive cannot be extracted");
    return report;
  }
  throwIfInterrupted();
  StageContext context(report, options, start);
  std::vector<DeclaredInterface> usable;
  for (const DeclaredInterface& i : present) {
    const std::string binaryEntry = binaryEntryName(i.modelIdentifier);
    const ChildOutcome loaded = runStage(context, "binary-loadable", "2.3", binaryEntry, [&](ChildChannel& c) {
      checkBinary(folder.path() / binaryEntry, binaryEntry, i.interface, c);
    });
    if (loaded.outOfBudget()) break;
    if (loaded.failure || hasErrors(loaded.findings)) {
      report.stages.push_back("binary: " + binaryEntry + " is not usable for " + toString(i.interface) +
                              "; its runtime checks skipped");
      continue;
    }
    report.stages.push_back("binary: " + binaryEntry + " loads, exports every FMI 2.0 " + toString(i.interface) +
                            " function, version \"2.0\", platform \"default\" (child process)");
    usable.push_back(i);
  }

  // 4. Runtime (sections 2.1.5-2.1.8, 3.2, 4.2), every part in a child of its own.
  if (!usable.empty() && !context.outOfTime("the binary checks")) {
    RuntimeTarget target;
    target.resourceUri = importer::fileUriFromPath(folder.path() / "resources") + "/";
    target.description = description;
    try {
      target.plan = planExperiment(description.defaultExperiment, crossCheck.options);
    } catch (const Error& e) {
      // The DefaultExperiment is a suggestion to the importer (2.2.5), so an unusable one is the
      // checker's lack of a run, not the FMU's fault.
      findings.push_back(infoFinding("default-experiment", "2.2.5", "DefaultExperiment",
                                     std::string(e.what()) + ", so the runtime checks were not run (give a run with "
                                                             "--options REF.opt)"));
      report.stages.push_back("runtime: not run: no experiment to run");
      return report;
    }
    target.inputs = bindInputs(description, crossCheck.inputs, crossCheck.inputName, findings);
    target.recorded = recordedVariables(description, crossCheck.reference, crossCheck.referenceName, findings);
    for (const DeclaredInterface& i : usable) {
      if (context.outOfTime(std::string("the ") + toString(i.interface) + " runtime")) break;
      target.binary = folder.path() / binaryEntryName(i.modelIdentifier);
      if (i.interface == Fmi2Interface::CoSimulation)
        runCoSimulationStages(context, target, crossCheck);
      else
        runModelExchangeStages(context, target, crossCheck);
    }
  }
  finishRuntime(context, !usable.empty());
  throwIfInterrupted();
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
  if (report.modelExchangeComparison) table(*report.modelExchangeComparison, "Model Exchange drive");
  const std::string verdict = std::string(report.passed() ? "passed" : "FAILED") + (report.strict ? " (strict)" : "");
  text += "flexarm check: " + report.fmu.filename().string() + ": " + verdict + ": " + std::to_string(report.errors()) +
          " errors, " + std::to_string(report.warnings()) + " warnings, " + std::to_string(report.infos()) + " infos";
  // The drives that were compared: "passed in both drives", or each drive's verdict.
  std::vector<std::pair<std::string, std::string>> drives;
  const auto add = [&](const std::optional<ComparisonResult>& c, const char* drive, bool ran) {
    if (ran) drives.emplace_back(drive, !c ? "not run" : c->passed ? "passed" : "FAILED");
  };
  const bool coSimulation = report.comparison || report.afterStepComparison;
  add(report.comparison, "master drive", coSimulation);
  add(report.afterStepComparison, "after-step drive", coSimulation);
  add(report.modelExchangeComparison, "Model Exchange drive", report.modelExchangeComparison.has_value());
  if (!drives.empty()) {
    const bool alike = std::all_of(drives.begin(), drives.end(), [&](const auto& d) { return d.second == drives[0].second; });
    text += "; result comparison ";
    if (alike && drives.size() > 1) {
      text += drives[0].second + (drives.size() == 2 ? " in both drives" : " in all " + std::to_string(drives.size()) + " drives");
    } else {
      for (std::size_t i = 0; i < drives.size(); ++i)
        text += (i > 0 ? ", " : "") + drives[i].second + " (" + drives[i].first + ")";
    }
  }
  return text + "\n";
}

}  // namespace flexarm::check
