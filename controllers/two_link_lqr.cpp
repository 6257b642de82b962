#include "controllers/two_link_lqr.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <sstream>

#include "common/error.hpp"
#include "controllers/riccati.hpp"

namespace flexarm::control {

void TwoLinkLqrWeights::validate() const {
  auto positive = [](const char* name, double v) {
    if (std::isfinite(v) && v > 0.0 && v < 1e15) return;
    std::ostringstream msg;
    msg << "TwoLinkLqrWeights." << name << " = " << v << " is out of range: allowed 0 < " << name << " < 1e15";
    throw Error(ErrorCode::InvalidArgument, msg.str());
  };
  positive("tipDeflection", tipDeflection);
  positive("torque", torque);
  positive("processNoise", processNoise);
  positive("measurementNoise", measurementNoise);
}

LinkLqrDesign designLinkLqr(const model::two_link::TwoLinkArm& arm, int link, const TwoLinkLqrWeights& weights) {
  weights.validate();
  LinkLqrDesign d;
  d.subsystem = flexibleSubsystem(arm, link);
  const FlexibleSubsystem& s = d.subsystem;
  const Eigen::MatrixXd q = weights.tipDeflection * s.C.transpose() * s.C;  // C' mu C (eq 93)
  const Eigen::MatrixXd r = Eigen::MatrixXd::Constant(1, 1, weights.torque);
  const RiccatiSolution control = solveCare(s.A, s.B, q, r);
  d.riccati = control.X;
  d.gain = control.K;
  d.riccatiResidual = control.relativeResidual;
  d.openLoopPoles = s.A.eigenvalues();
  d.closedLoopPoles = control.closedLoopEigenvalues;
  // The dual CARE: steady-state Kalman gain for a disturbance entering like the torque.
  const Eigen::MatrixXd qn = weights.processNoise * s.B * s.B.transpose();
  const Eigen::MatrixXd rn = Eigen::MatrixXd::Constant(1, 1, weights.measurementNoise);
  const RiccatiSolution observer = solveCare(s.A.transpose(), s.C.transpose(), qn, rn);
  d.observerGain = observer.K.transpose();
  d.observerPoles = (s.A - d.observerGain * s.C).eigenvalues();
  return d;
}

}  // namespace flexarm::control
