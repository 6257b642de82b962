// The Model Exchange drive (tools/check/model_exchange_drive.hpp) against closed forms: the Decay
// FMU of tests/check_fmus as Model Exchange only (x' = -x from x = 1, a state event where x falls
// through 1/2 at t = ln 2, a time event at t = 1) and the Reference FMU Dahlquist (x' = -k x,
// k = 1, x(0) = 1). The drive integrates with its own CVODE, so x must follow exp(-t) to the
// tolerance it works to, and the discrete outputs must change at the instants the closed form
// gives, to the communication step.
#include "tools/check/model_exchange_drive.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "check_test_support.hpp"

namespace flexarm::check {
namespace {

using namespace testing;
using Rules = std::vector<std::string>;

const std::string* stageWith(const CheckReport& report, const std::string& text) {
  for (const std::string& s : report.stages)
    if (s.find(text) != std::string::npos) return &s;
  return nullptr;
}

// time, x = exp(-t), below = (x < 1/2) = (t > ln 2), phase = (t >= 1), every 0.01 s from 0 to 2.
std::string decayReference() {
  std::string csv = "\"time\",\"x\",\"below\",\"phase\"\n";
  for (int i = 0; i <= 200; ++i) {
    const double t = 0.01 * i;
    char line[96];
    std::snprintf(line, sizeof line, "%.17g,%.17g,%d,%d\n", t, std::exp(-t), t > std::log(2.0) ? 1 : 0,
                  t >= 1.0 ? 1 : 0);
    csv += line;
  }
  return csv;
}

const VariableComparison& variable(const ComparisonResult& c, const std::string& name) {
  for (const VariableComparison& v : c.variables)
    if (v.name == name) return v;
  throw std::runtime_error("no comparison of " + name);
}

TEST(ModelExchangeDrive, AModelExchangeOnlyFmuIsCheckedAndPassesWithoutAnError) {
  // Valid FMI 2.0 (the schema: of ModelExchange and CoSimulation "At least one of the elements
  // must be present"); what does not apply to it is said, not failed.
  CheckOptions options;
  options.strict = true;
  const CheckReport report = checkFmu(decayFmu("decay_model_exchange"), options);
  EXPECT_TRUE(report.passed()) << shown(report);
  EXPECT_TRUE(report.findings.empty()) << shown(report);
  EXPECT_NE(stageWith(report, "exports every FMI 2.0 Model Exchange function"), nullptr) << shown(report);
  EXPECT_NE(stageWith(report, "wrong GUID: fmi2Instantiate(fmi2ModelExchange) with"), nullptr) << shown(report);
  // One state event (x = 1/2 once) and one time event (t = 1), and 201 rows at t = 0, 0.01, ..., 2.
  EXPECT_NE(stageWith(report, "201 rows of 3 variables, 1 state events, 1 time events, 0 step events"), nullptr)
      << shown(report);
  EXPECT_NE(stageWith(report, "not checked for Model Exchange: the read-independence rule, the FMU-state round "
                              "trip and the call-sequence probes"),
            nullptr)
      << shown(report);
}

TEST(ModelExchangeDrive, TheDriveFollowsTheClosedFormAndPlacesTheEventsWithinAStep) {
  ScratchFolder scratch;
  writeBytes(scratch.path() / "decay_ref.csv", decayReference());
  CheckOptions options;
  options.referenceFile = scratch.path() / "decay_ref.csv";
  const CheckReport report = checkFmu(decayFmu("decay_model_exchange"), options);
  EXPECT_EQ(report.errors(), 0u) << shown(report);
  ASSERT_TRUE(report.modelExchangeComparison) << shown(report);
  EXPECT_TRUE(report.modelExchangeComparison->passed);
  EXPECT_FALSE(report.comparison);  // no co-simulation drive for a Model Exchange FMU
  // CVODE at relative tolerance 1e-6 (and absolute 1e-6, the state's nominal being 1): the global
  // error of x over 2 s stays within ten times that.
  EXPECT_LE(variable(*report.modelExchangeComparison, "x").largestDeviation, 1e-5) << shown(report);
  // below turns true between t = 0.69 and 0.70 (ln 2 = 0.6931), phase at t = 1 itself: read at
  // the reference's own times, the drive's discrete outputs are the closed form's exactly.
  EXPECT_EQ(variable(*report.modelExchangeComparison, "below").largestDeviation, 0.0) << shown(report);
  EXPECT_EQ(variable(*report.modelExchangeComparison, "phase").largestDeviation, 0.0) << shown(report);
  EXPECT_NE(shown(report).find("result comparison passed (Model Exchange drive)"), std::string::npos)
      << shown(report);
}

TEST(ModelExchangeDrive, TheReferenceDahlquistAsModelExchangeFollowsTheClosedForm) {
  // The Reference FMU integrates x' = -x itself by forward Euler with h = 0.1 as co-simulation
  // (x_n = 0.9^n), but as Model Exchange it only gives the derivative: the checker's CVODE then
  // gives exp(-t), far closer than Euler's 0.9^n.
  const std::filesystem::path dahlquist = std::filesystem::path(FLEXARM_REFERENCE_FMU_DIR) / "Dahlquist.fmu";
  if (!std::filesystem::is_regular_file(dahlquist)) GTEST_SKIP() << "no Reference FMU " << dahlquist.string();
  ScratchFolder scratch;
  std::string csv = "\"time\",\"x\"\n";
  for (int i = 0; i <= 100; ++i) {
    char line[64];
    std::snprintf(line, sizeof line, "%.17g,%.17g\n", 0.1 * i, std::exp(-0.1 * i));
    csv += line;
  }
  writeBytes(scratch.path() / "Dahlquist_ref.csv", csv);
  CheckOptions options;
  options.referenceFile = scratch.path() / "Dahlquist_ref.csv";
  const CheckReport report = checkFmu(dahlquist, options);
  EXPECT_EQ(report.errors(), 0u) << shown(report);
  ASSERT_TRUE(report.modelExchangeComparison && report.comparison) << shown(report);
  const double me = variable(*report.modelExchangeComparison, "x").largestDeviation;
  const double euler = variable(*report.comparison, "x").largestDeviation;
  EXPECT_LE(me, 1e-5) << shown(report);
  // Euler's largest error, max |0.9^n - exp(-0.1 n)|, is at n = 10: 0.3679 - 0.3487 = 0.0192.
  EXPECT_NEAR(euler, std::exp(-1.0) - std::pow(0.9, 10), 1e-9) << shown(report);
}

TEST(ModelExchangeDrive, TheToleranceIsTheExperimentsOrOneInAMillion) {
  ExperimentPlan plan;
  EXPECT_EQ(modelExchangeTolerance(plan), 1e-6);
  plan.tolerance = 1e-4;
  EXPECT_EQ(modelExchangeTolerance(plan), 1e-4);
  plan.tolerance = 0.5;  // beyond what an integrator's tolerance means
  EXPECT_EQ(modelExchangeTolerance(plan), 1e-2);
}

}  // namespace
}  // namespace flexarm::check
