#pragma once
// The beam clamped at a radius r from the motor axis (the hub's clamp block) instead of on it, for
// the rig-gap study (issue 14). Seed 000 eq 1 becomes y(x,t) = (x + r) theta(t) + w(x,t) with x
// measured from the clamped root, so the kinetic energy of seed eqs 4 and 7 gains, over the
// matrices of assembleStructuralMatrices:
//   M(theta,theta) += rho A (L^2 r + L r^2) + M_p (2 L r + r^2)   [int (x+r)^2 - x^2, payload at L+r]
//   M(theta,q_j)   += r rho A int N_j dx (+ M_p r for w_n)        [int N_a = l/2, l^2/12, l/2, -l^2/12]
// The curvature of (x + r) theta vanishes, so K is unchanged. r = 0 adds nothing.
#include "model/structural_matrices.hpp"

namespace flexarm::model {

// Adds the terms above to matrices assembled by assembleStructuralMatrices(parameters).
void addRootOffset(StructuralMatrices& matrices, const ArmParameters& parameters, double rootRadius);

}  // namespace flexarm::model
