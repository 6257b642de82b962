#pragma once
// Computed-torque (open-loop) control of the two-link arm, seed 002 section 4.2 (eqs 59-62): each
// joint follows a bang-bang acceleration profile whose acceleration phase is left intact and whose
// braking is bounded so that the residual tip vibration of its link stays under u_max (eq 62, the
// seed's 24 mm and 8 mm); the torques are the rigid inverse dynamics of eq 60,
//   tau = D(theta_d) thetaDDot_d + h(theta_d, thetaDot_d) + c(theta_d).
//
// The bound is evaluated on each link's flexible subsystem (two_link_subsystem.hpp), undamped:
// mode i obeys q_i'' + omega_i^2 q_i = -(sigma_i alpha'' + P_i a + rho_i beta'') / m_i with alpha the
// absolute angle of the link's base (theta1 for link 1, theta1 + theta2 for link 2), a the acceleration
// of the base across the link (0 for link 1; l1 theta1'' for link 2, carried by link 1's tip) and beta''
// the turn of the body beyond the tip relative to the link (theta2'' for link 1, 0 for link 2). For
// piecewise-constant accelerations with jumps (d_k of alpha'', e_k of a) at t_k that end at zero, the
// free vibration left has the tip amplitude
//   A = sum_i |sum_k (sigma_i d_k + P_i e_k) exp(-i omega_i t_k)| / (m_i omega_i^2),
// the seed's |tau(i w)| <= L{u_max} / |G(i w)| at the resonances.
#include <Eigen/Core>
#include <array>

#include "model/two_link/arm.hpp"

namespace flexarm::control {

// +a for T_a, then -b for T_b, a T_a = b T_b (the joint stops), signed by the move.
struct JointMove {
  double start = 0.0;              // s
  double angle = 0.0;              // rad, signed
  double accelerationMagnitude = 0.0;  // rad/s^2, a
  double brakingMagnitude = 0.0;       // rad/s^2, b <= a
  double accelerationDuration = 0.0;   // s, T_a
  double brakingDuration = 0.0;        // s, T_b

  static JointMove plan(double start, double angle, double accelerationMagnitude, double brakingMagnitude);
  double duration() const { return accelerationDuration + brakingDuration; }
  // Relative to the angle at the start.
  double position(double t) const;
  double velocity(double t) const;
  double acceleration(double t) const;
};

struct TwoLinkComputedTorqueSpecification {
  Eigen::Vector2d start = Eigen::Vector2d::Zero();                                   // rad
  Eigen::Vector2d move = Eigen::Vector2d(0.5235987755982988, -0.5235987755982988);   // rad, seed 4.2.2
  double moveStart = 0.1;                          // s
  double uncontrolledDuration = 1.18;              // s: sets a = 4 |angle| / T^2 (the seed's 1.18 s)
  Eigen::Vector2d vibrationBound = Eigen::Vector2d(24e-3, 8e-3);  // m, u_jmax(l) (seed 4.2.2)
  bool boundBraking = true;                        // false: the uncontrolled symmetric move
  void validate() const;
};

struct TwoLinkComputedTorqueDesign {
  std::array<JointMove, 2> moves;
  Eigen::Vector2d residualAmplitude;  // m, A of each link for the chosen moves
  Eigen::Vector2d start;

  Eigen::Vector2d desiredAngle(double t) const;
  Eigen::Vector2d desiredVelocity(double t) const;
  Eigen::Vector2d desiredAcceleration(double t) const;
  // Eq 60 on the arm's parameters.
  Eigen::Vector2d torque(const model::two_link::TwoLinkParameters& parameters, double t) const;
};

// A of link `link` (1 or 2) for the two joint moves.
double residualTipAmplitude(const model::two_link::TwoLinkArm& arm, int link, const std::array<JointMove, 2>& moves);

// Eq 62 read literally for a constant bound: L{u_max}(i w) = u_max / (i w), so the condition
// |u_j(i w)| <= |L{u_max}(i w)| is w |U_j(i w)| <= u_max at every w, U_j the Laplace transform of the
// tip deflection of the damped subsystem (eq 59) under the moves. eq62Spectrum is w |U_j(i w)| (m);
// eq62Amplitude its largest value over 0.05 omega_1 <= w <= 3 omega_n (a 0.1 % grid). Not the design's
// condition (that is residualTipAmplitude); docs/two_link.md "The seed's results" compares the two.
double eq62Spectrum(const model::two_link::TwoLinkArm& arm, int link, const std::array<JointMove, 2>& moves,
                    double omega);
double eq62Amplitude(const model::two_link::TwoLinkArm& arm, int link, const std::array<JointMove, 2>& moves);

// Link 1's braking first (its vibration depends on joint 1 only), then link 2's given link 1's.
TwoLinkComputedTorqueDesign designTwoLinkComputedTorque(const model::two_link::TwoLinkArm& arm,
                                                        const TwoLinkComputedTorqueSpecification& spec);

}  // namespace flexarm::control
