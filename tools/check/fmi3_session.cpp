#include "tools/check/fmi3_session.hpp"

#include <charconv>
#include <cstdlib>
#include <algorithm>

#include "tools/check/finding.hpp"
#include "tools/importer/shared_library.hpp"

namespace flexarm::check {

using md::Fmi3Type;

namespace fmi3_session {


// What a row can hold: every type but String, Binary and Clock (an Enumeration is read as Int64).
bool isNumberType(Fmi3Type t) { return t != Fmi3Type::String && t != Fmi3Type::Binary && t != Fmi3Type::Clock; }

void logMessage(fmi3InstanceEnvironment environment, fmi3Status, fmi3String, fmi3String message) {
  auto* log = static_cast<Fmi3Log*>(environment);
  if (log == nullptr) return;
  ++log->messages;
  log->last = message == nullptr ? std::string("(NULL)") : std::string(message);
}

std::string statusText(fmi3Status s) {
  switch (s) {
    case fmi3OK: return "fmi3OK";
    case fmi3Warning: return "fmi3Warning";
    case fmi3Discard: return "fmi3Discard";
    case fmi3Error: return "fmi3Error";
    case fmi3Fatal: return "fmi3Fatal";
  }
  return "status " + std::to_string(static_cast<int>(s));
}

// A lexical start value as the double the setters convert from ("true" is 1).
double startNumber(const std::string& text) {
  if (text == "true") return 1.0;
  if (text == "false") return 0.0;
  return std::strtod(text.c_str(), nullptr);
}

// The lexical start values as T, one per element, into `storage` (8 bytes per element: room for
// every type, and aligned for each).
template <typename T>
void convertInto(const std::vector<std::string>& start, std::vector<std::uint64_t>& storage) {
  storage.assign(start.size(), 0);
  T* values = reinterpret_cast<T*>(storage.data());
  for (std::size_t i = 0; i < start.size(); ++i) {
    const std::string& s = start[i];
    if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool>) {
      T v{};
      const auto [end, error] = std::from_chars(s.data(), s.data() + s.size(), v);
      values[i] = error == std::errc() ? v : static_cast<T>(startNumber(s));
    } else if constexpr (std::is_same_v<T, bool>) {
      values[i] = startNumber(s) != 0.0;
    } else {
      values[i] = static_cast<T>(startNumber(s));
    }
  }
}

std::vector<std::uint64_t>& typedStart(const Fmi3Column& c, std::vector<std::uint64_t>& storage) {
  switch (c.type) {
    case Fmi3Type::Float64: convertInto<fmi3Float64>(c.start, storage); break;
    case Fmi3Type::Float32: convertInto<fmi3Float32>(c.start, storage); break;
    case Fmi3Type::Int8: convertInto<fmi3Int8>(c.start, storage); break;
    case Fmi3Type::UInt8: convertInto<fmi3UInt8>(c.start, storage); break;
    case Fmi3Type::Int16: convertInto<fmi3Int16>(c.start, storage); break;
    case Fmi3Type::UInt16: convertInto<fmi3UInt16>(c.start, storage); break;
    case Fmi3Type::Int32: convertInto<fmi3Int32>(c.start, storage); break;
    case Fmi3Type::UInt32: convertInto<fmi3UInt32>(c.start, storage); break;
    case Fmi3Type::Int64:
    case Fmi3Type::Enumeration: convertInto<fmi3Int64>(c.start, storage); break;
    case Fmi3Type::UInt64: convertInto<fmi3UInt64>(c.start, storage); break;
    case Fmi3Type::Boolean: convertInto<fmi3Boolean>(c.start, storage); break;
    default: storage.clear();
  }
  return storage;
}

}  // namespace fmi3_session

std::optional<std::size_t> fmi3ElementCount(const md::Fmi3ModelDescription& d, const md::Fmi3Variable& v) {
  std::size_t count = 1;
  for (const md::Fmi3Dimension& dim : v.dimensions) {
    std::uint64_t extent = 0;
    if (dim.start) {
      extent = *dim.start;
    } else if (dim.valueReference) {
      const md::Fmi3Variable* size = d.findVariable(*dim.valueReference);
      if (size == nullptr || size->start.size() != 1) return std::nullopt;
      extent = static_cast<std::uint64_t>(std::strtoull(size->start[0].c_str(), nullptr, 10));
    } else {
      return std::nullopt;
    }
    if (extent > (std::uint64_t{1} << 24)) return std::nullopt;  // no run holds rows that wide
    count *= static_cast<std::size_t>(extent);
  }
  return count;
}

void selectFmi3Columns(Fmi3Target& target) {
  const md::Fmi3ModelDescription& d = target.description;
  target.inputs.clear();
  target.outputs.clear();
  target.readable.clear();
  std::vector<Fmi3Column> others;
  for (const md::Fmi3Variable& v : d.modelVariables) {
    if (!fmi3_session::isNumberType(v.type)) continue;
    const std::optional<std::size_t> elements = fmi3ElementCount(d, v);
    if (!elements || *elements == 0) continue;
    Fmi3Column column{v.name, v.type, v.valueReference, *elements, {}};
    if (v.causality == md::Fmi3Causality::Input && v.clocks.empty() && v.start.size() == *elements) {
      column.start = v.start;
      target.inputs.push_back(column);
    }
    if (v.causality == md::Fmi3Causality::Output) {
      target.outputs.push_back(column);
    } else {
      others.push_back(column);
    }
  }
  // Outputs first, so that the master drive's rows begin with the after-step drive's columns.
  target.readable = target.outputs;
  target.readable.insert(target.readable.end(), others.begin(), others.end());
  for (Fmi3Column& c : target.inputs) c.start.resize(c.elements);
}

std::vector<VariableRef> fmi3ColumnNames(const std::vector<Fmi3Column>& columns) {
  std::vector<VariableRef> names;
  for (const Fmi3Column& c : columns) {
    for (std::size_t i = 0; i < c.elements; ++i)
      names.push_back(VariableRef{c.elements == 1 ? c.name : c.name + "[" + std::to_string(i + 1) + "]",
                                  md::VariableType::Real, c.valueReference});
  }
  return names;
}

std::size_t fmi3RowWidth(const std::vector<Fmi3Column>& columns) {
  std::size_t width = 1;
  for (const Fmi3Column& c : columns) width += c.elements;
  return width;
}

Fmi3Session::Fmi3Session(const importer::Fmi3Functions& functions, const Fmi3Target& target, ChildChannel& channel)
    : f_(functions), target_(target), channel_(channel) {
  for (const Fmi3Column& c : target.inputs) {
    TypedInput input{&c, {}};
    fmi3_session::typedStart(c, input.storage);
    inputs_.push_back(std::move(input));
  }
  std::size_t widest = 1;
  for (const auto* columns : {&target.outputs, &target.readable})
    for (const Fmi3Column& c : *columns) widest = std::max(widest, c.elements);
  readBuffer_.resize(widest);
}

Fmi3Session::~Fmi3Session() { freeInstance(); }

bool Fmi3Session::check(fmi3Status status, const std::string& call) {
  if (status == fmi3OK || status == fmi3Warning) return true;
  if (status == fmi3Fatal) fatal_ = true;
  channel_.finding(inFmi3(errorFinding("call-status", "2.2.4", call,
                                       "returned " + fmi3_session::statusText(status) +
                                           (log_.last.empty() ? std::string() : "; the FMU's last message: " + log_.last))));
  return false;
}

bool Fmi3Session::instantiate(const std::string& token, bool loggingOn) {
  channel_.progress("fmi3InstantiateCoSimulation");
  instance_ = f_.instantiateCoSimulation(kFmi3CheckInstanceName, token.c_str(),
                                         target_.resourcePath.empty() ? nullptr : target_.resourcePath.c_str(), fmi3False,
                                         loggingOn ? fmi3True : fmi3False, fmi3False, fmi3False, nullptr, 0, &log_,
                                         &fmi3_session::logMessage, nullptr);
  if (instance_ == nullptr) {
    channel_.finding(inFmi3(errorFinding(
        "instantiate", "2.3.1", "fmi3InstantiateCoSimulation",
        "returned NULL for the description's instantiationToken" +
            (log_.last.empty() ? std::string() : "; the FMU's last message: " + log_.last))));
    return false;
  }
  return true;
}

bool Fmi3Session::instantiateModelExchange(fmi3InstantiateModelExchangeTYPE* instantiateMe, const std::string& token) {
  channel_.progress("fmi3InstantiateModelExchange");
  instance_ = instantiateMe(kFmi3CheckInstanceName, token.c_str(),
                          target_.resourcePath.empty() ? nullptr : target_.resourcePath.c_str(), fmi3False, fmi3True, &log_,
                          &fmi3_session::logMessage);
  if (instance_ == nullptr) {
    channel_.finding(inFmi3(errorFinding(
        "instantiate", "2.3.1", "fmi3InstantiateModelExchange",
        "returned NULL for the description's instantiationToken" +
            (log_.last.empty() ? std::string() : "; the FMU's last message: " + log_.last))));
    return false;
  }
  return true;
}

bool Fmi3Session::initialise(std::optional<double> stopTime) {
  const ExperimentPlan& p = target_.plan;
  channel_.progress("fmi3EnterInitializationMode");
  const double stop = stopTime.value_or(p.stopTime);
  if (!check(f_.enterInitializationMode(instance_, p.tolerance ? fmi3True : fmi3False, p.tolerance.value_or(0.0),
                                        p.startTime, fmi3True, stop),
             "fmi3EnterInitializationMode"))
    return false;
  if (!setInputs()) return false;
  channel_.progress("fmi3ExitInitializationMode");
  return check(f_.exitInitializationMode(instance_), "fmi3ExitInitializationMode");
}

bool Fmi3Session::setInputs() {
  for (const TypedInput& input : inputs_) {
    const Fmi3Column& c = *input.column;
    const fmi3ValueReference vr = c.valueReference;
    const std::size_t n = c.elements;
    const void* v = input.storage.data();
    fmi3Status s = fmi3OK;
    switch (c.type) {
      case Fmi3Type::Float64: s = f_.setFloat64(instance_, &vr, 1, static_cast<const fmi3Float64*>(v), n); break;
      case Fmi3Type::Float32: s = f_.setFloat32(instance_, &vr, 1, static_cast<const fmi3Float32*>(v), n); break;
      case Fmi3Type::Int8: s = f_.setInt8(instance_, &vr, 1, static_cast<const fmi3Int8*>(v), n); break;
      case Fmi3Type::UInt8: s = f_.setUInt8(instance_, &vr, 1, static_cast<const fmi3UInt8*>(v), n); break;
      case Fmi3Type::Int16: s = f_.setInt16(instance_, &vr, 1, static_cast<const fmi3Int16*>(v), n); break;
      case Fmi3Type::UInt16: s = f_.setUInt16(instance_, &vr, 1, static_cast<const fmi3UInt16*>(v), n); break;
      case Fmi3Type::Int32: s = f_.setInt32(instance_, &vr, 1, static_cast<const fmi3Int32*>(v), n); break;
      case Fmi3Type::UInt32: s = f_.setUInt32(instance_, &vr, 1, static_cast<const fmi3UInt32*>(v), n); break;
      case Fmi3Type::Int64:
      case Fmi3Type::Enumeration: s = f_.setInt64(instance_, &vr, 1, static_cast<const fmi3Int64*>(v), n); break;
      case Fmi3Type::UInt64: s = f_.setUInt64(instance_, &vr, 1, static_cast<const fmi3UInt64*>(v), n); break;
      case Fmi3Type::Boolean: s = f_.setBoolean(instance_, &vr, 1, static_cast<const fmi3Boolean*>(v), n); break;
      default: continue;
    }
    if (!checked(s, [&] { return "fmi3Set" + std::string(md::toString(c.type)) + " '" + c.name + "'"; })) return false;
  }
  return true;
}

namespace fmi3_session {

// Reads n values of type T into `buffer` (8 bytes per element) and appends them to the row.
template <typename T, typename Getter>
fmi3Status readInto(Getter get, fmi3Instance instance, fmi3ValueReference vr, std::size_t n, std::uint64_t* buffer,
                    std::vector<double>& row) {
  T* values = reinterpret_cast<T*>(buffer);
  const fmi3Status s = get(instance, &vr, 1, values, n);
  for (std::size_t i = 0; i < n; ++i) row.push_back(static_cast<double>(values[i]));
  return s;
}

}  // namespace fmi3_session

bool Fmi3Session::readRow(double t, const std::vector<Fmi3Column>& columns, std::vector<double>& row) {
  row.clear();
  row.push_back(t);
  for (const Fmi3Column& c : columns) {
    const fmi3ValueReference vr = c.valueReference;
    const std::size_t n = c.elements;
    if (readBuffer_.size() < n) readBuffer_.resize(n);  // a list other than the target's
    fmi3Status s = fmi3OK;
    switch (c.type) {
      case Fmi3Type::Float64: s = fmi3_session::readInto<fmi3Float64>(f_.getFloat64, instance_, vr, n, readBuffer_.data(), row); break;
      case Fmi3Type::Float32: s = fmi3_session::readInto<fmi3Float32>(f_.getFloat32, instance_, vr, n, readBuffer_.data(), row); break;
      case Fmi3Type::Int8: s = fmi3_session::readInto<fmi3Int8>(f_.getInt8, instance_, vr, n, readBuffer_.data(), row); break;
      case Fmi3Type::UInt8: s = fmi3_session::readInto<fmi3UInt8>(f_.getUInt8, instance_, vr, n, readBuffer_.data(), row); break;
      case Fmi3Type::Int16: s = fmi3_session::readInto<fmi3Int16>(f_.getInt16, instance_, vr, n, readBuffer_.data(), row); break;
      case Fmi3Type::UInt16: s = fmi3_session::readInto<fmi3UInt16>(f_.getUInt16, instance_, vr, n, readBuffer_.data(), row); break;
      case Fmi3Type::Int32: s = fmi3_session::readInto<fmi3Int32>(f_.getInt32, instance_, vr, n, readBuffer_.data(), row); break;
      case Fmi3Type::UInt32: s = fmi3_session::readInto<fmi3UInt32>(f_.getUInt32, instance_, vr, n, readBuffer_.data(), row); break;
      case Fmi3Type::Int64:
      case Fmi3Type::Enumeration: s = fmi3_session::readInto<fmi3Int64>(f_.getInt64, instance_, vr, n, readBuffer_.data(), row); break;
      case Fmi3Type::UInt64: s = fmi3_session::readInto<fmi3UInt64>(f_.getUInt64, instance_, vr, n, readBuffer_.data(), row); break;
      case Fmi3Type::Boolean: s = fmi3_session::readInto<fmi3Boolean>(f_.getBoolean, instance_, vr, n, readBuffer_.data(), row); break;
      default: row.insert(row.end(), n, 0.0); continue;
    }
    if (s != fmi3OK && s != fmi3Warning)
      return check(s, "fmi3Get" + std::string(md::toString(c.type)) + " '" + c.name + "' at t = " + std::to_string(t));
  }
  return true;
}

bool Fmi3Session::step(long k, bool noSetFMUStatePriorToCurrentPoint) {
  const ExperimentPlan& p = target_.plan;
  const double t = p.time(k);
  channel_.progress("fmi3DoStep", t);
  fmi3Boolean eventHandlingNeeded = fmi3False, terminateSimulation = fmi3False, earlyReturn = fmi3False;
  fmi3Float64 lastSuccessfulTime = t;
  const fmi3Status s = f_.doStep(instance_, t, p.stepFrom(k), noSetFMUStatePriorToCurrentPoint ? fmi3True : fmi3False,
                                 &eventHandlingNeeded, &terminateSimulation, &earlyReturn, &lastSuccessfulTime);
  if (s == fmi3Discard) {
    end_ = RunEnd::Discarded;
    channel_.note("fmi3DoStep at t = " + std::to_string(t) + " returned fmi3Discard");
    return false;
  }
  if (!checked(s, [&] { return "fmi3DoStep at t = " + std::to_string(t); })) {
    end_ = RunEnd::Failed;
    return false;
  }
  if (terminateSimulation) {
    end_ = RunEnd::Terminated;
    channel_.note("the FMU asked to terminate at t = " + std::to_string(lastSuccessfulTime));
    return false;
  }
  return true;
}

bool Fmi3Session::terminate() {
  if (instance_ == nullptr || fatal_) return false;
  channel_.progress("fmi3Terminate");
  return check(f_.terminate(instance_), "fmi3Terminate");
}

void Fmi3Session::freeInstance() {
  if (instance_ == nullptr || fatal_) return;
  channel_.progress("fmi3FreeInstance");
  f_.freeInstance(instance_);
  instance_ = nullptr;
}

void runFmi3Drive(const Fmi3Target& target, const std::vector<Fmi3Column>* before,
                  const std::vector<Fmi3Column>* after, ChildChannel& channel) {
  channel.progress("dlopen");
  const importer::SharedLibrary library(target.binary);
  const importer::Fmi3Functions f = importer::resolveFmi3Functions(library);
  Fmi3Session session(f, target, channel);
  if (session.instantiate(target.description.instantiationToken) && session.initialise()) {
    const ExperimentPlan& p = target.plan;
    std::vector<double> row;
    bool going = true;
    if (after != nullptr) going = session.readRow(p.time(0), *after, row) && (channel.row(row), true);
    for (long k = 0; going && k < p.steps; ++k) {
      going = session.setInputs();
      if (going && before != nullptr) going = session.readRow(p.time(k), *before, row) && (channel.row(row), true);
      if (going) going = session.step(k);
      if (going && after != nullptr) going = session.readRow(p.time(k + 1), *after, row) && (channel.row(row), true);
    }
    if (going && before != nullptr && session.setInputs() && session.readRow(p.time(p.steps), *before, row))
      channel.row(row);
    if (session.end() != Fmi3Session::RunEnd::Failed && !session.fatal()) session.terminate();
  }
  session.freeInstance();
  channel.fmuMessages(session.log().messages);
}

}  // namespace flexarm::check
