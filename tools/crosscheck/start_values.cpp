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

model::two_link::TwoLinkParameters twoLinkArmStartValues() {
  model::two_link::TwoLinkParameters p;
  // The arm fitted to seed 002's poles (docs/two_link.md): the strip with E and c_j fitted per link.
  p.link1 = {0.5, 40e-3, 4e-3, 38.663e9, 2700.0, 26e9, 4.6530};
  p.link2 = {0.5, 40e-3, 4e-3, 3.0592e9, 2700.0, 26e9, 0.76466};
  p.hub1Inertia = 0.02;
  p.actuatorMass = 0.4;
  p.actuatorInertia = 2.5e-4;
  p.hub2Inertia = 5e-3;
  p.payloadMass = 0.1;
  p.payloadInertia = 0.0;
  p.gravity = 9.81;
  p.modeCount = 3;
  p.formulation = model::two_link::Formulation::Coupled;
  p.shearCorrection = false;
  p.tipLoad = model::two_link::TipLoad::RigidBody;
  return p;
}

}  // namespace flexarm::crosscheck
