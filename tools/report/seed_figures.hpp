#pragma once
// The figures the seeds print, which the report sets beside the model's: the rig's measured modes,
// the single-element model's frequencies and the hub-angle levels of the bang-bang tests.
#include <array>

namespace flexarm::report::seed {

constexpr double kRigHubInertia = 5.8598e-4;  // kg m^2

struct MeasuredModes {
  double payloadMass;            // kg
  std::array<double, 3> modes;   // Hz
};
// The rig's spectra: 0 g and 20 g (seed 000 section 5).
constexpr std::array<MeasuredModes, 2> kMeasuredModes{{{0.0, {11.72, 35.15, 65.60}}, {0.02, {10.3, 33.0, 59.4}}}};

struct SingleElementModes {
  double payloadMass;
  std::array<double, 2> modes;  // Hz, from seed 000 eq 16
};
constexpr std::array<SingleElementModes, 2> kSingleElementModes{{{0.0, {14.0, 47.5}}, {0.02, {12.6, 39.8}}}};

struct HubAngleLevel {
  double payloadMass;
  double degrees;  // steady-state hub angle of the rig under the bang-bang torque
};
constexpr std::array<HubAngleLevel, 3> kHubAngleLevels{{{0.0, 38.0}, {0.02, 31.0}, {0.06, 24.0}}};

}  // namespace flexarm::report::seed
