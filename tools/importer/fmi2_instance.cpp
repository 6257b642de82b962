#include "tools/importer/fmi2_instance.hpp"

#include <cstdlib>
#include <set>
#include <utility>

#include "common/error.hpp"
#include "tools/importer/fmi2_status.hpp"
#include "tools/importer/value_count.hpp"

namespace flexarm::importer {
namespace {

// The memory callbacks of section 2.1.5; calloc because the standard asks for zeroed memory.
void* allocateForFmu(std::size_t count, std::size_t size) { return std::calloc(count, size); }
void freeForFmu(void* memory) { std::free(memory); }

fmi2Boolean toFmi2Boolean(bool value) { return value ? fmi2True : fmi2False; }

}  // namespace

namespace detail {

// Everything the FMU may point to while the instance lives, at a stable address: the callbacks
// struct (FMUs built on the FMI 2.0 reference code keep the pointer, not a copy), the log that is
// the componentEnvironment, and the name. Freed last, after fmi2FreeInstance.
struct InstanceCore {
  InstanceCore(std::shared_ptr<const Fmi2Binary> loaded, const InstanceSettings& settings)
      : binary(std::move(loaded)),
        functions(binary->functions()),
        name(settings.instanceName),
        log(settings.instanceName, settings.sink) {
    callbacks.logger = &logFromFmu;
    callbacks.allocateMemory = &allocateForFmu;
    callbacks.freeMemory = &freeForFmu;
    callbacks.stepFinished = nullptr;  // no asynchronous doStep (section 4.2.2)
    callbacks.componentEnvironment = log.environment();
  }

  ~InstanceCore() {
    if (component == nullptr || binary->fatalRaised()) {
      return;
    }
    // The standard has fmi2FreeInstance free everything the instance allocated, but many FMUs
    // forget saved states; freeing the ones still held first costs nothing and leaks nothing.
    for (fmi2FMUstate state : liveStates) {
      functions.freeFMUstate(component, &state);
    }
    functions.freeInstance(component);
  }

  InstanceCore(const InstanceCore&) = delete;
  InstanceCore& operator=(const InstanceCore&) = delete;

  // Refuses any call after fmi2Fatal (section 2.1.3: no further call for any instance).
  void requireCallable(const char* function) const {
    if (binary->fatalRaised()) {
      throw Error(ErrorCode::InvalidState,
                  std::string(function) + " refused for instance '" + name +
                      "': an instance of this FMU returned fmi2Fatal, after which FMI 2.0 "
                      "section 2.1.3 forbids any further call");
    }
  }

  [[noreturn]] void fail(const char* function, fmi2Status status,
                         const std::string& detail = {}) const {
    if (status == fmi2Fatal) {
      binary->raiseFatal();
    }
    throw Fmi2CallError(function, name, status, log.lastLine(), detail);
  }

  // fmi2OK and fmi2Warning pass; everything else throws.
  fmi2Status check(fmi2Status status, const char* function) const {
    if (status == fmi2OK || status == fmi2Warning) {
      return status;
    }
    if (status == fmi2Pending) {
      fail(function, status, "no asynchronous execution was requested");
    }
    fail(function, status);
  }

  std::shared_ptr<const Fmi2Binary> binary;
  const Fmi2Functions& functions;  // owned by binary
  std::string name;
  InstanceLog log;
  fmi2CallbackFunctions callbacks{};
  fmi2Component component = nullptr;
  std::set<fmi2FMUstate> liveStates;  // handed out as FmuState and not yet freed
};

}  // namespace detail

// ---- FmuState ----

FmuState::FmuState(std::weak_ptr<detail::InstanceCore> owner, fmi2FMUstate state) noexcept
    : owner_(std::move(owner)), state_(state) {}

FmuState::~FmuState() { release(); }

FmuState::FmuState(FmuState&& other) noexcept
    : owner_(std::move(other.owner_)), state_(std::exchange(other.state_, nullptr)) {}

FmuState& FmuState::operator=(FmuState&& other) noexcept {
  if (this != &other) {
    release();
    owner_ = std::move(other.owner_);
    state_ = std::exchange(other.state_, nullptr);
  }
  return *this;
}

void FmuState::release() noexcept {
  if (state_ == nullptr) {
    return;
  }
  if (const auto core = owner_.lock(); core && !core->binary->fatalRaised()) {
    core->liveStates.erase(state_);
    // A failure to free cannot be reported from a destructor; the FMU has logged it.
    core->functions.freeFMUstate(core->component, &state_);
  }
  state_ = nullptr;
}

// ---- Fmi2Instance ----

Fmi2Instance::Fmi2Instance(std::shared_ptr<const Fmi2Binary> binary, InstanceSettings settings) {
  if (!binary) {
    throw Error(ErrorCode::InvalidArgument,
                "instance '" + settings.instanceName + "' needs a loaded FMU binary");
  }
  if (settings.instanceName.empty()) {
    throw Error(ErrorCode::InvalidArgument,
                "fmi2Instantiate needs a non-empty instance name (FMI 2.0 section 2.1.5)");
  }
  core_ = std::make_shared<detail::InstanceCore>(std::move(binary), settings);
  detail::InstanceCore& c = *core_;
  c.requireCallable("fmi2Instantiate");
  c.component = c.functions.instantiate(c.name.c_str(), fmi2CoSimulation, settings.guid.c_str(),
                                        settings.resourceUri.c_str(), &c.callbacks,
                                        toFmi2Boolean(settings.visible),
                                        toFmi2Boolean(settings.loggingOn));
  if (c.component == nullptr) {
    c.fail("fmi2Instantiate", fmi2Error, "it returned NULL for GUID " + settings.guid);
  }
}

Fmi2Instance::~Fmi2Instance() = default;
Fmi2Instance::Fmi2Instance(Fmi2Instance&&) noexcept = default;
Fmi2Instance& Fmi2Instance::operator=(Fmi2Instance&&) noexcept = default;

detail::InstanceCore& Fmi2Instance::core() const {
  if (!core_) {
    throw Error(ErrorCode::InvalidState, "use of a moved-from FMU instance");
  }
  return *core_;
}

const std::string& Fmi2Instance::name() const { return core().name; }
std::string Fmi2Instance::lastLogLine() const { return core().log.lastLine(); }
std::optional<LogMessage> Fmi2Instance::lastLogMessage() const {
  return core().log.lastMessage();
}

fmi2Status Fmi2Instance::setDebugLogging(bool loggingOn,
                                         const std::vector<std::string>& categories) {
  detail::InstanceCore& c = core();
  c.requireCallable("fmi2SetDebugLogging");
  std::vector<fmi2String> names;
  names.reserve(categories.size());
  for (const std::string& category : categories) {
    names.push_back(category.c_str());
  }
  return c.check(c.functions.setDebugLogging(c.component, toFmi2Boolean(loggingOn), names.size(),
                                             names.empty() ? nullptr : names.data()),
                 "fmi2SetDebugLogging");
}

fmi2Status Fmi2Instance::setupExperiment(std::optional<double> tolerance, double startTime,
                                         std::optional<double> stopTime) {
  detail::InstanceCore& c = core();
  c.requireCallable("fmi2SetupExperiment");
  return c.check(c.functions.setupExperiment(c.component, toFmi2Boolean(tolerance.has_value()),
                                             tolerance.value_or(0.0), startTime,
                                             toFmi2Boolean(stopTime.has_value()),
                                             stopTime.value_or(0.0)),
                 "fmi2SetupExperiment");
}

fmi2Status Fmi2Instance::enterInitializationMode() {
  detail::InstanceCore& c = core();
  c.requireCallable("fmi2EnterInitializationMode");
  return c.check(c.functions.enterInitializationMode(c.component), "fmi2EnterInitializationMode");
}

fmi2Status Fmi2Instance::exitInitializationMode() {
  detail::InstanceCore& c = core();
  c.requireCallable("fmi2ExitInitializationMode");
  return c.check(c.functions.exitInitializationMode(c.component), "fmi2ExitInitializationMode");
}

fmi2Status Fmi2Instance::terminate() {
  detail::InstanceCore& c = core();
  c.requireCallable("fmi2Terminate");
  return c.check(c.functions.terminate(c.component), "fmi2Terminate");
}

fmi2Status Fmi2Instance::reset() {
  detail::InstanceCore& c = core();
  c.requireCallable("fmi2Reset");
  return c.check(c.functions.reset(c.component), "fmi2Reset");
}

// ---- getters ----

void Fmi2Instance::getReal(std::span<const fmi2ValueReference> references,
                           std::span<double> values) {
  detail::InstanceCore& c = core();
  c.requireCallable("fmi2GetReal");
  requireSameSize(references.size(), values.size(), "fmi2GetReal", c.name);
  c.check(c.functions.getReal(c.component, references.data(), references.size(), values.data()),
          "fmi2GetReal");
}

void Fmi2Instance::getInteger(std::span<const fmi2ValueReference> references,
                              std::span<int> values) {
  detail::InstanceCore& c = core();
  c.requireCallable("fmi2GetInteger");
  requireSameSize(references.size(), values.size(), "fmi2GetInteger", c.name);
  c.check(
      c.functions.getInteger(c.component, references.data(), references.size(), values.data()),
      "fmi2GetInteger");
}

std::vector<bool> Fmi2Instance::getBoolean(std::span<const fmi2ValueReference> references) {
  detail::InstanceCore& c = core();
  c.requireCallable("fmi2GetBoolean");
  std::vector<fmi2Boolean> raw(references.size(), fmi2False);
  c.check(c.functions.getBoolean(c.component, references.data(), references.size(), raw.data()),
          "fmi2GetBoolean");
  return {raw.begin(), raw.end()};  // any non-zero fmi2Boolean is true
}

std::vector<std::string> Fmi2Instance::getString(std::span<const fmi2ValueReference> references) {
  detail::InstanceCore& c = core();
  c.requireCallable("fmi2GetString");
  std::vector<fmi2String> raw(references.size(), nullptr);
  c.check(c.functions.getString(c.component, references.data(), references.size(), raw.data()),
          "fmi2GetString");
  // The FMU's strings stay valid only until its next call (section 2.1.7): copy them now.
  std::vector<std::string> values;
  values.reserve(raw.size());
  for (std::size_t i = 0; i < raw.size(); ++i) {
    if (raw[i] == nullptr) {
      c.fail("fmi2GetString", fmi2Error,
             "it returned NULL for value reference " + std::to_string(references[i]));
    }
    values.emplace_back(raw[i]);
  }
  return values;
}

double Fmi2Instance::getReal(fmi2ValueReference reference) {
  double value = 0.0;
  getReal(std::span(&reference, 1), std::span(&value, 1));
  return value;
}

int Fmi2Instance::getInteger(fmi2ValueReference reference) {
  int value = 0;
  getInteger(std::span(&reference, 1), std::span(&value, 1));
  return value;
}

bool Fmi2Instance::getBoolean(fmi2ValueReference reference) {
  return getBoolean(std::span(&reference, 1)).front();
}

std::string Fmi2Instance::getString(fmi2ValueReference reference) {
  return getString(std::span(&reference, 1)).front();
}

// ---- setters ----

fmi2Status Fmi2Instance::setReal(std::span<const fmi2ValueReference> references,
                                 std::span<const double> values) {
  detail::InstanceCore& c = core();
  c.requireCallable("fmi2SetReal");
  requireSameSize(references.size(), values.size(), "fmi2SetReal", c.name);
  return c.check(
      c.functions.setReal(c.component, references.data(), references.size(), values.data()),
      "fmi2SetReal");
}

fmi2Status Fmi2Instance::setInteger(std::span<const fmi2ValueReference> references,
                                    std::span<const int> values) {
  detail::InstanceCore& c = core();
  c.requireCallable("fmi2SetInteger");
  requireSameSize(references.size(), values.size(), "fmi2SetInteger", c.name);
  return c.check(
      c.functions.setInteger(c.component, references.data(), references.size(), values.data()),
      "fmi2SetInteger");
}

fmi2Status Fmi2Instance::setBoolean(std::span<const fmi2ValueReference> references,
                                    std::span<const bool> values) {
  detail::InstanceCore& c = core();
  c.requireCallable("fmi2SetBoolean");
  requireSameSize(references.size(), values.size(), "fmi2SetBoolean", c.name);
  std::vector<fmi2Boolean> raw;
  raw.reserve(values.size());
  for (const bool value : values) {
    raw.push_back(toFmi2Boolean(value));
  }
  return c.check(
      c.functions.setBoolean(c.component, references.data(), references.size(), raw.data()),
      "fmi2SetBoolean");
}

fmi2Status Fmi2Instance::setString(std::span<const fmi2ValueReference> references,
                                   std::span<const std::string> values) {
  detail::InstanceCore& c = core();
  c.requireCallable("fmi2SetString");
  requireSameSize(references.size(), values.size(), "fmi2SetString", c.name);
  std::vector<fmi2String> raw;
  raw.reserve(values.size());
  for (const std::string& value : values) {
    raw.push_back(value.c_str());
  }
  return c.check(
      c.functions.setString(c.component, references.data(), references.size(), raw.data()),
      "fmi2SetString");
}

fmi2Status Fmi2Instance::setReal(fmi2ValueReference reference, double value) {
  return setReal(std::span(&reference, 1), std::span(&value, 1));
}

fmi2Status Fmi2Instance::setInteger(fmi2ValueReference reference, int value) {
  return setInteger(std::span(&reference, 1), std::span(&value, 1));
}

fmi2Status Fmi2Instance::setBoolean(fmi2ValueReference reference, bool value) {
  return setBoolean(std::span(&reference, 1), std::span(&value, 1));
}

fmi2Status Fmi2Instance::setString(fmi2ValueReference reference, const std::string& value) {
  return setString(std::span(&reference, 1), std::span(&value, 1));
}

// ---- stepping ----

StepResult Fmi2Instance::doStep(double currentCommunicationPoint, double communicationStepSize,
                                bool noSetFMUStatePriorToCurrentPoint) {
  detail::InstanceCore& c = core();
  c.requireCallable("fmi2DoStep");
  const fmi2Status status =
      c.functions.doStep(c.component, currentCommunicationPoint, communicationStepSize,
                         toFmi2Boolean(noSetFMUStatePriorToCurrentPoint));
  if (status == fmi2Discard) {
    return StepResult::Discarded;
  }
  return c.check(status, "fmi2DoStep") == fmi2OK ? StepResult::Completed
                                                 : StepResult::CompletedWithWarning;
}

fmi2Status Fmi2Instance::cancelStep() {
  detail::InstanceCore& c = core();
  c.requireCallable("fmi2CancelStep");
  return c.check(c.functions.cancelStep(c.component), "fmi2CancelStep");
}

// ---- FMU state ----

FmuState Fmi2Instance::getFmuState() {
  detail::InstanceCore& c = core();
  c.requireCallable("fmi2GetFMUstate");
  fmi2FMUstate state = nullptr;  // NULL asks the FMU for a new state (section 2.1.8)
  c.check(c.functions.getFMUstate(c.component, &state), "fmi2GetFMUstate");
  if (state == nullptr) {
    c.fail("fmi2GetFMUstate", fmi2Error, "it reported success but returned no state");
  }
  c.liveStates.insert(state);
  return FmuState(core_, state);
}

fmi2Status Fmi2Instance::setFmuState(const FmuState& state) {
  detail::InstanceCore& c = core();
  c.requireCallable("fmi2SetFMUstate");
  if (state.empty() || state.owner_.lock() != core_) {
    throw Error(ErrorCode::InvalidArgument,
                "fmi2SetFMUstate for instance '" + c.name +
                    "': the state is empty or was taken from another instance");
  }
  return c.check(c.functions.setFMUstate(c.component, state.state_), "fmi2SetFMUstate");
}

std::vector<fmi2Byte> Fmi2Instance::serializeFmuState(const FmuState& state) {
  detail::InstanceCore& c = core();
  c.requireCallable("fmi2SerializeFMUstate");
  if (state.empty() || state.owner_.lock() != core_) {
    throw Error(ErrorCode::InvalidArgument,
                "fmi2SerializeFMUstate for instance '" + c.name +
                    "': the state is empty or was taken from another instance");
  }
  std::size_t size = 0;
  c.check(c.functions.serializedFMUstateSize(c.component, state.state_, &size),
          "fmi2SerializedFMUstateSize");
  std::vector<fmi2Byte> bytes(size);
  c.check(c.functions.serializeFMUstate(c.component, state.state_, bytes.data(), bytes.size()),
          "fmi2SerializeFMUstate");
  return bytes;
}

FmuState Fmi2Instance::deserializeFmuState(std::span<const fmi2Byte> bytes) {
  detail::InstanceCore& c = core();
  c.requireCallable("fmi2DeSerializeFMUstate");
  fmi2FMUstate state = nullptr;
  c.check(c.functions.deSerializeFMUstate(c.component, bytes.data(), bytes.size(), &state),
          "fmi2DeSerializeFMUstate");
  if (state == nullptr) {
    c.fail("fmi2DeSerializeFMUstate", fmi2Error, "it reported success but returned no state");
  }
  c.liveStates.insert(state);
  return FmuState(core_, state);
}

// ---- status inquiry ----

namespace {

// Shared shape of the five status getters: fmi2Discard means "not available" (section 4.2.3).
template <typename Raw, typename Function>
std::optional<Raw> queryStatus(detail::InstanceCore& c, const char* name, Function function,
                               fmi2StatusKind kind) {
  c.requireCallable(name);
  Raw value{};
  const fmi2Status status = function(c.component, kind, &value);
  if (status == fmi2Discard) {
    return std::nullopt;
  }
  c.check(status, name);
  return value;
}

}  // namespace

std::optional<fmi2Status> Fmi2Instance::getStatus(fmi2StatusKind kind) {
  detail::InstanceCore& c = core();
  return queryStatus<fmi2Status>(c, "fmi2GetStatus", c.functions.getStatus, kind);
}

std::optional<double> Fmi2Instance::getRealStatus(fmi2StatusKind kind) {
  detail::InstanceCore& c = core();
  return queryStatus<fmi2Real>(c, "fmi2GetRealStatus", c.functions.getRealStatus, kind);
}

std::optional<int> Fmi2Instance::getIntegerStatus(fmi2StatusKind kind) {
  detail::InstanceCore& c = core();
  return queryStatus<fmi2Integer>(c, "fmi2GetIntegerStatus", c.functions.getIntegerStatus, kind);
}

std::optional<bool> Fmi2Instance::getBooleanStatus(fmi2StatusKind kind) {
  detail::InstanceCore& c = core();
  const auto value =
      queryStatus<fmi2Boolean>(c, "fmi2GetBooleanStatus", c.functions.getBooleanStatus, kind);
  return value ? std::optional<bool>(*value != fmi2False) : std::nullopt;
}

std::optional<std::string> Fmi2Instance::getStringStatus(fmi2StatusKind kind) {
  detail::InstanceCore& c = core();
  const auto value =
      queryStatus<fmi2String>(c, "fmi2GetStringStatus", c.functions.getStringStatus, kind);
  if (!value) {
    return std::nullopt;
  }
  return *value != nullptr ? std::string(*value) : std::string();
}

}  // namespace flexarm::importer
