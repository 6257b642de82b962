#pragma once
// The range checks of the model's parameter sets and steppers, in one wording, so that every bad
// value is reported the same way (flexarm::Error, InvalidArgument):
//   "<owner>.<field> = <value> is out of range: allowed <lo> <= <field> <= <hi> <unit>"
//   "<stepper>: step size = <h> s: allowed 0 < stepSize < inf"
#include <cmath>
#include <sstream>
#include <string_view>

#include "common/error.hpp"

namespace flexarm {

// Bounds are wide enough for any physical arm and narrow enough that the matrices stay
// representable: a 1e300 payload would make the mass matrix numerically singular.
inline void requireInRange(std::string_view owner, std::string_view field, double value, double lo, double hi,
                           bool loInclusive, std::string_view unit) {
  const bool aboveLo = loInclusive ? value >= lo : value > lo;
  if (std::isfinite(value) && aboveLo && value <= hi) return;
  std::ostringstream msg;
  msg << owner << "." << field << " = " << value << " is out of range: allowed " << lo
      << (loInclusive ? " <= " : " < ") << field << " <= " << hi;
  if (!unit.empty()) msg << " " << unit;
  throw Error(ErrorCode::InvalidArgument, msg.str());
}

inline void requireStepSize(std::string_view stepper, double stepSize) {
  if (stepSize > 0.0 && std::isfinite(stepSize)) return;
  std::ostringstream msg;
  msg << stepper << ": step size = " << stepSize << " s: allowed 0 < stepSize < inf";
  throw Error(ErrorCode::InvalidArgument, msg.str());
}

}  // namespace flexarm
