#pragma once
// Rigid motion of the two links by Lagrange-Euler, seed 002 eqs 31-33:
//   tau = D(theta) thetaDDot + h(theta, thetaDot) + c(theta).
// theta1 is link 1 from the horizontal, theta2 link 2 relative to link 1, both counter-clockwise;
// gravity along -y. Uniform links, actuator 2 at the tip of link 1, payload at the tip of link 2.
#include <Eigen/Dense>

#include "model/two_link/parameters.hpp"

namespace flexarm::model::two_link {

// The three constants D, h and c are built from (a textbook two-link arm).
struct RigidInertia {
  double link1AboutJoint1;  // kg m^2: J_h1 + J_a + m1 l1^2/3 + (m_a + m2 + m_t) l1^2
  double link2AboutJoint2;  // kg m^2: J_h2 + J_t + m2 l2^2/3 + m_t l2^2
  double coupling;          // kg m^2: (m2 l2/2 + m_t l2) l1
  double gravity1;          // kg m: m1 l1/2 + (m_a + m2 + m_t) l1
  double gravity2;          // kg m: m2 l2/2 + m_t l2
};
RigidInertia rigidInertia(const TwoLinkParameters& p);

struct RigidTerms {
  Eigen::Matrix2d inertia;   // D(theta), symmetric positive definite
  Eigen::Vector2d velocity;  // h(theta, thetaDot), Coriolis and centrifugal
  Eigen::Vector2d gravity;   // c(theta)
};
RigidTerms rigidTerms(const TwoLinkParameters& p, const Eigen::Vector2d& theta, const Eigen::Vector2d& thetaDot);

// Inverse dynamics, seed eq 33 (and eq 60 of the computed-torque law).
Eigen::Vector2d rigidTorque(const TwoLinkParameters& p, const Eigen::Vector2d& theta,
                            const Eigen::Vector2d& thetaDot, const Eigen::Vector2d& thetaDDot);
// Forward dynamics: D^-1 (tau - h - c).
Eigen::Vector2d rigidAcceleration(const TwoLinkParameters& p, const Eigen::Vector2d& theta,
                                  const Eigen::Vector2d& thetaDot, const Eigen::Vector2d& torque);

}  // namespace flexarm::model::two_link
