#include "model/two_link/stepper.hpp"

#include "common/error.hpp"
#include "model/two_link/cvode_stepper.hpp"
#include "model/two_link/exponential_stepper.hpp"

namespace flexarm::model::two_link {
namespace {

class Exponential final : public TwoLinkStepper {
 public:
  Exponential(const TwoLinkArm& arm, const CvodeOptions& o)
      : stepper_(arm, ExponentialOptions::fromTolerance(o.relativeTolerance, o.maxStepsPerCall)) {}
  void advance(Eigen::Ref<Eigen::VectorXd> state, const Eigen::Vector2d& torque, double stepSize) override {
    stepper_.advance(state, torque, stepSize);
  }

 private:
  TwoLinkExponentialStepper stepper_;
};

class Cvode final : public TwoLinkStepper {
 public:
  Cvode(const TwoLinkArm& arm, const CvodeOptions& o) : stepper_(arm, o) {}
  void advance(Eigen::Ref<Eigen::VectorXd> state, const Eigen::Vector2d& torque, double stepSize) override {
    stepper_.advance(state, torque, stepSize);
  }

 private:
  TwoLinkCvodeStepper stepper_;
};

}  // namespace

const char* toString(TwoLinkSolver solver) { return solver == TwoLinkSolver::Exponential ? "exponential" : "cvode"; }

TwoLinkSolver twoLinkSolverFromString(const std::string& name) {
  if (name == "exponential") return TwoLinkSolver::Exponential;
  if (name == "cvode") return TwoLinkSolver::Cvode;
  throw Error(ErrorCode::InvalidArgument, "two-link solver '" + name + "' is unknown: allowed exponential, cvode");
}

std::unique_ptr<TwoLinkStepper> makeTwoLinkStepper(TwoLinkSolver solver, const TwoLinkArm& arm,
                                                   const CvodeOptions& options) {
  options.validate();
  if (solver == TwoLinkSolver::Exponential) return std::make_unique<Exponential>(arm, options);
  return std::make_unique<Cvode>(arm, options);
}

}  // namespace flexarm::model::two_link
