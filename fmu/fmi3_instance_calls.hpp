#pragma once
// Internal to the FMI 3.0 layer's sources (fmi3_instance*.cpp): the one shape of every call, and
// the saved FMU state.
#include <new>
#include <string>

#include "fmu/fmi3_instance.hpp"

namespace flexarm::fmu {

// An fmi3FMUState: the generic instance's state and this layer's part, owned by the instance.
struct Fmi3SavedState {
  std::uint64_t marker = 0x464c585354415433ull;  // "FLXSTAT3"
  fmi2FMUstate inner = nullptr;
  std::vector<std::uint8_t> extras;
};

template <class Arguments>
void Fmi3Instance::logCall(Fmi3Call call, Arguments&& arguments) {
  // Formatted only when the category is on: formatting costs more than a step.
  if (!inner_->logger().callsEnabled()) return;
  inner_->logger().log(fmi2OK, kLogCalls, std::string(toString(call)) + "(" + arguments() + ")");
}

template <class Body>
fmi3Status Fmi3Instance::run(Fmi3Call call, bool muteInnerCalls, Body&& body) noexcept {
  const Serving serving(bridge_, toString(call), muteInnerCalls);
  try {
    if (!isAllowed(call, state_)) {
      logError(call, std::string("not allowed in state ") + toString(state_));
      return fmi3Error;
    }
    return body();
  } catch (const Error& e) {
    // This layer only refuses; a failure of the generic instance comes back as its status.
    try {
      logError(call, e.what());
    } catch (...) {
    }
  } catch (const std::bad_alloc&) {
    try {
      logError(call, "out of memory");
    } catch (...) {
    }
    state_ = Fmi3State::Error;
  } catch (const std::exception& e) {
    try {
      logError(call, e.what());
    } catch (...) {
    }
    state_ = Fmi3State::Error;
  } catch (...) {
    state_ = Fmi3State::Error;
  }
  return fmi3Error;
}

}  // namespace flexarm::fmu
