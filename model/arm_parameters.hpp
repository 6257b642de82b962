#pragma once
// Physical and numerical parameters of the single-link flexible manipulator of
// seed 000_71d620bd7bea6950.txt (Mohamed & Tokhi 2001), section 2 and 4: the Sheffield aluminium rig.
#include <string>

namespace flexarm::model {

enum class DampingModel {
  None,      // the seed's model: structural damping ignored (section 3)
  Rayleigh,  // c_i = alpha + beta * omega_i^2 on each flexible mode (rigid mode untouched)
  Modal,     // c_i = 2 * zeta * omega_i on each flexible mode
};

struct ArmParameters {
  // Geometry and material (seed section 4: 900 x 19.008 x 3.2004 mm, E = 71 GPa, rho = 2710 kg/m3).
  // The arm bends in the horizontal plane across its thickness: I = width * thickness^3 / 12
  // = 5.1924e-11 m^4, the seed's figure.
  double length = 0.9;            // m
  double width = 19.008e-3;       // m (vertical extent, stiff direction)
  double thickness = 3.2004e-3;   // m (in the bending plane)
  double youngsModulus = 71e9;    // N/m^2
  double density = 2710.0;        // kg/m^3
  // Hub and payload (seed section 3.2, eq 7).
  double hubInertia = 5.8598e-4;      // kg m^2, I_H
  double payloadMass = 0.0;           // kg, M_p
  double payloadRotaryInertia = 0.0;  // kg m^2 about the tip; the seed ignores it (section 5.2)
  // Radius r at which the hub clamps the beam root, m: y(x) = (x + r) theta + w(x) (model/root_offset.hpp).
  // 0, the seed's model, puts the root on the motor axis. The rig-gap study (docs/rig_gap.md) fits
  // r = 71.5 mm to the rig's 11.72 Hz mode 1, the best of its candidates, but that value misses
  // mode 3 by +7 % and the 0 g hub angle (30 deg against 38), so it stays off by default.
  double hubRadius = 0.0;
  // Discretisation: n Hermite-cubic elements, 2n+1 degrees of freedom after the pinned-hub
  // boundary conditions w0 = theta0 = 0.
  int elementCount = 1;
  // Damping (none in the seed).
  DampingModel damping = DampingModel::None;
  double rayleighMassCoefficient = 0.0;       // 1/s (alpha), applied to flexible modes only
  double rayleighStiffnessCoefficient = 0.0;  // s (beta)
  double modalDampingRatio = 0.0;             // zeta, for DampingModel::Modal
  // Hub friction: viscous b*thetaDot and Coulomb tau_c*tanh(thetaDot/v_s).
  double hubViscousFriction = 0.0;       // N m s/rad
  double hubCoulombFriction = 0.0;       // N m
  double coulombVelocityScale = 1e-3;    // rad/s, smoothing scale v_s of the Coulomb term

  // Throws flexarm::Error(InvalidArgument) naming the first offending field and its allowed range.
  void validate() const;

  bool operator==(const ArmParameters&) const = default;

  // Derived quantities.
  double crossSectionArea() const { return width * thickness; }                      // m^2
  double secondMomentOfArea() const { return width * thickness * thickness * thickness / 12.0; }  // m^4
  double massPerLength() const { return density * crossSectionArea(); }              // kg/m
  double flexuralRigidity() const { return youngsModulus * secondMomentOfArea(); }   // N m^2
  double elementLength() const { return length / elementCount; }                     // m
  // Distance of the tip from the motor axis, L + r.
  double tipRadius() const { return length + hubRadius; }
  // Inertia of the undeformed arm about the motor axis: I_H + rho A ((L+r)^3 - r^3) / 3 + M_p (L+r)^2 + J_p.
  double totalHubAxisInertia() const;
};

const char* toString(DampingModel model);
// Parses "none", "rayleigh" or "modal"; throws naming the allowed values otherwise.
DampingModel dampingModelFromString(const std::string& name);

}  // namespace flexarm::model
