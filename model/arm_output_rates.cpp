#include "model/arm_output_rates.hpp"

#include <cmath>

#include "model/structural_matrices.hpp"

namespace flexarm::model {

ArmOutputs outputRates(const FlexibleArm& arm, const Eigen::Ref<const Eigen::VectorXd>& state, double torque) {
  const int n = arm.dofCount();
  const int wn = deflectionDof(arm.elementCount());
  const double L = arm.parameters().tipRadius();
  Eigen::VectorXd rate(state.size());
  arm.derivative(state, torque, rate);  // [qDot; qDDot]
  const auto q = state.head(n);
  const auto qDot = state.tail(n);
  const auto qDDot = rate.tail(n);
  ArmOutputs d;
  d.hubAngle = rate(kHubAngleDof);
  d.hubVelocity = rate(n + kHubAngleDof);
  d.tipDeflection = rate(wn);
  d.tipDisplacement = L * rate(kHubAngleDof) + rate(wn);
  d.tipVelocity = L * rate(n + kHubAngleDof) + rate(n + wn);
  // The Coulomb torque's rate through the hub velocity (zero without friction).
  double coulombRate = 0.0;
  if (arm.hasCoulombFriction()) {
    const ArmParameters& p = arm.parameters();
    const double th = std::tanh(state(n + kHubAngleDof) / p.coulombVelocityScale);
    coulombRate = p.hubCoulombFriction / p.coulombVelocityScale * (1.0 - th * th) * rate(n + kHubAngleDof);
  }
  d.tipAcceleration = arm.outputRow(ArmOutput::TipAcceleration).dot(rate) -
                      arm.feedthrough(ArmOutput::TipAcceleration) * coulombRate;
  const StructuralMatrices& m = arm.structuralMatrices();
  d.kineticEnergy = qDot.dot(m.mass * qDDot);
  d.potentialEnergy = qDot.dot(m.stiffness * q);
  return d;
}

}  // namespace flexarm::model
