#pragma once
// The n-element flexible arm as a dynamical system: seed 000 eqs 6 and 8,
//   M qDDot + C qDot + K q = e_theta (tau - tau_coulomb(thetaDot)),
// with state x = [q; qDot] of size 2N, N = 2n + 1 (see structural_matrices.hpp for q).
#include <Eigen/Core>

#include "model/arm_parameters.hpp"
#include "model/modal_analysis.hpp"
#include "model/structural_matrices.hpp"

namespace flexarm::model {

enum class ArmOutput {
  HubAngle,         // theta, rad
  HubVelocity,      // thetaDot, rad/s
  TipDisplacement,  // y(L) = (L + r) theta + w_n, m (seed eq 1; hub radius r = 0 in the seed)
  TipDeflection,    // w_n, m
  TipVelocity,      // (L + r) thetaDot + wDot_n, m/s
  TipAcceleration,  // (L + r) thetaDDot + wDDot_n, m/s^2: depends directly on the torque
};

// True for the outputs that feed through from the torque without integration. The FMU's
// ModelStructure declares this dependency.
constexpr bool hasDirectFeedthrough(ArmOutput output) { return output == ArmOutput::TipAcceleration; }
const char* toString(ArmOutput output);

struct ArmOutputs {
  double hubAngle = 0.0;
  double hubVelocity = 0.0;
  double tipDisplacement = 0.0;
  double tipDeflection = 0.0;
  double tipVelocity = 0.0;
  double tipAcceleration = 0.0;
  double kineticEnergy = 0.0;    // J, 1/2 qDot^T M qDot
  double potentialEnergy = 0.0;  // J, 1/2 q^T K q
};

class FlexibleArm {
 public:
  // Validates the parameters (throws flexarm::Error naming the field) and assembles the model.
  explicit FlexibleArm(const ArmParameters& parameters);

  const ArmParameters& parameters() const { return parameters_; }
  int elementCount() const { return parameters_.elementCount; }
  int dofCount() const { return 2 * parameters_.elementCount + 1; }
  int stateSize() const { return 2 * dofCount(); }

  const StructuralMatrices& structuralMatrices() const { return matrices_; }
  const Eigen::MatrixXd& dampingMatrix() const { return damping_; }
  const ModalAnalysis& modes() const { return modes_; }
  // Flexible natural frequencies (undamped), ascending, Hz.
  Eigen::VectorXd flexibleFrequenciesHz() const { return modes_.flexibleFrequenciesHz(); }

  // Linear part of the state space of seed eq 8: xDot = A x + B tau (Coulomb friction excluded).
  const Eigen::MatrixXd& stateMatrix() const { return stateMatrix_; }
  const Eigen::VectorXd& inputVector() const { return inputVector_; }
  // y = C x + D tau for one output.
  Eigen::RowVectorXd outputRow(ArmOutput output) const;
  double feedthrough(ArmOutput output) const;

  bool hasCoulombFriction() const { return parameters_.hubCoulombFriction > 0.0; }
  // Smoothed Coulomb torque tau_c tanh(thetaDot / v_s), N m.
  double coulombTorque(double hubVelocity) const;

  // Full right-hand side including Coulomb friction.
  void derivative(const Eigen::Ref<const Eigen::VectorXd>& state, double torque,
                  Eigen::Ref<Eigen::VectorXd> stateDerivative) const;
  // d(derivative)/d(state), analytic.
  void jacobian(const Eigen::Ref<const Eigen::VectorXd>& state, Eigen::Ref<Eigen::MatrixXd> jacobian) const;

  ArmOutputs outputs(const Eigen::Ref<const Eigen::VectorXd>& state, double torque) const;
  // The same without the energies (left at 0), which cost O(n^2) here.
  ArmOutputs motionOutputs(const Eigen::Ref<const Eigen::VectorXd>& state, double torque) const;
  // Elastic deflection w(x) and total displacement y(x) = (x + r) theta + w(x) at 0 <= x <= L,
  // through the Hermite shape functions of the element that contains x.
  double deflectionAt(const Eigen::Ref<const Eigen::VectorXd>& state, double position) const;
  double displacementAt(const Eigen::Ref<const Eigen::VectorXd>& state, double position) const;
  double kineticEnergy(const Eigen::Ref<const Eigen::VectorXd>& state) const;
  double potentialEnergy(const Eigen::Ref<const Eigen::VectorXd>& state) const;

 private:
  Eigen::VectorXd tipSelector() const;  // c with c^T q = y(L)

  ArmParameters parameters_;
  StructuralMatrices matrices_;
  ModalAnalysis modes_;
  Eigen::MatrixXd damping_;
  Eigen::MatrixXd massInverse_;
  Eigen::MatrixXd stateMatrix_;
  Eigen::VectorXd inputVector_;
  Eigen::RowVectorXd tipAccelerationRow_;  // outputRow(TipAcceleration), so outputs() allocates nothing
  double tipAccelerationFeedthrough_ = 0.0;
};

}  // namespace flexarm::model
