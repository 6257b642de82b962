#pragma once
// What an LQR torque does at a joint that the scenarios also hold with a joint PD
// (tools/scenarios/two_link_*.ssd): the base acceleration of link j per unit extra torque at joint j,
// at frequency omega, from the rigid dynamics of seed 002 eq 33 linearised at rest on the horizontal
// (there h and the slope of c(theta) vanish):
//   D(0) theta'' + K_d theta' + K_p theta = tau,   alpha_1 = theta1, alpha_2 = theta1 + theta2,
//   alpha_j''(i omega) / tau_j(i omega) = -omega^2 e_j' (K_p + i omega K_d - omega^2 D(0))^-1 e_j
// (e_1 = [1 0]', e_2 = [1 1]' for the base angle, the other torque held at zero). The flexible
// subsystem the LQR is designed on (two_link_subsystem.hpp) assumes 1 / I_j, real and positive.
#include <Eigen/Core>
#include <complex>

#include "model/two_link/parameters.hpp"

namespace flexarm::control {

// link is 1 or 2; omega > 0 in rad/s; gains in N m/rad and N m s/rad.
std::complex<double> jointServoBaseAcceleration(const model::two_link::TwoLinkParameters& parameters, int link,
                                                double omega, const Eigen::Vector2d& proportionalGain,
                                                const Eigen::Vector2d& derivativeGain);

}  // namespace flexarm::control
