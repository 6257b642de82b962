#pragma once
// Quadratic optimal control of each link's flexible subsystem, seed 002 eqs 63-93: minimise
// integral (mu u_j(l)^2 + eta tau_j^2) dt (eqs 67, 90, 91) by the CARE of eq 93,
// K_j = R^-1 B_j' P_j (eq 87), tau_j = -K_j q_j (eq 88). The seed's weights mu = 2 and eta = sqrt 2
// are the defaults, in SI (1/m^2 and 1/(N m)^2).
// The modal states are not measured: a Kalman-type observer from the tip deflection estimates them.
#include <Eigen/Core>

#include "controllers/two_link_subsystem.hpp"

namespace flexarm::control {

struct TwoLinkLqrWeights {
  double tipDeflection = 2.0;          // 1/m^2, mu (eq 90)
  double torque = 1.4142135623730951;  // 1/(N m)^2, eta (eq 91)
  double processNoise = 1.0;           // observer: covariance of a torque-like disturbance, (N m)^2
  double measurementNoise = 1e-8;      // observer: tip deflection noise variance, m^2
  void validate() const;
};

struct LinkLqrDesign {
  FlexibleSubsystem subsystem;
  Eigen::RowVectorXd gain;      // K_j of eq 87
  Eigen::MatrixXd riccati;      // P_j of eq 93
  Eigen::VectorXd observerGain; // L_j: qhat' = A qhat + B tau + L (y - C qhat)
  Eigen::VectorXcd openLoopPoles, closedLoopPoles, observerPoles;
  double riccatiResidual = 0.0;
};

// Throws flexarm::Error naming a bad weight, or from the Riccati solver when it does not converge.
LinkLqrDesign designLinkLqr(const model::two_link::TwoLinkArm& arm, int link, const TwoLinkLqrWeights& weights);

}  // namespace flexarm::control
