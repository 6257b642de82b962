#pragma once
// One FMI 3.0 co-simulation instance, seen through the C ABI only (FMI 3.0 sections 2.2, 2.3 and
// 4.2): the raw calls, each checked as Fmi2Instance checks its own. fmi3OK and fmi3Warning pass
// (the FMU has logged the warning), fmi3Discard from doStep is a distinct result, and every other
// status becomes an Fmi3CallError naming the function, the instance, the status and the FMU's last
// log line. What a fixed-step master does with the results (events, early return, the step-mode
// reads) is Fmi3CoSimulation's (fmi3_cosimulation.hpp). One thread at a time per instance.
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "fmi3/fmi3FunctionTypes.h"
#include "tools/importer/fmi2_logger.hpp"
#include "tools/importer/fmi2_status.hpp"
#include "tools/importer/fmi3_binary.hpp"

namespace flexarm::importer {

// "fmi3OK", "fmi3Warning", ...; "unknown fmi3Status <n>" outside the enumeration.
std::string statusName(fmi3Status status);

class Fmi3CallError : public FmuCallError {
 public:
  Fmi3CallError(std::string function, std::string instanceName, fmi3Status status,
                std::string lastLogLine, const std::string& detail = {});
};

struct Fmi3InstanceSettings {
  std::string instanceName;
  std::string instantiationToken;  // the modelDescription's; the FMU refuses any other
  // Section 2.3.1: the absolute path of the unpacked resources folder with a trailing separator
  // (a path, not a URI as in FMI 2.0), or empty when the FMU has none (NULL is passed).
  std::string resourcePath;
  bool visible = false;
  bool loggingOn = false;
  bool eventModeUsed = false;       // the importer handles events (Event Mode, section 4.2.1)
  bool earlyReturnAllowed = false;  // the importer accepts a step that ends before t + h
  LogSink sink = standardErrorSink();
};

// What fmi3DoStep returned (section 4.2.1).
struct Fmi3StepOutcome {
  bool discarded = false;  // fmi3Discard: the FMU is as before the call; the out-arguments are undefined
  bool warning = false;
  bool eventHandlingNeeded = false;
  bool terminateSimulation = false;
  bool earlyReturn = false;
  double lastSuccessfulTime = 0.0;
};

// What fmi3UpdateDiscreteStates returned (section 2.3.5).
struct Fmi3DiscreteStates {
  bool discreteStatesNeedUpdate = false;
  bool terminateSimulation = false;
  bool nominalsOfContinuousStatesChanged = false;
  bool valuesOfContinuousStatesChanged = false;
  bool nextEventTimeDefined = false;
  double nextEventTime = 0.0;
};

namespace detail {
struct Fmi3Core;
}

class Fmi3Instance {
 public:
  // Calls fmi3InstantiateCoSimulation with no required intermediate variables and an
  // intermediate-update callback that never asks for an early return. Throws Fmi3CallError when
  // the FMU returns NULL (for example for a wrong instantiationToken), with its last message.
  Fmi3Instance(std::shared_ptr<const Fmi3Binary> binary, Fmi3InstanceSettings settings);
  ~Fmi3Instance();  // fmi3FreeInstance, unless fmi3Fatal forbids any further call
  Fmi3Instance(Fmi3Instance&&) noexcept;
  Fmi3Instance& operator=(Fmi3Instance&&) noexcept;
  Fmi3Instance(const Fmi3Instance&) = delete;
  Fmi3Instance& operator=(const Fmi3Instance&) = delete;

  const std::string& name() const;
  std::string lastLogLine() const;

  // Sections 2.3.1 to 2.3.5 and 4.2.1. Each returns fmi3OK or fmi3Warning, or throws.
  fmi3Status enterInitializationMode(std::optional<double> tolerance, double startTime,
                                     std::optional<double> stopTime);
  fmi3Status exitInitializationMode();
  fmi3Status enterEventMode();
  Fmi3DiscreteStates updateDiscreteStates();
  fmi3Status enterStepMode();
  // Section 2.2.8: fmi3SetClock activating these input clocks (in Event Mode), and
  // fmi3GetIntervalDecimal (in Initialization or Event Mode).
  void activateClocks(std::span<const fmi3ValueReference> clocks);
  std::vector<double> intervalDecimals(std::span<const fmi3ValueReference> clocks);
  fmi3Status terminate();
  fmi3Status reset();

  Fmi3StepOutcome doStep(double currentCommunicationPoint, double communicationStepSize,
                         bool noSetFMUStatePriorToCurrentPoint = true);

  // Section 2.2.7.2, for T one of float, double, int8_t ... uint64_t and bool: values holds every
  // element of every referenced variable, serialised in row-major order (section 2.2.7.1).
  template <typename T>
  void get(std::span<const fmi3ValueReference> references, std::span<T> values);
  template <typename T>
  void set(std::span<const fmi3ValueReference> references, std::span<const T> values);
  // Strings are copied at once: the FMU's stay valid only until its next call.
  std::vector<std::string> getString(std::span<const fmi3ValueReference> references, std::size_t nValues);
  void setString(std::span<const fmi3ValueReference> references, std::span<const std::string> values);

 private:
  detail::Fmi3Core& core() const;

  std::unique_ptr<detail::Fmi3Core> core_;
};

}  // namespace flexarm::importer
