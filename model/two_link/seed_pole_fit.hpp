#pragma once
// The two-link arm fitted to seed 002's open-loop poles (issue 21, docs/two_link.md "The seed's arm"). The
// seed prints no parameters, only the poles of each link's flexible subsystem (section 4.2.1, figure 4). In
// the seed's own formulation, the decoupled subsystem of eqs 52-57, a pole of mode i of link j is an
// eigenvalue of the block [0 1; -omega_ij^2 -c_j/m_ij]:
//   s = -c_j / (2 m_ij) +- i sqrt(omega_ij^2 - (c_j / 2 m_ij)^2), so the poles determine per link only the
// stiffness-to-mass scale of its modes, their tip-load ratio and the damping c_j over the modal masses. The
// fit frees one parameter of each kind that the poles can move towards their targets (SeedFitParameter) and
// holds the rest at the values of the aluminium-strip arm (parameters.hpp).
#include <array>
#include <complex>
#include <iosfwd>
#include <string>
#include <vector>

#include "model/two_link/parameters.hpp"

namespace flexarm::model::two_link {

// Seed 002 section 4.2.1 (figure 4): the open-loop poles of link 1's and link 2's subsystems, upper half
// plane, mode 1 to 3.
inline const std::array<std::array<std::complex<double>, 3>, 2> kSeedOpenLoopPoles = {{
    {{{-1.12, 10.24}, {-2.81, 52.65}, {-7.32, 124.33}}},
    {{{-2.25, 10.06}, {-5.62, 52.42}, {-14.24, 123.40}}},
}};
// Seed 002 section 4.3.2: the closed-loop poles under the LQR gains of eqs 96-97 (mu = 2, eta = sqrt 2).
inline const std::array<std::array<std::complex<double>, 3>, 2> kSeedClosedLoopPoles = {{
    {{{-1.29, 10.24}, {-2.90, 52.65}, {-7.32, 124.33}}},
    {{{-2.48, 10.06}, {-5.83, 52.42}, {-7.32, 124.40}}},
}};

// The parameters the fit frees: what the poles fix and a physical arm can change.
enum class SeedFitParameter {
  Link1YoungsModulus,  // E of link 1: EI_1, the scale of link 1's frequencies
  Link2YoungsModulus,  // E of link 2
  Link1Damping,        // c_1 of eq 39: the scale of link 1's real parts
  Link2Damping,        // c_2
};
inline constexpr std::array<SeedFitParameter, 4> kSeedFitParameters = {
    SeedFitParameter::Link1YoungsModulus, SeedFitParameter::Link2YoungsModulus, SeedFitParameter::Link1Damping,
    SeedFitParameter::Link2Damping};
const char* toString(SeedFitParameter parameter);  // the TwoLinkArm.fmu variable name
double& parameterValue(TwoLinkParameters& arm, SeedFitParameter parameter);

// The poles of link j's (1 or 2) flexible subsystem, seed eqs 52-57, in the decoupled reading of
// docs/two_link.md (modes of link_modes.hpp, damping c_j / m_ij): one per mode, upper half plane. Throws
// flexarm::Error(InvalidArgument) when a mode is overdamped (no complex pole to compare).
std::vector<std::complex<double>> subsystemPoles(const TwoLinkParameters& arm, int link);

// One pole against the seed's: log residuals, ln(model / seed) of the imaginary part (the damped frequency)
// and of the real part (the decay rate).
struct SeedPoleResidual {
  int link = 0, mode = 0;  // 1-based
  std::complex<double> seed, model;
  double frequencyResidual = 0.0;  // ln(Im model / Im seed)
  double decayResidual = 0.0;      // ln(Re model / Re seed)
  double weight = 0.0;             // (Im seed mode 1 / Im seed mode i)^2, see seedPoleObjective
};
std::vector<SeedPoleResidual> seedPoleResiduals(const TwoLinkParameters& arm);

// J = sum over the 12 poles of w_ij (frequencyResidual^2 + decayResidual^2), w_ij = (omega*_1j / omega*_ij)^2
// with the seed's own frequencies: a mode's share of the tip response to a torque, the static gain of eq 58,
// falls as 1 / omega_ij^2 (seed 4.2.1: "the dynamic response of both links is mainly dictated by the first
// modes"). Equal weights would let the unreachable mode ratios (docs/two_link.md) pull the first modes, which
// carry the seed's manoeuvres, far off.
double seedPoleObjective(const TwoLinkParameters& arm);

struct SeedPoleFit {
  TwoLinkParameters arm;        // the start arm with the fitted values
  double objective = 0.0;       // J at the fit
  double startObjective = 0.0;  // J at the start arm
  int iterations = 0;
  std::vector<SeedPoleResidual> residuals;
};
// Levenberg-Marquardt in the logarithms of the free parameters (they stay positive), central difference
// Jacobian; stops when a step changes J by less than 1e-14 relative. Throws flexarm::Error(NotConverged)
// after 200 iterations.
SeedPoleFit fitSeedPoles(const TwoLinkParameters& start);

// The fit as CSV: one row per pole (seed, model, residuals, weight), then one per fitted parameter.
void writeSeedPoleFitTable(std::ostream& out, const SeedPoleFit& fit);

}  // namespace flexarm::model::two_link
