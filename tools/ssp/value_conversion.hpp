#pragma once
// What happens to a value on its way along a flat connection, resolved against the FMUs once when
// the system is loaded (value_resolution.hpp): unit conversions and the SSP 1.0 transformations
// (section 4.5.2) as a short list of plain steps. The master applies it to every value the
// connection carries; an identity conversion has no steps and costs one test.
#include <utility>
#include <variant>
#include <vector>

namespace flexarm::ssp {

// value' = factor * value + offset, or with `inverse` value' = (value - offset) / factor: a unit's
// value_SI = factor * value + offset (FMI 2.0 section 2.2.2) and its inverse, each computed as
// the standard writes it, so that a conversion gives what its formula gives.
struct AffineStep {
  double factor = 1.0;
  double offset = 0.0;
  bool inverse = false;

  bool operator==(const AffineStep&) const = default;
};

// A partial table: a value it lists becomes its target, any other passes unchanged.
struct IntegerTableStep {
  std::vector<std::pair<int, int>> entries;
  bool operator==(const IntegerTableStep&) const = default;
};
struct BooleanTableStep {
  std::vector<std::pair<bool, bool>> entries;
  bool operator==(const BooleanTableStep&) const = default;
};

using ConversionStep = std::variant<AffineStep, IntegerTableStep, BooleanTableStep>;

struct ValueConversion {
  std::vector<ConversionStep> steps;  // in the order applied

  bool isIdentity() const noexcept { return steps.empty(); }
  // Each applies the steps of its type in order (a resolved conversion has steps of one type).
  double apply(double value) const;
  int apply(int value) const;
  bool apply(bool value) const;
  bool operator==(const ValueConversion&) const = default;
};

}  // namespace flexarm::ssp
