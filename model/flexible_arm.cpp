#include "model/flexible_arm.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <sstream>

#include "model/beam_element.hpp"
#include "model/damping.hpp"
#include "common/error.hpp"

namespace flexarm::model {

const char* toString(ArmOutput output) {
  switch (output) {
    case ArmOutput::HubAngle: return "hubAngle";
    case ArmOutput::HubVelocity: return "hubVelocity";
    case ArmOutput::TipDisplacement: return "tipDisplacement";
    case ArmOutput::TipDeflection: return "tipDeflection";
    case ArmOutput::TipVelocity: return "tipVelocity";
    case ArmOutput::TipAcceleration: return "tipAcceleration";
  }
  return "unknown";
}

FlexibleArm::FlexibleArm(const ArmParameters& parameters)
    : parameters_(parameters),
      matrices_(assembleStructuralMatrices(parameters)),
      modes_(analyseModes(matrices_)),
      damping_(assembleDampingMatrix(parameters, matrices_, modes_)) {
  const int n = dofCount();
  Eigen::LLT<Eigen::MatrixXd> llt(matrices_.mass);
  if (llt.info() != Eigen::Success)
    throw Error(ErrorCode::SolverFailure, "FlexibleArm: mass matrix is not positive definite");
  massInverse_ = llt.solve(Eigen::MatrixXd::Identity(n, n));
  massInverse_ = 0.5 * (massInverse_ + massInverse_.transpose());
  // Seed eq 8 generalised to n elements and damping: A = [0 I; -M^-1 K  -M^-1 C], B = [0; M^-1 e_theta].
  stateMatrix_ = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  stateMatrix_.topRightCorner(n, n).setIdentity();
  stateMatrix_.bottomLeftCorner(n, n) = -massInverse_ * matrices_.stiffness;
  stateMatrix_.bottomRightCorner(n, n) = -massInverse_ * damping_;
  inputVector_ = Eigen::VectorXd::Zero(2 * n);
  inputVector_.tail(n) = massInverse_.col(kHubAngleDof);
  tipAccelerationRow_ = outputRow(ArmOutput::TipAcceleration);
  tipAccelerationFeedthrough_ = feedthrough(ArmOutput::TipAcceleration);
}

Eigen::VectorXd FlexibleArm::tipSelector() const {
  Eigen::VectorXd c = Eigen::VectorXd::Zero(dofCount());
  c(kHubAngleDof) = parameters_.tipRadius();  // y(L) = (L + r) theta + w_n; r = 0 in the seed
  c(deflectionDof(elementCount())) = 1.0;
  return c;
}

Eigen::RowVectorXd FlexibleArm::outputRow(ArmOutput output) const {
  const int n = dofCount();
  Eigen::RowVectorXd row = Eigen::RowVectorXd::Zero(2 * n);
  switch (output) {
    case ArmOutput::HubAngle: row(kHubAngleDof) = 1.0; break;
    case ArmOutput::HubVelocity: row(n + kHubAngleDof) = 1.0; break;
    case ArmOutput::TipDisplacement: row.head(n) = tipSelector().transpose(); break;
    case ArmOutput::TipDeflection: row(deflectionDof(elementCount())) = 1.0; break;
    case ArmOutput::TipVelocity: row.tail(n) = tipSelector().transpose(); break;
    case ArmOutput::TipAcceleration: row = tipSelector().transpose() * stateMatrix_.bottomRows(n); break;
  }
  return row;
}

double FlexibleArm::feedthrough(ArmOutput output) const {
  if (!hasDirectFeedthrough(output)) return 0.0;
  return tipSelector().dot(inputVector_.tail(dofCount()));
}

double FlexibleArm::coulombTorque(double hubVelocity) const {
  if (!hasCoulombFriction()) return 0.0;
  return parameters_.hubCoulombFriction * std::tanh(hubVelocity / parameters_.coulombVelocityScale);
}

void FlexibleArm::derivative(const Eigen::Ref<const Eigen::VectorXd>& state, double torque,
                             Eigen::Ref<Eigen::VectorXd> stateDerivative) const {
  const double netTorque = torque - coulombTorque(state(dofCount() + kHubAngleDof));
  stateDerivative.noalias() = stateMatrix_ * state;
  stateDerivative.noalias() += inputVector_ * netTorque;
}

void FlexibleArm::jacobian(const Eigen::Ref<const Eigen::VectorXd>& state,
                           Eigen::Ref<Eigen::MatrixXd> jacobian) const {
  jacobian = stateMatrix_;
  if (hasCoulombFriction()) {
    const int velocityIndex = dofCount() + kHubAngleDof;
    const double scale = parameters_.coulombVelocityScale;
    const double sech = 1.0 / std::cosh(state(velocityIndex) / scale);
    const double slope = parameters_.hubCoulombFriction / scale * sech * sech;
    jacobian.col(velocityIndex) -= inputVector_ * slope;
  }
}

ArmOutputs FlexibleArm::outputs(const Eigen::Ref<const Eigen::VectorXd>& state, double torque) const {
  ArmOutputs out = motionOutputs(state, torque);
  out.kineticEnergy = kineticEnergy(state);
  out.potentialEnergy = potentialEnergy(state);
  return out;
}

ArmOutputs FlexibleArm::motionOutputs(const Eigen::Ref<const Eigen::VectorXd>& state, double torque) const {
  const int n = dofCount();
  const int wn = deflectionDof(elementCount());
  const double L = parameters_.tipRadius();
  ArmOutputs out;
  out.hubAngle = state(kHubAngleDof);
  out.hubVelocity = state(n + kHubAngleDof);
  out.tipDeflection = state(wn);
  out.tipDisplacement = L * state(kHubAngleDof) + state(wn);
  out.tipVelocity = L * state(n + kHubAngleDof) + state(n + wn);
  // The Coulomb torque enters exactly like the hub torque (seed eq 6 with friction).
  const double netTorque = torque - coulombTorque(state(n + kHubAngleDof));
  out.tipAcceleration = tipAccelerationRow_.dot(state) + tipAccelerationFeedthrough_ * netTorque;
  return out;
}

double FlexibleArm::deflectionAt(const Eigen::Ref<const Eigen::VectorXd>& state, double position) const {
  const double L = parameters_.length;
  if (!(position >= 0.0 && position <= L)) {
    std::ostringstream msg;
    msg << "deflectionAt: position = " << position << " m is outside the arm: allowed 0 <= position <= " << L
        << " m";
    throw Error(ErrorCode::InvalidArgument, msg.str());
  }
  const int n = elementCount();
  const double l = parameters_.elementLength();
  const int element = std::min(n, static_cast<int>(position / l) + 1);
  const double s = position - (element - 1) * l;
  const auto node = [&](int k, bool slope) {
    if (k == 0) return 0.0;  // pinned hub: w_0 = theta_0 = 0
    return state(slope ? slopeDof(k) : deflectionDof(k));
  };
  const Vector4 nodal{node(element - 1, false), node(element - 1, true), node(element, false), node(element, true)};
  return hermiteShape(s, l).dot(nodal);
}

double FlexibleArm::displacementAt(const Eigen::Ref<const Eigen::VectorXd>& state, double position) const {
  return (position + parameters_.hubRadius) * state(kHubAngleDof) + deflectionAt(state, position);
}

namespace {

// 1/2 v' S v for a symmetric S, column by column: no temporary vector (outputs are read after every
// step, and a step must not allocate).
double halfQuadraticForm(const Eigen::MatrixXd& symmetric, const Eigen::Ref<const Eigen::VectorXd>& v) {
  double sum = 0.0;
  for (Eigen::Index j = 0; j < v.size(); ++j) sum += v(j) * symmetric.col(j).dot(v);
  return 0.5 * sum;
}

}  // namespace

double FlexibleArm::kineticEnergy(const Eigen::Ref<const Eigen::VectorXd>& state) const {
  return halfQuadraticForm(matrices_.mass, state.tail(dofCount()));
}

double FlexibleArm::potentialEnergy(const Eigen::Ref<const Eigen::VectorXd>& state) const {
  return halfQuadraticForm(matrices_.stiffness, state.head(dofCount()));
}

}  // namespace flexarm::model
