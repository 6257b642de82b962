#include "tools/ssp/value_conversion.hpp"

namespace flexarm::ssp {
namespace {

template <typename Value, typename Table>
Value lookUp(const Table& table, Value value) {
  for (const auto& [source, target] : table.entries) {
    if (source == value) {
      return target;
    }
  }
  return value;
}

}  // namespace

double ValueConversion::apply(double value) const {
  for (const ConversionStep& step : steps) {
    if (const auto* affine = std::get_if<AffineStep>(&step)) {
      value = affine->inverse ? (value - affine->offset) / affine->factor
                              : affine->factor * value + affine->offset;
    }
  }
  return value;
}

int ValueConversion::apply(int value) const {
  for (const ConversionStep& step : steps) {
    if (const auto* table = std::get_if<IntegerTableStep>(&step)) {
      value = lookUp(*table, value);
    }
  }
  return value;
}

bool ValueConversion::apply(bool value) const {
  for (const ConversionStep& step : steps) {
    if (const auto* table = std::get_if<BooleanTableStep>(&step)) {
      value = lookUp(*table, value);
    }
  }
  return value;
}

}  // namespace flexarm::ssp
