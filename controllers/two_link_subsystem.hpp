#pragma once
// The flexible subsystem of one link of the two-link arm, seed 002 eqs 52-57:
//   q' = A_j q + B_j tau_j,   u_j(l) = C_j q,   q = [q1, q1', q2, q2', ...]
// with A_j's 2x2 blocks [0 1; -omega_ij^2 -c_j/m_ij] and B_j's entries b_ij. The seed's
// b_ij = -phi_ij(l)/k_ij (eq 44) is not a gain on a torque; b_ij here is the acceleration of mode i
// per unit joint torque through the link's base, -sigma_ij / (m_ij I_j), with I_j the rigid
// inertia the joint drives at theta2 = 0 (model/two_link/arm.cpp, decoupled formulation).
#include <Eigen/Core>

#include "model/two_link/arm.hpp"

namespace flexarm::control {

struct FlexibleSubsystem {
  Eigen::MatrixXd A;  // 2n x 2n
  Eigen::VectorXd B;  // 2n, per N m
  Eigen::RowVectorXd C;  // tip deflection, m
  double jointInertia = 0.0;  // kg m^2, I_j
};

// link is 1 or 2.
FlexibleSubsystem flexibleSubsystem(const model::two_link::TwoLinkArm& arm, int link);

}  // namespace flexarm::control
