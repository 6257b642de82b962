#pragma once
// A second discretisation of the coupled two-link arm (issue 21, docs/two_link.md "A second
// method"): each link as n Hermite-cubic Bernoulli-Euler elements (model/beam_element.hpp, as the
// single-link model), clamped at its joint, in place of the assumed modes of link_modes.hpp. The
// kinematics are the coupled formulation's (arm.hpp): points of link 1 at R(theta1) [x, w1(x)],
// of link 2 at elbow + R(theta1 + w1'(l1) + theta2) [x, w2(x)], no foreshortening; motor 2 and the
// payload lumped at the tips, the turning bodies as in arm.cpp. The elastic energy is
// 1/2 int EI w''^2 over the elements; there is no structural damping (the assumed-mode damping
// c_j q' acts on modal coordinates that have no counterpart here), so it is compared with an
// undamped TwoLinkArm.
//
// Coordinates: [theta1, theta2, link 1's nodal (w, w') at nodes 1..n, link 2's likewise].
#include <Eigen/Dense>
#include <array>
#include <vector>

#include "model/two_link/arm.hpp"
#include "model/two_link/parameters.hpp"

namespace flexarm::model::two_link {

class FiniteElementTwoLinkArm {
 public:
  FiniteElementTwoLinkArm(const TwoLinkParameters& parameters, int elementsPerLink);  // validates

  int elementsPerLink() const { return elements_; }
  Eigen::Index coordinateCount() const { return 2 + 4 * elements_; }
  Eigen::Index stateSize() const { return 2 * coordinateCount(); }

  // M(q) qDDot + h + g + K q = [tau1, tau2, 0...].
  void derivative(const Eigen::Ref<const Eigen::VectorXd>& state, const Eigen::Vector2d& torque,
                  Eigen::Ref<Eigen::VectorXd> stateDot) const;
  // At rest at `theta`, statically deflected (K q = -g_q(q)).
  Eigen::VectorXd equilibriumState(const Eigen::Vector2d& theta) const;
  Eigen::Vector2d tipDeflection(const Eigen::Ref<const Eigen::VectorXd>& state) const;  // m, across each link
  // Natural frequencies (rad/s, ascending) with both joints locked at `theta`, about the undeformed
  // arm and without gravity: the generalised eigenproblem of the elastic blocks of K and M.
  Eigen::VectorXd lockedJointFrequencies(const Eigen::Vector2d& theta) const;
  // The largest frequency of the whole arm, joints free (sqrt of the largest eigenvalue of M^-1 K at
  // rest; it is above the locked-joint ones): sets the explicit step of integrate().
  double highestFrequency() const { return highestFrequency_; }

  Eigen::MatrixXd massMatrix(const Eigen::Ref<const Eigen::VectorXd>& q) const;
  // M(q), h(q, qDot) and g(q) of the Lagrangian, as TwoLinkArm::coupledTerms gives them (no gravity energy).
  CoupledTerms coupledTerms(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& qDot) const;
  // K over all coordinates (zero in the joint rows and columns).
  Eigen::MatrixXd stiffnessMatrix() const;

 private:
  // A point of a link: w(x) = sum_a value[a] nodal[dof[a]] over the 4 Hermite functions of its
  // element (dof -1 at the clamp), so that each particle's Jacobian has at most 8 columns.
  struct Particle {
    double x, mass;
    std::array<int, 4> dof;
    Eigen::Vector4d value;
  };
  struct Terms {
    Eigen::MatrixXd mass;
    Eigen::VectorXd velocity, gravity;
  };
  Terms terms(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& qDot) const;

  TwoLinkParameters parameters_;
  int elements_ = 0;
  std::vector<Particle> link1_, link2_;
  Eigen::RowVectorXd tipShape1_, tipSlope1_, tipShape2_, tipSlope2_;
  Eigen::MatrixXd stiffness1_, stiffness2_;  // 2n x 2n
  double highestFrequency_ = 0.0;
};

// Classical RK4 of the FE arm over `duration` with the torques held, in equal substeps no longer than
// 1.8 / highestFrequency() (RK4 is stable to 2.8 / omega on an undamped oscillator).
void integrate(const FiniteElementTwoLinkArm& arm, Eigen::Ref<Eigen::VectorXd> state, const Eigen::Vector2d& torque,
               double duration);

}  // namespace flexarm::model::two_link
