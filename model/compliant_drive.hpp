#pragma once
// A compliant drive for the rig-gap study (issue 14): the torque acts on a drive inertia J_d
// (motor rotor, or the whole hub) joined by a torsional spring k to the beam-side hub, which
// keeps the rest of the hub inertia, I_H - J_d, and clamps the beam root. Seed 000 eq 7 gains
//   T += 1/2 J_d phiDot^2 (and the hub term becomes 1/2 (I_H - J_d) thetaDot^2),
//   V += 1/2 k (phi - theta)^2,
// so q = [theta, w_1, theta_1, ..., w_n, theta_n, phi] (2n + 2 degrees of freedom).
//   J_d = rotor inertia: a compliant motor-hub coupling;
//   J_d = I_H:           a compliant root clamp (nothing but beam beyond the spring);
//   k -> infinity:       today's model, the rigid drive.
#include "model/arm_parameters.hpp"
#include "model/structural_matrices.hpp"

namespace flexarm::model {

struct CompliantDrive {
  double driveInertia = 0.0;        // J_d, kg m^2, 0 < J_d <= I_H
  double couplingStiffness = 0.0;   // k, N m/rad, > 0
};

// Index of the drive angle phi in q.
inline int driveAngleDof(const ArmParameters& parameters) { return 2 * parameters.elementCount + 1; }

// M and K of size 2n + 2. Throws flexarm::Error(InvalidArgument) unless 0 < J_d <= I_H and k > 0.
StructuralMatrices assembleCompliantDriveMatrices(const ArmParameters& parameters, const CompliantDrive& drive);

}  // namespace flexarm::model
