#pragma once
// The start values the project FMUs declare in their modelDescription.xml, written out for the
// library runs (the reference must not take them from the FMU's code). The plant's are the rig of
// seed 000 section 4 with a 20 g payload on 8 elements; the references fail the cross-check when
// an FMU's start values change without this file.
#include "model/arm_parameters.hpp"
#include "model/two_link/parameters.hpp"

namespace flexarm::crosscheck {

// FlexibleArm at its start values: 20 g payload, I_H = 5.8598e-4 kg m2, 900 x 19.008 x 3.2004 mm,
// E = 71 GPa, rho = 2710 kg/m3, 8 elements, no damping, no friction, arm at rest at angle 0.
model::ArmParameters flexibleArmStartValues();

// TwoLinkArm at its start values: two 500 x 40 x 4 mm aluminium links (E = 70 GPa, G = 26 GPa,
// 2700 kg/m3, c = 0.5 kg/s), hub inertias 0.02 and 0.005 kg m2, a 0.4 kg motor 2 (2.5e-4 kg m2),
// a 0.1 kg payload, g = 9.81, three modes per link, coupled formulation, no shear correction.
model::two_link::TwoLinkParameters twoLinkArmStartValues();

}  // namespace flexarm::crosscheck
