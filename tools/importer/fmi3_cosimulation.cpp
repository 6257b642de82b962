#include "tools/importer/fmi3_cosimulation.hpp"

#include <charconv>
#include <cmath>
#include <tuple>
#include <type_traits>
#include <utility>

#include "common/error.hpp"
#include "common/number_text.hpp"
#include "modelDescription/lexical.hpp"

namespace flexarm::importer {
// A named namespace, not an anonymous one: Fmi3CoSimulation::Columns holds these types, and a
// class with linkage may not hold types of an anonymous namespace where this file is compiled as
// part of a larger unit (the cross builds are unity builds).
namespace fmi3_columns {

// A contiguous buffer of T; bool gets its own, as std::vector<bool> has no data().
template <typename T>
class Buffer {
 public:
  void resize(std::size_t n) { values_.resize(n); }
  std::size_t size() const { return values_.size(); }
  T* data() { return values_.data(); }
  T& operator[](std::size_t i) { return values_[i]; }

 private:
  std::vector<T> values_;
};

template <>
class Buffer<bool> {
 public:
  void resize(std::size_t n) {
    values_ = std::make_unique<bool[]>(n);
    size_ = n;
  }
  std::size_t size() const { return size_; }
  bool* data() { return values_.get(); }
  bool& operator[](std::size_t i) { return values_[i]; }

 private:
  std::unique_ptr<bool[]> values_;
  std::size_t size_ = 0;
};

// Every carried variable of one type: the snapshot of all their elements, and a batch for writes.
template <typename T>
struct Column {
  using Element = T;
  std::vector<fmi3ValueReference> references;
  std::vector<std::size_t> offsets;  // per slot: its first element in values
  std::vector<std::size_t> counts;
  Buffer<T> values;
  // A write's batch: the slots it touched (each once) and the concatenated values.
  std::vector<std::uint32_t> touched;
  std::vector<std::uint32_t> touchedStamp;  // per slot: the write that last touched it
  std::uint32_t stamp = 0;
  std::vector<fmi3ValueReference> batchReferences;
  std::vector<T> batchValues;
};

template <>
struct Column<std::string> {
  using Element = std::string;
  std::vector<fmi3ValueReference> references;
  std::vector<std::size_t> offsets;
  std::vector<std::size_t> counts;
  std::vector<std::string> values;
  std::vector<std::uint32_t> touched;
  std::vector<std::uint32_t> touchedStamp;
  std::uint32_t stamp = 0;
  std::vector<fmi3ValueReference> batchReferences;
  std::vector<std::string> batchValues;
};

}  // namespace fmi3_columns

using fmi3_columns::Column;

namespace {

constexpr std::uint8_t columnOf(md::Fmi3Type type) {
  switch (type) {
    case md::Fmi3Type::Float32: return 0;
    case md::Fmi3Type::Float64: return 1;
    case md::Fmi3Type::Int8: return 2;
    case md::Fmi3Type::UInt8: return 3;
    case md::Fmi3Type::Int16: return 4;
    case md::Fmi3Type::UInt16: return 5;
    case md::Fmi3Type::Int32: return 6;
    case md::Fmi3Type::UInt32: return 7;
    case md::Fmi3Type::Int64:
    case md::Fmi3Type::Enumeration: return 8;  // section 2.2.7.2: enumerations go through fmi3GetInt64
    case md::Fmi3Type::UInt64: return 9;
    case md::Fmi3Type::Boolean: return 10;
    default: return 11;  // String (Binary and Clock are not carried)
  }
}

constexpr std::size_t kColumnCount = 12;

}  // namespace

struct Fmi3CoSimulation::Columns {
  std::tuple<Column<float>, Column<double>, Column<std::int8_t>, Column<std::uint8_t>, Column<std::int16_t>,
             Column<std::uint16_t>, Column<std::int32_t>, Column<std::uint32_t>, Column<std::int64_t>,
             Column<std::uint64_t>, Column<bool>, Column<std::string>>
      all;

  template <typename F>
  decltype(auto) with(std::uint8_t column, F&& f) {
    switch (column) {
      case 0: return f(std::get<0>(all));
      case 1: return f(std::get<1>(all));
      case 2: return f(std::get<2>(all));
      case 3: return f(std::get<3>(all));
      case 4: return f(std::get<4>(all));
      case 5: return f(std::get<5>(all));
      case 6: return f(std::get<6>(all));
      case 7: return f(std::get<7>(all));
      case 8: return f(std::get<8>(all));
      case 9: return f(std::get<9>(all));
      case 10: return f(std::get<10>(all));
      default: return f(std::get<11>(all));
    }
  }
  template <typename F>
  void forEach(F&& f) {
    for (std::uint8_t c = 0; c < kColumnCount; ++c) with(c, f);
  }
};

namespace {

template <typename Column>
using ElementOf = typename Column::Element;

// A number read from the FMU as the master's value: Real is double, Integer is int (a value that
// does not fit is refused rather than wrapped).
template <typename Target, typename Source>
Target convertRead(Source value, const std::string& variable) {
  if constexpr (std::is_same_v<Target, double>) {
    if constexpr (std::is_arithmetic_v<Source>) return static_cast<double>(value);
  } else if constexpr (std::is_same_v<Target, int>) {
    if constexpr (std::is_integral_v<Source> && !std::is_same_v<Source, bool>) {
      if (!std::in_range<int>(value))
        throw Error(ErrorCode::Unsupported, "variable '" + variable + "' holds " + std::to_string(value) +
                                                ", outside the 32-bit range the master carries integers in");
      return static_cast<int>(value);
    }
  } else if constexpr (std::is_same_v<Target, bool>) {
    if constexpr (std::is_same_v<Source, bool>) return value;
  } else if constexpr (std::is_same_v<Target, std::string>) {
    if constexpr (std::is_same_v<Source, std::string>) return value;
  }
  throw Error(ErrorCode::InvalidArgument, "variable '" + variable + "' is not of the type read");
}

template <typename Target, typename Source>
Target convertWrite(const Source& value, const std::string& variable) {
  if constexpr (std::is_floating_point_v<Target> && std::is_same_v<Source, double>) {
    return static_cast<Target>(value);
  } else if constexpr (std::is_integral_v<Target> && !std::is_same_v<Target, bool> && std::is_same_v<Source, int>) {
    if (!std::in_range<Target>(value))
      throw Error(ErrorCode::InvalidArgument,
                  "value " + std::to_string(value) + " is outside the range of variable '" + variable + "'");
    return static_cast<Target>(value);
  } else if constexpr (std::is_same_v<Target, bool> && std::is_same_v<Source, bool>) {
    return value;
  } else if constexpr (std::is_same_v<Target, std::string> && std::is_same_v<Source, std::string>) {
    return value;
  } else {
    throw Error(ErrorCode::InvalidArgument, "variable '" + variable + "' is not of the type written");
  }
}

template <typename T>
T parseStart(const std::string& text) {
  if constexpr (std::is_same_v<T, std::string>) {
    return text;
  } else if constexpr (std::is_same_v<T, bool>) {
    return md::parseBoolean(text).value_or(false);
  } else if constexpr (std::is_floating_point_v<T>) {
    return static_cast<T>(md::parseDouble(text).value_or(0.0));
  } else {
    const std::string_view view = md::trimXmlSpace(text);
    T value{};
    std::from_chars(view.data(), view.data() + view.size(), value);
    return value;
  }
}

}  // namespace

Fmi3CoSimulation::Fmi3CoSimulation(std::shared_ptr<const Fmi3Binary> binary,
                                   std::shared_ptr<const md::Fmi3ModelDescription> description,
                                   std::shared_ptr<const Fmi3ScalarView> view, Fmi3InstanceSettings settings)
    : instance_([&] {
        settings.eventModeUsed = description->coSimulation && description->coSimulation->hasEventMode;
        settings.earlyReturnAllowed = false;
        return Fmi3Instance(std::move(binary), settings);
      }()),
      description_(std::move(description)),
      view_(std::move(view)),
      eventModeUsed_(settings.eventModeUsed),
      columns_(std::make_unique<Columns>()) {
  // Lay out the columns: every carried variable of a type, in description order.
  std::vector<std::uint32_t> slotOf(description_->modelVariables.size(), 0);
  for (std::size_t i = 0; i < description_->modelVariables.size(); ++i) {
    const std::size_t count = view_->elementCounts[i];
    if (count == 0) continue;
    const md::Fmi3Variable& v = description_->modelVariables[i];
    columns_->with(columnOf(v.type), [&](auto& column) {
      slotOf[i] = static_cast<std::uint32_t>(column.references.size());
      column.offsets.push_back(column.values.size());
      column.counts.push_back(count);
      column.references.push_back(v.valueReference);
      column.values.resize(column.values.size() + count);
      column.touchedStamp.push_back(0);
    });
  }
  handles_.reserve(view_->elements.size());
  for (const Fmi3ScalarElement& element : view_->elements) {
    const md::Fmi3Variable& v = description_->modelVariables[element.variable];
    Handle h;
    h.column = columnOf(v.type);
    h.slot = slotOf[element.variable];
    h.position = columns_->with(h.column, [&](auto& column) {
      return static_cast<std::uint32_t>(column.offsets[h.slot] + element.element);
    });
    handles_.push_back(h);
  }
  fillStartValues();
}

Fmi3CoSimulation::~Fmi3CoSimulation() = default;
Fmi3CoSimulation::Fmi3CoSimulation(Fmi3CoSimulation&&) noexcept = default;
Fmi3CoSimulation& Fmi3CoSimulation::operator=(Fmi3CoSimulation&&) noexcept = default;

void Fmi3CoSimulation::fillStartValues() {
  const auto& variables = view_->description.modelVariables;
  for (std::size_t h = 0; h < handles_.size(); ++h) {
    const Handle& handle = handles_[h];
    columns_->with(handle.column, [&](auto& column) {
      using T = ElementOf<std::remove_reference_t<decltype(column)>>;
      column.values[handle.position] = variables[h].start ? parseStart<T>(*variables[h].start) : T{};
    });
  }
}

const Fmi3CoSimulation::Handle& Fmi3CoSimulation::handle(std::uint32_t h, const char* function) const {
  if (h >= handles_.size())
    throw Error(ErrorCode::InvalidArgument, std::string(function) + " for instance '" + name() + "': no variable has handle " +
                                                std::to_string(h));
  return handles_[h];
}

void Fmi3CoSimulation::snapshotAll() {
  columns_->forEach([&](auto& column) {
    if (column.references.empty()) return;
    using T = ElementOf<std::remove_reference_t<decltype(column)>>;
    if constexpr (std::is_same_v<T, std::string>) {
      column.values = instance_.getString(column.references, column.values.size());
    } else {
      instance_.get<T>(column.references, std::span<T>(column.values.data(), column.values.size()));
    }
  });
}

void Fmi3CoSimulation::refresh(std::span<const std::uint32_t> handles) {
  for (const std::uint32_t h : handles) {
    const Handle& entry = handle(h, "fmi3Get");
    columns_->with(entry.column, [&](auto& column) {
      using T = ElementOf<std::remove_reference_t<decltype(column)>>;
      const fmi3ValueReference reference = column.references[entry.slot];
      const std::size_t offset = column.offsets[entry.slot], count = column.counts[entry.slot];
      if constexpr (std::is_same_v<T, std::string>) {
        const std::vector<std::string> read = instance_.getString(std::span(&reference, 1), count);
        for (std::size_t e = 0; e < count; ++e) column.values[offset + e] = read[e];
      } else {
        instance_.get<T>(std::span(&reference, 1), std::span<T>(column.values.data() + offset, count));
      }
    });
  }
}

void Fmi3CoSimulation::requireSettable(std::uint32_t h, const char* function) const {
  const std::size_t variable = view_->elements.at(h).variable;
  if (view_->structural[variable])
    throw Error(ErrorCode::Unsupported,
                std::string(function) + " for instance '" + name() + "': '" + description_->modelVariables[variable].name +
                    "' is a structural parameter (it sizes arrays, set only in Configuration Mode, FMI 3.0 section "
                    "2.3.6); the master keeps its start value");
}

template <typename Put>
void Fmi3CoSimulation::writeThrough(std::span<const std::uint32_t> handles, Put&& put, const char* function) {
  // Into the snapshot first, remembering each touched variable once per column ...
  for (std::size_t i = 0; i < handles.size(); ++i) {
    const Handle& entry = handle(handles[i], function);
    requireSettable(handles[i], function);
    columns_->with(entry.column, [&](auto& column) {
      if (column.touched.empty()) ++column.stamp;
      put(column, entry.position, i, view_->description.modelVariables[handles[i]].name);
      if (column.touchedStamp[entry.slot] != column.stamp) {
        column.touchedStamp[entry.slot] = column.stamp;
        column.touched.push_back(entry.slot);
      }
    });
  }
  // ... then one call per type with every touched variable whole (an array is set entire).
  columns_->forEach([&](auto& column) {
    if (column.touched.empty()) return;
    using T = ElementOf<std::remove_reference_t<decltype(column)>>;
    column.batchReferences.clear();
    column.batchValues.clear();
    for (const std::uint32_t slot : column.touched) {
      column.batchReferences.push_back(column.references[slot]);
      for (std::size_t e = 0; e < column.counts[slot]; ++e)
        column.batchValues.push_back(column.values[column.offsets[slot] + e]);
    }
    column.touched.clear();
    if constexpr (std::is_same_v<T, std::string>) {
      instance_.setString(column.batchReferences, column.batchValues);
    } else if constexpr (std::is_same_v<T, bool>) {
      // std::vector<bool> is packed: copy into a plain array for the C call.
      const std::unique_ptr<bool[]> raw = std::make_unique<bool[]>(column.batchValues.size());
      for (std::size_t k = 0; k < column.batchValues.size(); ++k) raw[k] = column.batchValues[k];
      instance_.set<bool>(column.batchReferences, std::span<const bool>(raw.get(), column.batchValues.size()));
    } else {
      instance_.set<T>(column.batchReferences, column.batchValues);
    }
  });
}

// ---- reads ----

#define FLEXARM_READ_LOOP(Target, out)                                                                        \
  if (mode_ == Mode::Initialization || mode_ == Mode::Event) refresh(handles);                                \
  for (std::size_t i = 0; i < handles.size(); ++i) {                                                          \
    const Handle& entry = handle(handles[i], "fmi3Get");                                                      \
    out = columns_->with(entry.column, [&](auto& column) -> Target {                                          \
      return convertRead<Target>(column.values[entry.position], view_->description.modelVariables[handles[i]].name); \
    });                                                                                                       \
  }

void Fmi3CoSimulation::getReal(std::span<const std::uint32_t> handles, std::span<double> values) {
  if (handles.size() != values.size())
    throw Error(ErrorCode::InvalidArgument, "getReal for instance '" + name() + "': sizes differ");
  FLEXARM_READ_LOOP(double, values[i])
}

void Fmi3CoSimulation::getInteger(std::span<const std::uint32_t> handles, std::span<int> values) {
  if (handles.size() != values.size())
    throw Error(ErrorCode::InvalidArgument, "getInteger for instance '" + name() + "': sizes differ");
  FLEXARM_READ_LOOP(int, values[i])
}

std::vector<bool> Fmi3CoSimulation::getBoolean(std::span<const std::uint32_t> handles) {
  std::vector<bool> values(handles.size());
  FLEXARM_READ_LOOP(bool, values[i])
  return values;
}

std::vector<std::string> Fmi3CoSimulation::getString(std::span<const std::uint32_t> handles) {
  std::vector<std::string> values(handles.size());
  FLEXARM_READ_LOOP(std::string, values[i])
  return values;
}
#undef FLEXARM_READ_LOOP

// ---- writes ----

namespace {

template <typename Source>
auto putter(std::span<const Source> values) {
  return [values](auto& column, std::uint32_t position, std::size_t i, const std::string& variable) {
    using T = ElementOf<std::remove_reference_t<decltype(column)>>;
    column.values[position] = convertWrite<T>(values[i], variable);
  };
}

}  // namespace

void Fmi3CoSimulation::setReal(std::span<const std::uint32_t> handles, std::span<const double> values) {
  if (handles.size() != values.size()) throw Error(ErrorCode::InvalidArgument, "setReal: sizes differ");
  writeThrough(handles, putter(values), "fmi3SetFloat64");
}

void Fmi3CoSimulation::setInteger(std::span<const std::uint32_t> handles, std::span<const int> values) {
  if (handles.size() != values.size()) throw Error(ErrorCode::InvalidArgument, "setInteger: sizes differ");
  writeThrough(handles, putter(values), "fmi3SetInt32");
}

void Fmi3CoSimulation::setBoolean(std::span<const std::uint32_t> handles, std::span<const bool> values) {
  if (handles.size() != values.size()) throw Error(ErrorCode::InvalidArgument, "setBoolean: sizes differ");
  writeThrough(handles, putter(values), "fmi3SetBoolean");
}

void Fmi3CoSimulation::setString(std::span<const std::uint32_t> handles, std::span<const std::string> values) {
  if (handles.size() != values.size()) throw Error(ErrorCode::InvalidArgument, "setString: sizes differ");
  writeThrough(handles, putter(values), "fmi3SetString");
}

// ---- the state machine ----

void Fmi3CoSimulation::setupExperiment(std::optional<double> tolerance, double startTime,
                                       std::optional<double> stopTime) {
  tolerance_ = tolerance;
  startTime_ = startTime;
  stopTime_ = stopTime;
}

void Fmi3CoSimulation::enterInitializationMode() {
  instance_.enterInitializationMode(tolerance_, startTime_, stopTime_);
  mode_ = Mode::Initialization;
}

void Fmi3CoSimulation::exitInitializationMode() {
  instance_.exitInitializationMode();
  if (eventModeUsed_) {
    mode_ = Mode::Event;  // section 2.3.3: with eventModeUsed the FMU is now in Event Mode
    settleEvents(startTime_, true);
  } else {
    mode_ = Mode::Step;
  }
  snapshotAll();
}

void Fmi3CoSimulation::settleEvents(double time, bool alreadyInEventMode) {
  if (!alreadyInEventMode) {
    instance_.enterEventMode();
    mode_ = Mode::Event;
  }
  for (int iteration = 1;; ++iteration) {
    const Fmi3DiscreteStates states = instance_.updateDiscreteStates();
    nextEventTime_ = states.nextEventTimeDefined ? std::optional<double>(states.nextEventTime) : std::nullopt;
    if (states.terminateSimulation) {
      endRequested_ = true;
      return;  // stays in Event Mode, where the values may be read and fmi3Terminate called
    }
    if (!states.discreteStatesNeedUpdate) break;
    if (iteration == kMaxEventIterations)
      throw Error(ErrorCode::NotConverged, "instance '" + name() + "': the event iteration at t = " + secondsText(time) +
                                               " still needed an update after " + std::to_string(kMaxEventIterations) +
                                               " calls of fmi3UpdateDiscreteStates");
  }
  instance_.enterStepMode();
  mode_ = Mode::Step;
}

StepResult Fmi3CoSimulation::doStep(double currentCommunicationPoint, double communicationStepSize) {
  if (mode_ != Mode::Step)
    throw Error(ErrorCode::InvalidState, "fmi3DoStep for instance '" + name() + "' outside Step Mode" +
                                             (endRequested_ ? " (it asked to end the simulation)" : ""));
  const Fmi3StepOutcome outcome = instance_.doStep(currentCommunicationPoint, communicationStepSize);
  if (outcome.discarded) return StepResult::Discarded;
  if (outcome.earlyReturn && !outcome.terminateSimulation)
    throw Error(ErrorCode::Unsupported,
                "instance '" + name() + "' returned early from fmi3DoStep at t = " + secondsText(outcome.lastSuccessfulTime) +
                    " in the step from t = " + secondsText(currentCommunicationPoint) +
                    ", which a fixed-step master does not allow (earlyReturnAllowed = false, FMI 3.0 section 4.2.1)");
  if (outcome.terminateSimulation) {
    endRequested_ = true;
  } else if (eventModeUsed_) {
    const double reached = currentCommunicationPoint + communicationStepSize;
    // Section 4.2.1: Event Mode when the FMU asks, or when time reaches the nextEventTime it gave.
    const bool timeEvent =
        nextEventTime_ && *nextEventTime_ <= reached + 1e-9 * std::max(1.0, std::abs(reached));
    if (outcome.eventHandlingNeeded || timeEvent) settleEvents(reached, false);
  }
  snapshotAll();
  return outcome.warning ? StepResult::CompletedWithWarning : StepResult::Completed;
}

void Fmi3CoSimulation::terminate() {
  if (mode_ == Mode::Terminated) return;
  instance_.terminate();
  mode_ = Mode::Terminated;
}

void Fmi3CoSimulation::reset() {
  instance_.reset();
  mode_ = Mode::Instantiated;
  endRequested_ = false;
  nextEventTime_.reset();
  fillStartValues();
}

}  // namespace flexarm::importer
