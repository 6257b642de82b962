#include "model/two_link/rigid_dynamics.hpp"

#include <cmath>

namespace flexarm::model::two_link {

RigidInertia rigidInertia(const TwoLinkParameters& p) {
  const double l1 = p.link1.length, l2 = p.link2.length, m1 = p.link1.mass(), m2 = p.link2.mass();
  const double carried = p.actuatorMass + m2 + p.payloadMass;
  RigidInertia r{};
  r.link1AboutJoint1 = p.hub1Inertia + p.actuatorInertia + m1 * l1 * l1 / 3.0 + carried * l1 * l1;
  r.link2AboutJoint2 = p.hub2Inertia + p.payloadInertia + m2 * l2 * l2 / 3.0 + p.payloadMass * l2 * l2;
  r.gravity2 = m2 * l2 / 2.0 + p.payloadMass * l2;
  r.coupling = r.gravity2 * l1;
  r.gravity1 = m1 * l1 / 2.0 + carried * l1;
  return r;
}

RigidTerms rigidTerms(const TwoLinkParameters& p, const Eigen::Vector2d& theta, const Eigen::Vector2d& thetaDot) {
  const RigidInertia r = rigidInertia(p);
  const double c2 = std::cos(theta(1)), s2 = std::sin(theta(1));
  RigidTerms t;
  // Seed eq 32: D_ik, h_ikm and c_i of the Lagrangian of eq 31.
  t.inertia << r.link1AboutJoint1 + r.link2AboutJoint2 + 2.0 * r.coupling * c2, r.link2AboutJoint2 + r.coupling * c2,
      r.link2AboutJoint2 + r.coupling * c2, r.link2AboutJoint2;
  t.velocity << -r.coupling * s2 * (2.0 * thetaDot(0) * thetaDot(1) + thetaDot(1) * thetaDot(1)),
      r.coupling * s2 * thetaDot(0) * thetaDot(0);
  const double g = p.gravity;
  t.gravity << g * (r.gravity1 * std::cos(theta(0)) + r.gravity2 * std::cos(theta(0) + theta(1))),
      g * r.gravity2 * std::cos(theta(0) + theta(1));
  return t;
}

Eigen::Vector2d rigidTorque(const TwoLinkParameters& p, const Eigen::Vector2d& theta,
                            const Eigen::Vector2d& thetaDot, const Eigen::Vector2d& thetaDDot) {
  const RigidTerms t = rigidTerms(p, theta, thetaDot);
  return t.inertia * thetaDDot + t.velocity + t.gravity;
}

Eigen::Vector2d rigidAcceleration(const TwoLinkParameters& p, const Eigen::Vector2d& theta,
                                  const Eigen::Vector2d& thetaDot, const Eigen::Vector2d& torque) {
  const RigidTerms t = rigidTerms(p, theta, thetaDot);
  return t.inertia.ldlt().solve(torque - t.velocity - t.gravity);
}

}  // namespace flexarm::model::two_link
