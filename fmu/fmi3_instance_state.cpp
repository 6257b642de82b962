// The FMU states of an FMI 3.0 instance (section 2.2.7.4): the generic instance's state (its
// variables, time, experiment and slave, fmu/instance.cpp) and this layer's own part (Event or Step
// Mode, the clocks' ticks, the discrete outputs held in Step Mode). Serialised as
//   frameState(instantiationToken, u32 layout version | generic state bytes | this layer's bytes)
// (fmu/state_archive.hpp: versioned, checksummed, refused by an instance of another FMU), so that a
// state restores bit for bit in another instance, also of another process.
#include <algorithm>
#include <cstdio>
#include <cstring>

#include "fmu/fmi3_instance.hpp"
#include "fmu/fmi3_instance_calls.hpp"
#include "fmu/state_archive.hpp"

namespace flexarm::fmu {

namespace {

constexpr std::uint32_t kLayoutVersion = 1;

[[noreturn]] void corrupt(const std::string& what) { throw Error(ErrorCode::Parse, "FMU state: " + what); }

std::string pointerText(const void* p) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%p", p);
  return buffer;
}

}  // namespace

struct Fmi3Instance::Extras {
  bool eventMode = false;  // Event rather than Step Mode (the generic instance says StepComplete for both)
  double startTime = 0.0;
  std::vector<ClockTicks> ticks;
  bool holding = false;
  std::vector<HeldValue> held;
};

std::vector<std::uint8_t> Fmi3Instance::captureExtras() const {
  StateWriter w;
  w.boolean(state_ == Fmi3State::EventMode);
  w.f64(startTime_);
  w.u32(static_cast<std::uint32_t>(ticks_.size()));
  for (const ClockTicks& t : ticks_) {
    w.u64(static_cast<std::uint64_t>(t.next));
    w.boolean(t.activated);
    w.boolean(t.reportedInterval.has_value());
    w.f64(t.reportedInterval.value_or(0.0));
  }
  w.boolean(holding_);
  w.u32(static_cast<std::uint32_t>(held_.size()));
  for (const HeldValue& v : held_) {
    w.f64(v.real);
    w.i32(v.integer);
    w.boolean(v.boolean);
  }
  return w.take();
}

Fmi3Instance::Extras Fmi3Instance::parseExtras(const std::vector<std::uint8_t>& bytes) const {
  StateReader r(bytes.data(), bytes.size());
  Extras e;
  e.eventMode = r.boolean();
  if (e.eventMode && !eventModeUsed_)
    throw refusal("FMU state: it was taken in Event Mode, and this instance was created with eventModeUsed = fmi3False");
  e.startTime = r.f64();
  if (r.u32() != ticks_.size()) corrupt("clock count does not match");
  e.ticks.resize(ticks_.size());
  for (ClockTicks& t : e.ticks) {
    t.next = static_cast<std::int64_t>(r.u64());
    if (t.next < 0) corrupt("a negative clock tick");
    t.activated = r.boolean();
    const bool reported = r.boolean();
    const double interval = r.f64();
    if (reported) t.reportedInterval = interval;
  }
  e.holding = r.boolean();
  if (r.u32() != held_.size()) corrupt("held output count does not match");
  e.held.resize(held_.size());
  for (HeldValue& v : e.held) {
    v.real = r.f64();
    v.integer = r.i32();
    v.boolean = r.boolean();
  }
  r.expectEnd();
  return e;
}

void Fmi3Instance::applyExtras(const Extras& e) {
  // The calling state follows the generic instance's restored one; Event or Step Mode from the extras.
  switch (inner_->state()) {
    case CallState::Instantiated: state_ = Fmi3State::Instantiated; break;
    case CallState::InitializationMode: state_ = Fmi3State::InitializationMode; break;
    case CallState::Terminated: state_ = Fmi3State::Terminated; break;
    default: state_ = e.eventMode ? Fmi3State::EventMode : Fmi3State::StepMode; break;
  }
  startTime_ = e.startTime;
  ticks_ = e.ticks;
  holding_ = e.holding && eventModeUsed_;
  held_ = e.held;
}

Fmi3SavedState* Fmi3Instance::ownedState(fmi3FMUState state) const {
  for (const auto& s : savedStates_)
    if (s.get() == state) return s.get();
  throw refusal("FMUState is not a state of this instance (NULL, freed, or from another instance)");
}

std::vector<std::uint8_t> Fmi3Instance::serialized(const Fmi3SavedState& saved) {
  std::size_t size = 0;
  if (inner_->serializedFmuStateSize(saved.inner, &size) != fmi2OK) corrupt("the generic state cannot be sized");
  std::vector<std::uint8_t> innerBytes(size);
  if (inner_->serializeFmuState(saved.inner, reinterpret_cast<fmi2Byte*>(innerBytes.data()), size) != fmi2OK)
    corrupt("the generic state cannot be serialised");
  StateWriter w;
  w.u32(kLayoutVersion);
  w.bytes(innerBytes);
  w.bytes(saved.extras);
  return frameState(definition_.instantiationToken(), w.data());
}

fmi3Status Fmi3Instance::getFmuState(fmi3FMUState* state) noexcept {
  return run(Fmi3Call::GetFMUState, true, [&] {
    logCall(Fmi3Call::GetFMUState, [&] { return "FMUState=" + (state != nullptr ? pointerText(*state) : "NULL pointer"); });
    if (state == nullptr) throw refusal("FMUState pointer is NULL");
    Fmi3SavedState* existing = *state != nullptr ? ownedState(*state) : nullptr;
    std::vector<std::uint8_t> extras = captureExtras();
    if (existing != nullptr) {
      // Section 2.2.7.4: a non-NULL *FMUState is a previous state of ours, to be overwritten.
      const fmi3Status status = fromInner(inner_->getFmuState(&existing->inner));
      if (status != fmi3OK) return status;
      existing->extras = std::move(extras);
      return fmi3OK;
    }
    auto saved = std::make_unique<Fmi3SavedState>();
    const fmi3Status status = fromInner(inner_->getFmuState(&saved->inner));
    if (status != fmi3OK) return status;
    saved->extras = std::move(extras);
    *state = saved.get();
    savedStates_.push_back(std::move(saved));
    return fmi3OK;
  });
}

fmi3Status Fmi3Instance::setFmuState(fmi3FMUState state) noexcept {
  return run(Fmi3Call::SetFMUState, true, [&] {
    logCall(Fmi3Call::SetFMUState, [&] { return "FMUState=" + pointerText(state); });
    const Fmi3SavedState* saved = ownedState(state);
    const Extras extras = parseExtras(saved->extras);  // checked before anything changes
    const fmi3Status status = fromInner(inner_->setFmuState(saved->inner));
    if (status != fmi3OK) return status;
    applyExtras(extras);
    return fmi3OK;
  });
}

fmi3Status Fmi3Instance::freeFmuState(fmi3FMUState* state) noexcept {
  return run(Fmi3Call::FreeFMUState, true, [&] {
    logCall(Fmi3Call::FreeFMUState, [&] { return "FMUState=" + (state != nullptr ? pointerText(*state) : "NULL pointer"); });
    if (state == nullptr) throw refusal("FMUState pointer is NULL");
    if (*state == nullptr) return fmi3OK;  // freeing NULL is a no-op
    Fmi3SavedState* saved = ownedState(*state);
    const fmi3Status status = fromInner(inner_->freeFmuState(&saved->inner));
    if (status != fmi3OK) return status;
    savedStates_.erase(std::find_if(savedStates_.begin(), savedStates_.end(), [&](const auto& s) { return s.get() == saved; }));
    *state = nullptr;
    return fmi3OK;
  });
}

fmi3Status Fmi3Instance::serializedFmuStateSize(fmi3FMUState state, size_t* size) noexcept {
  return run(Fmi3Call::SerializedFMUStateSize, true, [&] {
    logCall(Fmi3Call::SerializedFMUStateSize, [&] { return "FMUState=" + pointerText(state); });
    if (size == nullptr) throw refusal("size pointer is NULL");
    *size = serialized(*ownedState(state)).size();
    return fmi3OK;
  });
}

fmi3Status Fmi3Instance::serializeFmuState(fmi3FMUState state, fmi3Byte bytes[], size_t size) noexcept {
  return run(Fmi3Call::SerializeFMUState, true, [&] {
    logCall(Fmi3Call::SerializeFMUState, [&] {
      return "FMUState=" + pointerText(state) + ", serializedState=" + pointerText(bytes) + ", size=" + std::to_string(size);
    });
    const std::vector<std::uint8_t> data = serialized(*ownedState(state));
    if (bytes == nullptr) throw refusal("serializedState[] is NULL");
    if (size < data.size())
      throw refusal("size = " + std::to_string(size) + " is too small: fmi3SerializedFMUStateSize says " +
                    std::to_string(data.size()));
    std::memcpy(bytes, data.data(), data.size());
    return fmi3OK;
  });
}

fmi3Status Fmi3Instance::deserializeFmuState(const fmi3Byte bytes[], size_t size, fmi3FMUState* state) noexcept {
  return run(Fmi3Call::DeserializeFMUState, true, [&] {
    logCall(Fmi3Call::DeserializeFMUState, [&] {
      return "serializedState=" + pointerText(bytes) + ", size=" + std::to_string(size) +
             ", FMUState=" + (state != nullptr ? pointerText(*state) : "NULL pointer");
    });
    if (state == nullptr) throw refusal("FMUState pointer is NULL");
    if (bytes == nullptr) throw refusal("serializedState[] is NULL");
    Fmi3SavedState* existing = *state != nullptr ? ownedState(*state) : nullptr;
    // Everything is checked now, not at fmi3SetFMUState: the frame (token, checksum), this layer's
    // part, and the generic part (by the generic instance).
    const std::vector<std::uint8_t> payload = unframeState(definition_.instantiationToken(), bytes, size);
    StateReader r(payload.data(), payload.size());
    if (r.u32() != kLayoutVersion) corrupt("unknown FMI 3.0 layout version");
    const std::vector<std::uint8_t> innerBytes = r.bytes();
    std::vector<std::uint8_t> extras = r.bytes();
    r.expectEnd();
    parseExtras(extras);
    fmi2FMUstate inner = existing != nullptr ? existing->inner : nullptr;
    const fmi3Status status = fromInner(
        inner_->deserializeFmuState(reinterpret_cast<const fmi2Byte*>(innerBytes.data()), innerBytes.size(), &inner));
    if (status != fmi3OK) return status;
    if (existing != nullptr) {
      existing->extras = std::move(extras);
      return fmi3OK;
    }
    auto saved = std::make_unique<Fmi3SavedState>();
    saved->inner = inner;
    saved->extras = std::move(extras);
    *state = saved.get();
    savedStates_.push_back(std::move(saved));
    return fmi3OK;
  });
}

}  // namespace flexarm::fmu
