#include "model/zoh_stepper.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <unsupported/Eigen/MatrixFunctions>

#include "common/error.hpp"
#include "common/range_checks.hpp"

namespace flexarm::model {

ZohStepper::ZohStepper(const FlexibleArm& arm)
    : arm_(arm), modal_(arm), modalState_(arm.stateSize()), lastReturned_(arm.stateSize()) {
  const int n = arm.dofCount();
  const Eigen::MatrixXd& phi = arm.modes().modes;
  const Eigen::VectorXd& lambda = arm.modes().eigenvalues;
  Eigen::VectorXd w(n);
  w(0) = n > 1 ? std::sqrt(std::max(lambda(1), 1.0)) : 1.0;  // rigid mode: any scale, the first flexible one balances
  for (int i = 1; i < n; ++i) w(i) = std::sqrt(std::max(lambda(i), 0.0));
  const Eigen::MatrixXd phiTm = phi.transpose() * arm.structuralMatrices().mass;  // Phi^-1, as Phi^T M Phi = I
  fromModal_ = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  fromModal_.topLeftCorner(n, n) = phi * w.cwiseInverse().asDiagonal();
  fromModal_.bottomRightCorner(n, n) = phi;
  toModal_ = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  toModal_.topLeftCorner(n, n) = w.asDiagonal() * phiTm;
  toModal_.bottomRightCorner(n, n) = phiTm;
  modalStateMatrix_ = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  modalStateMatrix_.topRightCorner(n, n) = w.asDiagonal();
  for (int i = 1; i < n; ++i) modalStateMatrix_(n + i, i) = -lambda(i) / w(i);  // K Phi_0 = 0: rigid entry stays 0
  modalStateMatrix_.bottomRightCorner(n, n) = -phi.transpose() * arm.dampingMatrix() * phi;
  modalInput_ = toModal_ * arm.inputVector();
  cache_.reserve(kCacheSize);
}

const ZohStepper::Discretisation& ZohStepper::discretisation(double stepSize) {
  for (std::size_t i = 0; i < cache_.size(); ++i) {
    if (cache_[i].stepSize == stepSize) {
      if (i != 0) std::rotate(cache_.begin(), cache_.begin() + static_cast<long>(i), cache_.begin() + static_cast<long>(i) + 1);
      return cache_.front();
    }
  }
  const int n = arm_.stateSize();
  Eigen::MatrixXd augmented = Eigen::MatrixXd::Zero(n + 1, n + 1);
  augmented.topLeftCorner(n, n) = modalStateMatrix_ * stepSize;
  augmented.topRightCorner(n, 1) = modalInput_ * stepSize;
  const Eigen::MatrixXd exponential = augmented.exp();
  if (!exponential.allFinite())
    throw Error(ErrorCode::SolverFailure, "exact zero-order-hold stepper: matrix exponential is not finite");
  Discretisation d{stepSize, fromModal_ * exponential.topLeftCorner(n, n) * toModal_,
                   fromModal_ * exponential.topRightCorner(n, 1)};
  if (cache_.size() == kCacheSize) cache_.pop_back();
  cache_.insert(cache_.begin(), std::move(d));
  return cache_.front();
}

void ZohStepper::advance(Eigen::Ref<Eigen::VectorXd> state, double torque, double stepSize) {
  requireStepSize("exact zero-order-hold stepper", stepSize);
  if (!continuing_ || state != lastReturned_) modal_.toModal(state, modalState_);
  continuing_ = false;  // until this step has succeeded
  modal_.advance(modalState_, torque, stepSize);
  modal_.toPhysical(modalState_, state);
  lastReturned_ = state;
  continuing_ = true;
}

}  // namespace flexarm::model
