#include "tools/crosscheck/start_values.hpp"

namespace flexarm::crosscheck {

model::ArmParameters flexibleArmStartValues() {
  model::ArmParameters p;
  p.payloadMass = 0.02;
  p.hubInertia = 5.8598e-4;
  p.payloadRotaryInertia = 0.0;
  p.hubRadius = 0.0;
  p.length = 0.9;
  p.width = 19.008e-3;
  p.thickness = 3.2004e-3;
  p.youngsModulus = 71e9;
  p.density = 2710.0;
  p.elementCount = 8;
  p.damping = model::DampingModel::None;
  p.hubViscousFriction = 0.0;
  p.hubCoulombFriction = 0.0;
  p.coulombVelocityScale = 1e-3;
  return p;
}

}  // namespace flexarm::crosscheck
