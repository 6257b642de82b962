#include "model/two_link/cvode_stepper.hpp"

#include <cvode/cvode_ls.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <cmath>
#include <sstream>

#include "common/error.hpp"
#include "common/range_checks.hpp"
#include "model/sundials_vector_operations.hpp"

namespace flexarm::model::two_link {
namespace {

int rightHandSide(realtype, N_Vector y, N_Vector yDot, void* userData) {
  auto* data = static_cast<TwoLinkCvodeStepper::CallbackData*>(userData);
  const auto n = static_cast<Eigen::Index>(N_VGetLength(y));
  Eigen::Map<const Eigen::VectorXd> state(N_VGetArrayPointer(y), n);
  Eigen::Map<Eigen::VectorXd> derivative(N_VGetArrayPointer(yDot), n);
  try {
    data->arm->derivative(state, data->torque, derivative);
  } catch (const Error& e) {
    data->lastSolverMessage = e.what();
    return -1;  // unrecoverable: CVODE stops and the stepper throws
  }
  return derivative.allFinite() ? 0 : 1;  // positive: recoverable, CVODE retries with a smaller step
}

void keepSolverMessage(int, const char* module, const char* function, char* message, void* userData) {
  auto* data = static_cast<TwoLinkCvodeStepper::CallbackData*>(userData);
  data->lastSolverMessage = std::string(module) + "/" + function + ": " + message;
}

}  // namespace

TwoLinkCvodeStepper::TwoLinkCvodeStepper(const TwoLinkArm& arm, const CvodeOptions& options)
    : context_(sundials::makeContext()), storage_(Eigen::VectorXd::Zero(arm.stateSize())) {
  options.validate();
  data_.arm = &arm;
  const auto n = static_cast<sunindextype>(arm.stateSize());
  state_.reset(N_VMake_Serial(n, storage_.data(), context_.get()));
  sundials::checkNotNull(state_.get(), "N_VMake_Serial");
  sundials::useCompiledVectorOperations(state_.get());  // CVODE's vectors are clones of this one
  matrix_.reset(SUNDenseMatrix(n, n, context_.get()));
  sundials::checkNotNull(matrix_.get(), "SUNDenseMatrix");
  linearSolver_.reset(SUNLinSol_Dense(state_.get(), matrix_.get(), context_.get()));
  sundials::checkNotNull(linearSolver_.get(), "SUNLinSol_Dense");
  cvode_.reset(CVodeCreate(CV_BDF, context_.get()));  // Newton is CVODE's default nonlinear solver
  sundials::checkNotNull(cvode_.get(), "CVodeCreate");
  void* mem = cvode_.get();
  sundials::checkCvodeFlag(CVodeSetErrHandlerFn(mem, keepSolverMessage, &data_), "CVodeSetErrHandlerFn");
  sundials::checkCvodeFlag(CVodeInit(mem, rightHandSide, 0.0, state_.get()), "CVodeInit");
  sundials::checkCvodeFlag(CVodeSetUserData(mem, &data_), "CVodeSetUserData");
  sundials::checkCvodeFlag(CVodeSStolerances(mem, options.relativeTolerance, options.absoluteTolerance),
                           "CVodeSStolerances");
  sundials::checkCvodeFlag(CVodeSetLinearSolver(mem, linearSolver_.get(), matrix_.get()), "CVodeSetLinearSolver");
  // No CVodeSetJacFn: CVODE's dense difference-quotient Jacobian.
  sundials::checkCvodeFlag(CVodeSetMaxNumSteps(mem, options.maxStepsPerCall), "CVodeSetMaxNumSteps");
  sundials::checkCvodeFlag(CVodeSetMaxOrd(mem, options.maxOrder), "CVodeSetMaxOrd");
}

void TwoLinkCvodeStepper::advance(Eigen::Ref<Eigen::VectorXd> state, const Eigen::Vector2d& torque, double stepSize) {
  requireStepSize("two-link CVODE stepper", stepSize);
  if (state.size() != storage_.size())
    throw Error(ErrorCode::InvalidArgument, "two-link CVODE stepper: state has the wrong size");
  if (!state.allFinite() || !torque.allFinite())
    throw Error(ErrorCode::InvalidArgument, "two-link CVODE stepper: state or torque is not finite");
  void* mem = cvode_.get();
  storage_ = state;
  data_.torque = torque;
  data_.lastSolverMessage.clear();
  sundials::checkCvodeFlag(CVodeReInit(mem, 0.0, state_.get()), "CVodeReInit");
  sundials::checkCvodeFlag(CVodeSetStopTime(mem, stepSize), "CVodeSetStopTime");
  realtype reached = 0.0;
  sundials::checkCvodeFlag(CVode(mem, stepSize, state_.get(), &reached, CV_NORMAL), "CVode", data_.lastSolverMessage);
  long steps = 0;
  CVodeGetNumSteps(mem, &steps);
  lastInternalSteps_ = steps;
  state = storage_;
}

}  // namespace flexarm::model::two_link
