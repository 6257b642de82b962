#include "tools/check/fmi3_check.hpp"

#include <algorithm>

#include "common/error.hpp"
#include "common/number_text.hpp"
#include "modelDescription/fmi3_parser.hpp"
#include "modelDescription/fmi3_rules.hpp"
#include "modelDescription/xsd_check.hpp"
#include "tools/check/archive_rules.hpp"
#include "tools/check/fmi3_binary_checks.hpp"
#include "tools/check/fmi3_runtime.hpp"
#include "tools/check/platform_binaries.hpp"
#include "tools/check/schema_location.hpp"
#include "tools/check/termination_guard.hpp"
#include "tools/importer/platform.hpp"
#include "tools/importer/temporary_folder.hpp"

namespace flexarm::check {
namespace fmi3_check {

namespace fs = std::filesystem;

constexpr std::uint64_t kMaxForeignBinaryBytes = 512U << 20;  // read for its header only

struct Interface {
  const char* element;  // "CoSimulation"
  std::string modelIdentifier;
};

std::vector<Interface> interfacesOf(const md::Fmi3ModelDescription& d) {
  std::vector<Interface> interfaces;
  if (d.coSimulation) interfaces.push_back({"CoSimulation", d.coSimulation->modelIdentifier});
  if (d.modelExchange) interfaces.push_back({"ModelExchange", d.modelExchange->modelIdentifier});
  if (d.scheduledExecution) interfaces.push_back({"ScheduledExecution", d.scheduledExecution->modelIdentifier});
  return interfaces;
}

// Section 2.5.1.4: the binary of this program's platform tuple for every interface; as in FMI 2.0
// only an error when the folder holds other libraries or the archive no other implementation
// ("sources" or another platform: section 2.5.1 lets an FMU carry either).
std::vector<Finding> binariesPresent(const std::vector<Interface>& interfaces,
                                     const std::vector<importer::ArchiveEntry>& entries) {
  const std::string hostFolder = "binaries/" + std::string(importer::kHostPlatformTuple) + "/";
  const bool otherImplementation = std::any_of(entries.begin(), entries.end(), [&](const importer::ArchiveEntry& e) {
    return e.kind == importer::ArchiveEntryKind::File &&
           (e.name.rfind("sources/", 0) == 0 || (e.name.rfind("binaries/", 0) == 0 && e.name.rfind(hostFolder, 0) != 0));
  });
  const bool hostLibraries = std::any_of(entries.begin(), entries.end(), [&](const importer::ArchiveEntry& e) {
    return e.name.rfind(hostFolder, 0) == 0 && e.name.size() > hostFolder.size() + 3 &&
           e.name.compare(e.name.size() - 3, 3, std::string(importer::kSharedLibrarySuffix)) == 0;
  });
  std::vector<Finding> findings;
  std::vector<std::string> seen;
  for (const Interface& i : interfaces) {
    const std::string entry = importer::hostFmi3BinaryEntryName(i.modelIdentifier);
    if (hasFileEntry(entries, entry) || std::find(seen.begin(), seen.end(), entry) != seen.end()) continue;
    seen.push_back(entry);
    const std::string missing = std::string("is missing: the FMU declares ") + i.element + " with modelIdentifier '" +
                                i.modelIdentifier + "', which names its shared library";
    if (hostLibraries)
      findings.push_back(inFmi3(errorFinding("binary-present", "2.5.1.4", "entry '" + entry + "'",
                                             missing + ", though " + hostFolder +
                                                 " holds other shared libraries: an importer loads the one the "
                                                 "modelIdentifier names and cannot load this FMU")));
    else if (otherImplementation)
      findings.push_back(inFmi3(warningFinding(
          "binary-present", "2.5.1.4", "entry '" + entry + "'",
          missing + " (a warning: the archive holds sources or binaries of another platform, which the standard "
                    "allows, but this flexarm runs " + std::string(importer::kHostPlatformTuple) +
                    " binaries only and cannot check the runtime)")));
    else
      findings.push_back(inFmi3(errorFinding("binary-present", "2.5.1.4", "entry '" + entry + "'",
                                             missing + ", and the archive holds no other implementation (no "
                                                       "sources, no binaries): the FMU implements nothing")));
  }
  return findings;
}

bool hasErrors(const std::vector<Finding>& findings) { return countFindings(findings, Severity::Error) > 0; }

// The checker runs at most this many of the FMU's fixed internal steps (fixedInternalStepSize).
constexpr double kMaxInternalSteps = 1e5;

// The DefaultExperiment, or its first part when it would take the FMU more than kMaxInternalSteps
// of its declared fixedInternalStepSize (an info says so): the experiment is a suggestion to the
// importer (section 2.4.4), and a check needs the calling sequence, not the whole horizon
// (Roberts.fmu of the Reference FMUs suggests 10^8 s at a fixed step of 10^-3 s).
md::DefaultExperiment boundedExperiment(const md::Fmi3ModelDescription& d, std::vector<Finding>& findings) {
  md::DefaultExperiment e = d.defaultExperiment;
  const std::optional<double> fixed = d.coSimulation ? d.coSimulation->fixedInternalStepSize : std::nullopt;
  const double start = e.startTime.value_or(0.0);
  if (!fixed || !(*fixed > 0.0) || !e.stopTime || !((*e.stopTime - start) / *fixed > kMaxInternalSteps)) return e;
  const double stop = start + kMaxInternalSteps * *fixed;
  findings.push_back(inFmi3(infoFinding(
      "default-experiment", "2.4.4", "DefaultExperiment",
      "stopTime " + shortestNumber(*e.stopTime) + " s would take " +
          shortestNumber((*e.stopTime - start) / *fixed) + " internal steps of the fixedInternalStepSize " +
          shortestNumber(*fixed) + " s, so the runtime checks run to t = " + shortestNumber(stop) + " s (" +
          shortestNumber(kMaxInternalSteps) + " internal steps)")));
  e.stopTime = stop;
  if (e.stepSize && *e.stepSize > (stop - start) / 10.0) e.stepSize.reset();
  return e;
}

}  // namespace fmi3_check

void checkFmi3Fmu(const std::filesystem::path& fmu, const std::string& xml,
                  const std::vector<importer::ArchiveEntry>& entries, bool safeArchive, const CheckOptions& options,
                  std::chrono::steady_clock::time_point start, CheckReport& report) {
  using namespace fmi3_check;
  auto& findings = report.findings;
  // The FMI 3.0 schema line replaces the FMI 2.0 one the check began with.
  const SchemaLocation schema = locateSchema(processSchemaSearch(options.fmi3SchemaFolder, kFmi3Schema));
  if (!report.stages.empty()) report.stages.front() = describeSchemaLocation(schema);

  if (schema.folder) {
    const std::vector<std::string> violations = md::validateAgainstFmi3Schema(xml, *schema.folder);
    for (const std::string& v : violations)
      findings.push_back(inFmi3(errorFinding("xml-schema", "2.4", kModelDescriptionEntry, v)));
    report.stages.push_back("description: " + std::to_string(violations.size()) + " violations of the FMI 3.0 XSD");
  }
  md::Fmi3ModelDescription description;
  try {
    description = md::parseFmi3ModelDescription(xml);
  } catch (const Error& e) {
    findings.push_back(inFmi3(errorFinding("model-description-parse", "2.4", kModelDescriptionEntry, e.what())));
    report.stages.push_back("description: unreadable; nothing else checked");
    return;
  }
  const std::vector<Finding> semantic = md::checkFmi3Rules(description);
  appendUnique(findings, semantic);
  report.stages.push_back("description: FMI 3.0 '" + description.modelName + "', " +
                          std::to_string(description.modelVariables.size()) + " variables, " +
                          std::to_string(countFindings(semantic, Severity::Error)) +
                          " semantic errors (sections 2.4, 3.4, 4.4, 5.4)");
  const std::vector<Interface> interfaces = interfacesOf(description);
  appendUnique(findings, binariesPresent(interfaces, entries));
  std::vector<std::string> identifiers;
  for (const Interface& i : interfaces)
    if (std::find(identifiers.begin(), identifiers.end(), i.modelIdentifier) == identifiers.end())
      identifiers.push_back(i.modelIdentifier);
  const PlatformSummary platforms = checkPlatformBinaries(
      identifiers, entries, [&](const std::string& name) { return readArchiveEntry(fmu, name, kMaxForeignBinaryBytes); },
      kFmi3Platforms);
  appendUnique(findings, platforms.findings);
  report.stages.push_back(platforms.stage);
  if (interfaces.empty()) {
    report.stages.push_back("binary and runtime: skipped: the FMU declares no interface");
    return;
  }
  if (!safeArchive) {
    report.stages.push_back("binary and runtime: skipped: the archive is not safe to extract");
    return;
  }
  importer::TemporaryFolder folder("flexarm-check-");
  try {
    importer::extractArchive(fmu, folder.path());
  } catch (const Error& e) {
    findings.push_back(inFmi3(errorFinding("archive-extract", "2.5", fmu.filename().string(), e.what())));
    report.stages.push_back("binary and runtime: skipped: the archive cannot be extracted");
    return;
  }
  throwIfInterrupted();
  StageContext context(report, options, start);
  std::vector<std::string> usable;
  for (const std::string& id : identifiers) {
    const std::string entry = importer::hostFmi3BinaryEntryName(id);
    if (!hasFileEntry(entries, entry)) {
      report.stages.push_back("binary and runtime: skipped for '" + id + "': no " + entry);
      continue;
    }
    const ChildOutcome loaded = runStage(
        context, "binary-loadable", "2.5.1.4", entry,
        [&](ChildChannel& c) { checkFmi3Binary(folder.path() / entry, entry, c); }, {}, "3.0");
    if (loaded.outOfBudget()) break;
    if (loaded.failure || hasErrors(loaded.findings)) {
      report.stages.push_back("binary: " + entry + " is not usable; its runtime checks skipped");
      continue;
    }
    report.stages.push_back("binary: " + entry + " loads, exports all " + std::to_string(fmi3ApiFunctionNames().size()) +
                            " functions of fmi3Functions.h, version \"3.0\" (child process)");
    usable.push_back(id);
  }
  const auto usableFor = [&](const auto& element) {
    return element && std::find(usable.begin(), usable.end(), element->modelIdentifier) != usable.end();
  };
  const bool coSimulationUsable = usableFor(description.coSimulation);
  const bool modelExchangeUsable = usableFor(description.modelExchange);
  if (description.scheduledExecution)
    report.stages.push_back("runtime: Scheduled Execution not driven (the checker drives co-simulation and Model "
                            "Exchange; the master refuses it too)");
  if ((coSimulationUsable || modelExchangeUsable) && !context.outOfTime("the binary checks")) {
    Fmi3Target target;
    std::error_code none;
    if (fs::is_directory(folder.path() / "resources", none))
      target.resourcePath = (folder.path() / "resources").string() + "/";
    target.description = description;
    try {
      target.plan = planExperiment(boundedExperiment(description, findings), std::nullopt);
    } catch (const Error& e) {
      findings.push_back(inFmi3(infoFinding("default-experiment", "2.4.4", "DefaultExperiment",
                                            std::string(e.what()) + ", so the runtime checks were not run")));
      report.stages.push_back("runtime: not run: no experiment to run");
      return;
    }
    selectFmi3Columns(target);
    if (coSimulationUsable) {
      target.binary = folder.path() / importer::hostFmi3BinaryEntryName(description.coSimulation->modelIdentifier);
      runFmi3CoSimulationStages(context, target);
    }
    if (modelExchangeUsable && !context.outOfTime("the co-simulation runtime")) {
      target.binary = folder.path() / importer::hostFmi3BinaryEntryName(description.modelExchange->modelIdentifier);
      runFmi3ModelExchangeStage(context, target);
    }
  }
  if (context.outOfBudgetIn)
    findings.push_back(infoFinding("check-budget", "", "",
                                   "the check's time budget ran out during " + *context.outOfBudgetIn +
                                       "; what had not run by then is not checked (--budget S gives more time)"));
  throwIfInterrupted();
}

}  // namespace flexarm::check
