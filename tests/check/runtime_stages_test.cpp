// The runtime stages of `flexarm check` (tools/check/runtime_stages.hpp) on the Decay FMUs of
// tests/check_fmus, each made for one limit of the checker, and on rogue Dahlquist variants:
// a run of 10^6 steps, a hang or a crash in a forbidden call only, the end of the time budget, a
// state restored to 1e-7 relative, a message logged under another name. What each must give
// follows from how the FMU was written (tests/check_fmus/decay.c) and the standard's words that
// docs/checker.md quotes for each severity.
#include "tools/check/runtime_stages.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "check_test_support.hpp"

namespace flexarm::check {
namespace {

using namespace testing;
using namespace std::chrono_literals;
using Rules = std::vector<std::string>;
using Clock = std::chrono::steady_clock;

const std::string* stageWith(const CheckReport& report, const std::string& text) {
  for (const std::string& s : report.stages)
    if (s.find(text) != std::string::npos) return &s;
  return nullptr;
}

const Finding* findingOf(const CheckReport& report, const std::string& rule, const std::string& location = {}) {
  for (const Finding& f : report.findings)
    if (f.rule == rule && (location.empty() || f.location == location)) return &f;
  return nullptr;
}

std::size_t count(const CheckReport& report, const std::string& rule) {
  return static_cast<std::size_t>(std::count_if(report.findings.begin(), report.findings.end(),
                                                [&](const Finding& f) { return f.rule == rule; }));
}

TEST(RuntimeStages, TheDecayFmuPassesEveryStageWithoutAFinding) {
  // The variant every other one changes one thing of: guarded, exact, restores bit for bit.
  CheckOptions options;
  options.strict = true;
  const CheckReport report = checkFmu(decayFmu("decay"), options);
  EXPECT_TRUE(report.passed()) << shown(report);
  EXPECT_TRUE(report.findings.empty()) << shown(report);
  // DefaultExperiment 0 to 2 s in steps of 0.01: 200 steps, a row before each and one at the end.
  EXPECT_NE(stageWith(report, "master drive (set the inputs of t_k, read, step): 201 rows of 3 variables"), nullptr)
      << shown(report);
  EXPECT_NE(stageWith(report, "12 refused with fmi2Error"), nullptr) << shown(report);
}

TEST(RuntimeStages, AMillionStepsRunThroughEveryStageAndAreComparedRowByRow) {
  // stopTime 1, stepSize 1e-6: 10^6 steps; the state is saved at the middle, t = 0.5, and the
  // 500001 rows from there on fit the round trip's window (3 recorded variables and the time).
  // The reference is x = exp(-t) in closed form, which the FMU's exact steps
  // x(t + h) = x(t) exp(-h) repeat to rounding; the rows are compared as they come.
  ScratchFolder scratch;
  std::string csv = "\"time\",\"x\"\n";
  for (int i = 0; i <= 100; ++i) {
    char line[64];
    std::snprintf(line, sizeof line, "%.17g,%.17g\n", 0.01 * i, std::exp(-0.01 * i));
    csv += line;
  }
  writeBytes(scratch.path() / "decay_ref.csv", csv);
  CheckOptions options;
  options.referenceFile = scratch.path() / "decay_ref.csv";
  const CheckReport report = checkFmu(decayFmu("decay_million_steps"), options);
  EXPECT_EQ(report.errors(), 0u) << shown(report);
  EXPECT_EQ(report.warnings(), 0u) << shown(report);
  EXPECT_NE(stageWith(report, "runtime: 1000000 steps of 1e-06 s from 0 to 1 s"), nullptr) << shown(report);
  EXPECT_NE(stageWith(report, "master drive (set the inputs of t_k, read, step): 1000001 rows"), nullptr)
      << shown(report);
  EXPECT_NE(stageWith(report, "after-step drive (set the inputs of t_k, step, read after the step, as FMPy and "
                              "fmusim): 1000001 rows"),
            nullptr)
      << shown(report);
  EXPECT_NE(stageWith(report, "saved at t = 0.5, restored and run again to t = 1 (500001 rows)"), nullptr)
      << shown(report);
  for (const auto* comparison : {&report.comparison, &report.afterStepComparison}) {
    ASSERT_TRUE(*comparison);
    ASSERT_EQ((*comparison)->variables.size(), 1u);
    const VariableComparison& x = (*comparison)->variables[0];
    EXPECT_EQ(x.samples, 1000001u);
    EXPECT_EQ(x.outside, 0u);
    // 10^6 products of exp(-1e-6) stay within 1e-9 of exp(-t) (10^6 roundings of 1.1e-16 each).
    EXPECT_LE(x.largestDeviation, 1e-9);
  }
}

TEST(RuntimeStages, ACrashOnlyOnAForbiddenCallIsAWarningOfThatProbe) {
  // The FMU logs nothing in the allowed sequence and crashes only on fmi2DoStep after
  // fmi2Terminate, a call section 4.2.4 forbids the importer to make: the drives do not make it.
  const CheckReport report = checkFmu(decayFmu("decay_crashes_after_terminate"));
  EXPECT_TRUE(report.passed()) << shown(report);
  EXPECT_EQ(report.errors(), 0u) << shown(report);
  EXPECT_EQ(report.rules(Severity::Warning), Rules{"forbidden-call"}) << shown(report);
  const Finding* f = findingOf(report, "forbidden-call", "fmi2DoStep after fmi2Terminate");
  ASSERT_NE(f, nullptr) << shown(report);
  EXPECT_EQ(f->message.rfind("crashed with signal 11", 0), 0u) << f->message;
  EXPECT_EQ(count(report, "call-status"), 0u) << shown(report);
  EXPECT_NE(stageWith(report, "11 refused with fmi2Error"), nullptr) << shown(report);
}

TEST(RuntimeStages, AProbeThatHangsIsOneFindingAndTheCheckEndsWithinItsBudget) {
  CheckOptions options;
  options.probeTimeout = 1s;
  options.budget = 60s;
  const auto begin = Clock::now();
  const CheckReport report = checkFmu(decayFmu("decay_hangs_after_terminate"), options);
  EXPECT_LT(Clock::now() - begin, options.budget);
  EXPECT_TRUE(report.passed()) << shown(report);
  EXPECT_EQ(count(report, "forbidden-call"), 1u) << shown(report);
  const Finding* f = findingOf(report, "forbidden-call", "fmi2DoStep after fmi2Terminate");
  ASSERT_NE(f, nullptr) << shown(report);
  EXPECT_EQ(f->severity, Severity::Warning);
  EXPECT_EQ(f->message.rfind("did not return within 1 s on the call: a master that made it by mistake would wait "
                             "for ever",
                             0),
            0u)
      << f->message;
  EXPECT_EQ(findingOf(report, "check-budget"), nullptr) << shown(report);
}

TEST(RuntimeStages, WhenEveryProbeHangsTheBudgetEndsTheCheckAndNamesWhatWasNotRun) {
  // Each of the 12 probes would hang for its 1 s; the budget of 4 s leaves time for a few.
  CheckOptions options;
  options.probeTimeout = 1s;
  options.budget = 4s;
  const auto begin = Clock::now();
  const CheckReport report = checkFmu(decayFmu("decay_hangs_on_forbidden_calls"), options);
  EXPECT_LT(Clock::now() - begin, options.budget + 2s);
  EXPECT_TRUE(report.passed()) << shown(report);
  const Finding* budget = findingOf(report, "check-budget");
  ASSERT_NE(budget, nullptr) << shown(report);
  EXPECT_EQ(budget->severity, Severity::Info);
  EXPECT_NE(budget->message.find("the check's time budget of 4 s ran out during the call-sequence probes"),
            std::string::npos)
      << budget->message;
  const std::string* probes = stageWith(report, "call-sequence probes: 12 forbidden calls");
  ASSERT_NE(probes, nullptr) << shown(report);
  const std::size_t hung = count(report, "forbidden-call");
  EXPECT_GE(hung, 1u) << shown(report);
  EXPECT_LE(hung, 4u) << shown(report);
  EXPECT_NE(probes->find(std::to_string(12 - hung) + " not run, as the check's time budget of 4 s ran out: "),
            std::string::npos)
      << *probes;
  EXPECT_NE(probes->find("fmi2EnterInitializationMode after fmi2Terminate"), std::string::npos) << *probes;
}

TEST(RuntimeStages, AStateRestoredToOnePartInTenMillionIsAWarningWithItsSize) {
  // fmi2SetFMUstate multiplies x by 1 + 1e-7: every later row of x is 1e-7 relative too large.
  const CheckReport report = checkFmu(decayFmu("decay_restores_nearly"));
  EXPECT_TRUE(report.passed()) << shown(report);
  EXPECT_EQ(report.errors(), 0u) << shown(report);
  const Finding* f = findingOf(report, "state-round-trip", "fmi2SetFMUstate");
  ASSERT_NE(f, nullptr) << shown(report);
  EXPECT_EQ(f->severity, Severity::Warning);
  EXPECT_NE(f->message.find("repeats the first to within 1e-07 relative, not bit for bit"), std::string::npos)
      << f->message;
  // At the saved point, t = 1: x = exp(-1) = 0.36787944117144233 and the restored 1e-7 more.
  EXPECT_NE(f->message.find("'x' at t = 1: 0.3678794779"), std::string::npos) << f->message;
  CheckOptions strict;
  strict.strict = true;
  EXPECT_FALSE(checkFmu(decayFmu("decay_restores_nearly"), strict).passed());
}

TEST(RuntimeStages, AStateThatIsNotRestoredAtAllIsStillAnError) {
  // rogue_forgets_state keeps x as it is at the end of the first run: far more than 1e-6 off.
  const CheckReport report = checkFmu(rogueFmu("rogue_forgets_state"));
  const Finding* f = findingOf(report, "state-round-trip", "fmi2SetFMUstate");
  ASSERT_NE(f, nullptr) << shown(report);
  EXPECT_EQ(f->severity, Severity::Error);
  EXPECT_NE(f->message.find("beyond the 1e-06 relative a solver's tolerance explains"), std::string::npos)
      << f->message;
}

TEST(RuntimeStages, AWrongGuidThatIsRefusedReadsSoEvenWhenTheFmuBreaksALoggingRule) {
  // rogue_null_category refuses the wrong GUID; its one error is the NULL category.
  const CheckReport report = checkFmu(rogueFmu("rogue_null_category"));
  EXPECT_EQ(errorRules(report), Rules{"log-category"}) << shown(report);
  const std::string* guid = stageWith(report, "wrong GUID: fmi2Instantiate(fmi2CoSimulation) with ");
  ASSERT_NE(guid, nullptr) << shown(report);
  EXPECT_NE(guid->find(" returns NULL (child process)"), std::string::npos) << *guid;
}

TEST(RuntimeStages, AnFmuThatKeepsTheInstanceNamePointerIsToldWhatItLogged) {
  const CheckReport report = checkFmu(rogueFmu("rogue_keeps_name_pointer"));
  EXPECT_EQ(errorRules(report), Rules{"instance-name-copied"}) << shown(report);
  const Finding* f = findingOf(report, "instance-name-copied");
  ASSERT_NE(f, nullptr);
  EXPECT_NE(f->message.find("the FMU logged under the name '#############', the bytes the checker wrote over its "
                            "instanceName 'flexarm-check' after fmi2Instantiate returned: it kept the pointer"),
            std::string::npos)
      << f->message;
}

TEST(RuntimeStages, AnFmuThatLogsUnderItsModelIdentifierIsWarnedOfThatAndNotOfFreedMemory) {
  const CheckReport report = checkFmu(rogueFmu("rogue_logs_under_model_identifier"));
  EXPECT_EQ(report.errors(), 0u) << shown(report);
  EXPECT_EQ(count(report, "instance-name-copied"), 0u) << shown(report);
  const Finding* f = findingOf(report, "logger-instance-name");
  ASSERT_NE(f, nullptr) << shown(report);
  EXPECT_EQ(f->severity, Severity::Warning);
  EXPECT_EQ(f->message.rfind("the FMU logged under the name 'dahlquist', not the instanceName 'flexarm-check", 0), 0u)
      << f->message;
  EXPECT_EQ(count(report, "logger-instance-name"), 1u) << "once, though several children saw it\n" << shown(report);
}

}  // namespace
}  // namespace flexarm::check
