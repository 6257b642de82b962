#pragma once
// The FMU-state round trip (FMI 2.0 section 2.1.8), for FMUs whose CoSimulation element claims
// canGetAndSetFMUstate, run inside a child process:
//   1. run from the start to the middle communication point t_m and save the state there
//      (fmi2GetFMUstate);
//   2. run on over the window from t_m (to the stop time, or fewer steps when the rows would not
//      fit kMaxKeptStateValues: the window is what the child holds), recording every row;
//   3. restore the saved state (fmi2SetFMUstate) and run the window again, comparing each row with
//      the first run's as it comes;
//   4. with canSerializeFMUstate also: serialise the state (fmi2SerializedFMUstateSize,
//      fmi2SerializeFMUstate), deserialise it (fmi2DeSerializeFMUstate) and run the window from
//      it, in this instance and in a second, freshly initialised instance (a state that holds
//      pointers into its instance breaks there).
// Section 2.1.8: the state consists of "all values that are needed to continue a simulation", and
// "fmi2SetFMUstate copies the content of the previously copied FMUstate back and uses it as actual
// new FMU state". A repeat identical bit for bit passes. One within kStateRestoreTolerance
// relative (row_difference.hpp) is a warning with the size of the difference: an FMU with an
// internal variable-step solver that restarts it at the restored state continues within its
// tolerance, which is a continuation, though not the same one. A larger difference, or a crash,
// is an error "state-round-trip" / "state-serialization"; failing state calls are "call-status".
#include <cstddef>

#include "tools/check/fmu_session.hpp"

namespace flexarm::check {

inline constexpr double kStateRestoreTolerance = 1e-6;
inline constexpr std::size_t kMaxKeptStateValues = std::size_t{4} << 20;  // 32 MiB of doubles

// The steps of the round trip: saved at t_middle, compared up to t_last (both communication-point
// indices), `rows` rows per run.
struct StateWindow {
  long middle = 0;
  long last = 0;
  std::size_t rows = 0;
};
StateWindow stateWindow(const ExperimentPlan& plan, std::size_t recordedVariables);

void checkStateRoundTrip(const RuntimeTarget& target, ChildChannel& channel);

}  // namespace flexarm::check
