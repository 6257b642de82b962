#include "model/modal_zoh_stepper.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <unsupported/Eigen/MatrixFunctions>

#include "common/error.hpp"
#include "common/range_checks.hpp"

namespace flexarm::model {
namespace {

constexpr ArmOutput kOutputs[] = {ArmOutput::HubAngle,      ArmOutput::HubVelocity, ArmOutput::TipDisplacement,
                                  ArmOutput::TipDeflection, ArmOutput::TipVelocity, ArmOutput::TipAcceleration};

}  // namespace

ModalZohStepper::ModalZohStepper(const FlexibleArm& arm)
    : dofs_(arm.dofCount()), decoupled_(arm.parameters().hubViscousFriction == 0.0), scratch_(arm.stateSize()) {
  if (arm.hasCoulombFriction())
    throw Error(ErrorCode::Unsupported,
                "exact zero-order-hold stepper: not valid with Coulomb hub friction (hubCoulombFriction > 0); "
                "use the CVODE stepper");
  const Eigen::Index n = dofs_;
  const Eigen::MatrixXd& phi = arm.modes().modes;
  const Eigen::VectorXd& lambda = arm.modes().eigenvalues;
  // The same scaling as ZohStepper: the rigid-body mode takes the first flexible frequency.
  Eigen::VectorXd w(n);
  w(0) = n > 1 ? std::sqrt(std::max(lambda(1), 1.0)) : 1.0;
  for (Eigen::Index i = 1; i < n; ++i) w(i) = std::sqrt(std::max(lambda(i), 0.0));
  const Eigen::MatrixXd phiTm = phi.transpose() * arm.structuralMatrices().mass;  // Phi^-1
  fromModal_ = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  fromModal_.topLeftCorner(n, n) = phi * w.cwiseInverse().asDiagonal();
  fromModal_.bottomRightCorner(n, n) = phi;
  toModal_ = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  toModal_.topLeftCorner(n, n) = w.asDiagonal() * phiTm;
  toModal_.bottomRightCorner(n, n) = phiTm;
  modalStateMatrix_ = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  modalStateMatrix_.topRightCorner(n, n) = w.asDiagonal();
  for (Eigen::Index i = 1; i < n; ++i) modalStateMatrix_(n + i, i) = -lambda(i) / w(i);
  modalStateMatrix_.bottomRightCorner(n, n) = -phi.transpose() * arm.dampingMatrix() * phi;
  modalInput_ = toModal_ * arm.inputVector();
  outputRows_.resize(6, 2 * n);
  for (int o = 0; o < 6; ++o) {
    outputRows_.row(o) = arm.outputRow(kOutputs[o]) * fromModal_;
    feedthrough_(o) = arm.feedthrough(kOutputs[o]);
  }
  potentialWeights_ = lambda.cwiseQuotient(w.cwiseAbs2());
  cache_.reserve(kCacheSize);
}

void ModalZohStepper::toModal(const Eigen::Ref<const Eigen::VectorXd>& physical, Eigen::Ref<Eigen::VectorXd> modal) const {
  modal.noalias() = toModal_ * physical;
}

void ModalZohStepper::toPhysical(const Eigen::Ref<const Eigen::VectorXd>& modal,
                                 Eigen::Ref<Eigen::VectorXd> physical) const {
  physical.noalias() = fromModal_ * modal;
}

const ModalZohStepper::Discretisation& ModalZohStepper::discretisation(double stepSize) {
  for (std::size_t i = 0; i < cache_.size(); ++i) {
    if (cache_[i].stepSize == stepSize) {
      if (i != 0) std::rotate(cache_.begin(), cache_.begin() + static_cast<long>(i), cache_.begin() + static_cast<long>(i) + 1);
      return cache_.front();
    }
  }
  const Eigen::Index n = dofs_;
  Discretisation d;
  d.stepSize = stepSize;
  if (decoupled_) {
    // Van Loan's augmented exponential of each mode's 2x2 block and its input pair.
    d.modes.reserve(static_cast<std::size_t>(n));
    for (Eigen::Index i = 0; i < n; ++i) {
      Eigen::Matrix3d augmented = Eigen::Matrix3d::Zero();
      augmented(0, 1) = modalStateMatrix_(i, n + i);
      augmented(1, 0) = modalStateMatrix_(n + i, i);
      augmented(1, 1) = modalStateMatrix_(n + i, n + i);
      augmented(0, 2) = modalInput_(i);
      augmented(1, 2) = modalInput_(n + i);
      const Eigen::Matrix3d e = (augmented * stepSize).exp();
      d.modes.push_back({e(0, 0), e(0, 1), e(1, 0), e(1, 1), e(0, 2), e(1, 2)});
    }
  } else {
    Eigen::MatrixXd augmented = Eigen::MatrixXd::Zero(2 * n + 1, 2 * n + 1);
    augmented.topLeftCorner(2 * n, 2 * n) = modalStateMatrix_ * stepSize;
    augmented.topRightCorner(2 * n, 1) = modalInput_ * stepSize;
    const Eigen::MatrixXd e = augmented.exp();
    d.transition = e.topLeftCorner(2 * n, 2 * n);
    d.input = e.topRightCorner(2 * n, 1);
  }
  const bool finite = decoupled_ ? std::all_of(d.modes.begin(), d.modes.end(),
                                               [](const ModeStep& m) {
                                                 return std::isfinite(m.p00 + m.p01 + m.p10 + m.p11 + m.g0 + m.g1);
                                               })
                                 : d.transition.allFinite() && d.input.allFinite();
  if (!finite) throw Error(ErrorCode::SolverFailure, "exact zero-order-hold stepper: matrix exponential is not finite");
  if (cache_.size() == kCacheSize) cache_.pop_back();
  cache_.insert(cache_.begin(), std::move(d));
  return cache_.front();
}

void ModalZohStepper::advance(Eigen::Ref<Eigen::VectorXd> modal, double torque, double stepSize) {
  requireStepSize("exact zero-order-hold stepper", stepSize);
  const Discretisation& d = discretisation(stepSize);
  if (!decoupled_) {
    scratch_.noalias() = d.transition * modal;
    scratch_.noalias() += d.input * torque;
    modal = scratch_;
    return;
  }
  const Eigen::Index n = dofs_;
  for (Eigen::Index i = 0; i < n; ++i) {
    const ModeStep& m = d.modes[static_cast<std::size_t>(i)];
    const double a = modal(i), b = modal(n + i);
    modal(i) = m.p00 * a + m.p01 * b + m.g0 * torque;
    modal(n + i) = m.p10 * a + m.p11 * b + m.g1 * torque;
  }
}

ArmOutputs ModalZohStepper::motionOutputs(const Eigen::Ref<const Eigen::VectorXd>& modal, double torque) const {
  Eigen::Matrix<double, 6, 1> y = Eigen::Matrix<double, 6, 1>::Zero();
  for (Eigen::Index j = 0; j < modal.size(); ++j) y += outputRows_.col(j) * modal(j);
  ArmOutputs out;
  out.hubAngle = y(0);
  out.hubVelocity = y(1);
  out.tipDisplacement = y(2);
  out.tipDeflection = y(3);
  out.tipVelocity = y(4);
  out.tipAcceleration = y(5) + feedthrough_(5) * torque;
  return out;
}

double ModalZohStepper::kineticEnergy(const Eigen::Ref<const Eigen::VectorXd>& modal) const {
  return 0.5 * modal.tail(dofs_).squaredNorm();
}

double ModalZohStepper::potentialEnergy(const Eigen::Ref<const Eigen::VectorXd>& modal) const {
  return 0.5 * potentialWeights_.dot(modal.head(dofs_).cwiseAbs2());
}

}  // namespace flexarm::model
