#pragma once
// CVODE for the two-link arm: BDF with Newton iterations and a dense direct linear solver; the
// Jacobian is CVODE's own difference-quotient one (the coupled equations' analytic Jacobian would
// need dM/dq, and the DQ Jacobian costs 2(2+2n) right-hand sides only when CVODE refreshes it).
// Every call restarts the integrator from the state it is given, so the result depends only on
// (state, torques, step size): a saved and restored FMU state continues bit for bit.
#include <Eigen/Dense>
#include <string>

#include "model/stepper.hpp"
#include "model/sundials_handles.hpp"
#include "model/two_link/arm.hpp"

namespace flexarm::model::two_link {

class TwoLinkCvodeStepper {
 public:
  TwoLinkCvodeStepper(const TwoLinkArm& arm, const CvodeOptions& options);
  // Advances `state` from t to t + stepSize with the joint torques held; throws flexarm::Error
  // (SolverFailure) naming the CVODE function and flag when the integration fails.
  void advance(Eigen::Ref<Eigen::VectorXd> state, const Eigen::Vector2d& torque, double stepSize);
  long lastInternalStepCount() const { return lastInternalSteps_; }

  struct CallbackData {
    const TwoLinkArm* arm = nullptr;
    Eigen::Vector2d torque = Eigen::Vector2d::Zero();
    std::string lastSolverMessage;
  };

 private:
  // Destruction runs bottom-up: the context is declared first so it outlives every handle.
  sundials::Context context_;
  CallbackData data_;
  Eigen::VectorXd storage_;  // the N_Vector below is a view over this Eigen storage
  sundials::Vector state_;
  sundials::Matrix matrix_;
  sundials::LinearSolver linearSolver_;
  sundials::CvodeMemory cvode_;
  long lastInternalSteps_ = 0;
};

}  // namespace flexarm::model::two_link
