#include "controllers/lqg_controller.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "common/error.hpp"

namespace flexarm::control {

LqgController::LqgController(ReducedArmModel model, LqrDesign lqr, ObserverDesign observer, double torqueLimit)
    : model_(std::move(model)), lqr_(std::move(lqr)), observer_(std::move(observer)), torqueLimit_(torqueLimit) {
  restDirection_ = model_.restAt(1.0);
  estimate_.resize(model_.stateSize());
  correction_.resize(model_.stateSize());
  error_.resize(model_.stateSize());
  if (!(std::isfinite(torqueLimit) && torqueLimit > 0.0))
    throw Error(ErrorCode::InvalidArgument,
                "torqueLimit = " + std::to_string(torqueLimit) + " N m is out of range: allowed 0 < torqueLimit");
  initialise(0.0);
}

void LqgController::initialise(double hubAngle) {
  state_.prediction = model_.restAt(hubAngle);
  state_.actingTorque = 0.0;
  state_.lastCommand = 0.0;
  estimateValid_ = false;
}

const Eigen::VectorXd& LqgController::cachedEstimate(const Measurement& y) const {
  if (estimateValid_ && y.hubAngle == estimatedFor_.hubAngle && y.hubVelocity == estimatedFor_.hubVelocity &&
      y.tipAcceleration == estimatedFor_.tipAcceleration)
    return estimate_;
  const Eigen::Vector3d measured(y.hubAngle, y.hubVelocity, y.tipAcceleration);
  const Eigen::Vector3d innovation =
      measured - observer_.C * state_.prediction - observer_.D * state_.actingTorque;
  correction_.noalias() = observer_.gain * innovation;  // the product first, then the sum: as before
  estimate_ = state_.prediction + correction_;
  estimatedFor_ = y;
  estimateValid_ = true;
  return estimate_;
}

Eigen::VectorXd LqgController::estimate(const Measurement& y) const { return cachedEstimate(y); }

double LqgController::commandFrom(const Eigen::VectorXd& zHat, double referenceAngle) const {
  error_ = zHat - restDirection_ * referenceAngle;  // zHat - restAt(referenceAngle), in place
  double u = 0.0;
  if (lqr_.oneSampleDelay) {
    // Augmented state [z_k; torque acting over the coming sample (= u_{k-1})].
    u = -(lqr_.gain.head(error_.size()).dot(error_) + lqr_.gain(error_.size()) * state_.lastCommand);
  } else {
    u = -lqr_.gain.dot(error_);
  }
  return std::clamp(u, -torqueLimit_, torqueLimit_);
}

double LqgController::command(const Measurement& y, double referenceAngle) const {
  return commandFrom(cachedEstimate(y), referenceAngle);
}

double LqgController::estimatedTipDeflection(const Measurement& y) const {
  return model_.tipDeflection.row.dot(cachedEstimate(y));
}

void LqgController::advance(const Measurement& y, double referenceAngle) {
  const Eigen::VectorXd& zHat = cachedEstimate(y);
  const double u = commandFrom(zHat, referenceAngle);
  // The torque acting over the coming sample: u_k, or u_{k-1} when the D/A waits one sample.
  const double acting = lqr_.oneSampleDelay ? state_.lastCommand : u;
  state_.prediction.noalias() = lqr_.plant.A * zHat;  // zHat is a member of its own: no aliasing
  state_.prediction.noalias() += lqr_.plant.B.col(0) * acting;
  state_.actingTorque = acting;
  state_.lastCommand = u;
  estimateValid_ = false;
}

void LqgController::restore(const State& state) {
  if (state.prediction.size() != model_.stateSize())
    throw Error(ErrorCode::Parse, "controller state has " + std::to_string(state.prediction.size()) +
                                      " entries, the design model " + std::to_string(model_.stateSize()));
  state_ = state;
  estimateValid_ = false;
}

model::ArmParameters lqrStartDesignArm() {
  model::ArmParameters p;
  p.payloadMass = 0.02;
  p.hubInertia = 5.8598e-4;
  p.elementCount = 8;
  p.damping = model::DampingModel::Modal;
  p.modalDampingRatio = 0.01;
  return p;
}

LqgController designLqgController(const model::FlexibleArm& designArm, const LqgSettings& settings) {
  ReducedArmModel reduced = reduceArm(designArm, settings.flexibleModes);
  LqrDesign lqr = designLqr(reduced, settings.weights, settings.samplePeriod, settings.oneSampleDelay);
  ObserverDesign observer = designObserver(reduced, lqr.plant, settings.noise);
  return LqgController(std::move(reduced), std::move(lqr), std::move(observer), settings.torqueLimit);
}

}  // namespace flexarm::control
