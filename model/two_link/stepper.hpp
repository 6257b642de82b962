#pragma once
// One interface over the two-link arm's integrators, chosen by the plant FMU's `solver` parameter:
// both advance the state over a communication step with the joint torques held, and both depend
// only on (state, torques, step size), so that an FMU state is the state vector alone.
#include <Eigen/Core>
#include <memory>
#include <string>

#include "model/stepper.hpp"

namespace flexarm::model::two_link {

class TwoLinkArm;

enum class TwoLinkSolver {
  Exponential,  // exprb43 about the nearest grid pose (exponential_stepper.hpp), the default
  Cvode,        // CVODE BDF at the given tolerances (cvode_stepper.hpp), the reference
};

class TwoLinkStepper {
 public:
  virtual ~TwoLinkStepper() = default;
  // Advances `state` from t to t + stepSize; `state` is unchanged when it throws flexarm::Error.
  virtual void advance(Eigen::Ref<Eigen::VectorXd> state, const Eigen::Vector2d& torque, double stepSize) = 0;
};

const char* toString(TwoLinkSolver solver);
TwoLinkSolver twoLinkSolverFromString(const std::string& name);  // "exponential" or "cvode"

// The arm must outlive the stepper. The exponential stepper takes its substep from the relative
// tolerance (ExponentialOptions::fromTolerance) and at most maxStepsPerCall substeps.
std::unique_ptr<TwoLinkStepper> makeTwoLinkStepper(TwoLinkSolver solver, const TwoLinkArm& arm,
                                                   const CvodeOptions& options);

}  // namespace flexarm::model::two_link
