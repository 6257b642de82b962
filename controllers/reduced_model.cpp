#include "controllers/reduced_model.hpp"

#include "common/error.hpp"
#include "model/structural_matrices.hpp"

namespace flexarm::control {

ReducedArmModel reduceArm(const model::FlexibleArm& arm, int flexibleModes) {
  const int available = arm.dofCount() - 1;
  if (flexibleModes < 1 || flexibleModes > std::min(available, 6))
    throw Error(ErrorCode::InvalidArgument,
                "flexibleModes = " + std::to_string(flexibleModes) + " is out of range: allowed 1 <= flexibleModes <= " +
                    std::to_string(std::min(available, 6)) + " for " + std::to_string(arm.elementCount()) + " elements");
  const int r = flexibleModes + 1;
  const auto& modes = arm.modes();
  const Eigen::MatrixXd phi = modes.modes.leftCols(r);
  const Eigen::MatrixXd& m = arm.structuralMatrices().mass;
  ReducedArmModel out;
  out.flexibleModes = flexibleModes;
  out.modes = phi;
  out.massTimesModes = m * phi;
  // Modal damping of the kept modes (diagonal for none/Rayleigh/modal; hub friction couples them).
  const Eigen::MatrixXd modalDamping = phi.transpose() * arm.dampingMatrix() * phi;
  out.A = Eigen::MatrixXd::Zero(2 * r, 2 * r);
  out.A.topRightCorner(r, r).setIdentity();
  for (int i = 1; i < r; ++i) out.A(r + i, i) = -modes.eigenvalues(i);  // the rigid mode has no stiffness
  out.A.bottomRightCorner(r, r) = -modalDamping;
  out.B = Eigen::VectorXd::Zero(2 * r);
  out.B.tail(r) = phi.row(model::kHubAngleDof).transpose();  // phi_i(theta): the torque acts on theta
  // Output rows from the mode shapes at the hub and the tip.
  const int wn = model::deflectionDof(arm.elementCount());
  const double L = arm.parameters().tipRadius();  // L + r, the tip from the motor axis
  const Eigen::RowVectorXd atHub = phi.row(model::kHubAngleDof);
  const Eigen::RowVectorXd atTipDeflection = phi.row(wn);
  const Eigen::RowVectorXd atTip = L * atHub + atTipDeflection;
  auto positionRow = [&](const Eigen::RowVectorXd& shape) {
    Eigen::RowVectorXd row = Eigen::RowVectorXd::Zero(2 * r);
    row.head(r) = shape;
    return OutputMap{row, 0.0};
  };
  auto velocityRow = [&](const Eigen::RowVectorXd& shape) {
    Eigen::RowVectorXd row = Eigen::RowVectorXd::Zero(2 * r);
    row.tail(r) = shape;
    return OutputMap{row, 0.0};
  };
  out.hubAngle = positionRow(atHub);
  out.hubVelocity = velocityRow(atHub);
  out.tipDisplacement = positionRow(atTip);
  out.tipDeflection = positionRow(atTipDeflection);
  out.tipVelocity = velocityRow(atTip);
  // a = atTip . etaDDot = atTip . (A_lower z + B_lower tau).
  out.tipAcceleration.row = atTip * out.A.bottomRows(r);
  out.tipAcceleration.feedthrough = atTip.dot(out.B.tail(r));
  out.frequenciesHz = modes.flexibleFrequenciesHz().head(flexibleModes);
  return out;
}

Eigen::VectorXd ReducedArmModel::project(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  const auto n = massTimesModes.rows();
  const auto r = massTimesModes.cols();
  Eigen::VectorXd z(2 * r);
  z.head(r) = massTimesModes.transpose() * x.head(n);
  z.tail(r) = massTimesModes.transpose() * x.tail(n);
  return z;
}

Eigen::VectorXd ReducedArmModel::restAt(double angle) const {
  // q = hubAngle e_theta is the rigid rotation; its modal coordinates are (M Phi)^T q.
  const auto r = massTimesModes.cols();
  Eigen::VectorXd z = Eigen::VectorXd::Zero(2 * r);
  z.head(r) = massTimesModes.row(model::kHubAngleDof).transpose() * angle;
  return z;
}

}  // namespace flexarm::control
