#pragma once
// One FMU instance driven through the raw FMI 2.0 C functions inside a child process, by the
// standard co-simulation calling sequence (FMI 2.0 section 4.2.4): fmi2Instantiate,
// fmi2SetupExperiment, fmi2EnterInitializationMode, the inputs of t0, fmi2ExitInitializationMode,
// then one fmi2DoStep from every communication point t_k after setting the inputs of t_k, and
// fmi2Terminate, fmi2FreeInstance. Where the recorded variables are read is the drive:
//   master      at every t_k: set the inputs of t_k, read, fmi2DoStep; at the stop time the
//               inputs and one last row (flexarm's master: an output with direct feedthrough
//               then shows the inputs of t_k, which the project's cross-check references assume)
//   after-step  read right after initialisation and right after every fmi2DoStep, before the
//               next inputs are set (FMPy's simulate_fmu and fmusim; section 4.1.2 writes a
//               communication step as: set u(t_i), fmi2DoStep, get y(t_i+1))
// Every row carries the time of its read first.
//
// Every call that returns something other than fmi2OK or fmi2Warning becomes an error finding
// "call-status" naming the call and the FMU's last message; after fmi2Fatal nothing else is
// called, not even fmi2FreeInstance (section 2.1.3). A step that returns fmi2Discard is asked
// about through fmi2GetBooleanStatus(fmi2Terminated) and fmi2GetRealStatus(fmi2LastSuccessfulTime)
// (section 4.2.3).
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "modelDescription/model_description.hpp"
#include "tools/check/experiment.hpp"
#include "tools/check/fmi2_callbacks.hpp"
#include "tools/check/isolation.hpp"
#include "tools/importer/fmi2_functions.hpp"

namespace flexarm::check {

// Everything a child needs, prepared by the parent.
struct RuntimeTarget {
  std::filesystem::path binary;
  std::string resourceUri;  // file:///.../resources/
  md::ModelDescription description;
  ExperimentPlan plan;
  ExperimentInputs inputs;
  std::vector<VariableRef> recorded;
};

inline constexpr const char* kCheckInstanceName = "flexarm-check";

enum class DriveMode { Master, AfterStep };

// "master drive" / "after-step drive"
std::string_view toString(DriveMode mode);

// Where a row was read: after the inputs of t_k and before the step from t_k, or right after a
// step (or after initialisation, or wherever the run starts).
enum class ReadPoint { BeforeStep, AfterStep };

// Which reads a run makes; a drive makes one kind, the read-independence check both.
struct Reads {
  bool beforeStep = true;
  bool afterStep = false;
};
Reads readsOf(DriveMode mode);

using ReadSink = std::function<void(const std::vector<double>& row, ReadPoint point)>;

// The instanceName handed to fmi2Instantiate lives in this buffer, which is overwritten with '#'
// as soon as the call returns ("all pointers passed into this function are only valid during the
// extent of the call", FMI 2.0 section 2.1.5) and stays allocated: an FMU that kept the pointer
// then logs "#############", which tells it apart from one that logs under another name, and
// reading it is no fault of the checker.
class InstanceNameBuffer {
 public:
  explicit InstanceNameBuffer(std::string_view name);
  const char* get() const { return text_; }
  void overwrite();

 private:
  char text_[64] = {};
};

// True when `logged` is what an InstanceNameBuffer of one of `names` holds once overwritten.
bool isOverwrittenName(const std::string& logged, const std::vector<std::string>& names);

class FmuSession {
 public:
  enum class RunEnd { Completed, Discarded, Terminated, Failed };

  FmuSession(const importer::Fmi2Functions& functions, const RuntimeTarget& target, CheckerCallbacks& callbacks,
             ChildChannel& channel);
  ~FmuSession();  // frees the instance when it is still there and no fmi2Fatal forbids it
  FmuSession(const FmuSession&) = delete;
  FmuSession& operator=(const FmuSession&) = delete;

  // fmi2Instantiate with the description's GUID, the name given through an InstanceNameBuffer.
  // False (after an error finding "instantiate") when the FMU returns NULL.
  bool instantiate(std::string_view instanceName, bool loggingOn, fmi2Type type = fmi2CoSimulation);
  void adopt(fmi2Component component) { component_ = component; }
  fmi2Component component() const { return component_; }
  const importer::Fmi2Functions& functions() const { return f_; }
  CheckerCallbacks& callbacks() { return callbacks_; }

  // Records the outcome of one call: true for fmi2OK and fmi2Warning, otherwise an error finding.
  bool check(fmi2Status status, const std::string& call, const std::string& section);
  // The same, with the call's text made only on a failure (a run makes millions of calls).
  template <typename Describe>
  bool checked(fmi2Status status, Describe&& describe, const char* section) {
    return status == fmi2OK || status == fmi2Warning || check(status, describe(), section);
  }

  bool initialise();  // setup, enter, inputs of t0, exit
  // The inputs of t; with continuousTimeOnly only the continuous-time Reals (a Model Exchange FMU
  // in Continuous-Time Mode takes no others).
  bool setInputs(double t, bool continuousTimeOnly = false);
  bool readRow(double t, std::vector<double>& row);
  // From t_firstStep to t_lastStep (the stop time by default); onRow gets every row read (time of
  // the read first). With before-step reads the run ends with the inputs and a row at t_lastStep.
  RunEnd run(long firstStep, const ReadSink& onRow, bool noSetFMUStatePriorToCurrentPoint = true,
             Reads reads = readsOf(DriveMode::Master), std::optional<long> lastStep = std::nullopt);
  bool terminate();
  void freeInstance();

  bool fatal() const { return fatal_; }
  double reachedTime() const { return reachedTime_; }

 private:
  const importer::Fmi2Functions& f_;
  const RuntimeTarget& target_;
  CheckerCallbacks& callbacks_;
  ChildChannel& channel_;
  // The recorded variables by base type, and room for their values: made once, read every row.
  std::vector<fmi2ValueReference> reals_, integers_, booleans_;
  std::vector<fmi2Real> realValues_;
  std::vector<fmi2Integer> integerValues_;
  std::vector<fmi2Boolean> booleanValues_;
  fmi2Component component_ = nullptr;
  std::vector<std::unique_ptr<InstanceNameBuffer>> names_;  // each at a fixed address while the instance lives
  bool fatal_ = false;
  double reachedTime_ = 0.0;
};

// The findings about how the FMU logged (section 2.1.5): a NULL category where the FMU declares
// log categories, a changed componentEnvironment, the overwritten copy of the instance name (it
// kept the pointer) or another name; and how many messages it logged.
void reportLogging(const CallbackLog& log, const md::ModelDescription& description, ChildChannel& channel);

// "0.25" (shortest form that reads back).
std::string formatTime(double t);

}  // namespace flexarm::check
