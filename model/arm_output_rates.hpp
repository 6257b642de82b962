#pragma once
// The time derivatives of the arm's outputs (ArmOutputs) at a state, with the hub torque held, as
// FMI 3.0's fmi3GetOutputDerivatives asks of a co-simulation FMU (section 4.1.2: first order, "at
// the current time", the inputs held over the step). From xDot = f(x, tau) (seed 000 eq 8 with the
// smoothed Coulomb torque, FlexibleArm::derivative), x = [q; qDot]:
//   theta' = thetaDot, thetaDot' = thetaDDot, w_n' = wDot_n, y(L)' = (L + r) theta' + w_n',
//   yDot(L)' = (L + r) thetaDDot + wDDot_n (= tipAcceleration), and
//   tipAcceleration' = c_a xDot - d_a tau_c'(thetaDot) thetaDDot, tipAcceleration = c_a x + d_a (tau - tau_c),
//   tau_c' = tau_c / v_s (1 - tanh^2(thetaDot / v_s)),
//   (1/2 qDot' M qDot)' = qDot' M qDDot, (1/2 q' K q)' = qDot' K q (M, K symmetric).
#include <Eigen/Core>

#include "model/flexible_arm.hpp"

namespace flexarm::model {

// `state` is the physical state x = [q; qDot] (ArmIntegrator::physicalState).
ArmOutputs outputRates(const FlexibleArm& arm, const Eigen::Ref<const Eigen::VectorXd>& state, double torque);

}  // namespace flexarm::model
