#include "fmu/fmi3_call_state.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <vector>

#include "fmu/fmi3_log_bridge.hpp"

using namespace flexarm::fmu;

// The Co-Simulation states of FMI 3.0 (sections 2.3 and 4.2.1), transcribed here from their
// "Allowed Function Calls": for each function, the states that list it.
TEST(Fmi3CallState, MasksFollowTheAllowedCallsOfEachState) {
  using S = Fmi3State;
  const std::vector<S> all = {S::Instantiated, S::ConfigurationMode, S::InitializationMode, S::EventMode,
                              S::StepMode, S::IntermediateUpdateMode, S::ReconfigurationMode, S::Terminated, S::Error};
  const std::map<Fmi3Call, std::vector<S>> table = {
      {Fmi3Call::EnterInitializationMode, {S::Instantiated}},
      {Fmi3Call::ExitInitializationMode, {S::InitializationMode}},
      {Fmi3Call::EnterEventMode, {S::StepMode}},
      {Fmi3Call::EnterStepMode, {S::EventMode}},
      {Fmi3Call::UpdateDiscreteStates, {S::EventMode}},
      {Fmi3Call::SetClock, {S::EventMode}},
      {Fmi3Call::DoStep, {S::StepMode}},
      {Fmi3Call::Terminate, {S::EventMode, S::StepMode}},
      {Fmi3Call::GetOutputDerivatives, {S::StepMode, S::Terminated}},
      {Fmi3Call::GetDirectionalDerivative, {S::InitializationMode, S::EventMode, S::StepMode, S::Terminated}},
      // Instantiated: "Get variable start values" (2.3.2); Error: for debugging.
      {Fmi3Call::GetFloat64,
       {S::Instantiated, S::InitializationMode, S::EventMode, S::StepMode, S::Terminated, S::Error}},
      {Fmi3Call::SetFloat64, {S::Instantiated, S::ConfigurationMode, S::ReconfigurationMode, S::InitializationMode,
                              S::EventMode, S::StepMode}},
      {Fmi3Call::GetIntervalDecimal, {S::InitializationMode, S::EventMode}},
      {Fmi3Call::ExitConfigurationMode, {S::ConfigurationMode, S::ReconfigurationMode}},
      // The FMU State Settable super state (2.3.1), Error included for restoring and freeing.
      {Fmi3Call::SetFMUState, {S::Instantiated, S::ConfigurationMode, S::ReconfigurationMode, S::InitializationMode,
                               S::EventMode, S::StepMode, S::Terminated, S::Error}},
      {Fmi3Call::GetFMUState, {S::Instantiated, S::InitializationMode, S::EventMode, S::StepMode, S::Terminated}},
      {Fmi3Call::Reset, {S::Instantiated, S::ConfigurationMode, S::ReconfigurationMode, S::InitializationMode,
                         S::EventMode, S::StepMode, S::Terminated, S::Error}},
  };
  for (const auto& [call, allowed] : table)
    for (S s : all) {
      const bool expected = std::find(allowed.begin(), allowed.end(), s) != allowed.end();
      EXPECT_EQ(isAllowed(call, s), expected) << toString(call) << " in " << toString(s);
    }
}

TEST(Fmi3CallState, NamesAreTheStandardsFunctionNames) {
  EXPECT_STREQ(toString(Fmi3Call::InstantiateCoSimulation), "fmi3InstantiateCoSimulation");
  EXPECT_STREQ(toString(Fmi3Call::GetFloat64), "fmi3GetFloat64");
  EXPECT_STREQ(toString(Fmi3Call::DeserializeFMUState), "fmi3DeserializeFMUState");
  EXPECT_STREQ(toString(Fmi3State::StepMode), "StepMode");
}

namespace {

struct Received {
  std::vector<std::pair<fmi3Status, std::string>> messages;
};
void receive(fmi3InstanceEnvironment environment, fmi3Status status, fmi3String, fmi3String message) {
  static_cast<Received*>(environment)->messages.emplace_back(status, message);
}

}  // namespace

// The bridge between the generic instance's FMI 2.0 logger and FMI 3.0's logMessage.
TEST(Fmi3LogBridge, RenamesTheCallDoublesHashesAndMutesCallLinesOnly) {
  Received received;
  Fmi3LogBridge bridge(receive, &received);
  {
    const Serving serving(bridge, "fmi3SetFloat64");
    Fmi3LogBridge::log(&bridge, "instance", fmi2Error, "logStatusError", "%s", "fmi2SetReal: variable '#7?' refused");
  }
  Fmi3LogBridge::log(&bridge, "instance", fmi2OK, "logModel", "%s", "fmi2X is not renamed when no call is served");
  {
    const Serving serving(bridge, "fmi3GetFMUState", true);
    Fmi3LogBridge::log(&bridge, "instance", fmi2OK, "logCalls", "%s", "fmi2GetFMUstate(FMUstate=0x1)");
    Fmi3LogBridge::log(&bridge, "instance", fmi2Error, "logStatusError", "%s", "fmi2GetFMUstate: refused");
  }
  ASSERT_EQ(received.messages.size(), 3u);
  EXPECT_EQ(received.messages[0].first, fmi3Error);
  // Section 2.3.1, logMessage: "#" opens a value reference, "##" is the character itself.
  EXPECT_EQ(received.messages[0].second, "fmi3SetFloat64: variable '##7?' refused");
  EXPECT_EQ(received.messages[1].second, "fmi2X is not renamed when no call is served");
  EXPECT_EQ(received.messages[2].second, "fmi3GetFMUState: refused");  // the errors of a muted call pass
}
