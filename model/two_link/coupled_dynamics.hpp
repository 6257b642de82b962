#pragma once
// The coupled formulation's Lagrangian terms (docs/two_link.md, De Luca & Siciliano 1991) in
// closed form. The particle sums M = sum m J^T J, h = sum m J^T (dJ/dt qDot) and
// g = sum m g dy/dq over a link's points reduce, because a point moves linearly with the modal
// coordinates (no foreshortening) and rotations preserve dot products, to six moments per link,
//   sum m,  sum m x,  sum m x^2,  sum m phi,  sum m x phi,  sum m phi phi^T,
// and the rotation beta = u_1'(l_1) + theta2 of link 2 against link 1. That is O(n^2) work without
// allocation, where the particle sums cost 50 Jacobians of 2 x (2 + 2n) each; the moments are the
// same 24-point Gauss-Legendre sums (plus the lumped masses), so both give the same terms to
// round-off (tests/model/two_link_arm_test.cpp checks them against an independent Lagrangian).
#include <Eigen/Dense>

#include "model/two_link/link_modes.hpp"
#include "model/two_link/parameters.hpp"

namespace flexarm::model::two_link {

constexpr int kMaxModes = 4;  // TwoLinkParameters::modeCount is 1..4
constexpr int kMaxCoordinates = 2 + 2 * kMaxModes;
// Fixed-capacity storage: nothing on the heap in the right-hand side.
using CoordinateVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxCoordinates, 1>;
using CoordinateMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxCoordinates, kMaxCoordinates>;
using ModeVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxModes, 1>;
using ModeMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxModes, kMaxModes>;

// Sums over the points of one link (quadrature points and lumped masses), x along the link.
struct LinkMoments {
  double mass = 0.0;          // kg, sum m
  double firstMoment = 0.0;   // kg m, sum m x
  double secondMoment = 0.0;  // kg m^2, sum m x^2
  ModeVector shapeSum;        // kg, sum m phi(x)
  ModeVector shapeMoment;     // kg m, sum m x phi(x)
  ModeMatrix shapeGram;       // kg, sum m phi(x) phi(x)^T
};

// M(q) qDDot + h(q, qDot) + g(q) + K q + C qDot = [tau1, tau2, 0...] over [theta1, theta2, q1, q2].
struct CoupledEvaluation {
  CoordinateMatrix mass;
  CoordinateVector velocity;  // h: Coriolis and centrifugal
  CoordinateVector gravity;   // g = dV_gravity/dq
  double gravityEnergy = 0.0;
};

class CoupledDynamics {
 public:
  CoupledDynamics() = default;
  // Link 1 carries actuator 2 as a lumped mass at its tip, link 2 the payload; both links are
  // distributed bodies (link 2 is not a tip mass of link 1 here), integrated by 24-point
  // Gauss-Legendre.
  CoupledDynamics(const TwoLinkParameters& parameters, const LinkModes& link1, const LinkModes& link2);

  // q and qDot of size 2 + 2n.
  void evaluate(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& qDot,
                CoupledEvaluation& out) const;
  // The right-hand side xDot = f(x, tau) of the coupled formulation, x = [q; qDot] of size 4 + 4n:
  // qDDot = M^-1 ([tau; 0] - h - g - K q - C qDot), with K q + C qDot of seed eq 39 times m_ij.
  void derivative(const Eigen::Ref<const Eigen::VectorXd>& state, const Eigen::Vector2d& torque,
                  Eigen::Ref<Eigen::VectorXd> stateDot) const;

  // 1/2 qDot' M(q) qDot and the gravity energy at x = [q; qDot], without the rest of evaluate().
  void energies(const Eigen::Ref<const Eigen::VectorXd>& state, double& kinetic, double& gravity) const;

  const LinkMoments& moments(int link) const { return link == 1 ? link1_ : link2_; }

  // The same at a mode count fixed at compile time (N = 1..4): fixed-size storage throughout.
  template <int N>
  struct Fixed {
    Eigen::Matrix<double, 2 + 2 * N, 2 + 2 * N> mass;
    Eigen::Matrix<double, 2 + 2 * N, 1> velocity, gravity;
    double gravityEnergy = 0.0;
  };
  template <int N>
  void evaluateFixed(const double* q, const double* qDot, Fixed<N>& out) const;
  template <int N>
  void derivativeFixed(const double* state, const Eigen::Vector2d& torque, double* stateDot) const;

 private:
  int modeCount_ = 0;
  double link1Length_ = 0.0, gravity_ = 0.0;
  LinkMoments link1_, link2_;
  ModeVector tipShape1_, tipSlope1_;
  CoordinateMatrix turningBodies_;  // sum J a a^T of the bodies that only turn (hubs, housing, payload)
  CoordinateVector stiffness_, damping_;  // K and C on the diagonal (zero on the joints)
};

}  // namespace flexarm::model::two_link
