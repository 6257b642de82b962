#pragma once
// The exact zero-order-hold step of the linear arm, taken and kept in its energy-normalised modal
// coordinates (the coordinates ZohStepper takes its exponential in):
//   z = [W Phi^T M q; Phi^T M qDot],  W = diag(omega_i) (omega_1 for the rigid-body mode).
// Rayleigh and modal damping act mode by mode and leave the rigid-body mode undamped, so without
// hub viscous friction the modes decouple: a step is one 2x2 transition and input pair per mode,
// O(n), and so are the outputs (the rows of C S) and the energies
//   T = 1/2 |eta'|^2,  V = 1/2 sum lambda_i eta_i^2 = 1/2 sum (lambda_i / omega_i^2) z_i^2.
// Hub viscous friction couples the modes: then a step is the full exponential, O(n^2). Like
// ZohStepper, a step depends only on (z, torque, stepSize), with one discretisation cached per
// recent step size.
#include <Eigen/Core>
#include <vector>

#include "model/flexible_arm.hpp"

namespace flexarm::model {

class ModalZohStepper {
 public:
  // Throws flexarm::Error(Unsupported) for an arm with Coulomb friction (not linear).
  explicit ModalZohStepper(const FlexibleArm& arm);

  // True when every mode steps on its own (no hub viscous friction).
  bool decoupled() const { return decoupled_; }
  Eigen::Index stateSize() const { return 2 * dofs_; }

  // Between physical x = [q; qDot] and modal z: O(n^2), for set-up and inspection.
  void toModal(const Eigen::Ref<const Eigen::VectorXd>& physical, Eigen::Ref<Eigen::VectorXd> modal) const;
  void toPhysical(const Eigen::Ref<const Eigen::VectorXd>& modal, Eigen::Ref<Eigen::VectorXd> physical) const;

  // z(t + h) with the torque held over the step.
  void advance(Eigen::Ref<Eigen::VectorXd> modal, double torque, double stepSize);

  // The motion outputs (energies left at 0) and the energies, from z.
  ArmOutputs motionOutputs(const Eigen::Ref<const Eigen::VectorXd>& modal, double torque) const;
  double kineticEnergy(const Eigen::Ref<const Eigen::VectorXd>& modal) const;
  double potentialEnergy(const Eigen::Ref<const Eigen::VectorXd>& modal) const;

 private:
  struct ModeStep {  // [z_i; z_{N+i}] <- [p00 p01; p10 p11] [z_i; z_{N+i}] + [g0; g1] tau
    double p00, p01, p10, p11, g0, g1;
  };
  struct Discretisation {
    double stepSize = 0.0;
    std::vector<ModeStep> modes;  // decoupled
    Eigen::MatrixXd transition;   // coupled
    Eigen::VectorXd input;
  };
  const Discretisation& discretisation(double stepSize);

  static constexpr std::size_t kCacheSize = 4;
  Eigen::Index dofs_ = 0;
  bool decoupled_ = true;
  Eigen::MatrixXd toModal_, fromModal_;
  Eigen::MatrixXd modalStateMatrix_;
  Eigen::VectorXd modalInput_;
  // The output rows of C S in modal coordinates as the columns of a 6 x 2N matrix: the six outputs
  // are one pass over z, six sums carried in registers (a fifth of six separate dot products).
  Eigen::Matrix<double, 6, Eigen::Dynamic> outputRows_;
  Eigen::Matrix<double, 6, 1> feedthrough_;
  Eigen::VectorXd potentialWeights_;  // lambda_i / omega_i^2
  std::vector<Discretisation> cache_;  // most recently used first
  Eigen::VectorXd scratch_;
};

}  // namespace flexarm::model
