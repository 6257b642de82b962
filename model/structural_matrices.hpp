#pragma once
// Assembly of the arm's mass, stiffness and damping matrices over n elements, with the hub
// inertia and the payload of seed 000 eq 7, after the pinned-hub boundary conditions.
//
// Reduced generalised coordinates (size N = 2n + 1):
//   q = [theta, w_1, theta_1, ..., w_n, theta_n]
// theta is the hub angle; w_k, theta_k the elastic deflection and slope at node k measured from
// the rotating line OX (seed eq 1: y(x,t) = x theta(t) + w(x,t)). w_0 = theta_0 = 0 at the hub.
#include <Eigen/Core>

#include "model/arm_parameters.hpp"

namespace flexarm::model {

// Index helpers into q.
constexpr int kHubAngleDof = 0;
inline int deflectionDof(int node) { return 2 * node - 1; }  // w_node, node = 1..n
inline int slopeDof(int node) { return 2 * node; }           // theta_node, node = 1..n

struct StructuralMatrices {
  Eigen::MatrixXd mass;       // M (N x N), symmetric positive definite
  Eigen::MatrixXd stiffness;  // K (N x N), symmetric positive semi-definite, one zero eigenvalue
};

// M and K without damping: element matrices of seed eqs 4-5 assembled, then
//   M(theta,theta) += I_H + M_p L^2 + J_p,  M(theta,w_n) += M_p L,  M(w_n,w_n) += M_p,
//   M(theta,theta_n) += J_p,  M(theta_n,theta_n) += J_p
// from T = 1/2 I_H thetaDot^2 + 1/2 M_p (L thetaDot + wDot_n)^2 + 1/2 J_p (thetaDot + thetaDot_n)^2.
// Seed eq 7 prints the payload's contribution to the hub-axis inertia as M_p L; the kinetic
// energy above (and the seed's own m_1 = 420/(rho A l) (l^2 M_p + I_H)) give M_p L^2.
// A nonzero hubRadius adds the terms of model/root_offset.hpp.
StructuralMatrices assembleStructuralMatrices(const ArmParameters& parameters);

}  // namespace flexarm::model
