#pragma once
// The data of seed 002's figures 4 and 5 on an arm (the report's two-link section, flexarm-model
// --two-link-seed): the root loci of each link's flexible subsystem under the LQR of eq 93 as the
// tip-deflection weight mu sweeps (eta fixed), and the Nyquist curve of each subsystem's open-loop
// transfer function G_j(i w) = C_j (i w I - A_j)^-1 B_j (eq 58, tip deflection per N m).
#include <iosfwd>

#include "controllers/two_link_lqr.hpp"

namespace flexarm::control {

// CSV "link,mode,curve,mu,real,imaginary": for mu = base.tipDeflection x 10^(k/8), k = -32..16, and
// mu = 0 (the open loop), the closed-loop poles of each link, upper half plane, by mode; curve = 10 link
// + mode.
void writeRootLoci(std::ostream& out, const model::two_link::TwoLinkArm& arm, const TwoLinkLqrWeights& base);

// CSV "link,frequency,real,imaginary" (rad/s; m/(N m)) on 2000 log-spaced frequencies from 0.1 to 1000 rad/s.
void writeNyquist(std::ostream& out, const model::two_link::TwoLinkArm& arm);

}  // namespace flexarm::control
