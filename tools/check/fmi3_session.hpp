#pragma once
// One FMI 3.0 co-simulation instance driven through the raw C functions inside a child process,
// for `flexarm check` on FMI 3.0 FMUs: fmi3InstantiateCoSimulation (eventModeUsed and
// earlyReturnAllowed false: the plain calling sequence every importer can make, FMI 3.0 section
// 4.2.1), fmi3EnterInitializationMode with the experiment's times, the inputs, fmi3Exit-
// InitializationMode, then from every communication point t_k the inputs and one fmi3DoStep,
// fmi3Terminate, fmi3FreeInstance. Inputs hold their start values (every input that is not a
// clock, clocked, a String or a Binary, set before every step); a row is the time, then every
// element of the recorded variables, converted to double.
//
// A call that returns fmi3Error or fmi3Fatal is an error finding "call-status" (section 2.2.4)
// naming the call and the FMU's last message; after fmi3Fatal nothing else is called. A step that
// returns fmi3Discard, or asks to terminate, ends the run there (section 4.2.1).
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "fmi3/fmi3FunctionTypes.h"
#include "modelDescription/fmi3_model_description.hpp"
#include "tools/check/experiment.hpp"
#include "tools/check/isolation.hpp"
#include "tools/importer/fmi3_functions.hpp"

namespace flexarm::check {

// A variable as the runs read or set it: every element of an array, in row-major order.
struct Fmi3Column {
  std::string name;
  md::Fmi3Type type = md::Fmi3Type::Float64;
  std::uint32_t valueReference = 0;
  std::size_t elements = 1;
  std::vector<std::string> start;  // inputs: the lexical start values, one per element
};

// Everything a child needs, prepared by the parent.
struct Fmi3Target {
  std::filesystem::path binary;
  std::string resourcePath;  // the unpacked resources folder with a trailing '/' (section 2.3.1)
  md::Fmi3ModelDescription description;
  ExperimentPlan plan;
  std::vector<Fmi3Column> inputs;
  std::vector<Fmi3Column> outputs;   // the outputs that can be read as numbers
  std::vector<Fmi3Column> readable;  // every variable that can: the master drive's reads
};

// The element count of a variable whose extents are fixed or structural parameters with a start
// value; nullopt where it cannot be known before the FMU runs.
std::optional<std::size_t> fmi3ElementCount(const md::Fmi3ModelDescription& description, const md::Fmi3Variable& v);

// The inputs, outputs and readable variables of the description, in ModelVariables order.
void selectFmi3Columns(Fmi3Target& target);

// Names for the row comparisons (time first is implied): "x", or "x[2]" per array element.
std::vector<VariableRef> fmi3ColumnNames(const std::vector<Fmi3Column>& columns);
std::size_t fmi3RowWidth(const std::vector<Fmi3Column>& columns);  // the time and every element

inline constexpr const char* kFmi3CheckInstanceName = "flexarm-check";

// What the FMU logged to an instance (its instanceEnvironment).
struct Fmi3Log {
  std::size_t messages = 0;
  std::string last;
};

class Fmi3Session {
 public:
  enum class RunEnd { Completed, Discarded, Terminated, Failed };

  Fmi3Session(const importer::Fmi3Functions& functions, const Fmi3Target& target, ChildChannel& channel);
  ~Fmi3Session();  // frees the instance when it is still there and no fmi3Fatal forbids it
  Fmi3Session(const Fmi3Session&) = delete;
  Fmi3Session& operator=(const Fmi3Session&) = delete;

  // False (after an error finding "instantiate") when the FMU returns NULL.
  bool instantiate(const std::string& token, bool loggingOn = true);
  // The same through fmi3InstantiateModelExchange (section 3.2), for the Model Exchange drive.
  bool instantiateModelExchange(fmi3InstantiateModelExchangeTYPE* instantiateMe, const std::string& token);
  bool initialise(std::optional<double> stopTime = std::nullopt);  // enter, inputs, exit
  bool setInputs();
  bool readRow(double t, const std::vector<Fmi3Column>& columns, std::vector<double>& row);
  // One step from t_k; false when the run ends there (how: end()).
  bool step(long k, bool noSetFMUStatePriorToCurrentPoint = true);
  bool terminate();
  void freeInstance();

  // Records one call's status: true for fmi3OK and fmi3Warning, else an error finding.
  bool check(fmi3Status status, const std::string& call);
  // The same, with the call's text made only on a failure (a run makes millions of calls).
  template <typename Describe>
  bool checked(fmi3Status status, Describe&& describe) {
    return status == fmi3OK || status == fmi3Warning || check(status, describe());
  }

  fmi3Instance instance() const { return instance_; }
  const importer::Fmi3Functions& functions() const { return f_; }
  const Fmi3Log& log() const { return log_; }
  bool fatal() const { return fatal_; }
  RunEnd end() const { return end_; }

 private:
  // An input's start values in its own type, converted once (setInputs runs before every step).
  struct TypedInput {
    const Fmi3Column* column;
    std::vector<std::uint64_t> storage;  // the values' bytes, 8 per element at most
  };
  const importer::Fmi3Functions& f_;
  const Fmi3Target& target_;
  ChildChannel& channel_;
  std::vector<TypedInput> inputs_;
  std::vector<std::uint64_t> readBuffer_;  // room for the widest recorded variable, reused every row
  Fmi3Log log_;
  fmi3Instance instance_ = nullptr;
  bool fatal_ = false;
  RunEnd end_ = RunEnd::Completed;
};

// A whole run in one child: instantiate, initialise, then for k = 0..steps: set the inputs, read
// `before` (when not null) at t_k, step, read `after` (when not null) at t_k+1; the rows go to
// the channel. The after-step reads start with one right after initialisation.
void runFmi3Drive(const Fmi3Target& target, const std::vector<Fmi3Column>* before,
                  const std::vector<Fmi3Column>* after, ChildChannel& channel);

}  // namespace flexarm::check
