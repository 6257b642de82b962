#include "model/cvode_stepper.hpp"

#include <cvode/cvode_ls.h>
#include <sundials/sundials_linearsolver.h>

#include <cmath>
#include <sstream>

#include "common/error.hpp"
#include "common/range_checks.hpp"
#include "model/sundials_vector_operations.hpp"

namespace flexarm::model {

double CvodeStepper::ModalSystem::frictionTorque(double hubVelocity) const {
  double t = viscousFriction * hubVelocity;
  if (coulombFriction > 0.0) t += coulombFriction * std::tanh(hubVelocity / coulombVelocityScale);
  return t;
}

double CvodeStepper::ModalSystem::frictionSlope(double hubVelocity) const {
  double s = viscousFriction;
  if (coulombFriction > 0.0) {
    const double sech = 1.0 / std::cosh(hubVelocity / coulombVelocityScale);
    s += coulombFriction / coulombVelocityScale * sech * sech;
  }
  return s;
}

// The Newton system (I - gamma J) [x; y] = [r1; r2] of the modal arm, J = [0 I; -Lambda, -D - s phi phi^T]
// with s the friction slope at the last set-up: x = r1 + gamma y and
//   (G + gamma s phi phi^T) y = r2 - gamma Lambda r1,   G = I + gamma D + gamma^2 Lambda (diagonal),
// solved by Sherman-Morrison. A SUNDIALS "matrix-embedded" linear solver: CVODE hands it no
// matrix; it asks CVODE for the current gamma at each solve and for the state at each set-up.
struct CvodeStepper::NewtonSolver {
  const ModalSystem* system = nullptr;
  void* cvode = nullptr;
  double slope = 0.0;
  // G^-1, G^-1 phi and 1 + gamma s phi^T G^-1 phi for the gamma and s they were computed at.
  Eigen::VectorXd diagonalInverse, hubScaled;
  double denominator = 1.0, forGamma = -1.0, forSlope = -1.0;

  static NewtonSolver& of(SUNLinearSolver s) { return *static_cast<NewtonSolver*>(s->content); }

  static SUNLinearSolver_Type type(SUNLinearSolver) { return SUNLINEARSOLVER_MATRIX_EMBEDDED; }

  static int setup(SUNLinearSolver s, SUNMatrix) {
    NewtonSolver& n = of(s);
    N_Vector y = nullptr;
    if (CVodeGetCurrentState(n.cvode, &y) != CV_SUCCESS || y == nullptr) return SUNLS_MEM_FAIL;
    const auto size = static_cast<Eigen::Index>(N_VGetLength(y));
    const Eigen::Map<const Eigen::VectorXd> z(N_VGetArrayPointer(y), size);
    n.slope = n.system->frictionSlope(n.system->hub.dot(z.tail(size / 2)));
    return std::isfinite(n.slope) ? SUNLS_SUCCESS : SUNLS_PACKAGE_FAIL_REC;
  }

  static int solve(SUNLinearSolver s, SUNMatrix, N_Vector xVector, N_Vector bVector, realtype) {
    NewtonSolver& n = of(s);
    double gamma = 0.0;
    if (CVodeGetCurrentGamma(n.cvode, &gamma) != CV_SUCCESS) return SUNLS_MEM_FAIL;
    const ModalSystem& m = *n.system;
    const Eigen::Index dofs = m.hub.size();
    const Eigen::Map<const Eigen::VectorXd> b(N_VGetArrayPointer(bVector), 2 * dofs);
    Eigen::Map<Eigen::VectorXd> x(N_VGetArrayPointer(xVector), 2 * dofs);
    const double gs = gamma * n.slope;
    if (gamma != n.forGamma || n.slope != n.forSlope) {  // gamma changes with the step and the order only
      n.diagonalInverse = (1.0 + gamma * m.damping.array() + gamma * gamma * m.stiffness.array()).inverse();
      n.hubScaled = n.diagonalInverse.cwiseProduct(m.hub);
      n.denominator = 1.0 + gs * m.hub.dot(n.hubScaled);
      n.forGamma = gamma;
      n.forSlope = n.slope;
    }
    // y = G^-1 c - G^-1 phi (gamma s phi^T G^-1 c) / (1 + gamma s phi^T G^-1 phi)
    auto y = x.tail(dofs);
    y = n.diagonalInverse.cwiseProduct(b.tail(dofs) - gamma * m.stiffness.cwiseProduct(b.head(dofs)));
    y -= (gs * m.hub.dot(y) / n.denominator) * n.hubScaled;
    x.head(dofs) = b.head(dofs) + gamma * y;
    return std::isfinite(x.sum()) ? SUNLS_SUCCESS : SUNLS_PACKAGE_FAIL_REC;  // a NaN or inf anywhere
  }

  static int free(SUNLinearSolver s) {
    s->content = nullptr;  // owned by the stepper
    SUNLinSolFreeEmpty(s);
    return SUNLS_SUCCESS;
  }
};

namespace {

int rightHandSide(realtype, N_Vector y, N_Vector yDot, void* userData) {
  auto* data = static_cast<CvodeStepper::CallbackData*>(userData);
  const CvodeStepper::ModalSystem& m = *data->system;
  const Eigen::Index dofs = m.hub.size();
  const Eigen::Map<const Eigen::VectorXd> z(N_VGetArrayPointer(y), 2 * dofs);
  Eigen::Map<Eigen::VectorXd> zDot(N_VGetArrayPointer(yDot), 2 * dofs);
  const auto eta = z.head(dofs), rate = z.tail(dofs);
  // Seed 000 eq 6 with the hub friction, mode by mode: the torque acts through phi = Phi^T e_theta.
  const double net = data->torque - m.frictionTorque(m.hub.dot(rate));
  zDot.head(dofs) = rate;
  zDot.tail(dofs) = net * m.hub - m.stiffness.cwiseProduct(eta) - m.damping.cwiseProduct(rate);
  // A NaN or inf anywhere makes the sum one. Positive: recoverable, CVODE retries with a smaller step.
  return std::isfinite(zDot.sum()) ? 0 : 1;
}

// CVODE's error weights: the ones setModalTolerances computed for this communication step.
int errorWeights(N_Vector, N_Vector weights, void* userData) {
  const auto* data = static_cast<CvodeStepper::CallbackData*>(userData);
  Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(weights), data->weights->size()) = *data->weights;
  return 0;
}

void keepSolverMessage(int, const char* module, const char* function, char* message, void* userData) {
  auto* data = static_cast<CvodeStepper::CallbackData*>(userData);
  data->lastSolverMessage = std::string(module) + "/" + function + ": " + message;
}

// Phi^T X Phi must be diagonal (up to `what`'s round-off); returns its diagonal.
Eigen::VectorXd modalDiagonal(const Eigen::MatrixXd& modal, const char* what) {
  const Eigen::VectorXd diagonal = modal.diagonal();
  const double scale = std::max(modal.cwiseAbs().maxCoeff(), 1e-300);
  const double offDiagonal = (modal - Eigen::MatrixXd(diagonal.asDiagonal())).cwiseAbs().maxCoeff();
  if (offDiagonal > 1e-8 * scale)
    throw Error(ErrorCode::Unsupported, std::string("CVODE stepper: the ") + what +
                                            " does not act mode by mode (off-diagonal " + std::to_string(offDiagonal / scale) +
                                            " of its largest modal entry)");
  return diagonal;
}

CvodeStepper::ModalSystem modalSystem(const FlexibleArm& arm) {
  const ArmParameters& p = arm.parameters();
  CvodeStepper::ModalSystem m;
  m.shapes = arm.modes().modes;
  m.toModal = m.shapes.transpose() * arm.structuralMatrices().mass;
  m.stiffness = modalDiagonal(m.shapes.transpose() * arm.structuralMatrices().stiffness * m.shapes, "stiffness");
  m.stiffness(0) = 0.0;  // the rigid-body mode: K Phi_0 = 0 up to the eigensolver's round-off
  m.hub = m.shapes.row(kHubAngleDof).transpose();
  m.viscousFriction = p.hubViscousFriction;
  const Eigen::MatrixXd damping = m.shapes.transpose() * arm.dampingMatrix() * m.shapes -
                                  m.viscousFriction * m.hub * m.hub.transpose();
  m.damping = modalDiagonal(damping, "structural damping");
  m.coulombFriction = p.hubCoulombFriction;
  m.coulombVelocityScale = p.coulombVelocityScale;
  return m;
}

}  // namespace

void CvodeOptions::validate() const {
  auto fail = [](const std::string& what) { throw Error(ErrorCode::InvalidArgument, what); };
  if (!(relativeTolerance >= 1e-14 && relativeTolerance <= 1e-1))
    fail("CvodeOptions.relativeTolerance = " + std::to_string(relativeTolerance) +
         " is out of range: allowed 1e-14 <= relativeTolerance <= 0.1");
  if (!(absoluteTolerance > 0.0 && absoluteTolerance <= 1.0))
    fail("CvodeOptions.absoluteTolerance = " + std::to_string(absoluteTolerance) +
         " is out of range: allowed 0 < absoluteTolerance <= 1");
  if (maxStepsPerCall < 1 || maxStepsPerCall > 100000000)
    fail("CvodeOptions.maxStepsPerCall = " + std::to_string(maxStepsPerCall) +
         " is out of range: allowed 1 <= maxStepsPerCall <= 1e8");
  if (maxOrder < 1 || maxOrder > 5)
    fail("CvodeOptions.maxOrder = " + std::to_string(maxOrder) + " is out of range: allowed 1 <= maxOrder <= 5");
}

CvodeStepper::CvodeStepper(const FlexibleArm& arm, const CvodeOptions& options)
    : context_(sundials::makeContext()), options_(options) {
  options.validate();
  system_ = modalSystem(arm);
  data_.system = &system_;
  const Eigen::Index dofs = arm.dofCount();
  storage_ = Eigen::VectorXd::Zero(2 * dofs);
  weights_ = Eigen::VectorXd::Constant(2 * dofs, 1.0 / options.absoluteTolerance);
  data_.weights = &weights_;
  squaredShapes_ = system_.shapes.cwiseAbs2().transpose();
  physical_ = Eigen::VectorXd::Zero(2 * dofs);
  const auto n = static_cast<sunindextype>(2 * dofs);
  state_.reset(N_VMake_Serial(n, storage_.data(), context_.get()));
  sundials::checkNotNull(state_.get(), "N_VMake_Serial");
  sundials::useCompiledVectorOperations(state_.get());  // CVODE's vectors are clones of this one
  newton_ = std::make_unique<NewtonSolver>();
  newton_->system = &system_;
  linearSolver_.reset(SUNLinSolNewEmpty(context_.get()));
  sundials::checkNotNull(linearSolver_.get(), "SUNLinSolNewEmpty");
  linearSolver_->content = newton_.get();
  linearSolver_->ops->gettype = &NewtonSolver::type;
  linearSolver_->ops->setup = &NewtonSolver::setup;
  linearSolver_->ops->solve = &NewtonSolver::solve;
  linearSolver_->ops->free = &NewtonSolver::free;
  cvode_.reset(CVodeCreate(CV_BDF, context_.get()));
  sundials::checkNotNull(cvode_.get(), "CVodeCreate");
  void* mem = cvode_.get();
  newton_->cvode = mem;
  sundials::checkCvodeFlag(CVodeSetErrHandlerFn(mem, keepSolverMessage, &data_), "CVodeSetErrHandlerFn");
  sundials::checkCvodeFlag(CVodeInit(mem, rightHandSide, 0.0, state_.get()), "CVodeInit");
  sundials::checkCvodeFlag(CVodeSetUserData(mem, &data_), "CVodeSetUserData");
  sundials::checkCvodeFlag(CVodeWFtolerances(mem, errorWeights), "CVodeWFtolerances");
  sundials::checkCvodeFlag(CVodeSetLinearSolver(mem, linearSolver_.get(), nullptr), "CVodeSetLinearSolver");
  sundials::checkCvodeFlag(CVodeSetMaxNumSteps(mem, options.maxStepsPerCall), "CVodeSetMaxNumSteps");
  sundials::checkCvodeFlag(CVodeSetMaxOrd(mem, options.maxOrder), "CVodeSetMaxOrd");
}

CvodeStepper::~CvodeStepper() = default;

void CvodeStepper::restart(const Eigen::Ref<const Eigen::VectorXd>& state) {
  const Eigen::Index dofs = system_.hub.size();
  storage_.head(dofs).noalias() = system_.toModal * state.head(dofs);
  storage_.tail(dofs).noalias() = system_.toModal * state.tail(dofs);
  sundials::checkCvodeFlag(CVodeReInit(cvode_.get(), 0.0, state_.get()), "CVodeReInit");
  time_ = 0.0;
  history_.restartState = state;
  history_.steps.clear();
}

void CvodeStepper::toPhysical(Eigen::Ref<Eigen::VectorXd> state) const {
  const Eigen::Index dofs = system_.hub.size();
  state.head(dofs).noalias() = system_.shapes * storage_.head(dofs);
  state.tail(dofs).noalias() = system_.shapes * storage_.tail(dofs);
}

// CVODE's error weights in physical coordinates, w_j = 1 / (rtol |x_j| + atol), carried to the
// modal components by the diagonal of Phi^T W^2 Phi (an error e_i in component i alone moves x by
// Phi_i e_i), from the state at the start of each communication step: the norm CVODE applied to the
// physical state, without its cross terms between modes.
void CvodeStepper::setModalTolerances() {
  const Eigen::Index dofs = system_.hub.size();
  toPhysical(physical_);
  const auto weights = [&](Eigen::Index offset) {
    const Eigen::VectorXd w = (options_.relativeTolerance * physical_.segment(offset, dofs).cwiseAbs().array() +
                               options_.absoluteTolerance).inverse().square().matrix();
    weights_.segment(offset, dofs) = (squaredShapes_ * w).cwiseSqrt();
  };
  weights(0);
  weights(dofs);
}

void CvodeStepper::integrate(double torque, double stepSize) {
  void* mem = cvode_.get();
  setModalTolerances();
  data_.torque = torque;
  data_.lastSolverMessage.clear();
  const double end = time_ + stepSize;
  long stepsBefore = 0;
  CVodeGetNumSteps(mem, &stepsBefore);
  sundials::checkCvodeFlag(CVodeSetStopTime(mem, end), "CVodeSetStopTime");
  realtype reached = 0.0;
  const int flag = CVode(mem, end, state_.get(), &reached, CV_NORMAL);
  sundials::checkCvodeFlag(flag, "CVode", data_.lastSolverMessage);
  long steps = 0;
  CVodeGetNumSteps(mem, &steps);
  lastInternalSteps_ = steps - stepsBefore;
  time_ = end;
  history_.steps.push_back({torque, stepSize});
}

void CvodeStepper::advance(Eigen::Ref<Eigen::VectorXd> state, double torque, double stepSize) {
  requireStepSize("CVODE stepper", stepSize);
  if (state.size() != storage_.size())
    throw Error(ErrorCode::InvalidArgument, "CVODE stepper: state has the wrong size");
  const bool keepHistory = continuing_ && torque == lastTorque_ &&
                           history_.steps.size() < kMaxStepsSinceRestart && state == lastReturned_;
  continuing_ = false;  // until this step has succeeded
  if (!keepHistory) restart(state);
  integrate(torque, stepSize);
  toPhysical(state);
  lastReturned_ = state;
  lastTorque_ = torque;
  continuing_ = true;
}

void CvodeStepper::restore(const History& history, const Eigen::Ref<const Eigen::VectorXd>& state) {
  continuing_ = false;
  if (history.restartState.size() != storage_.size() || history.steps.empty() ||
      history.steps.size() > kMaxStepsSinceRestart)
    return;  // nothing to replay: the next step restarts from the state it is given
  restart(history.restartState);
  for (const Step& step : history.steps) integrate(step.torque, step.stepSize);
  Eigen::VectorXd reached(state.size());
  toPhysical(reached);
  if (reached != state) return;  // not reproduced: restart from `state` at the next step
  lastReturned_ = state;
  lastTorque_ = history.steps.back().torque;
  continuing_ = true;
}

}  // namespace flexarm::model
