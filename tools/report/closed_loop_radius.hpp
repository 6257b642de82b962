#pragma once
// Small-signal stability of the shipped controllers' loops on a plant other than their design:
// the spectral radius of the sampled closed loop (< 1: stable).
#include "model/arm_parameters.hpp"

namespace flexarm::report {

// The LqrController FMU's design at its start values (20 g, rig hub inertia, 8 elements, 1 %
// damping, rigid mode + 2 flexible modes, its weights and observer noise, 1 ms) closing the loop
// on `plant` (controllers/closed_loop.hpp).
double lqrSpectralRadius(const model::ArmParameters& plant);

// The computed-torque controller's PD feedback u_k = -kp theta_k - kd thetaDot_k, held over each
// sample period T, on `plant` discretised exactly (ZOH): the largest |eigenvalue| of Phi - Gamma K.
// The feedforward does not enter the small-signal loop.
double pdSpectralRadius(const model::ArmParameters& plant, double kp, double kd, double samplePeriod);

}  // namespace flexarm::report
