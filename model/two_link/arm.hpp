#pragma once
// The two-flexible-link arm of seed 002 in the vertical plane: two joints, n assumed modes per link
// (link-tip-load-corrected clamped-free shapes, link_modes.hpp), in one of two formulations.
//
// State (SI units), size 2 (2 + 2n):
//   [theta1, theta2, q1_1..q1_n, q2_1..q2_n, and the time derivatives of the same, in that order]
//   theta1  rad  link 1 from the horizontal, counter-clockwise
//   theta2  rad  link 2 relative to the tangent at the tip of link 1 (seed section 3.2.2)
//   qj_i    m    modal coordinates of link j (phi_i(l) = 1: the tip deflection is sum_i qj_i)
// Coupled: q is the whole deflection, gravity sag included. Decoupled: q is the deviation from the
// static deflection u_0j of seed eqs 46 and 49, which is added in the outputs (seed eqs 45, 48).
#include <Eigen/Dense>
#include <vector>

#include "model/two_link/coupled_dynamics.hpp"
#include "model/two_link/link_modes.hpp"
#include "model/two_link/parameters.hpp"

namespace flexarm::model::two_link {

struct Observation {
  Eigen::Vector2d tipDeflection;  // m, u_j(l_j) across link j, upward positive
  Eigen::Vector2d tipSlope;       // rad, du_j/dx(l_j)
  Eigen::Vector2d elbow;          // m, (x, y) of the tip of link 1 (origin of link 2)
  Eigen::Vector2d endEffector;    // m, (x, y) of the tip of link 2
  double link2AbsoluteAngle = 0;  // rad, theta1 + du_1/dx(l_1) + theta2 (seed section 3.2.2)
  double kineticEnergy = 0;       // J
  double gravityEnergy = 0;       // J, zero with both links on the horizontal through joint 1
  double elasticEnergy = 0;       // J
};

// The Lagrangian terms of the coupled formulation at (q, qDot), generalised coordinates
// [theta1, theta2, q1, q2]: M(q) qDDot + h(q, qDot) + g(q) + K q + C qDot = [tau1, tau2, 0...].
struct CoupledTerms {
  Eigen::MatrixXd mass;
  Eigen::VectorXd velocity;  // h: Coriolis and centrifugal
  Eigen::VectorXd gravity;   // g = dV_gravity/dq
  double gravityEnergy = 0.0;
};

class TwoLinkArm {
 public:
  explicit TwoLinkArm(const TwoLinkParameters& parameters);  // validates

  const TwoLinkParameters& parameters() const { return parameters_; }
  const LinkModes& modes(int link) const { return link == 1 ? modes1_ : modes2_; }
  int modeCount() const { return parameters_.modeCount; }
  Eigen::Index coordinateCount() const { return 2 + 2 * parameters_.modeCount; }
  Eigen::Index stateSize() const { return 2 * coordinateCount(); }

  // xDot = f(x, tau) with the joint torques held.
  void derivative(const Eigen::Ref<const Eigen::VectorXd>& state, const Eigen::Vector2d& torque,
                  Eigen::Ref<Eigen::VectorXd> stateDot) const;
  // withEnergies = false may leave kineticEnergy and gravityEnergy at 0 (in the coupled
  // formulation they cost as much as a right-hand side; the elastic energy is always there).
  Observation observe(const Eigen::Ref<const Eigen::VectorXd>& state, bool withEnergies = true) const;
  double totalEnergy(const Eigen::Ref<const Eigen::VectorXd>& state) const;

  // The arm at rest at joint angles theta under gravity (coupled: the deflection solving
  // K q = -g_q; decoupled: q = 0), and the joint torques that hold it there.
  Eigen::VectorXd equilibriumState(const Eigen::Vector2d& theta) const;
  Eigen::Vector2d holdingTorque(const Eigen::Vector2d& theta) const;

  CoupledTerms coupledTerms(const Eigen::Ref<const Eigen::VectorXd>& q,
                            const Eigen::Ref<const Eigen::VectorXd>& qDot) const;

 private:
  TwoLinkParameters parameters_;
  LinkModes modes1_, modes2_;
  CoupledDynamics coupled_;  // the coupled formulation's M, h, g in closed form
  Eigen::VectorXd tipShape1_, tipSlope1_, tipShape2_, tipSlope2_;

  void decoupledDerivative(const Eigen::Ref<const Eigen::VectorXd>& state, const Eigen::Vector2d& torque,
                           Eigen::Ref<Eigen::VectorXd> stateDot) const;
  void coupledDerivative(const Eigen::Ref<const Eigen::VectorXd>& state, const Eigen::Vector2d& torque,
                         Eigen::Ref<Eigen::VectorXd> stateDot) const;
  Eigen::VectorXd elasticForce(const Eigen::Ref<const Eigen::VectorXd>& q,
                               const Eigen::Ref<const Eigen::VectorXd>& qDot) const;  // K q + C qDot
};

}  // namespace flexarm::model::two_link
