#pragma once
// The report's sections, each running its studies and scenarios and returning what it shows.
#include <vector>

#include "model/arm_parameters.hpp"
#include "tools/report/report_content.hpp"
#include "tools/report/report_runs.hpp"

namespace flexarm::report {

// Seed 000 figures 2-5 and the frequency table; sets the converged element count it chose.
Section frequencySection(const ReportContext& context, int& convergedElements);
// The first three zero frequencies (Hz) of torque -> hub angle (seed 000 eq 11, G_2); NaN where
// the mesh has fewer.
std::vector<double> hubAngleZeroFrequencies(const model::ArmParameters& parameters);
// Seed 000 figure 6.
Section zerosSection(const ReportContext& context, int convergedElements);
// Seed 000 figures 8-11.
Section bangBangSection(const ReportContext& context, int convergedElements);
// Seed 000 figures 13-14: the rig adapter's signals and their spectra.
Section rigSpectraSection(const ReportContext& context);
// Seed 002 figures 6-12 in spirit: the LQR and computed-torque moves and their figures.
Section controllerSection(const ReportContext& context);
// The gap in mode 1 between the converged model and the rig: the candidates fitted.
Section rigGapSection(const ReportContext& context);
// The second seed's own arm: link frequencies, the +30/-30 deg manoeuvre open loop, under computed
// torque and under LQR.
Section twoLinkSection(const ReportContext& context);
// The 20 g designs over plant payload and hub inertia.
Section robustnessSection(const ReportContext& context);

}  // namespace flexarm::report
