// `flexarm check` end to end through the library (tools/check/check_fmu.hpp): the project's FMUs,
// the third-party-style Dahlquist FMUs, the rogue Dahlquist variants (one broken runtime rule
// each) and hand-built archives must each give exactly the expected error rules.
#include "tools/check/check_fmu.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "check_test_support.hpp"
#include "common/error.hpp"
#include "tools/check/cross_check_files.hpp"

namespace flexarm::check {
namespace {

using namespace testing;
using Rules = std::vector<std::string>;

const std::vector<std::string> kProjectFmus = {"FlexibleArm", "TwoLinkArm", "BangBangTorque", "RigAdapter", "LqrController",
                                               "ComputedTorqueController", "TwoLinkComputedTorque", "TwoLinkLqr"};

bool hasStage(const CheckReport& report, const std::string& text) {
  return std::any_of(report.stages.begin(), report.stages.end(),
                     [&](const std::string& s) { return s.find(text) != std::string::npos; });
}

const Finding* findingOf(const CheckReport& report, const std::string& rule, const std::string& location) {
  for (const Finding& f : report.findings)
    if (f.rule == rule && f.location == location) return &f;
  return nullptr;
}

// ---- The project's FMUs ----------------------------------------------------------------------

class ProjectFmu : public ::testing::TestWithParam<std::string> {};

TEST_P(ProjectFmu, HasNoErrorAndNoWarning) {
  const CheckReport report = checkFmu(projectFmu(GetParam()));
  EXPECT_EQ(report.errors(), 0u) << shown(report);
  EXPECT_EQ(report.warnings(), 0u) << shown(report);
  EXPECT_TRUE(hasStage(report, "12 forbidden calls, each on a fresh instance in its own child process: 12 refused"))
      << shown(report);
  EXPECT_TRUE(hasStage(report, "state round trip: saved at")) << shown(report);
}

TEST_P(ProjectFmu, PassesAgainstItsOwnCrossCheckSetAndMatchesItToRounding) {
  const std::string id = GetParam();
  CheckOptions options;
  options.referenceFile = crossCheckFile(id, "_ref.csv");  // _in.csv and _ref.opt are found next to it
  const CheckReport report = checkFmu(projectFmu(id), options);
  EXPECT_EQ(report.errors(), 0u) << shown(report);
  ASSERT_TRUE(report.comparison);
  EXPECT_TRUE(report.comparison->passed) << shown(report);
  // FMPy's and fmusim's drive (read only after steps) must pass the same rule.
  ASSERT_TRUE(report.afterStepComparison);
  EXPECT_TRUE(report.afterStepComparison->passed) << shown(report);
  const Rules errors = errorRules(report);
  EXPECT_EQ(std::count(errors.begin(), errors.end(), "read-independence"), 0) << shown(report);
  const TimeSeries reference = readCrossCheckCsv(crossCheckFile(id, "_ref.csv"));
  EXPECT_TRUE(report.comparison->notInResult.empty());
  ASSERT_EQ(report.comparison->variables.size(), reference.names.size());
  for (std::size_t c = 0; c < reference.names.size(); ++c) {
    const VariableComparison& v = report.comparison->variables[c];
    EXPECT_EQ(v.outside, 0u) << v.name;
    // The reference holds 12 significant digits: beyond their rounding the FMU and the library agree.
    double scale = 0.0;
    for (double y : reference.columns[c]) scale = std::max(scale, std::abs(y));
    EXPECT_LE(v.largestDeviation, 1e-11 * std::max(scale, 1e-300)) << v.name;
  }
}

INSTANTIATE_TEST_SUITE_P(CheckFmu, ProjectFmu, ::testing::ValuesIn(kProjectFmus),
                         [](const ::testing::TestParamInfo<std::string>& parameter) { return parameter.param; });

TEST(CheckFmu, TheArmWithoutItsTorqueInputFailsTheComparisonOfItsHubAngle) {
  ScratchFolder scratch;
  writeBytes(scratch.path() / "zero_in.csv", "\"time\",\"torque\"\n0,0\n3,0\n");
  CheckOptions options;
  options.referenceFile = crossCheckFile("FlexibleArm", "_ref.csv");
  options.inputFile = scratch.path() / "zero_in.csv";
  const CheckReport report = checkFmu(projectFmu("FlexibleArm"), options);
  EXPECT_EQ(errorRules(report), Rules{"result-comparison"}) << shown(report);
  EXPECT_NE(findingOf(report, "result-comparison", "FlexibleArm_ref.csv 'hubAngle', master drive"), nullptr)
      << shown(report);
  EXPECT_NE(findingOf(report, "result-comparison", "FlexibleArm_ref.csv 'hubAngle', after-step drive"), nullptr)
      << shown(report);
}

// ---- The Dahlquist FMUs of tests/data -------------------------------------------------------

TEST(CheckFmu, TheDahlquistFmuOnlyLetsAGetterThroughBeforeInitialisationWhichIsAWarning) {
  // A real finding of the third-party-style test FMU: its fmi2GetReal does not check the state.
  // Section 4.2.4 forbids the importer to make the call; it does not oblige the FMU to refuse it.
  const CheckReport report = checkFmu(dataFmu("dahlquist"));
  EXPECT_EQ(report.errors(), 0u) << shown(report);
  EXPECT_EQ(report.rules(Severity::Warning), Rules{"forbidden-call"}) << shown(report);
  const Finding* f = findingOf(report, "forbidden-call", "fmi2GetReal('x') in state Instantiated");
  ASSERT_NE(f, nullptr) << shown(report);
  EXPECT_EQ(f->section, "4.2.4");
  EXPECT_EQ(f->severity, Severity::Warning);
  EXPECT_NE(f->message.find("returned fmi2OK after fmi2Instantiate: the FMU does not guard this call"),
            std::string::npos)
      << f->message;
  EXPECT_NE(f->message.find("forbids the importer to make this call; the FMU need not refuse it"), std::string::npos)
      << f->message;
  EXPECT_TRUE(report.passed());
}

TEST(CheckFmu, StrictMakesTheWarningOfTheDahlquistFmuFailTheCheck) {
  CheckOptions options;
  options.strict = true;
  const CheckReport report = checkFmu(dataFmu("dahlquist"), options);
  EXPECT_EQ(report.errors(), 0u) << shown(report);
  EXPECT_EQ(report.warnings(), 1u) << shown(report);
  EXPECT_FALSE(report.passed());
  EXPECT_NE(shown(report).find("dahlquist.fmu: FAILED (strict): 0 errors, 1 warnings, 0 infos"), std::string::npos)
      << shown(report);
}

TEST(CheckFmu, StrictPassesAnFmuWithoutWarnings) {
  CheckOptions options;
  options.strict = true;
  const CheckReport report = checkFmu(rogueFmu("rogue_strict_getters"), options);
  EXPECT_TRUE(report.passed()) << shown(report);
  EXPECT_NE(shown(report).find("rogue_strict_getters.fmu: passed (strict): 0 errors, 0 warnings"), std::string::npos)
      << shown(report);
}

TEST(CheckFmu, AMissingFunctionIsNamed) {
  const CheckReport report = checkFmu(dataFmu("dahlquist_without_cancel_step"));
  EXPECT_EQ(errorRules(report), Rules{"required-functions"}) << shown(report);
  // (Not the first finding: without the schema folder an info saying so comes first.)
  const auto missing = std::find_if(report.findings.begin(), report.findings.end(),
                                    [](const Finding& f) { return f.rule == "required-functions"; });
  ASSERT_NE(missing, report.findings.end()) << shown(report);
  EXPECT_NE(missing->message.find("does not export fmi2CancelStep"), std::string::npos) << shown(report);
}

TEST(CheckFmu, AWrongVersionStringIsTheVersionRule) {
  const CheckReport report = checkFmu(dataFmu("dahlquist_reporting_version_1"));
  EXPECT_EQ(errorRules(report), Rules{"version-function"}) << shown(report);
}

TEST(CheckFmu, AStaleGuidIsRefusedByTheBinaryAndStopsTheRuntimeChecks) {
  const CheckReport report = checkFmu(dataFmu("dahlquist_stale_guid"));
  EXPECT_EQ(errorRules(report), Rules{"instantiate"}) << shown(report);
  EXPECT_TRUE(hasStage(report, "skipped: fmi2Instantiate refuses the description's GUID"));
}

TEST(CheckFmu, AnFmi1DescriptionIsTheVersionRuleAlone) {
  const CheckReport report = checkFmu(dataFmu("dahlquist_fmi1"));
  EXPECT_EQ(errorRules(report), Rules{"fmi-version"}) << shown(report);
  EXPECT_EQ(report.findings.size(), 1u);
}

TEST(CheckFmu, AModelExchangeDescriptionOverACoSimulationBinaryLacksTheModelExchangeFunctions) {
  // Declaring ModelExchange alone is valid FMI 2.0; this binary, though, is the co-simulation
  // Dahlquist's and exports none of the functions of section 3.2.
  const CheckReport report = checkFmu(dataFmu("dahlquist_model_exchange_only"));
  EXPECT_EQ(errorRules(report), Rules{"required-functions"}) << shown(report);
  const Finding* f = findingOf(report, "required-functions", "binaries/linux64/dahlquist.so");
  ASSERT_NE(f, nullptr) << shown(report);
  EXPECT_NE(f->message.find("does not export fmi2EnterEventMode, fmi2NewDiscreteStates"), std::string::npos)
      << f->message;
  EXPECT_NE(f->message.find("a Model Exchange FMU must export every function of sections 2.1 and 3.2"),
            std::string::npos)
      << f->message;
}

TEST(CheckFmu, AnFmuWithoutItsBinaryIsTheBinaryRule) {
  const CheckReport report = checkFmu(dataFmu("dahlquist_without_binary"));
  EXPECT_EQ(errorRules(report), Rules{"binary-present"}) << shown(report);
  EXPECT_NE(findingOf(report, "binary-present", "entry 'binaries/linux64/dahlquist.so'"), nullptr) << shown(report);
}

// ---- The rogue Dahlquist variants (tests/check/rogue) -----------------------------------------

TEST(CheckFmu, TheDahlquistFmuWithStrictGettersPassesEveryCheck) {
  const CheckReport report = checkFmu(rogueFmu("rogue_strict_getters"));
  EXPECT_EQ(report.errors(), 0u) << shown(report);
  EXPECT_EQ(report.warnings(), 0u) << shown(report);
}

TEST(CheckFmu, AnFmuThatKeepsTheInstanceNamePointerLogsUnderAFreedName) {
  const CheckReport report = checkFmu(rogueFmu("rogue_keeps_name_pointer"));
  EXPECT_EQ(errorRules(report), Rules{"instance-name-copied"}) << shown(report);
}

TEST(CheckFmu, ANullLogCategoryIsAnError) {
  const CheckReport report = checkFmu(rogueFmu("rogue_null_category"));
  EXPECT_EQ(errorRules(report), Rules{"log-category"}) << shown(report);
  EXPECT_EQ(report.errors(), 1u) << shown(report);  // reported once, though every child saw it
}

TEST(CheckFmu, AnFmuThatAcceptsAnyGuidFailsTheGuidRule) {
  const CheckReport report = checkFmu(rogueFmu("rogue_accepts_any_guid"));
  EXPECT_EQ(errorRules(report), Rules{"guid-refused"}) << shown(report);
  EXPECT_TRUE(hasStage(report, "with {00000000-0000-0000-0000-0000flexarm0} returns an instance: not refused"))
      << shown(report);
}

TEST(CheckFmu, AnExperimentTooLongToRunIsAnInfoNotAnError) {
  // 3 s in steps of 1e-10 s: 3e10 steps, beyond the checker's 1e8; the DefaultExperiment is a
  // suggestion to the importer (2.2.5), so the FMU broke nothing.
  ScratchFolder scratch;
  auto entries = bangBangEntries();
  entries["modelDescription.xml"] =
      replaced(entries["modelDescription.xml"], "stepSize=\"0.001\"", "stepSize=\"1e-10\"");
  const CheckReport report = checkFmu(buildFmu(scratch.path() / "long.fmu", entries));
  EXPECT_EQ(report.errors(), 0u) << shown(report);
  const Finding* f = findingOf(report, "default-experiment", "DefaultExperiment");
  ASSERT_NE(f, nullptr) << shown(report);
  EXPECT_EQ(f->severity, Severity::Info);
  EXPECT_TRUE(hasStage(report, "runtime: not run: no experiment to run")) << shown(report);
}

TEST(CheckFmu, AStateThatIsNotRestoredBreaksTheRoundTripAndTheSerialisedCopy) {
  const CheckReport report = checkFmu(rogueFmu("rogue_forgets_state"));
  EXPECT_EQ(errorRules(report), (Rules{"state-round-trip", "state-serialization"})) << shown(report);
}

TEST(CheckFmu, ACrashOnAForbiddenCallIsAWarningOfThatProbeThatSaysItCrashed) {
  // The importer must not make the call (4.2.4); the standard does not say what the FMU does then.
  const CheckReport report = checkFmu(rogueFmu("rogue_crashes_on_early_step"));
  EXPECT_EQ(report.errors(), 0u) << shown(report);
  EXPECT_EQ(report.rules(Severity::Warning), Rules{"forbidden-call"}) << shown(report);
  const Finding* f = findingOf(report, "forbidden-call", "fmi2DoStep before fmi2EnterInitializationMode");
  ASSERT_NE(f, nullptr) << shown(report);
  EXPECT_EQ(f->severity, Severity::Warning);
  EXPECT_EQ(f->message.rfind("crashed with signal 11", 0), 0u) << f->message;
  EXPECT_NE(f->message.find("on the call: a master that made it by mistake would lose its whole process"),
            std::string::npos)
      << f->message;
}

TEST(CheckFmu, AHangOnAForbiddenCallIsStoppedAtTheProbeTimeoutAndIsAWarning) {
  CheckOptions options;
  options.probeTimeout = std::chrono::seconds(2);
  const CheckReport report = checkFmu(rogueFmu("rogue_hangs_on_early_exit"), options);
  EXPECT_EQ(report.errors(), 0u) << shown(report);
  EXPECT_EQ(report.rules(Severity::Warning), Rules{"forbidden-call"}) << shown(report);
  const Finding* f =
      findingOf(report, "forbidden-call", "fmi2ExitInitializationMode without fmi2EnterInitializationMode");
  ASSERT_NE(f, nullptr) << shown(report);
  EXPECT_EQ(f->message.rfind("did not return within 2 s on the call", 0), 0u) << f->message;
}

// ---- Reading must not change what the FMU computes (read_independence.hpp) ---------------------
// The Dahlquist variants step x_n+1 = 0.75 x_n (k h = 0.25) unless the tunable parameter hold is
// true; the input file sets hold = 1 from t = 1.1 (a discrete signal holds the row before, also at
// a row's own time: hold(1) = 0, hold(1.25) = 1), so in the master drive the steps from t = 1.25
// on keep x = 0.75^5.

constexpr const char* kHoldAfterOneSecond = "\"time\",\"hold\"\n0,0\n1,0\n1.1,1\n2.5,1\n";

TEST(CheckFmu, AnFmuWhoseStepObeysTheLastReadFailsReadIndependence) {
  // rogue_computes_on_read latches hold in fmi2GetReal. Read before each step, the step from
  // t = 1.25 obeys hold(1.25) = 1, so x(1.5) = 0.75^5 = 0.2373046875; read only after steps, it
  // obeys hold(1) = 0, read after the step to 1.25, so x(1.5) = 0.75^6 = 0.177978515625.
  ScratchFolder scratch;
  writeBytes(scratch.path() / "hold_in.csv", kHoldAfterOneSecond);
  CheckOptions options;
  options.inputFile = scratch.path() / "hold_in.csv";
  const CheckReport report = checkFmu(rogueFmu("rogue_computes_on_read"), options);
  EXPECT_EQ(errorRules(report), Rules{"read-independence"}) << shown(report);
  const Finding* f = findingOf(report, "read-independence", "fmi2GetXXX");
  ASSERT_NE(f, nullptr) << shown(report);
  EXPECT_EQ(f->section, "2.1.7");
  EXPECT_NE(f->message.find("'x' at t = 1.5 is 0.2373046875 with those reads and 0.177978515625 without them"),
            std::string::npos)
      << f->message;
}

TEST(CheckFmu, AnFmuThatObeysItsSettersKeepsReadIndependenceUnderTheSameInputs) {
  ScratchFolder scratch;
  writeBytes(scratch.path() / "hold_in.csv", kHoldAfterOneSecond);
  CheckOptions options;
  options.inputFile = scratch.path() / "hold_in.csv";
  const CheckReport report = checkFmu(rogueFmu("rogue_strict_getters"), options);
  EXPECT_EQ(report.errors(), 0u) << shown(report);
  EXPECT_EQ(report.warnings(), 0u) << shown(report);
  // x, k, x0, stepCount and hold: every variable but the String label.
  EXPECT_TRUE(hasStage(report, "read independence: the after-step values of all 5 variables that are not Strings, with "
                               "the master's reads before each step, are identical to those without"))
      << shown(report);
}

TEST(CheckFmu, WithConstantInputsReadingBeforeTheStepCannotChangeTheRogueResult) {
  // Without the input file hold stays false: the latched value equals the set one, and the rule
  // has nothing to see (it compares runs, it does not read the FMU's code).
  const CheckReport report = checkFmu(rogueFmu("rogue_computes_on_read"));
  EXPECT_EQ(report.errors(), 0u) << shown(report);
}

TEST(CheckFmu, ADiscardedStepIsAWarningWithTheLastSuccessfulTime) {
  const CheckReport report = checkFmu(rogueFmu("rogue_discards_after_one_second"));
  EXPECT_EQ(report.errors(), 0u) << shown(report);
  EXPECT_EQ(report.rules(Severity::Warning), Rules{"step-discarded"}) << shown(report);
  const Finding* f = findingOf(report, "step-discarded", "fmi2DoStep(t = 1, h = 0.25)");
  ASSERT_NE(f, nullptr) << shown(report);
  EXPECT_NE(f->message.find("last successful time 1)"), std::string::npos) << f->message;
}

// ---- Hand-built archives (tests/tools/zip_builder.hpp) ----------------------------------------

TEST(CheckFmu, AnEntryThatClimbsOutOfTheFolderIsAnErrorAndStopsTheRuntimeChecks) {
  ScratchFolder scratch;
  auto entries = bangBangEntries();
  entries["../x"] = "outside";
  const CheckReport report = checkFmu(buildFmu(scratch.path() / "climbing.fmu", entries));
  EXPECT_EQ(errorRules(report), Rules{"archive-entry-name"}) << shown(report);
  EXPECT_NE(findingOf(report, "archive-entry-name", "entry '../x'"), nullptr);
  EXPECT_TRUE(hasStage(report, "skipped: the archive is not safe to extract"));
  EXPECT_TRUE(hasStage(report, "0 semantic errors")) << "the description is still checked";
}

TEST(CheckFmu, ABackslashInAnEntryNameIsAnError) {
  ScratchFolder scratch;
  auto entries = bangBangEntries();
  entries["resources\\table.txt"] = "1 2 3";
  const CheckReport report = checkFmu(buildFmu(scratch.path() / "backslash.fmu", entries));
  EXPECT_EQ(errorRules(report), Rules{"archive-entry-name"}) << shown(report);
}

TEST(CheckFmu, ASymbolicLinkInTheArchiveIsAnError) {
  ScratchFolder scratch;
  flexarm::testing::ZipBuilder zip(scratch.path() / "link.fmu");
  for (const auto& [name, bytes] : bangBangEntries()) zip.addFile(name, bytes);
  zip.addSymbolicLink("resources/passwd", "/etc/passwd");
  zip.close();
  const CheckReport report = checkFmu(scratch.path() / "link.fmu");
  EXPECT_EQ(errorRules(report), Rules{"archive-entry-kind"}) << shown(report);
}

TEST(CheckFmu, AnArchiveWithoutModelDescriptionIsThatRule) {
  ScratchFolder scratch;
  auto entries = bangBangEntries();
  entries.erase("modelDescription.xml");
  const CheckReport report = checkFmu(buildFmu(scratch.path() / "nodescription.fmu", entries));
  EXPECT_EQ(errorRules(report), Rules{"model-description-present"}) << shown(report);
}

TEST(CheckFmu, AFileThatIsNotAZipIsUnreadable) {
  ScratchFolder scratch;
  writeBytes(scratch.path() / "text.fmu", "this is not a zip archive");
  const CheckReport report = checkFmu(scratch.path() / "text.fmu");
  EXPECT_EQ(errorRules(report), Rules{"archive-readable"}) << shown(report);
}

TEST(CheckFmu, AnUndeclaredUnitIsTheSemanticRuleAndTheRuntimeStillPasses) {
  ScratchFolder scratch;
  auto entries = bangBangEntries();
  entries["modelDescription.xml"] = replaced(entries["modelDescription.xml"], "unit=\"N.m\"", "unit=\"furlong\"");
  const CheckReport report = checkFmu(buildFmu(scratch.path() / "unit.fmu", entries));
  EXPECT_EQ(errorRules(report), Rules{"unit-declared"}) << shown(report);
  EXPECT_TRUE(hasStage(report, "12 refused with fmi2Error")) << shown(report);
}

TEST(CheckFmu, AnAttributeTheSchemaDoesNotKnowIsASchemaError) {
  ScratchFolder scratch;
  auto entries = bangBangEntries();
  entries["modelDescription.xml"] =
      replaced(entries["modelDescription.xml"], "<ScalarVariable ", "<ScalarVariable colour=\"red\" ");
  CheckOptions options;
  options.schemaFolder = FLEXARM_DEFAULT_FMI2_SCHEMA_DIR;
  if (!std::filesystem::exists(*options.schemaFolder / "fmi2ModelDescription.xsd"))
    GTEST_SKIP() << "no FMI 2.0 schema at " << options.schemaFolder->string();
  const CheckReport report = checkFmu(buildFmu(scratch.path() / "schema.fmu", entries), options);
  EXPECT_EQ(errorRules(report), Rules{"xml-schema"}) << shown(report);
}

TEST(CheckFmu, TheFirstStageNamesTheSchemaGivenWithTheOptionAndTheDescriptionIsValidatedWithIt) {
  const std::filesystem::path real = FLEXARM_DEFAULT_FMI2_SCHEMA_DIR;
  if (!std::filesystem::exists(real / "fmi2ModelDescription.xsd"))
    GTEST_SKIP() << "no FMI 2.0 schema at " << real.string();
  ScratchFolder scratch;
  std::filesystem::create_directory_symlink(real, scratch.path() / "xsd");
  CheckOptions options;
  options.schemaFolder = scratch.path() / "xsd";
  const CheckReport report = checkFmu(projectFmu("BangBangTorque"), options);
  ASSERT_FALSE(report.stages.empty());
  EXPECT_EQ(report.stages.front(),
            "schema: FMI 2.0 XSD from --schema: " + (scratch.path() / "xsd" / "fmi2ModelDescription.xsd").string());
  EXPECT_TRUE(hasStage(report, "description: 0 violations of the XSD")) << shown(report);
}

TEST(CheckFmu, ASchemaOptionWithoutTheSchemaIsAnErrorOfTheCheckersInput) {
  ScratchFolder scratch;
  CheckOptions options;
  options.schemaFolder = scratch.path();
  try {
    (void)checkFmu(projectFmu("BangBangTorque"), options);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "--schema '" + scratch.path().string() +
                                         "': the folder holds no fmi2ModelDescription.xsd (give the folder of the "
                                         "FMI 2.0 XSD files)");
  }
}

// ---- The result comparison on the Dahlquist FMU, derived by hand -------------------------------
// The corrected Dahlquist FMU steps x_n = (1 - k h)^n x0 = 0.75^n at t = 0.25 n, n = 0..10.

std::string exactDahlquist(double offset) {
  std::string text = "\"time\",\"x\"\n";
  for (int n = 0; n <= 10; ++n) text += std::to_string(0.25 * n) + "," + std::to_string(std::pow(0.75, n) + offset) + "\n";
  return text;
}

TEST(CheckFmu, AReferenceWithinTheBandPasses) {
  // The reference shifted by 0.05: its range is 1 - 0.75^10 = 0.9437, so w = 0.094 > 0.05.
  ScratchFolder scratch;
  writeBytes(scratch.path() / "dahlquist_ref.csv", exactDahlquist(0.05));
  CheckOptions options;
  options.referenceFile = scratch.path() / "dahlquist_ref.csv";
  const CheckReport report = checkFmu(rogueFmu("rogue_strict_getters"), options);
  EXPECT_EQ(report.errors(), 0u) << shown(report);
  ASSERT_TRUE(report.comparison);
  EXPECT_TRUE(report.comparison->passed);
  EXPECT_NEAR(report.comparison->variables.at(0).largestDeviation, 0.05, 1e-6);
  ASSERT_TRUE(report.afterStepComparison);
  EXPECT_TRUE(report.afterStepComparison->passed);
  EXPECT_NEAR(report.afterStepComparison->variables.at(0).largestDeviation, 0.05, 1e-6);
}

TEST(CheckFmu, AReferenceBeyondTheBandFailsTheComparison) {
  // A constant reference 1: w = 0.1, the band [0.9, 1.1]; x = 0.75^n <= 0.75 at the nine inner
  // samples n = 1..9, so 9 of 11 samples (81.8 %) are outside.
  ScratchFolder scratch;
  writeBytes(scratch.path() / "dahlquist_ref.csv", "\"time\",\"x\"\n0,1\n2.5,1\n");
  CheckOptions options;
  options.referenceFile = scratch.path() / "dahlquist_ref.csv";
  const CheckReport report = checkFmu(rogueFmu("rogue_strict_getters"), options);
  EXPECT_EQ(errorRules(report), Rules{"result-comparison"}) << shown(report);
  ASSERT_TRUE(report.comparison);
  EXPECT_EQ(report.comparison->variables.at(0).outside, 9u);
  // Without inputs both drives read the same x_n at t_n, so both fail alike.
  ASSERT_TRUE(report.afterStepComparison);
  EXPECT_EQ(report.afterStepComparison->variables.at(0).outside, 9u);
  for (const char* drive : {"master drive", "after-step drive"}) {
    const Finding* f = findingOf(report, "result-comparison", std::string("dahlquist_ref.csv 'x', ") + drive);
    ASSERT_NE(f, nullptr) << shown(report);
    EXPECT_EQ(f->message, "81.8 % of 11 samples are outside the band (fails at 10.0 %); the first at t = 0.25");
  }
}

}  // namespace
}  // namespace flexarm::check
