#pragma once
// The logger that the FMI 3.0 layer hands to the generic instance it runs on (fmu/instance.hpp):
// an fmi2CallbackLogger whose componentEnvironment is this bridge, forwarding every message to the
// importer's fmi3LogMessageCallback (FMI 3.0 section 2.3.1: instanceEnvironment, status, category
// and the message as plain text: no instance name, no format). On the way
//   - the instance's leading "fmi2Xxx" (its call's name) becomes the FMI 3.0 function being served,
//     so that a refusal reads "fmi3SetFloat64: variable 'torque' = inf is not finite";
//   - every '#' is doubled: a single '#' opens a value reference in an FMI 3.0 message
//     ("#1365#", section 2.3.1, logMessage);
//   - while muted, the instance's logCalls lines are dropped: for calls whose arguments the FMI 3.0
//     layer logs itself.
#include "fmi2FunctionTypes.h"
#include "fmi3FunctionTypes.h"

namespace flexarm::fmu {

class Fmi3LogBridge {
 public:
  Fmi3LogBridge(fmi3LogMessageCallback callback, fmi3InstanceEnvironment environment)
      : callback_(callback), environment_(environment) {}

  // The fmi2CallbackLogger; componentEnvironment is the bridge.
  static void log(fmi2ComponentEnvironment bridge, fmi2String instanceName, fmi2Status status, fmi2String category,
                  fmi2String message, ...);

  void forward(fmi2Status status, const char* category, const char* message) noexcept;

  // For the duration of one FMI 3.0 call (see Serving).
  const char* serving() const { return serving_; }
  bool muted() const { return muted_; }
  void setServing(const char* fmi3Name, bool muteCalls) {
    serving_ = fmi3Name;
    muted_ = muteCalls;
  }

 private:
  fmi3LogMessageCallback callback_;
  fmi3InstanceEnvironment environment_;
  const char* serving_ = nullptr;
  bool muted_ = false;
};

// While alive, the bridge serves this FMI 3.0 call (nested calls restore the outer one).
class Serving {
 public:
  Serving(Fmi3LogBridge& bridge, const char* fmi3Name, bool muteCalls = false)
      : bridge_(bridge), previousName_(bridge.serving()), previousMuted_(bridge.muted()) {
    bridge_.setServing(fmi3Name, muteCalls || previousMuted_);
  }
  ~Serving() { bridge_.setServing(previousName_, previousMuted_); }
  Serving(const Serving&) = delete;
  Serving& operator=(const Serving&) = delete;

 private:
  Fmi3LogBridge& bridge_;
  const char* previousName_;
  bool previousMuted_;
};

}  // namespace flexarm::fmu
