#pragma once
// An FMI 3.0 co-simulation instance as a fixed-step master drives it (FMI 3.0 section 4), behind
// the scalar view of its FMU (fmi3_scalar_view.hpp): values are read and written by the view's
// handles, with array elements and the eleven numeric types mapped onto the FMU's calls.
//
// Step Mode reads (section 4.2.1). "fmi3Get{VariableType} does not trigger an evaluation of
// f_doStep" and "calling fmi3Get{VariableType} is not allowed after fmi3Set{VariableType} without
// calling fmi3DoStep in between": in Step Mode every value is what the last fmi3DoStep (or event
// iteration) computed. So right after each of them every carried variable is read once, one call
// per type, and every read until the next step is answered from that snapshot; a write goes to the
// FMU at once and into the snapshot. The master may therefore read any value at any time, as it
// does with FMI 2.0, and the FMU never sees a get after a set. In Initialization and Event Mode,
// where the FMU evaluates its equations on a get, reads go to the FMU.
//
// Events (sections 2.3.5 and 4.2.1). The instance is created with eventModeUsed = hasEventMode and
// earlyReturnAllowed = false: a fixed-step master cannot move the others to an earlier time. After
// fmi3ExitInitializationMode (which then leaves the FMU in Event Mode), and after a step that
// returned eventHandlingNeeded or reached the nextEventTime the FMU gave, it enters Event Mode,
// calls fmi3UpdateDiscreteStates until discreteStatesNeedUpdate is false (at most 100 times), and
// returns to Step Mode. terminateSimulation from the step or the event iteration ends the
// simulation after this communication point (endsSimulation()). An early return is refused.
//
// Direct feedthrough at a communication point (section 4.2.1: in Step Mode a get after a set is
// not allowed, so Step Mode has none). With eventModeUsed, the first write at a communication
// point enters Event Mode, where "fmi3Get{VariableType} ... triggers an evaluation": the inputs
// set there give the outputs read there, as fmi2Set then fmi2Get does in FMI 2.0. The next
// fmi3DoStep first leaves that Event Mode (fmi3UpdateDiscreteStates until settled, then
// fmi3EnterStepMode). Without Event Mode an output read after a write is the last step's.
//
// Clocks (section 2.2.8.2). The time-based periodic input clocks (md::isPeriodicInputClock; the
// package refuses any other) tick at t_start + shift + k T, T from fmi3GetIntervalDecimal at the
// end of Initialization Mode. At every communication point that is a tick the instance enters
// Event Mode and activates them with fmi3SetClock before anything is written or read there (right
// after fmi3ExitInitializationMode for the ticks at t_start). A tick that falls inside a
// communication step cannot be reached by a fixed-step master: the FMU refuses that step (or
// returns early, which is refused), with its message.
#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "modelDescription/fmi3_model_description.hpp"
#include "tools/importer/fmi2_instance.hpp"
#include "tools/importer/fmi3_instance.hpp"
#include "tools/importer/fmi3_scalar_view.hpp"

namespace flexarm::importer {

inline constexpr int kMaxEventIterations = 100;

class Fmi3CoSimulation {
 public:
  // settings.eventModeUsed is taken from the description (hasEventMode); earlyReturnAllowed is
  // always false.
  Fmi3CoSimulation(std::shared_ptr<const Fmi3Binary> binary, std::shared_ptr<const md::Fmi3ModelDescription> description,
                   std::shared_ptr<const Fmi3ScalarView> view, Fmi3InstanceSettings settings);
  ~Fmi3CoSimulation();
  Fmi3CoSimulation(Fmi3CoSimulation&&) noexcept;
  Fmi3CoSimulation& operator=(Fmi3CoSimulation&&) noexcept;

  const std::string& name() const { return instance_.name(); }
  std::string lastLogLine() const { return instance_.lastLogLine(); }

  // The arguments FMI 2.0 gives fmi2SetupExperiment are fmi3EnterInitializationMode's.
  void setupExperiment(std::optional<double> tolerance, double startTime, std::optional<double> stopTime);
  void enterInitializationMode();
  void exitInitializationMode();
  StepResult doStep(double currentCommunicationPoint, double communicationStepSize);
  // True once the FMU returned terminateSimulation, from a step or an event iteration.
  bool endsSimulation() const noexcept { return endRequested_; }
  void terminate();
  void reset();  // fmi3Reset: back to Instantiated, the start values in the snapshot again

  // By the view's handles (its valueReferences); the span sizes must match.
  void getReal(std::span<const std::uint32_t> handles, std::span<double> values);
  void getInteger(std::span<const std::uint32_t> handles, std::span<int> values);
  std::vector<bool> getBoolean(std::span<const std::uint32_t> handles);
  std::vector<std::string> getString(std::span<const std::uint32_t> handles);
  void setReal(std::span<const std::uint32_t> handles, std::span<const double> values);
  void setInteger(std::span<const std::uint32_t> handles, std::span<const int> values);
  void setBoolean(std::span<const std::uint32_t> handles, std::span<const bool> values);
  void setString(std::span<const std::uint32_t> handles, std::span<const std::string> values);

  // One column of the snapshot per FMI 3.0 type; Enumeration shares Int64's (fmi3GetInt64).
  struct Columns;

 private:
  enum class Mode { Instantiated, Initialization, Event, Step, Terminated };
  struct Handle {
    std::uint8_t column = 0;     // index of the column (its FMI 3.0 type)
    std::uint32_t slot = 0;      // the variable's place in its column
    std::uint32_t position = 0;  // the element's place in the column's values
  };

  const Handle& handle(std::uint32_t h, const char* function) const;
  void fillStartValues();
  void snapshotAll();
  // In Initialization and Event Mode: reads the variables of these handles from the FMU.
  void refresh(std::span<const std::uint32_t> handles);
  void settleEvents(double time, bool alreadyInEventMode);
  // Event Mode at `time` (entered unless the FMU is in it), the clocks that tick then activated.
  void eventModeAt(double time);
  bool clockTicksAt(double time) const;
  void requireSettable(std::uint32_t h, const char* function) const;
  template <typename Put>
  void writeThrough(std::span<const std::uint32_t> handles, Put&& put, const char* function);

  Fmi3Instance instance_;
  std::shared_ptr<const md::Fmi3ModelDescription> description_;
  std::shared_ptr<const Fmi3ScalarView> view_;
  bool eventModeUsed_ = false;
  Mode mode_ = Mode::Instantiated;
  std::optional<double> tolerance_, stopTime_;
  double startTime_ = 0.0;
  std::optional<double> nextEventTime_;
  double time_ = 0.0;  // the current communication point
  struct PeriodicClock {
    fmi3ValueReference valueReference = 0;
    double shift = 0.0;
    double interval = 0.0;
    std::int64_t next = 0;  // the index of the next tick to activate
  };
  std::vector<PeriodicClock> clocks_;
  bool endRequested_ = false;
  std::vector<Handle> handles_;
  std::unique_ptr<Columns> columns_;
};

}  // namespace flexarm::importer
