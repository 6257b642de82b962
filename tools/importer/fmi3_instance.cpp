#include "tools/importer/fmi3_instance.hpp"

#include <cstdint>
#include <type_traits>
#include <utility>

#include "common/error.hpp"
#include "tools/importer/value_count.hpp"

namespace flexarm::importer {

std::string statusName(fmi3Status status) {
  switch (status) {
    case fmi3OK:
      return "fmi3OK";
    case fmi3Warning:
      return "fmi3Warning";
    case fmi3Discard:
      return "fmi3Discard";
    case fmi3Error:
      return "fmi3Error";
    case fmi3Fatal:
      return "fmi3Fatal";
  }
  return "unknown fmi3Status " + std::to_string(static_cast<int>(status));
}

Fmi3CallError::Fmi3CallError(std::string function, std::string instanceName, fmi3Status status,
                             std::string lastLogLine, const std::string& detail)
    // fmi3OK to fmi3Fatal have fmi2OK to fmi2Fatal's values (FMI 3.0 section 2.2.4).
    : FmuCallError(std::move(function), std::move(instanceName), static_cast<fmi2Status>(status),
                   importer::statusName(status), std::move(lastLogLine), detail) {}

namespace {

// The fmi3LogMessageCallback of every instance: instanceEnvironment is its InstanceLog. The
// message is plain text (section 2.3.1), never a format; category may be NULL when the FMU
// declares no categories. Nothing may unwind into the FMU.
void logFromFmi3(fmi3InstanceEnvironment environment, fmi3Status status, fmi3String category,
                 fmi3String message) {
  auto* log = static_cast<InstanceLog*>(environment);
  if (log == nullptr) return;
  try {
    LogMessage entry;
    entry.instanceName = log->instanceName();
    entry.status = static_cast<fmi2Status>(status);
    entry.category = category != nullptr ? category : "";
    entry.message = message != nullptr ? message : "";
    entry.fmiVersion = 3;
    log->record(std::move(entry));
  } catch (...) {
  }
}

// Section 4.2.2: the master never asks for an early return, nor reads or writes in Intermediate
// Update Mode (it requires no intermediate variables); an FMU that calls back anyway is answered
// "no early return".
void ignoreIntermediateUpdate(fmi3InstanceEnvironment, fmi3Float64, fmi3Boolean, fmi3Boolean, fmi3Boolean,
                              fmi3Boolean, fmi3Boolean* earlyReturnRequested, fmi3Float64* earlyReturnTime) {
  if (earlyReturnRequested != nullptr) *earlyReturnRequested = fmi3False;
  if (earlyReturnTime != nullptr) *earlyReturnTime = 0.0;
}

}  // namespace

namespace detail {

struct Fmi3Core {
  Fmi3Core(std::shared_ptr<const Fmi3Binary> loaded, const Fmi3InstanceSettings& settings)
      : binary(std::move(loaded)), functions(binary->functions()), name(settings.instanceName),
        log(settings.instanceName, settings.sink) {}

  ~Fmi3Core() {
    if (instance != nullptr && !binary->fatalRaised()) functions.freeInstance(instance);
  }
  Fmi3Core(const Fmi3Core&) = delete;
  Fmi3Core& operator=(const Fmi3Core&) = delete;

  void requireCallable(const char* function) const {
    if (binary->fatalRaised())
      throw Error(ErrorCode::InvalidState, std::string(function) + " refused for instance '" + name +
                                               "': an instance of this FMU returned fmi3Fatal, after which FMI 3.0 "
                                               "section 2.2.4 forbids any further call");
  }

  [[noreturn]] void fail(const char* function, fmi3Status status, const std::string& detail = {}) const {
    if (status == fmi3Fatal) binary->raiseFatal();
    throw Fmi3CallError(function, name, status, log.lastLine(), detail);
  }

  fmi3Status check(fmi3Status status, const char* function) const {
    if (status == fmi3OK || status == fmi3Warning) return status;
    fail(function, status);
  }

  std::shared_ptr<const Fmi3Binary> binary;
  const Fmi3Functions& functions;
  std::string name;
  InstanceLog log;
  fmi3Instance instance = nullptr;
};

}  // namespace detail

Fmi3Instance::Fmi3Instance(std::shared_ptr<const Fmi3Binary> binary, Fmi3InstanceSettings settings) {
  if (!binary)
    throw Error(ErrorCode::InvalidArgument, "instance '" + settings.instanceName + "' needs a loaded FMU binary");
  if (settings.instanceName.empty())
    throw Error(ErrorCode::InvalidArgument,
                "fmi3InstantiateCoSimulation needs a non-empty instance name (FMI 3.0 section 2.3.1)");
  core_ = std::make_unique<detail::Fmi3Core>(std::move(binary), settings);
  detail::Fmi3Core& c = *core_;
  c.requireCallable("fmi3InstantiateCoSimulation");
  c.instance = c.functions.instantiateCoSimulation(
      c.name.c_str(), settings.instantiationToken.c_str(),
      settings.resourcePath.empty() ? nullptr : settings.resourcePath.c_str(), settings.visible, settings.loggingOn,
      settings.eventModeUsed, settings.earlyReturnAllowed, nullptr, 0, c.log.environment(), &logFromFmi3,
      &ignoreIntermediateUpdate);
  if (c.instance == nullptr)
    c.fail("fmi3InstantiateCoSimulation", fmi3Error,
           "it returned NULL for instantiationToken " + settings.instantiationToken);
}

Fmi3Instance::~Fmi3Instance() = default;
Fmi3Instance::Fmi3Instance(Fmi3Instance&&) noexcept = default;
Fmi3Instance& Fmi3Instance::operator=(Fmi3Instance&&) noexcept = default;

detail::Fmi3Core& Fmi3Instance::core() const {
  if (!core_) throw Error(ErrorCode::InvalidState, "use of a moved-from FMU instance");
  return *core_;
}

const std::string& Fmi3Instance::name() const { return core().name; }
std::string Fmi3Instance::lastLogLine() const { return core().log.lastLine(); }

fmi3Status Fmi3Instance::enterInitializationMode(std::optional<double> tolerance, double startTime,
                                                 std::optional<double> stopTime) {
  detail::Fmi3Core& c = core();
  c.requireCallable("fmi3EnterInitializationMode");
  return c.check(c.functions.enterInitializationMode(c.instance, tolerance.has_value(), tolerance.value_or(0.0),
                                                     startTime, stopTime.has_value(), stopTime.value_or(0.0)),
                 "fmi3EnterInitializationMode");
}

#define FLEXARM_FMI3_SIMPLE_CALL(method, member, label)    \
  fmi3Status Fmi3Instance::method() {                      \
    detail::Fmi3Core& c = core();                          \
    c.requireCallable(label);                              \
    return c.check(c.functions.member(c.instance), label); \
  }
FLEXARM_FMI3_SIMPLE_CALL(exitInitializationMode, exitInitializationMode, "fmi3ExitInitializationMode")
FLEXARM_FMI3_SIMPLE_CALL(enterEventMode, enterEventMode, "fmi3EnterEventMode")
FLEXARM_FMI3_SIMPLE_CALL(enterStepMode, enterStepMode, "fmi3EnterStepMode")
FLEXARM_FMI3_SIMPLE_CALL(terminate, terminate, "fmi3Terminate")
FLEXARM_FMI3_SIMPLE_CALL(reset, reset, "fmi3Reset")
#undef FLEXARM_FMI3_SIMPLE_CALL

Fmi3DiscreteStates Fmi3Instance::updateDiscreteStates() {
  detail::Fmi3Core& c = core();
  c.requireCallable("fmi3UpdateDiscreteStates");
  fmi3Boolean needUpdate = fmi3False, terminate = fmi3False, nominals = fmi3False, values = fmi3False,
              nextDefined = fmi3False;
  fmi3Float64 next = 0.0;
  c.check(c.functions.updateDiscreteStates(c.instance, &needUpdate, &terminate, &nominals, &values, &nextDefined, &next),
          "fmi3UpdateDiscreteStates");
  return {needUpdate, terminate, nominals, values, nextDefined, next};
}

Fmi3StepOutcome Fmi3Instance::doStep(double currentCommunicationPoint, double communicationStepSize,
                                     bool noSetFMUStatePriorToCurrentPoint) {
  detail::Fmi3Core& c = core();
  c.requireCallable("fmi3DoStep");
  fmi3Boolean eventHandlingNeeded = fmi3False, terminateSimulation = fmi3False, earlyReturn = fmi3False;
  fmi3Float64 lastSuccessfulTime = currentCommunicationPoint;
  const fmi3Status status =
      c.functions.doStep(c.instance, currentCommunicationPoint, communicationStepSize, noSetFMUStatePriorToCurrentPoint,
                         &eventHandlingNeeded, &terminateSimulation, &earlyReturn, &lastSuccessfulTime);
  Fmi3StepOutcome outcome;
  if (status == fmi3Discard) {
    outcome.discarded = true;
    return outcome;
  }
  outcome.warning = c.check(status, "fmi3DoStep") == fmi3Warning;
  outcome.eventHandlingNeeded = eventHandlingNeeded;
  outcome.terminateSimulation = terminateSimulation;
  outcome.earlyReturn = earlyReturn;
  outcome.lastSuccessfulTime = lastSuccessfulTime;
  return outcome;
}

namespace {

// The C function and its name for each element type.
template <typename T>
auto getterOf(const Fmi3Functions& f) {
  if constexpr (std::is_same_v<T, float>) return std::pair{f.getFloat32, "fmi3GetFloat32"};
  else if constexpr (std::is_same_v<T, double>) return std::pair{f.getFloat64, "fmi3GetFloat64"};
  else if constexpr (std::is_same_v<T, std::int8_t>) return std::pair{f.getInt8, "fmi3GetInt8"};
  else if constexpr (std::is_same_v<T, std::uint8_t>) return std::pair{f.getUInt8, "fmi3GetUInt8"};
  else if constexpr (std::is_same_v<T, std::int16_t>) return std::pair{f.getInt16, "fmi3GetInt16"};
  else if constexpr (std::is_same_v<T, std::uint16_t>) return std::pair{f.getUInt16, "fmi3GetUInt16"};
  else if constexpr (std::is_same_v<T, std::int32_t>) return std::pair{f.getInt32, "fmi3GetInt32"};
  else if constexpr (std::is_same_v<T, std::uint32_t>) return std::pair{f.getUInt32, "fmi3GetUInt32"};
  else if constexpr (std::is_same_v<T, std::int64_t>) return std::pair{f.getInt64, "fmi3GetInt64"};
  else if constexpr (std::is_same_v<T, std::uint64_t>) return std::pair{f.getUInt64, "fmi3GetUInt64"};
  else {
    static_assert(std::is_same_v<T, bool>);
    return std::pair{f.getBoolean, "fmi3GetBoolean"};
  }
}

template <typename T>
auto setterOf(const Fmi3Functions& f) {
  if constexpr (std::is_same_v<T, float>) return std::pair{f.setFloat32, "fmi3SetFloat32"};
  else if constexpr (std::is_same_v<T, double>) return std::pair{f.setFloat64, "fmi3SetFloat64"};
  else if constexpr (std::is_same_v<T, std::int8_t>) return std::pair{f.setInt8, "fmi3SetInt8"};
  else if constexpr (std::is_same_v<T, std::uint8_t>) return std::pair{f.setUInt8, "fmi3SetUInt8"};
  else if constexpr (std::is_same_v<T, std::int16_t>) return std::pair{f.setInt16, "fmi3SetInt16"};
  else if constexpr (std::is_same_v<T, std::uint16_t>) return std::pair{f.setUInt16, "fmi3SetUInt16"};
  else if constexpr (std::is_same_v<T, std::int32_t>) return std::pair{f.setInt32, "fmi3SetInt32"};
  else if constexpr (std::is_same_v<T, std::uint32_t>) return std::pair{f.setUInt32, "fmi3SetUInt32"};
  else if constexpr (std::is_same_v<T, std::int64_t>) return std::pair{f.setInt64, "fmi3SetInt64"};
  else if constexpr (std::is_same_v<T, std::uint64_t>) return std::pair{f.setUInt64, "fmi3SetUInt64"};
  else {
    static_assert(std::is_same_v<T, bool>);
    return std::pair{f.setBoolean, "fmi3SetBoolean"};
  }
}

}  // namespace

template <typename T>
void Fmi3Instance::get(std::span<const fmi3ValueReference> references, std::span<T> values) {
  detail::Fmi3Core& c = core();
  const auto [function, label] = getterOf<T>(c.functions);
  c.requireCallable(label);
  if (references.size() > values.size()) requireSameSize(references.size(), values.size(), label, c.name);
  c.check(function(c.instance, references.data(), references.size(), values.data(), values.size()), label);
}

template <typename T>
void Fmi3Instance::set(std::span<const fmi3ValueReference> references, std::span<const T> values) {
  detail::Fmi3Core& c = core();
  const auto [function, label] = setterOf<T>(c.functions);
  c.requireCallable(label);
  if (references.size() > values.size()) requireSameSize(references.size(), values.size(), label, c.name);
  c.check(function(c.instance, references.data(), references.size(), values.data(), values.size()), label);
}

#define FLEXARM_FMI3_TYPED(T)                                                                          \
  template void Fmi3Instance::get<T>(std::span<const fmi3ValueReference>, std::span<T>);              \
  template void Fmi3Instance::set<T>(std::span<const fmi3ValueReference>, std::span<const T>);
FLEXARM_FMI3_TYPED(float)
FLEXARM_FMI3_TYPED(double)
FLEXARM_FMI3_TYPED(std::int8_t)
FLEXARM_FMI3_TYPED(std::uint8_t)
FLEXARM_FMI3_TYPED(std::int16_t)
FLEXARM_FMI3_TYPED(std::uint16_t)
FLEXARM_FMI3_TYPED(std::int32_t)
FLEXARM_FMI3_TYPED(std::uint32_t)
FLEXARM_FMI3_TYPED(std::int64_t)
FLEXARM_FMI3_TYPED(std::uint64_t)
FLEXARM_FMI3_TYPED(bool)
#undef FLEXARM_FMI3_TYPED

std::vector<std::string> Fmi3Instance::getString(std::span<const fmi3ValueReference> references, std::size_t nValues) {
  detail::Fmi3Core& c = core();
  c.requireCallable("fmi3GetString");
  std::vector<fmi3String> raw(nValues, nullptr);
  c.check(c.functions.getString(c.instance, references.data(), references.size(), raw.data(), raw.size()),
          "fmi3GetString");
  std::vector<std::string> values;
  values.reserve(raw.size());
  for (const fmi3String text : raw) {
    if (text == nullptr) c.fail("fmi3GetString", fmi3Error, "it returned NULL for a value");
    values.emplace_back(text);
  }
  return values;
}

void Fmi3Instance::setString(std::span<const fmi3ValueReference> references, std::span<const std::string> values) {
  detail::Fmi3Core& c = core();
  c.requireCallable("fmi3SetString");
  std::vector<fmi3String> raw;
  raw.reserve(values.size());
  for (const std::string& value : values) raw.push_back(value.c_str());
  c.check(c.functions.setString(c.instance, references.data(), references.size(), raw.data(), raw.size()),
          "fmi3SetString");
}

}  // namespace flexarm::importer
