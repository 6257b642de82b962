#include "fmu/units.hpp"

#include <numbers>

#include "common/error.hpp"

namespace flexarm::fmu {
namespace {

md::Unit make(const std::string& name, md::BaseUnit base, std::vector<md::DisplayUnit> display = {}) {
  return md::Unit{name, base, std::move(display)};
}

}  // namespace

md::Unit unitDefinition(const std::string& name) {
  constexpr double kDeg = 180.0 / std::numbers::pi;  // display value = factor * SI value
  md::BaseUnit b;
  if (name == "rad") return make(name, {.rad = 1}, {{"deg", kDeg, 0.0}});
  if (name == "rad/s") return make(name, {.s = -1, .rad = 1}, {{"deg/s", kDeg, 0.0}});
  if (name == "rad/s2") return make(name, {.s = -2, .rad = 1}, {{"deg/s2", kDeg, 0.0}});
  if (name == "m") return make(name, {.m = 1}, {{"mm", 1000.0, 0.0}});
  if (name == "m/s") return make(name, {.m = 1, .s = -1});
  if (name == "m/s2") return make(name, {.m = 1, .s = -2});
  if (name == "kg") return make(name, {.kg = 1}, {{"g", 1000.0, 0.0}});
  if (name == "kg.m2") return make(name, {.kg = 1, .m = 2});
  if (name == "kg/s") return make(name, {.kg = 1, .s = -1});  // modal damping c_j (seed 002 eq 39)
  if (name == "kg/m3") return make(name, {.kg = 1, .m = -3});
  if (name == "N.m") return make(name, {.kg = 1, .m = 2, .s = -2});
  if (name == "N.m.s/rad") return make(name, {.kg = 1, .m = 2, .s = -1, .rad = -1});
  if (name == "N/m2") return make(name, {.kg = 1, .m = -1, .s = -2});
  if (name == "J") return make(name, {.kg = 1, .m = 2, .s = -2});
  if (name == "s") return make(name, {.s = 1}, {{"ms", 1000.0, 0.0}});
  if (name == "1/s") return make(name, {.s = -1});
  if (name == "Hz") return make(name, {.s = -1});
  if (name == "V") return make(name, {.kg = 1, .m = 2, .s = -3, .A = -1});
  if (name == "A") return make(name, {.A = 1});
  if (name == "A/V") return make(name, {.kg = -1, .m = -2, .s = 3, .A = 2});
  if (name == "N.m/A") return make(name, {.kg = 1, .m = 2, .s = -2, .A = -1});
  if (name == "V.s/rad") return make(name, {.kg = 1, .m = 2, .s = -2, .A = -1, .rad = -1});
  if (name == "V.s2/m") return make(name, {.kg = 1, .m = 1, .s = -1, .A = -1});
  if (name == "1/rad") return make(name, {.rad = -1});  // encoder counts per radian
  if (name == "N.m/rad") return make(name, {.kg = 1, .m = 2, .s = -2, .rad = -1});
  // Weights of quadratic costs: the inverse square of what they weight.
  if (name == "1/rad2") return make(name, {.rad = -2});
  if (name == "1/m2") return make(name, {.m = -2});
  if (name == "s2/rad2") return make(name, {.s = 2, .rad = -2});
  if (name == "s2/m2") return make(name, {.m = -2, .s = 2});
  if (name == "1/(N.m)2") return make(name, {.kg = -2, .m = -4, .s = 4});
  (void)b;
  throw Error(ErrorCode::InvalidArgument, "unit '" + name + "' is not in the project's unit catalogue (fmu/units.cpp)");
}

}  // namespace flexarm::fmu
