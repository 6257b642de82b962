// `flexarm check` on FMI 3.0 FMUs (tools/check/fmi3_check.hpp): the nine Reference FMUs 3.0 of
// the Modelica Association (third-party FMUs, read where they are in ../shared, never changed)
// and every project FMU 3.0 pass, and copies of a Reference FMU 3.0 that each break one rule of
// the FMI 3.0 standard fail naming exactly that rule. The function list is compared with the
// standard's own fmi3Functions.h.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <regex>
#include <set>

#include "check_test_support.hpp"
#include "common/error.hpp"
#include "tools/check/archive_rules.hpp"
#include "modelDescription/fmi3_parser.hpp"
#include "tools/check/fmi3_binary_checks.hpp"
#include "tools/check/fmi3_model_exchange_drive.hpp"
#include "tools/importer/platform.hpp"
#include "tools/importer/archive.hpp"

namespace flexarm::check {
namespace {

namespace fs = std::filesystem;
using namespace testing;
using Entries = std::map<std::string, std::string>;
using Rules = std::vector<std::string>;

const fs::path kReference3Folder = FLEXARM_REFERENCE_FMU3_DIR;
const fs::path kFmi3Standard = FLEXARM_FMI3_STANDARD_DIR;

fs::path reference3(const std::string& model) { return kReference3Folder / (model + ".fmu"); }

Entries entriesOf(const fs::path& fmu) {
  Entries entries;
  for (const importer::ArchiveEntry& e : importer::listEntries(fmu))
    if (e.kind == importer::ArchiveEntryKind::File) entries[e.name] = readArchiveEntry(fmu, e.name, std::uint64_t{64} << 20);
  return entries;
}

CheckOptions withSchema() {
  CheckOptions o;
  if (fs::exists(kFmi3Standard / "schema" / "fmi3ModelDescription.xsd")) o.fmi3SchemaFolder = kFmi3Standard / "schema";
  return o;
}

bool hasStage(const CheckReport& report, const std::string& text) {
  return std::any_of(report.stages.begin(), report.stages.end(),
                     [&](const std::string& s) { return s.find(text) != std::string::npos; });
}

Rules rulesOf(const CheckReport& report, Severity severity) { return report.rules(severity); }

TEST(Fmi3Check, TheFunctionListIsTheStandardHeadersDeclarations) {
  const fs::path header = kFmi3Standard / "headers" / "fmi3Functions.h";
  if (!fs::exists(header)) GTEST_SKIP() << "no FMI 3.0 standard at " << kFmi3Standard.string();
  const std::string text = readBytes(header);
  const std::regex declaration(R"(FMI3_Export\s+fmi3\w+TYPE\s+(fmi3\w+);)");
  std::vector<std::string> declared;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), declaration); it != std::sregex_iterator(); ++it)
    declared.push_back((*it)[1]);
  EXPECT_EQ(declared.size(), 75u);
  EXPECT_EQ(fmi3ApiFunctionNames(), declared);
}

// ---- Third-party FMUs that follow the standard: no error ----------------------------------------

class ReferenceFmu3 : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    if (!fs::is_regular_file(reference3(GetParam())))
      GTEST_SKIP() << "the Reference FMU " << reference3(GetParam()).string() << " is not there";
  }
};

TEST_P(ReferenceFmu3, PassesWithEveryStageItsInterfacesAllow) {
  const CheckReport report = checkFmu(reference3(GetParam()), withSchema());
  EXPECT_TRUE(report.passed()) << shown(report);
  EXPECT_EQ(report.errors(), 0u) << shown(report);
  EXPECT_TRUE(hasStage(report, "schema: FMI 3.0 XSD")) << shown(report);
  EXPECT_TRUE(hasStage(report, "0 violations of the FMI 3.0 XSD")) << shown(report);
  EXPECT_TRUE(hasStage(report, "exports all 75 functions of fmi3Functions.h")) << shown(report);
  if (GetParam() == "Clocks") {
    // Scheduled Execution only: checked up to its binary.
    EXPECT_TRUE(hasStage(report, "Scheduled Execution not driven")) << shown(report);
    return;
  }
  EXPECT_TRUE(hasStage(report, "wrong instantiationToken: fmi3InstantiateCoSimulation returns NULL")) << shown(report);
  EXPECT_TRUE(hasStage(report, "the outputs of both drives are identical, bit for bit")) << shown(report);
  EXPECT_TRUE(hasStage(report, "also through a serialised copy: identical rows")) << shown(report);
  EXPECT_TRUE(hasStage(report, "refused with fmi3Error")) << shown(report);
  // Every finding cites the FMI 3.0 standard (or none, for the checker's own budget).
  for (const Finding& f : report.findings) EXPECT_TRUE(f.standard == "3.0" || f.section.empty()) << formatFinding(f);
}

INSTANTIATE_TEST_SUITE_P(Fmi3Check, ReferenceFmu3,
                         ::testing::Values("BouncingBall", "Clocks", "Dahlquist", "Feedthrough", "Resource", "Roberts",
                                           "Stair", "StateSpace", "VanDerPol"));

TEST(Fmi3Check, RobertsHorizonIsBoundedByItsFixedInternalStepAndItsRepeatedEntriesAreWarnings) {
  if (!fs::is_regular_file(reference3("Roberts"))) GTEST_SKIP() << "no Reference FMU Roberts";
  const CheckReport report = checkFmu(reference3("Roberts"), withSchema());
  // stopTime 1e8 s at fixedInternalStepSize 1e-3 s: 1e11 steps; the check runs 1e5 of them.
  EXPECT_EQ(rulesOf(report, Severity::Info), Rules{"default-experiment"}) << shown(report);
  EXPECT_TRUE(hasStage(report, "500 steps of 0.2 s from 1e-05 to 100.00001 s")) << shown(report);
  // The archive holds six entries twice, each copy identical (same size and CRC-32).
  EXPECT_EQ(rulesOf(report, Severity::Warning), Rules{"archive-duplicate-entry"}) << shown(report);
  EXPECT_EQ(report.warnings(), 6u) << shown(report);
}

TEST(Fmi3Check, AFixedParameterSetInStepModeIsOnlyAWarning) {
  // The Reference FMUs accept fmi3SetFloat64 of a fixed parameter in Step Mode, which the state
  // machine does not allow; the standard does not oblige an FMU to detect it.
  if (!fs::is_regular_file(reference3("Dahlquist"))) GTEST_SKIP() << "no Reference FMU Dahlquist";
  const CheckReport report = checkFmu(reference3("Dahlquist"), withSchema());
  EXPECT_EQ(rulesOf(report, Severity::Warning), Rules{"forbidden-call"}) << shown(report);
  EXPECT_TRUE(hasStage(report, "7 of 8 refused with fmi3Error")) << shown(report);
}

TEST(Fmi3Check, TheModelExchangeDriveSeesTheEventsTheFmi2DriveSees) {
  // The same models as the FMI 2.0 Reference FMUs, whose FMI 2.0 Model Exchange drive counts 11
  // state events for BouncingBall and 9 time events for Stair (docs/checker.md).
  for (const auto& [model, events] : std::vector<std::pair<std::string, std::string>>{
           {"BouncingBall", "11 state events, 0 time events"}, {"Stair", "0 state events, 9 time events"}}) {
    if (!fs::is_regular_file(reference3(model))) GTEST_SKIP() << "no Reference FMU " << model;
    const CheckReport report = checkFmu(reference3(model), withSchema());
    EXPECT_TRUE(hasStage(report, "runtime: Model Exchange drive")) << shown(report);
    EXPECT_TRUE(hasStage(report, events)) << shown(report);
  }
}

// Extracts a Reference FMU 3.0 and runs one drive of it in a child, keeping the last row.
std::vector<double> lastRowOf(const std::string& model, bool modelExchange, const fs::path& folder) {
  importer::extractArchive(reference3(model), folder);
  Fmi3Target target;
  target.description = md::parseFmi3ModelDescription(readBytes(folder / "modelDescription.xml"));
  target.binary = folder / importer::hostFmi3BinaryEntryName(model);
  target.plan = planExperiment(target.description.defaultExperiment, std::nullopt);
  selectFmi3Columns(target);
  std::vector<double> last;
  const ChildOutcome run = runInChild(
      [&](ChildChannel& c) {
        if (modelExchange)
          runFmi3ModelExchangeExperiment(target, c);
        else
          runFmi3Drive(target, nullptr, &target.outputs, c);
      },
      ChildLimits{}, [&](std::span<const double> row) { last.assign(row.begin(), row.end()); });
  EXPECT_TRUE(run.finished && run.findings.empty()) << (run.findings.empty() ? "" : formatFinding(run.findings[0]));
  return last;
}

TEST(Fmi3Check, BothDrivesOfDahlquistMeetTheirClosedForms) {
  if (!fs::is_regular_file(reference3("Dahlquist"))) GTEST_SKIP() << "no Reference FMU Dahlquist";
  ScratchFolder scratch;
  fs::create_directories(scratch.path() / "cs");
  fs::create_directories(scratch.path() / "me");
  // Co-simulation: explicit Euler at its fixedInternalStepSize 0.1 over 10 s with k = 1, so
  // x(10) = 0.9^100.
  const std::vector<double> stepped = lastRowOf("Dahlquist", false, scratch.path() / "cs");
  ASSERT_EQ(stepped.size(), 2u);
  EXPECT_DOUBLE_EQ(stepped[0], 10.0);
  EXPECT_NEAR(stepped[1], std::pow(0.9, 100), 1e-12 * std::pow(0.9, 100));
  // Model Exchange: the checker's CVODE at relative tolerance 1e-6 (absolute 1e-6 on the nominal
  // 1), so x(10) = exp(-10) within about 1e-6.
  const std::vector<double> integrated = lastRowOf("Dahlquist", true, scratch.path() / "me");
  ASSERT_EQ(integrated.size(), 2u);
  EXPECT_DOUBLE_EQ(integrated[0], 10.0);
  EXPECT_NEAR(integrated[1], std::exp(-10.0), 2e-6);
}

// ---- The project's FMI 3.0 FMUs: no error, no warning -------------------------------------------

class ProjectFmu3 : public ::testing::TestWithParam<std::string> {};

TEST_P(ProjectFmu3, PassesStrictlyOnEveryPlatformFolder) {
  const fs::path fmu = fs::path(FLEXARM_FMU_OUTPUT_DIR) / "fmi3" / (GetParam() + ".fmu");
  CheckOptions o = withSchema();
  o.strict = true;
  const CheckReport report = checkFmu(fmu, o);
  EXPECT_TRUE(report.passed()) << shown(report);
  EXPECT_TRUE(hasStage(report, "refused with fmi3Error")) << shown(report);
  EXPECT_TRUE(hasStage(report, "the outputs of both drives are identical, bit for bit")) << shown(report);
  EXPECT_TRUE(hasStage(report, "identical rows")) << shown(report);
#ifdef FLEXARM_CROSS_PLATFORMS
  EXPECT_TRUE(hasStage(report, "aarch64-linux (ELF header checked)")) << shown(report);
  EXPECT_TRUE(hasStage(report, "x86_64-windows (PE header checked)")) << shown(report);
#endif
}

INSTANTIATE_TEST_SUITE_P(Fmi3Check, ProjectFmu3,
                         ::testing::Values("FlexibleArm", "RigAdapter", "LqrController", "ComputedTorqueController",
                                           "BangBangTorque", "TwoLinkArm", "TwoLinkComputedTorque", "TwoLinkLqr"));

// ---- Broken copies of a Reference FMU 3.0: each fails naming the rule it breaks -----------------

struct BrokenCopy3 {
  std::string name;
  std::string model;
  std::string broken;  // the rule of the standard, for the failure message
  std::function<void(Entries&)> edit;
  Rules errors;
};
void PrintTo(const BrokenCopy3& copy, std::ostream* out) { *out << copy.name; }

std::string& description(Entries& e) { return e.at("modelDescription.xml"); }

const std::vector<BrokenCopy3>& brokenCopies3() {
  static const std::vector<BrokenCopy3> copies = {
      {"NoModelDescription", "Dahlquist", "modelDescription.xml is required (2.5.1)",
       [](Entries& e) { e.erase("modelDescription.xml"); }, {"model-description-present"}},
      {"NoImplementationAtAll", "Dahlquist", "the FMU carries binaries or sources (2.5.1)",
       [](Entries& e) {
         std::erase_if(e, [](const auto& entry) {
           return entry.first.rfind("binaries/", 0) == 0 || entry.first.rfind("sources/", 0) == 0;
         });
       },
       {"binary-present"}},
      {"NoInstantiationToken", "Dahlquist", "instantiationToken is a required attribute (2.4.1)",
       [](Entries& e) {
         description(e) = std::regex_replace(description(e), std::regex(R"(instantiationToken="[^"]*")"), "");
       },
       {"xml-schema", "model-description-parse"}},
      {"TokenTheBinaryDoesNotKnow", "Dahlquist", "the importer passes the description's instantiationToken (2.4.1)",
       [](Entries& e) {
         description(e) = std::regex_replace(description(e), std::regex(R"(instantiationToken="[^"]*")"),
                                             "instantiationToken=\"{00000000-0000-0000-0000-000000000000}\"");
       },
       {"instantiate"}},
      {"WindowsFolderHoldingALinuxLibrary", "Dahlquist",
       "a binary in binaries/x86_64-windows/ is a PE file for x86-64 (2.5.1.4.1)",
       [](Entries& e) { e["binaries/x86_64-windows/Dahlquist.dll"] = e.at("binaries/x86_64-linux/Dahlquist.so"); },
       {"platform-binary-format"}},
      {"ArmFolderWithoutTheLibrary", "Dahlquist",
       "a platform tuple folder holds the binary the modelIdentifier names (2.5.1.4.1)",
       [](Entries& e) { e["binaries/aarch64-linux/README.txt"] = "built elsewhere\n"; }, {"platform-binary-missing"}},
      {"BinaryThatIsNoSharedLibrary", "Dahlquist", "the binary loads (2.5.1.4)",
       [](Entries& e) { e.at("binaries/x86_64-linux/Dahlquist.so") = "this is not a shared library\n"; },
       {"binary-loadable"}},
  };
  return copies;
}

class BrokenReferenceFmu3 : public ::testing::TestWithParam<BrokenCopy3> {
 protected:
  void SetUp() override {
    if (!fs::is_regular_file(reference3(GetParam().model)))
      GTEST_SKIP() << "the Reference FMU " << reference3(GetParam().model).string() << " is not there";
  }
  ScratchFolder scratch_;
};

TEST_P(BrokenReferenceFmu3, FailsTheCheckNamingTheRuleItBreaks) {
  const BrokenCopy3& copy = GetParam();
  Entries entries = entriesOf(reference3(copy.model));
  copy.edit(entries);
  const fs::path fmu = buildFmu(scratch_.path() / (copy.name + ".fmu"), entries);
  const CheckOptions o = withSchema();
  Rules expected = copy.errors;
  if (!o.fmi3SchemaFolder) std::erase(expected, std::string("xml-schema"));
  const CheckReport report = checkFmu(fmu, o);
  EXPECT_FALSE(report.passed()) << "breaks: " << copy.broken << "\n" << shown(report);
  EXPECT_EQ(errorRules(report), expected) << "breaks: " << copy.broken << "\n" << shown(report);
  // Without a description the version is not known; with one, every error cites FMI 3.0.
  for (const Finding& f : report.findings) {
    if (f.severity == Severity::Error && entries.count("modelDescription.xml") > 0) {
      EXPECT_EQ(f.standard, "3.0") << formatFinding(f);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Fmi3Check, BrokenReferenceFmu3, ::testing::ValuesIn(brokenCopies3()),
                         [](const ::testing::TestParamInfo<BrokenCopy3>& p) { return p.param.name; });

TEST(Fmi3Check, AnFmi2LibraryInAnFmi3ArchiveLacksTheFmi3Functions) {
  // The FMI 2.0 Dahlquist's binary where the FMI 3.0 one belongs: it loads, but exports none of
  // the 75 functions of fmi3Functions.h.
  const fs::path fmi2 = fs::path(FLEXARM_REFERENCE_FMU_DIR) / "Dahlquist.fmu";
  if (!fs::is_regular_file(reference3("Dahlquist")) || !fs::is_regular_file(fmi2))
    GTEST_SKIP() << "no Reference FMUs Dahlquist 2.0 and 3.0";
  ScratchFolder scratch;
  Entries entries = entriesOf(reference3("Dahlquist"));
  entries.at("binaries/x86_64-linux/Dahlquist.so") = readArchiveEntry(fmi2, "binaries/linux64/Dahlquist.so", 64U << 20);
  const CheckReport report = checkFmu(buildFmu(scratch.path() / "mixed.fmu", entries), withSchema());
  EXPECT_EQ(errorRules(report), Rules{"required-functions"}) << shown(report);
  EXPECT_TRUE(hasStage(report, "is not usable; its runtime checks skipped")) << shown(report);
}

TEST(Fmi3Check, AnFmi2PlatformFolderInAnFmi3ArchiveIsAWarning) {
  if (!fs::is_regular_file(reference3("Dahlquist"))) GTEST_SKIP() << "no Reference FMU Dahlquist";
  ScratchFolder scratch;
  Entries entries = entriesOf(reference3("Dahlquist"));
  entries["binaries/linux64/Dahlquist.so"] = entries.at("binaries/x86_64-linux/Dahlquist.so");
  const CheckReport report = checkFmu(buildFmu(scratch.path() / "linux64.fmu", entries), withSchema());
  EXPECT_EQ(report.errors(), 0u) << shown(report);
  const Rules warnings = rulesOf(report, Severity::Warning);
  EXPECT_NE(std::find(warnings.begin(), warnings.end(), "platform-folder"), warnings.end()) << shown(report);
}

TEST(Fmi3Check, ADuplicateEntryWithOtherContentsIsAnError) {
  if (!fs::is_regular_file(reference3("Dahlquist"))) GTEST_SKIP() << "no Reference FMU Dahlquist";
  ScratchFolder scratch;
  flexarm::testing::ZipBuilder zip(scratch.path() / "twice.fmu");
  for (const auto& [name, bytes] : entriesOf(reference3("Dahlquist"))) zip.addFile(name, bytes);
  zip.addFile("documentation/notes.txt", "one\n");
  zip.addFile("documentation/notez.txt", "two\n");  // libzip adds no name twice: renamed below
  zip.close();
  // The name is stored raw in the local header and the central directory, so an equal-length
  // edit of the bytes makes the second entry a second "notes.txt" with other contents.
  std::string bytes = readBytes(scratch.path() / "twice.fmu");
  for (std::size_t at = bytes.find("documentation/notez.txt"); at != std::string::npos;
       at = bytes.find("documentation/notez.txt", at))
    bytes[at + std::string("documentation/note").size()] = 's';
  writeBytes(scratch.path() / "twice.fmu", bytes);
  const CheckReport report = checkFmu(scratch.path() / "twice.fmu", withSchema());
  const Rules errors = errorRules(report);
  EXPECT_NE(std::find(errors.begin(), errors.end(), "archive-duplicate-entry"), errors.end()) << shown(report);
}

TEST(Fmi3Check, AnFmi3SchemaFolderWithoutTheSchemaIsAnErrorNamingTheOption) {
  if (!fs::is_regular_file(reference3("Dahlquist"))) GTEST_SKIP() << "no Reference FMU Dahlquist";
  ScratchFolder scratch;
  CheckOptions o;
  o.fmi3SchemaFolder = scratch.path();
  try {
    (void)checkFmu(reference3("Dahlquist"), o);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::InvalidArgument);
    EXPECT_EQ(std::string(e.what()), "--fmi3-schema '" + scratch.path().string() +
                                         "': the folder holds no fmi3ModelDescription.xsd (give the folder of the "
                                         "FMI 3.0 XSD files)");
  }
}

// ---- Rogue binaries: the runtime rules -----------------------------------------------------------

// The Reference FMU Dahlquist 3.0 with its binary replaced by a variant of rogue_dahlquist3.c.
class RogueFmu3 : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::is_regular_file(reference3("Dahlquist"))) GTEST_SKIP() << "no Reference FMU Dahlquist 3.0";
  }
  CheckReport check(const std::string& variant, bool strict = false) {
    Entries entries = entriesOf(reference3("Dahlquist"));
    entries.at("binaries/x86_64-linux/Dahlquist.so") =
        readBytes(fs::path(FLEXARM_ROGUE3_DIR) / variant / "Dahlquist.so");
    // The rogue binary is co-simulation only.
    description(entries) = std::regex_replace(description(entries), std::regex(R"(<ModelExchange[^>]*/>)"), "");
    CheckOptions o = withSchema();
    o.strict = strict;
    return checkFmu(buildFmu(scratch_.path() / (variant + ".fmu"), entries), o);
  }
  ScratchFolder scratch_;
};

TEST_F(RogueFmu3, TheStrictVariantPassesStrictly) {
  const CheckReport report = check("strict", true);
  EXPECT_TRUE(report.passed()) << shown(report);
  EXPECT_TRUE(hasStage(report, "8 of 8 refused with fmi3Error")) << shown(report);
}

TEST_F(RogueFmu3, AcceptingAnyTokenIsAWarning) {
  const CheckReport report = check("accepts_any_token");
  EXPECT_EQ(report.errors(), 0u) << shown(report);
  EXPECT_EQ(rulesOf(report, Severity::Warning), Rules{"token-refused"}) << shown(report);
}

TEST_F(RogueFmu3, ASuccessfulStepPastTheStopTimeIsAnError) {
  const CheckReport report = check("steps_past_stop");
  EXPECT_EQ(errorRules(report), Rules{"stop-time"}) << shown(report);
}

TEST_F(RogueFmu3, AStateThatDoesNotRestoreXIsAnError) {
  const CheckReport report = check("forgets_state");
  EXPECT_EQ(errorRules(report), Rules{"state-round-trip"}) << shown(report);
}

TEST_F(RogueFmu3, AReadThatChangesTheStateBreaksReadIndependence) {
  const CheckReport report = check("computes_on_read");
  const Rules errors = errorRules(report);
  ASSERT_FALSE(errors.empty()) << shown(report);
  EXPECT_EQ(errors.front(), "read-independence") << shown(report);
}

TEST_F(RogueFmu3, AcceptingEveryCallIsAWarningPerForbiddenCall) {
  const CheckReport report = check("allows_any_call");
  EXPECT_EQ(rulesOf(report, Severity::Warning), Rules{"forbidden-call"}) << shown(report);
  EXPECT_TRUE(hasStage(report, "1 of 8 refused with fmi3Error")) << shown(report);  // only the stop time
}

}  // namespace
}  // namespace flexarm::check
