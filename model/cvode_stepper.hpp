#pragma once
// CVODE stepper: BDF in the arm's modal coordinates, where the Newton matrix is diagonal plus one
// rank-one term, solved in O(n) by a SUNDIALS linear solver of its own (modal_newton_solver.hpp).
// Handles the smoothed Coulomb hub friction that the exact stepper cannot.
//
// With z = [eta; eta'], eta = Phi^T M q (Phi^T M Phi = I, Phi^T K Phi = Lambda) the arm reads
//   eta'' + D eta' + Lambda eta = phi (tau - b thetaDot - tau_c tanh(thetaDot / v_s)),
//   thetaDot = phi^T eta',  phi = Phi^T e_theta,
// with D diagonal (Rayleigh or modal damping act mode by mode) and b the hub viscous friction: an
// O(n) right-hand side where the physical one is a dense 2N x 2N product, and a Newton matrix that
// needs no LU (the dense LU of the 34 x 34 matrix was 55 % of the instructions at n = 8).
// Tolerances: the physical error weights 1 / (rtol |x_j| + atol) carried to the modal components
// (setModalTolerances), so that the error test stays the one CVODE made in physical coordinates.
//
// BDF carries a history (its order, step size and Nordsieck array). A restart at every
// communication point throws it away and begins again at order 1 with a tiny step; so the stepper
// keeps it from one point to the next while the held torque stays the same (and the state handed
// in is the one it returned), and restarts where the torque changes (a discontinuity) and after
// kMaxStepsSinceRestart points. A run thus depends on the state at its last restart and the steps
// since: history() gives them and restore() replays them, so that a saved and restored FMU state
// continues bit for bit.
#include <memory>
#include <string>
#include <vector>

#include "model/flexible_arm.hpp"
#include "model/stepper.hpp"
#include "model/sundials_handles.hpp"

namespace flexarm::model {

class CvodeStepper final : public Stepper {
 public:
  CvodeStepper(const FlexibleArm& arm, const CvodeOptions& options);
  ~CvodeStepper() override;
  CvodeStepper(const CvodeStepper&) = delete;
  CvodeStepper& operator=(const CvodeStepper&) = delete;
  void advance(Eigen::Ref<Eigen::VectorXd> state, double torque, double stepSize) override;
  StepperKind kind() const override { return StepperKind::Cvode; }
  // Internal steps taken by the last advance (for benchmarks and diagnostics).
  long lastInternalStepCount() const { return lastInternalSteps_; }

  struct Step {
    double torque = 0.0;
    double stepSize = 0.0;
  };
  struct History {
    Eigen::VectorXd restartState;  // empty before the first step
    std::vector<Step> steps;       // since the restart
  };
  static constexpr std::size_t kMaxStepsSinceRestart = 1000;
  const History& history() const { return history_; }
  // Replays `history` and then continues from where it ends; `state` is the state it must reach
  // (the one saved with it): when the replay does not reach it bit for bit, the next step restarts
  // from `state` instead. Throws like advance() when the replay fails.
  void restore(const History& history, const Eigen::Ref<const Eigen::VectorXd>& state);

  // The arm in modal coordinates: everything the right-hand side and the Newton solver need.
  struct ModalSystem {
    Eigen::MatrixXd shapes;        // Phi, mass-normalised
    Eigen::MatrixXd toModal;       // Phi^T M
    Eigen::VectorXd stiffness;     // Lambda (diagonal of Phi^T K Phi)
    Eigen::VectorXd damping;       // D (diagonal of Phi^T C Phi without the hub viscous friction)
    Eigen::VectorXd hub;           // phi = Phi^T e_theta
    double viscousFriction = 0.0;  // b
    double coulombFriction = 0.0;  // tau_c
    double coulombVelocityScale = 1.0;  // v_s
    double frictionTorque(double hubVelocity) const;  // b thetaDot + tau_c tanh(thetaDot / v_s)
    double frictionSlope(double hubVelocity) const;   // its derivative
  };
  struct CallbackData {
    const ModalSystem* system = nullptr;
    double torque = 0.0;
    const Eigen::VectorXd* weights = nullptr;  // CVODE's error weights, per modal component
    std::string lastSolverMessage;  // CVODE's own error text, reported in the thrown Error
  };
  struct NewtonSolver;  // the O(n) linear solver, in the .cpp

 private:
  // Destruction runs bottom-up: the context is declared first so it outlives every handle.
  sundials::Context context_;
  ModalSystem system_;
  CallbackData data_;
  std::unique_ptr<NewtonSolver> newton_;
  Eigen::VectorXd storage_;  // modal z; the N_Vector below is a view over this Eigen storage
  Eigen::VectorXd weights_;             // per modal component, set at each communication step
  Eigen::MatrixXd squaredShapes_;       // (Phi_ji^2)^T
  Eigen::VectorXd physical_;            // scratch
  sundials::Vector state_;
  sundials::LinearSolver linearSolver_;
  sundials::CvodeMemory cvode_;
  CvodeOptions options_;
  long lastInternalSteps_ = 0;

  void restart(const Eigen::Ref<const Eigen::VectorXd>& state);  // physical state
  void integrate(double torque, double stepSize);  // from time_ to time_ + stepSize, into storage_
  void toPhysical(Eigen::Ref<Eigen::VectorXd> state) const;      // from storage_
  void setModalTolerances();
  double time_ = 0.0;  // integration time since the last restart
  double lastTorque_ = 0.0;
  bool continuing_ = false;
  Eigen::VectorXd lastReturned_;
  History history_;
};

}  // namespace flexarm::model
