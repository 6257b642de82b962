// The FMI 3.0 C ABI of the packaged FMUs under calls the standard forbids and arguments it does not
// allow: every refusal answers fmi3Error (or NULL from an instantiation) with a log line that names
// the FMI 3.0 function and what was wrong, nothing crosses the ABI, and a refused call changes
// nothing: the instance then computes what an instance that never saw it computes.
#include <gtest/gtest.h>

#include <limits>
#include <thread>

#include "fmi3_test_support.hpp"
#include "fmu_test_support.hpp"

namespace flexarm::test {
namespace {

const Fmi3Package& plant() {
  static const Fmi3Package p(projectFmi3Fmu("FlexibleArm"));
  return p;
}
const Fmi3Package& twoLink() {
  static const Fmi3Package p(projectFmi3Fmu("TwoLinkArm"));
  return p;
}

// Every message an FMU logged names an FMI 3.0 function, never one of FMI 2.0.
void expectFmi3Names(const Fmi3MessageLog& log) {
  for (const auto& m : log.messages) {
    EXPECT_EQ(m.message.find("fmi2"), std::string::npos) << m.message;
    EXPECT_EQ(m.message.rfind("fmi3", 0), 0u) << m.message;
  }
}

TEST(Fmi3CallingSequence, InstantiationRefusesWrongTokensBlankNamesIntermediateVariablesAndOtherInterfaces) {
  const auto& f = plant().f();
  Fmi3MessageLog log;
  const std::string token = plant().description().instantiationToken;
  EXPECT_EQ(f.InstantiateCoSimulation("p", "{00000000-0000-0000-0000-000000000000}", nullptr, false, false, false,
                                      false, nullptr, 0, &log, recordFmi3Message, nullptr),
            nullptr);
  EXPECT_TRUE(log.contains("instantiationToken mismatch")) << log.text();
  EXPECT_TRUE(log.contains(token)) << "the message names the binary's own token";
  EXPECT_EQ(f.InstantiateCoSimulation(" \t", token.c_str(), nullptr, false, false, false, false, nullptr, 0, &log,
                                      recordFmi3Message, nullptr),
            nullptr);
  EXPECT_TRUE(log.contains("instanceName is NULL or blank"));
  const fmi3ValueReference torque = plant().description().variable("torque").valueReference;
  EXPECT_EQ(f.InstantiateCoSimulation("p", token.c_str(), nullptr, false, false, false, false, &torque, 1, &log,
                                      recordFmi3Message, nullptr),
            nullptr);
  EXPECT_TRUE(log.contains("intermediateUpdate"));
  EXPECT_EQ(f.InstantiateModelExchange("p", token.c_str(), nullptr, false, false, &log, recordFmi3Message), nullptr);
  EXPECT_TRUE(log.contains("fmi3InstantiateModelExchange: this FMU implements Co-Simulation only"));
  EXPECT_FALSE(log.nullCategorySeen);
  for (const auto& m : log.messages) EXPECT_EQ(m.status, fmi3Error);
  expectFmi3Names(log);
  f.FreeInstance(nullptr);  // section 2.3.1: ignored
}

TEST(Fmi3CallingSequence, CallsOutsideTheirStateAreRefusedWithTheCallAndStateNamed) {
  Fmi3Raw raw(plant(), "plant");
  ASSERT_NE(raw.i(), nullptr);
  const auto& f = raw.f();
  EXPECT_EQ(raw.step(0.0, 1e-3), fmi3Error);
  EXPECT_TRUE(raw.log().contains("fmi3DoStep: not allowed in state Instantiated"));
  EXPECT_EQ(f.ExitInitializationMode(raw.i()), fmi3Error);
  EXPECT_TRUE(raw.log().contains("fmi3ExitInitializationMode: not allowed in state Instantiated"));
  EXPECT_EQ(f.EnterInitializationMode(raw.i(), false, 0.0, 0.0, false, 0.0), fmi3OK);
  EXPECT_EQ(f.EnterStepMode(raw.i()), fmi3Error);
  EXPECT_TRUE(raw.log().contains("fmi3EnterStepMode: not allowed in state InitializationMode"));
  EXPECT_EQ(f.ExitInitializationMode(raw.i()), fmi3OK);  // eventModeUsed = false: Step Mode
  EXPECT_EQ(f.EnterEventMode(raw.i()), fmi3Error);
  EXPECT_TRUE(raw.log().contains("fmi3EnterEventMode: Event Mode is not used"));
  EXPECT_EQ(f.EnterConfigurationMode(raw.i()), fmi3Error);
  EXPECT_TRUE(raw.log().contains("no structural parameters"));
  EXPECT_EQ(f.SetTime(raw.i(), 0.5), fmi3Error);
  EXPECT_TRUE(raw.log().contains("fmi3SetTime: not a Co-Simulation function"));
  std::size_t n = 0;
  EXPECT_EQ(f.GetNumberOfContinuousStates(raw.i(), &n), fmi3Error);
  EXPECT_EQ(f.GetNumberOfVariableDependencies(raw.i(), 30, &n), fmi3Error);
  EXPECT_TRUE(raw.log().contains("providesPerElementDependencies = false"));
  EXPECT_EQ(raw.step(0.0, 1e-3), fmi3OK);  // nothing of the above changed the instance
  EXPECT_EQ(f.Terminate(raw.i()), fmi3OK);
  EXPECT_EQ(raw.step(1e-3, 1e-3), fmi3Error);
  EXPECT_TRUE(raw.log().contains("fmi3DoStep: not allowed in state Terminated"));
  EXPECT_EQ(f.Reset(raw.i()), fmi3OK);
  EXPECT_EQ(raw.step(0.0, 1e-3), fmi3Error);
  EXPECT_TRUE(raw.log().contains("fmi3DoStep: not allowed in state Instantiated"));
  EXPECT_EQ(raw.initialise(), fmi3OK);
  EXPECT_EQ(raw.step(0.0, 1e-3), fmi3OK);
  expectFmi3Names(raw.log());
}

// The run every refusal below is compared with: torque 0.25 over ten steps of 1 ms.
std::vector<double> tenSteps(Fmi3Raw& raw) {
  std::vector<double> values;
  EXPECT_EQ(raw.setReal("torque", 0.25), fmi3OK);
  for (int k = 0; k < 10; ++k) {
    EXPECT_EQ(raw.step(k * 1e-3, 1e-3), fmi3OK) << raw.log().text();
    for (const char* name : {"hubAngle", "tipDeflection", "tipAcceleration"}) values.push_back(raw.real(name));
  }
  return values;
}

TEST(Fmi3CallingSequence, BadArgumentsAreRefusedWithTheVariableNamedAndChangeNothing) {
  Fmi3Raw reference(plant(), "reference");
  ASSERT_EQ(reference.initialise(), fmi3OK);
  const std::vector<double> expected = tenSteps(reference);

  Fmi3Raw raw(plant(), "plant");
  const auto& f = raw.f();
  fmi3Instance i = raw.i();
  ASSERT_EQ(f.EnterInitializationMode(i, false, 0.0, 0.0, true, 10.0), fmi3OK);
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(raw.setReal("torque", nan), fmi3Error);
  EXPECT_TRUE(raw.log().contains("fmi3SetFloat64: variable 'torque' = nan is not finite")) << raw.log().text();
  EXPECT_EQ(raw.setReal("payloadMass", -1.0), fmi3Error);
  EXPECT_TRUE(raw.log().contains("'payloadMass' = -1 is out of range: allowed 0 <= payloadMass <= 1000 kg"));
  const fmi3ValueReference unknown = 777, torque = raw.vr("torque"), time = raw.vr("time");
  double x = 0.0;
  EXPECT_EQ(f.GetFloat64(i, &unknown, 1, &x, 1), fmi3Error);
  EXPECT_TRUE(raw.log().contains("fmi3GetFloat64: value reference 777 is not a variable of FlexibleArm"));
  fmi3Int32 n = 0;
  EXPECT_EQ(f.GetInt32(i, &torque, 1, &n, 1), fmi3Error);
  EXPECT_TRUE(raw.log().contains("fmi3GetInt32: value reference 20 ('torque') is a Float64 variable, not Int32"));
  EXPECT_EQ(f.GetFloat64(i, &torque, 1, nullptr, 1), fmi3Error);
  EXPECT_TRUE(raw.log().contains("values[] is NULL"));
  EXPECT_EQ(f.GetFloat64(i, &torque, 1, &x, 2), fmi3Error);
  EXPECT_TRUE(raw.log().contains("nValues = 2, but the 1 value references hold 1 values"));
  EXPECT_EQ(f.SetFloat64(i, &time, 1, &inf, 1), fmi3Error);
  EXPECT_TRUE(raw.log().contains("'time' is the independent variable"));
  // An Enumeration is an Int64 (section 2.2.7.2); out of its range, and beyond 32 bits.
  const fmi3ValueReference damping = raw.vr("dampingModel");
  const fmi3Int64 seven = 7, huge = fmi3Int64{1} << 40;
  fmi3Int64 model = 0;
  EXPECT_EQ(f.GetInt64(i, &damping, 1, &model, 1), fmi3OK);
  EXPECT_EQ(model, 1);  // its start value, "none"
  EXPECT_EQ(f.SetInt64(i, &damping, 1, &seven, 1), fmi3Error);
  EXPECT_TRUE(raw.log().contains("'dampingModel' = 7 is out of range: allowed 1 <= dampingModel <= 3"));
  EXPECT_EQ(f.SetInt64(i, &damping, 1, &huge, 1), fmi3Error);
  EXPECT_TRUE(raw.log().contains("'dampingModel' = 1099511627776 is out of range"));
  EXPECT_EQ(f.SetInt32(i, &damping, 1, &n, 1), fmi3Error);
  EXPECT_TRUE(raw.log().contains("an Enumeration, read and set with fmi3GetInt64 and fmi3SetInt64"));
  const float single = 1.0f;
  EXPECT_EQ(f.SetFloat32(i, &torque, 1, &single, 1), fmi3Error);
  EXPECT_TRUE(raw.log().contains("FlexibleArm has no variable of the type of fmi3SetFloat32"));
  ASSERT_EQ(f.ExitInitializationMode(i), fmi3OK);
  const fmi3ValueReference hubAngle = raw.vr("hubAngle"), payload = raw.vr("payloadMass");
  EXPECT_EQ(f.SetFloat64(i, &hubAngle, 1, &x, 1), fmi3Error);
  EXPECT_TRUE(raw.log().contains("variable 'hubAngle' (causality output, variability continuous) cannot be set in state"));
  const double heavier = 0.1;
  EXPECT_EQ(f.SetFloat64(i, &payload, 1, &heavier, 1), fmi3Error);
  EXPECT_TRUE(raw.log().contains("a fixed parameter can only be set before initialisation ends"));
  EXPECT_EQ(raw.step(0.0, -1.0), fmi3Error);
  EXPECT_TRUE(raw.log().contains("fmi3DoStep: communicationStepSize = -1 s"));
  EXPECT_EQ(raw.step(0.5, 1e-3), fmi3Error);
  EXPECT_TRUE(raw.log().contains("does not match the FMU's time 0 s"));
  EXPECT_EQ(raw.step(0.0, 11.0), fmi3Error);
  EXPECT_TRUE(raw.log().contains("goes beyond stopTime = 10 s"));
  EXPECT_EQ(f.DoStep(i, 0.0, 1e-3, false, nullptr, nullptr, nullptr, nullptr), fmi3Error);
  EXPECT_TRUE(raw.log().contains("an output argument pointer"));
  for (const auto& m : raw.log().messages) {
    EXPECT_EQ(m.status, fmi3Error);
    EXPECT_EQ(m.category, "logStatusError");
  }
  expectFmi3Names(raw.log());
  EXPECT_EQ(tenSteps(raw), expected) << "a refused call changed what the instance computes";
}

TEST(Fmi3CallingSequence, ArraysAreReadAndSetWholeInRowMajorOrder) {
  Fmi3Raw raw(twoLink(), "arm");
  const auto& f = raw.f();
  ASSERT_EQ(f.EnterInitializationMode(raw.i(), false, 0.0, 0.0, false, 0.0), fmi3OK);
  const fmi3ValueReference refs[] = {raw.vr("initialJointAngle"), raw.vr("torque")};
  const double set[] = {0.1, -0.2, 1.5, 2.5};  // initialJointAngle[1..2], torque[1..2]
  ASSERT_EQ(f.SetFloat64(raw.i(), refs, 2, set, 4), fmi3OK) << raw.log().text();
  double back[4] = {};
  ASSERT_EQ(f.GetFloat64(raw.i(), refs, 2, back, 4), fmi3OK);
  EXPECT_EQ(std::vector<double>(back, back + 4), std::vector<double>(set, set + 4));
  ASSERT_EQ(f.ExitInitializationMode(raw.i()), fmi3OK);
  // The joint angles at the start are the initial ones (the arm starts at rest there).
  const fmi3ValueReference joints = raw.vr("jointAngle");
  double angles[2] = {};
  ASSERT_EQ(f.GetFloat64(raw.i(), &joints, 1, angles, 2), fmi3OK);
  EXPECT_EQ(angles[0], 0.1);
  EXPECT_EQ(angles[1], -0.2);
}

// Section 4.1: Step Mode has no direct feedthrough; Event Mode at a communication point has. The
// plant's tipAcceleration there follows the torque set in the same Event Mode, with the values the
// FMI 2.0 version gives when its torque is set and the acceleration read at the same point.
TEST(Fmi3CallingSequence, EventModeAtACommunicationPointGivesTheOutputsThatFollowTheInputs) {
  const importer::FmuPackage fmi2(fs::path(FLEXARM_FMU_OUTPUT_DIR) / "FlexibleArm.fmu");
  RawInstance v2(fmi2, "fmi2");
  v2.initialise();
  Fmi3Raw raw(plant(), "plant", {.eventModeUsed = true});
  ASSERT_EQ(raw.initialise(), fmi3OK) << raw.log().text();  // now in Event Mode (section 2.3.3)
  const fmi2ValueReference torque2 = vr(fmi2.description(), "torque"), acceleration2 = vr(fmi2.description(), "tipAcceleration");
  for (int k = 0; k < 20; ++k) {
    const double t = k * 1e-3, torque = 0.05 * (k % 7) - 0.1;
    ASSERT_EQ(raw.setReal("torque", torque), fmi3OK);
    v2.setReal(torque2, torque);
    EXPECT_EQ(raw.real("tipAcceleration"), v2.real(acceleration2)) << "t = " << t;
    bool needUpdate = true, terminate = true, nominals = true, values = true, nextDefined = true;
    double next = 0.0;
    ASSERT_EQ(raw.f().UpdateDiscreteStates(raw.i(), &needUpdate, &terminate, &nominals, &values, &nextDefined, &next), fmi3OK);
    EXPECT_FALSE(needUpdate || terminate || nextDefined);
    ASSERT_EQ(raw.f().EnterStepMode(raw.i()), fmi3OK);
    bool event = true;
    ASSERT_EQ(raw.step(t, 1e-3, &event), fmi3OK);
    EXPECT_FALSE(event) << "the plant has no event of its own";
    ASSERT_EQ(v2.f().doStep(v2.c(), t, 1e-3, fmi2True), fmi2OK);
    ASSERT_EQ(raw.f().EnterEventMode(raw.i()), fmi3OK);
  }
}

TEST(Fmi3CallingSequence, StartValuesCanBeReadBeforeInitialisationAndTheTimeFollowsTheSteps) {
  Fmi3Raw raw(plant(), "plant");
  EXPECT_EQ(raw.real("payloadMass"), 0.02);  // section 2.3.2: start values in Instantiated
  EXPECT_EQ(raw.setReal("payloadMass", 0.06), fmi3OK);
  EXPECT_EQ(raw.real("payloadMass"), 0.06);
  ASSERT_EQ(raw.f().EnterInitializationMode(raw.i(), false, 0.0, 2.0, false, 0.0), fmi3OK);
  ASSERT_EQ(raw.f().ExitInitializationMode(raw.i()), fmi3OK);
  EXPECT_EQ(raw.real("time"), 2.0);
  double last = 0.0;
  for (int k = 0; k < 3; ++k) ASSERT_EQ(raw.step(2.0 + k * 0.25, 0.25, nullptr, nullptr, &last), fmi3OK);
  EXPECT_EQ(last, 2.75);
  EXPECT_EQ(raw.real("time"), 2.75);
}

TEST(Fmi3CallingSequence, ADiscardedStepLeavesTheInstanceAsBeforeAndMayBeRetried) {
  Fmi3Raw raw(plant(), "plant", {.loggingOn = false});
  const auto& f = raw.f();
  ASSERT_EQ(f.EnterInitializationMode(raw.i(), false, 0.0, 0.0, false, 0.0), fmi3OK);
  const fmi3ValueReference stepper = raw.vr("stepper"), maxSteps = raw.vr("maxSolverSteps");
  const fmi3Int64 cvode = 2;
  const fmi3Int32 three = 3;
  ASSERT_EQ(f.SetInt64(raw.i(), &stepper, 1, &cvode, 1), fmi3OK);
  ASSERT_EQ(f.SetInt32(raw.i(), &maxSteps, 1, &three, 1), fmi3OK);
  ASSERT_EQ(f.ExitInitializationMode(raw.i()), fmi3OK);
  ASSERT_EQ(raw.setReal("torque", 0.3), fmi3OK);
  double last = -1.0;
  EXPECT_EQ(raw.step(0.0, 0.1, nullptr, nullptr, &last), fmi3Discard);
  EXPECT_EQ(last, 0.0);
  EXPECT_TRUE(raw.log().contains("fmi3DoStep: step from 0 s discarded")) << raw.log().text();
  EXPECT_EQ(raw.real("hubVelocity"), 0.0);  // the state at the step's start
  // Section 2.2.4, fmi3Discard: "the FMU is in the same state as before the call": a smaller step
  // is not refused by the state machine (FMI 2.0's StepFailed refuses it).
  raw.step(0.0, 1e-6);
  EXPECT_FALSE(raw.log().contains("not allowed in state"));
  EXPECT_EQ(f.Terminate(raw.i()), fmi3OK);
}

TEST(Fmi3CallingSequence, LoggingFollowsItsCategoriesAndLogCallsNamesTheFmi3CallsWithTheirValues) {
  Fmi3Raw raw(plant(), "plant");
  const auto& f = raw.f();
  const char* calls[] = {"logCalls"};
  const char* unknown[] = {"logEverything"};
  EXPECT_EQ(f.SetDebugLogging(raw.i(), true, 1, unknown), fmi3Error);
  EXPECT_TRUE(raw.log().contains("log category 'logEverything' is not declared"));
  ASSERT_EQ(f.SetDebugLogging(raw.i(), true, 1, calls), fmi3OK);
  ASSERT_EQ(raw.initialise(), fmi3OK);
  ASSERT_EQ(raw.setReal("torque", 0.5), fmi3OK);
  ASSERT_EQ(raw.step(0.0, 1e-3), fmi3OK);
  raw.real("hubAngle");
  EXPECT_TRUE(raw.log().contains("fmi3EnterInitializationMode(toleranceDefined=false")) << raw.log().text();
  EXPECT_TRUE(raw.log().contains("fmi3SetFloat64(torque=0.5)"));
  EXPECT_TRUE(raw.log().contains("fmi3DoStep(currentCommunicationPoint=0, communicationStepSize=0.001"));
  EXPECT_TRUE(raw.log().contains("fmi3GetFloat64(hubAngle="));
  expectFmi3Names(raw.log());
  // Switched off (the switching call still logs itself): nothing more is logged.
  ASSERT_EQ(f.SetDebugLogging(raw.i(), false, 1, calls), fmi3OK);
  const std::size_t before = raw.log().messages.size();
  raw.step(1e-3, 1e-3);
  EXPECT_EQ(raw.log().messages.size(), before);
}

TEST(Fmi3CallingSequence, InstancesInThreadsGiveTheSameResultsAsOneAfterAnother) {
  Fmi3Raw alone(plant(), "alone");
  ASSERT_EQ(alone.initialise(), fmi3OK);
  const std::vector<double> expected = tenSteps(alone);
  std::vector<std::vector<double>> results(8);
  {
    std::vector<std::thread> threads;
    for (std::size_t t = 0; t < results.size(); ++t)
      threads.emplace_back([&, t] {
        Fmi3Raw raw(plant(), "thread" + std::to_string(t));
        if (raw.initialise() == fmi3OK) results[t] = tenSteps(raw);
      });
    for (auto& thread : threads) thread.join();
  }
  for (const auto& r : results) EXPECT_EQ(r, expected);
}

}  // namespace
}  // namespace flexarm::test
