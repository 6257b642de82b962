// The sampling clocks of the FMI 3.0 controllers and rig adapter (section 2.2.8.2): a fixed
// periodic input clock whose interval is the sample period. With Event Mode the importer activates
// it at its ticks; the FMU samples exactly there, so a clocked drive gives the FMI 2.0 version's
// values at every tick; a step never crosses a tick (early return, or a refusal), a tick is never
// skipped, and between Event Modes the discrete outputs hold (section 2.4.7.4, discrete).
#include <gtest/gtest.h>

#include <bit>

#include "cross_check_experiment.hpp"
#include "fmi3_test_support.hpp"
#include "fmu_test_support.hpp"

namespace flexarm::test {
namespace {

struct ClockCalls {
  Fmi3Raw& raw;
  fmi3ValueReference clock;
  fmi3Status activate() const {
    const fmi3Clock active = fmi3ClockActive;
    return raw.f().SetClock(raw.i(), &clock, 1, &active);
  }
  fmi3Status update() const {
    bool needUpdate = true, terminate = true, nominals = true, values = true, nextDefined = true;
    double next = -1.0;
    const fmi3Status s = raw.f().UpdateDiscreteStates(raw.i(), &needUpdate, &terminate, &nominals, &values, &nextDefined, &next);
    EXPECT_FALSE(needUpdate || terminate || nominals || values || nextDefined);
    return s;
  }
};

TEST(Fmi3Clocks, TheIntervalIsTheSamplePeriodAndFollowsItInInitializationMode) {
  const Fmi3Package lqr(projectFmi3Fmu("LqrController"));
  Fmi3Raw raw(lqr, "lqr", {.eventModeUsed = true});
  ASSERT_NE(raw.i(), nullptr) << raw.log().text();
  const auto& f = raw.f();
  const fmi3ValueReference clock = raw.vr("sampleClock");
  double interval = 0.0, shift = -1.0;
  fmi3IntervalQualifier qualifier = fmi3IntervalNotYetKnown;
  EXPECT_EQ(f.GetIntervalDecimal(raw.i(), &clock, 1, &interval, &qualifier), fmi3Error);  // not in Instantiated
  ASSERT_EQ(f.EnterInitializationMode(raw.i(), false, 0.0, 0.0, false, 0.0), fmi3OK);
  ASSERT_EQ(f.GetIntervalDecimal(raw.i(), &clock, 1, &interval, &qualifier), fmi3OK);
  EXPECT_EQ(interval, raw.real("samplePeriod"));
  EXPECT_EQ(qualifier, fmi3IntervalChanged);  // the first answer
  ASSERT_EQ(f.GetIntervalDecimal(raw.i(), &clock, 1, &interval, &qualifier), fmi3OK);
  EXPECT_EQ(qualifier, fmi3IntervalUnchanged);
  ASSERT_EQ(f.GetShiftDecimal(raw.i(), &clock, 1, &shift), fmi3OK);
  EXPECT_EQ(shift, 0.0);
  const double two = 0.002;
  ASSERT_EQ(f.SetIntervalDecimal(raw.i(), &clock, 1, &two), fmi3OK) << raw.log().text();
  EXPECT_EQ(raw.real("samplePeriod"), 0.002);  // one quantity, two handles
  ASSERT_EQ(f.GetIntervalDecimal(raw.i(), &clock, 1, &interval, &qualifier), fmi3OK);
  EXPECT_EQ(interval, 0.002);
  EXPECT_EQ(qualifier, fmi3IntervalChanged);
  EXPECT_EQ(f.SetShiftDecimal(raw.i(), &clock, 1, &two), fmi3Error);
  EXPECT_EQ(f.GetIntervalFraction(raw.i(), &clock, 1, nullptr, nullptr, nullptr), fmi3Error);
  EXPECT_TRUE(raw.log().contains("supportsFraction = false"));
  ASSERT_EQ(f.ExitInitializationMode(raw.i()), fmi3OK);
  EXPECT_EQ(f.SetIntervalDecimal(raw.i(), &clock, 1, &two), fmi3Error);
  EXPECT_TRUE(raw.log().contains("set in Initialization Mode only"));
}

// The controller driven as an importer with Event Mode drives it: at every tick Event Mode, set the
// inputs, activate the clock, read, update, Step Mode, step to the next tick. The FMI 2.0 version
// is driven as the FMI 2.0 master does: set the inputs, read, step. The values read at each tick
// agree bit for bit.
TEST(Fmi3Clocks, AClockedDriveOfTheLqrControllerGivesTheFmi2ValuesAtEveryTick) {
  const std::string id = "LqrController";
  const importer::FmuPackage fmi2(projectFmu(id));
  const Fmi3Package fmi3(projectFmi3Fmu(id));
  Experiment e = experimentOf(fmi2.description(), id);
  e.steps = std::min(e.steps, 500L);
  const std::vector<std::string> outputs = {"torqueCommand", "estimatedTipDeflection"};

  RawInstance v2(fmi2, "fmi2");
  const auto& f2 = v2.f();
  auto set2 = [&](double t) {
    for (std::size_t i = 0; i < e.inputs.size(); ++i) v2.setReal(e.inputs[i]->valueReference, e.signals.value(i, t));
  };
  f2.setupExperiment(v2.c(), fmi2False, 0.0, e.options.startTime, fmi2False, 0.0);
  f2.enterInitializationMode(v2.c());
  set2(e.options.startTime);
  f2.exitInitializationMode(v2.c());

  Fmi3Raw v3(fmi3, "fmi3", {.eventModeUsed = true});
  ASSERT_NE(v3.i(), nullptr) << v3.log().text();
  const ClockCalls clock{v3, v3.vr("sampleClock")};
  auto set3 = [&](double t) {
    for (std::size_t i = 0; i < e.inputs.size(); ++i)
      ASSERT_EQ(v3.setReal(e.inputs[i]->name, e.signals.value(i, t)), fmi3OK) << v3.log().text();
  };
  ASSERT_EQ(v3.f().EnterInitializationMode(v3.i(), false, 0.0, e.options.startTime, false, 0.0), fmi3OK);
  set3(e.options.startTime);
  ASSERT_EQ(v3.f().ExitInitializationMode(v3.i()), fmi3OK);  // Event Mode (section 2.3.3)
  ASSERT_EQ(e.options.stepSize, v3.real("samplePeriod")) << "the set's step is one sample period: every point a tick";
  for (long k = 0; k < e.steps; ++k) {
    const double t = e.time(k), h = e.time(k + 1) - t;
    set2(t);
    set3(t);
    ASSERT_EQ(clock.activate(), fmi3OK) << "tick " << k << ": " << v3.log().text();
    for (const auto& name : outputs)
      ASSERT_EQ(std::bit_cast<std::uint64_t>(v3.real(name)), std::bit_cast<std::uint64_t>(v2.real(vr(fmi2.description(), name))))
          << name << " at the tick t = " << t;
    ASSERT_EQ(clock.update(), fmi3OK);
    ASSERT_EQ(v3.f().EnterStepMode(v3.i()), fmi3OK);
    bool event = false;
    ASSERT_EQ(v3.step(t, h, &event), fmi3OK) << v3.log().text();
    EXPECT_TRUE(event) << "a step to a tick asks for Event Mode";
    ASSERT_EQ(f2.doStep(v2.c(), t, h, fmi2True), fmi2OK);
    ASSERT_EQ(v3.f().EnterEventMode(v3.i()), fmi3OK);
  }
}

TEST(Fmi3Clocks, AStepNeverCrossesATickAndATickIsNeverSkipped) {
  const Fmi3Package lqr(projectFmi3Fmu("ComputedTorqueController"));
  Fmi3Raw strict(lqr, "strict", {.eventModeUsed = true});
  ASSERT_EQ(strict.initialise(), fmi3OK);  // Event Mode at t = 0, tick 0 due
  const ClockCalls clock{strict, strict.vr("sampleClock")};
  const double T = strict.real("samplePeriod");
  ASSERT_EQ(strict.f().EnterStepMode(strict.i()), fmi3OK);
  EXPECT_EQ(strict.step(0.0, T / 2), fmi3Error);  // tick 0 was not activated
  EXPECT_TRUE(strict.log().contains("ticks at t = 0 s and was not activated")) << strict.log().text();
  ASSERT_EQ(strict.f().EnterEventMode(strict.i()), fmi3OK);
  ASSERT_EQ(clock.activate(), fmi3OK);
  ASSERT_EQ(strict.f().EnterStepMode(strict.i()), fmi3OK);
  bool event = true;
  ASSERT_EQ(strict.step(0.0, T / 2, &event), fmi3OK);
  EXPECT_FALSE(event) << "half a period: no tick reached";
  EXPECT_EQ(strict.step(T / 2, T), fmi3Error);  // would cross the tick at T
  EXPECT_TRUE(strict.log().contains("crosses the tick of 'sampleClock' at 0.001 s")) << strict.log().text();
  ASSERT_EQ(strict.f().EnterEventMode(strict.i()), fmi3OK);
  EXPECT_EQ(clock.activate(), fmi3Error);  // not a tick
  EXPECT_TRUE(strict.log().contains("'sampleClock' does not tick at t = 5e-04 s")) << strict.log().text();
  const fmi3Clock inactive = fmi3ClockInactive;
  EXPECT_EQ(strict.f().SetClock(strict.i(), &clock.clock, 1, &inactive), fmi3Error);
  EXPECT_TRUE(strict.log().contains("cannot be deactivated"));
  fmi3Clock state = false;
  EXPECT_EQ(strict.f().GetClock(strict.i(), &clock.clock, 1, &state), fmi3Error);
  EXPECT_TRUE(strict.log().contains("is an input clock"));

  Fmi3Raw early(lqr, "early", {.eventModeUsed = true, .earlyReturnAllowed = true});
  ASSERT_EQ(early.initialise(), fmi3OK);
  const ClockCalls earlyClock{early, early.vr("sampleClock")};
  ASSERT_EQ(earlyClock.activate(), fmi3OK);
  ASSERT_EQ(early.f().EnterStepMode(early.i()), fmi3OK);
  bool returnedEarly = false;
  double last = 0.0;
  ASSERT_EQ(early.step(0.0, 2.5 * T, &event, &returnedEarly, &last), fmi3OK) << early.log().text();
  EXPECT_TRUE(event);
  EXPECT_TRUE(returnedEarly);
  EXPECT_EQ(last, T) << "section 4.2.1: the time reached is lastSuccessfulTime, the tick";
  EXPECT_EQ(early.real("time"), T);
}

TEST(Fmi3Clocks, TheRigsDiscreteOutputsHoldInStepModeAndItsDaUpdateIsAnEvent) {
  const Fmi3Package rig(projectFmi3Fmu("RigAdapter"));
  Fmi3Raw raw(rig, "rig", {.eventModeUsed = true});
  const auto& f = raw.f();
  ASSERT_EQ(f.EnterInitializationMode(raw.i(), false, 0.0, 0.0, false, 0.0), fmi3OK);
  const double T = raw.real("samplePeriod");
  ASSERT_EQ(raw.setReal("computationTime", 0.3 * T), fmi3OK);
  ASSERT_EQ(raw.setReal("torqueCommand", 0.1), fmi3OK);
  ASSERT_EQ(f.ExitInitializationMode(raw.i()), fmi3OK);
  const ClockCalls clock{raw, raw.vr("sampleClock")};
  ASSERT_EQ(clock.activate(), fmi3OK);
  double held = raw.real("torque");  // what this Event Mode leaves
  ASSERT_EQ(f.EnterStepMode(raw.i()), fmi3OK);
  // Steps of T/10: the D/A takes the command sampled at 0 at the first point at or after 0.3 T.
  std::vector<bool> events;
  for (int k = 0; k < 10; ++k) {
    bool event = false;
    ASSERT_EQ(raw.step(k * T / 10, T / 10, &event), fmi3OK) << raw.log().text();
    events.push_back(event);
    EXPECT_EQ(raw.real("torque"), held) << "k = " << k << ": Step Mode shows the value of the last Event Mode";
    if (!event) continue;
    ASSERT_EQ(f.EnterEventMode(raw.i()), fmi3OK);
    const double now = raw.real("torque");
    if (k == 2) {
      EXPECT_NE(now, held) << "the D/A update shows in the Event Mode it asked for";
    }
    held = now;
    if (k < 9) {
      ASSERT_EQ(f.EnterStepMode(raw.i()), fmi3OK);
    }
  }
  // Events: the point that reaches 0.3 T (k = 2, t = 0.3 T) and the tick at T (k = 9).
  std::vector<bool> expected(10, false);
  expected[2] = expected[9] = true;
  EXPECT_EQ(events, expected);
}

}  // namespace
}  // namespace flexarm::test
