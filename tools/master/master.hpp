#pragma once
// The fixed-step co-simulation master (FMI 2.0 section 4, co-simulation).
//
// Time. Communication points t_k = t0 + k h are computed from the integer k, never summed; the
// last one is the stop time itself. The run has N = (stop - t0) / h base steps, which must be a
// whole number (to 1e-9 relative).
//
// Initialisation. Instantiate every component (in .ssd order), fmi2SetupExperiment(tolerance if
// given, t0, stop), fmi2EnterInitializationMode, the .ssd parameter bindings, then the --set
// assignments (start values are otherwise the FMUs' own), propagate (propagation.hpp, loops
// solved), fmi2ExitInitializationMode, and propagate again at t0, since leaving Initialization
// Mode may change outputs.
//
// A base step from t_k to t_{k+1}, with every input consistent at t_k:
//   Jacobi        every component due at t_k steps with the inputs of t_k, in .ssd order.
//   Gauss-Seidel  the due components step one after another in Gauss-Seidel order
//                 (component_order.hpp); each first re-reads its inputs from the current outputs,
//                 so it sees the t_{k+1} outputs of the components already stepped.
//   Then propagate at t_{k+1}.
// Along a chain of two integrators a -> b (x' = u, y = x), Jacobi steps b with a's output at t_k
// and Gauss-Seidel with a's output at t_{k+1}: Jacobi lags one step behind.
//
// Multi-rate. A component with step multiple m steps only when k % m == 0, with
// doStep(t_k, m h); its inputs are written only at those points and hold in between, and its
// outputs hold between its steps. N must be a multiple of every m.
//
// FMI versions. Components may be FMI 2.0 or FMI 3.0 co-simulation FMUs, mixed: the master calls
// them through importer::FmuInstance, which makes an FMI 3.0 FMU look as the FMI 2.0 calling
// sequence above expects (fmi2SetupExperiment's arguments go to fmi3EnterInitializationMode, the
// events an FMI 3.0 step reports are handled inside its doStep, reads in Step Mode are served
// from the values the last step computed: fmi3_cosimulation.hpp).
//
// Ending early. An FMI 2.0 component ends the simulation by discarding a step and answering
// fmi2Terminated = true: the run ends at t_k, where that step started. An FMI 3.0 component
// answers terminateSimulation from a completed step or its event iteration: the other due
// components still take the step and the run ends at t_{k+1}, after its propagation.
//
// Failure. fmi2Discard or fmi2Error (fmi3Discard, fmi3Error) from a doStep throws StepFailure
// naming the component, the time and the status, with the FMU's last log line. The instances are freed when the Master is
// destroyed, whatever happened (FMI 2.0 allows fmi2FreeInstance in every state); terminate() is
// for a run that ends normally or is interrupted.
#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "common/error.hpp"
#include "tools/importer/fmu_instance.hpp"
#include "tools/master/algorithm.hpp"
#include "tools/master/assignment.hpp"
#include "tools/master/loaded_system.hpp"
#include "tools/master/port_graph.hpp"
#include "tools/master/propagation.hpp"

namespace flexarm::master {

struct MasterSettings {
  double startTime = 0.0;
  double stopTime = 1.0;
  double stepSize = 1e-3;
  Algorithm algorithm = Algorithm::GaussSeidel;
  std::optional<double> tolerance;  // handed to fmi2SetupExperiment
  std::vector<Assignment> assignments;
  // Overrides of the .ssd's step multiples: (component name, m).
  std::vector<std::pair<std::string, int>> stepMultiples;
  bool loopSolving = true;  // false: any algebraic loop is refused when the Master is built
  LoopSolverSettings loopSolver;
  importer::LogSink fmuLog = importer::standardErrorSink();  // where the FMUs' log messages go
};

// A doStep that returned fmi2Discard or fmi2Error.
class StepFailure : public Error {
 public:
  StepFailure(std::string component, double time, fmi2Status status, const std::string& message)
      : Error(ErrorCode::SolverFailure, message),
        component_(std::move(component)),
        time_(time),
        status_(status) {}
  const std::string& component() const noexcept { return component_; }
  double time() const noexcept { return time_; }
  fmi2Status status() const noexcept { return status_; }

 private:
  std::string component_;
  double time_;
  fmi2Status status_;
};

class Master {
 public:
  // Checks the settings against the system (times, step multiples, loops) and plans the run; no
  // FMU is called yet. Throws flexarm::Error(InvalidArgument) with one readable line.
  Master(const LoadedSystem& system, MasterSettings settings);

  const LoadedSystem& system() const noexcept { return system_; }
  const MasterSettings& settings() const noexcept { return settings_; }
  const PortGraph& portGraph() const noexcept { return graph_; }
  const std::vector<std::size_t>& gaussSeidelOrder() const noexcept { return order_; }
  const std::vector<int>& stepMultiples() const noexcept { return multiples_; }
  long stepCount() const noexcept { return stepCount_; }  // N
  double timeAt(long k) const;
  long currentStep() const noexcept { return step_; }
  double currentTime() const { return timeAt(step_); }
  bool finished() const noexcept { return step_ >= stepCount_ || endedBy_.has_value(); }
  // A component that discarded a step and answered fmi2Terminated = true wants the simulation to
  // end (FMI 2.0 section 4.2.3): the run ends at the point the step started from. An FMI 3.0
  // component that answered terminateSimulation (FMI 3.0 section 4.2.1) ends it at the point its
  // step reached.
  struct EndRequest {
    std::string component;
    double time = 0.0;
    bool afterStep = false;  // FMI 3.0: the step completed and the run ends at its end
  };
  const std::optional<EndRequest>& endedBy() const noexcept { return endedBy_; }
  const LoopStatistics& loopStatistics() const noexcept { return propagator_.statistics(); }

  // Instantiates and initialises every component; afterwards everything is consistent at t0.
  void initialize();
  // The same system again from t0 with other assignments (a study's next case): every instance is
  // reset (fmi2Reset) and initialised anew; one whose reset is refused is instantiated again,
  // unless it declares canBeInstantiatedOnlyOncePerProcess: then flexarm::Error(Unsupported)
  // naming it, and this process cannot run the system again.
  void restart(std::vector<Assignment> assignments);
  // Resets refused in the last restart (those components were instantiated again).
  std::size_t resetsRefused() const noexcept { return resetsRefused_; }
  // True after a restart failed because such a component refused its reset.
  bool cannotRestart() const noexcept { return cannotRestart_; }
  // One base step, t_k -> t_{k+1}, ending with the propagation at t_{k+1}.
  void advance();
  // fmi2Terminate on every instance.
  void terminate();

  importer::FmuInstance& instance(std::size_t component);
  Value read(const VariableRef& ref);

 private:
  std::vector<bool> dueAt(long k) const;
  void fillDue(long k, std::vector<bool>& due) const;
  // False when the component ended the simulation at t_k (fmi2Discard with fmi2Terminated).
  bool stepComponent(std::size_t component);
  importer::FmuInstance instantiate(std::size_t component) const;
  void initializeInstances();  // setup, initialisation mode, bindings, assignments, propagation

  const LoadedSystem& system_;
  MasterSettings settings_;
  PortGraph graph_;
  std::vector<std::size_t> order_;
  std::vector<int> multiples_;
  long stepCount_ = 0;
  long step_ = 0;
  std::vector<bool> due_;  // which components step at the current point (reused every step)
  std::optional<EndRequest> endedBy_;
  std::optional<EndRequest> endAfterStep_;  // an FMI 3.0 terminateSimulation during this step
  std::size_t resetsRefused_ = 0;
  bool cannotRestart_ = false;
  Propagator propagator_;
  bool initialized_ = false;  // a system may have no component at all
  std::vector<importer::FmuInstance> instances_;  // each freed (fmi2FreeInstance) with the Master
};

}  // namespace flexarm::master
