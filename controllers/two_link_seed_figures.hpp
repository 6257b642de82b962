#pragma once
// The data of seed 002's figures 4 and 5 on an arm (the report's two-link section, flexarm-model
// --two-link-seed): the root loci of each link's flexible subsystem under the LQR of eq 93 as the
// tip-deflection weight mu sweeps (eta fixed), and the Nyquist curve of each subsystem's open-loop
// transfer function G_j(i w) = C_j (i w I - A_j)^-1 B_j (eq 58, tip deflection per N m).
#include <Eigen/Core>
#include <iosfwd>

#include "controllers/two_link_computed_torque.hpp"
#include "controllers/two_link_lqr.hpp"

namespace flexarm::control {

// CSV "link,mode,curve,mu,real,imaginary": for mu = base.tipDeflection x 10^(k/8), k = -32..16, and
// mu = 0 (the open loop), the closed-loop poles of each link, upper half plane, by mode; curve = 10 link
// + mode.
void writeRootLoci(std::ostream& out, const model::two_link::TwoLinkArm& arm, const TwoLinkLqrWeights& base);

// CSV "link,frequency,real,imaginary" (rad/s; m/(N m)) on 2000 log-spaced frequencies from 0.1 to 1000 rad/s.
void writeNyquist(std::ostream& out, const model::two_link::TwoLinkArm& arm);

// CSV "link,frequency,spectrum,bound" (rad/s; m): eq 62 read literally, w |U_j(i w)| of eq62Spectrum for
// the uncontrolled symmetric move of `spec` (its boundBraking ignored) and the bound u_jmax, on 1500
// log-spaced frequencies from 0.5 rad/s to 3 times the highest mode.
void writeEq62Spectra(std::ostream& out, const model::two_link::TwoLinkArm& arm,
                      const TwoLinkComputedTorqueSpecification& spec);

// CSV "link,frequency,magnitude,phase" (rad/s; relative to the design's 1 / I_j; deg): the base acceleration
// per unit joint torque under the joint PD (two_link_joint_servo.hpp), 1 to 100 rad/s, 1000 log-spaced points.
void writeJointServo(std::ostream& out, const model::two_link::TwoLinkArm& arm, const Eigen::Vector2d& proportionalGain,
                     const Eigen::Vector2d& derivativeGain);

// CSV "link,frequency": each link's first mode (rad/s), the marks of the figure above.
void writeFirstModes(std::ostream& out, const model::two_link::TwoLinkArm& arm);

}  // namespace flexarm::control
