#pragma once
// The two-link arm's default integrator: the exponential Rosenbrock-type method exprb43
// (Hochbruck, Ostermann & Schweitzer 2009: three stages, fourth order with the exact Jacobian) with
// its linear operator L frozen at the arm's linearisation about the nearest pose of a grid:
//   x' = f(x, tau) = L x + g(x),   L = df/dx at rest at (theta1, theta2) rounded to the grid, under
//   the torques that hold it there.
// The linear part, which carries the fast and lightly damped modes (up to 1250 rad/s on the default
// arm), is advanced exactly through the phi functions of hL; only the remainder g, smooth and slow
// (gravity, Coriolis and centrifugal terms, the change of the mass matrix with the pose), is
// approximated. Three right-hand sides per step where CVODE takes 20 to 35 BDF steps at its default
// tolerance, and no history: a step depends only on (state, torques, step size), so a saved and
// restored FMU state continues bit for bit and a reset needs nothing. The phi functions of each
// visited grid pose are kept (a few kilobytes each), so a manoeuvre computes them a few times only.
// The comparison with CVODE and ARKODE, and the accuracy against a reference, are in
// docs/two_link.md.
#include <Eigen/Core>
#include <memory>

#include "model/two_link/arm.hpp"

namespace flexarm::model::two_link {

struct ExponentialOptions {
  double maxInternalStep = 1e-3;  // s: a communication step is cut into equal substeps of at most this
  double poseGrid = 0.1;          // rad: the grid of joint angles at which L is linearised
  long maxSubsteps = 500000;      // per communication step

  // The method's error against a reference falls as the square of its step (its order with the
  // frozen L; docs/two_link.md): a relative tolerance r gives substeps of 1 ms * sqrt(r / 1e-8),
  // which at the default 1e-8 is as accurate as CVODE at that tolerance or better.
  static ExponentialOptions fromTolerance(double relativeTolerance, long maxSubsteps);
  void validate() const;
};

class TwoLinkExponentialStepper {
 public:
  // The arm must outlive the stepper.
  TwoLinkExponentialStepper(const TwoLinkArm& arm, const ExponentialOptions& options = {});
  ~TwoLinkExponentialStepper();
  TwoLinkExponentialStepper(const TwoLinkExponentialStepper&) = delete;
  TwoLinkExponentialStepper& operator=(const TwoLinkExponentialStepper&) = delete;

  // Advances `state` from t to t + stepSize with the joint torques held; `state` is unchanged when
  // it throws flexarm::Error (InvalidArgument for bad arguments, SolverFailure when the result is
  // not finite or the linearisation fails).
  void advance(Eigen::Ref<Eigen::VectorXd> state, const Eigen::Vector2d& torque, double stepSize);

  long lastSubstepCount() const { return lastSubsteps_; }
  long linearisationCount() const;  // phi-function sets computed so far (for benchmarks)

  class Core;  // the method at a fixed state size, in the .cpp

 private:
  const TwoLinkArm& arm_;
  ExponentialOptions options_;
  std::unique_ptr<Core> core_;
  long lastSubsteps_ = 0;
};

}  // namespace flexarm::model::two_link
