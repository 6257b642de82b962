// The 20 g designs judged on other plants: payload 0-100 g and hub inertia 0.5-2 times the rig's.
// The moves come from studies of the shipped scenarios (the FMUs through the rig adapter); the
// spectral radii from the model and controller libraries (closed_loop_radius.hpp).
#include "common/number_text.hpp"
#include "model/arm_parameters.hpp"
#include "tools/report/closed_loop_radius.hpp"
#include "tools/report/report_sections.hpp"
#include "tools/report/section_support.hpp"
#include "tools/report/seed_figures.hpp"

namespace flexarm::report {
namespace {

struct Controller {
  const char* name;
  const char* id;
  const char* scenario;
};
constexpr std::array<Controller, 2> kControllers{{{"LQR", "lqr", "lqr_30deg.ssd"},
                                                  {"computed torque", "computed_torque", "computed_torque_30deg.ssd"}}};
// The computed-torque scenario's PD feedback and the controllers' sample period.
constexpr double kProportionalGain = 2.0, kDerivativeGain = 0.6, kSamplePeriod = 1e-3;

}  // namespace

Section robustnessSection(const ReportContext& context) {
  const std::vector<double> payloads = context.quick ? std::vector<double>{0.0, 0.02, 0.1}
                                                     : std::vector<double>{0, 0.01, 0.02, 0.03, 0.04, 0.05, 0.06, 0.07, 0.08, 0.09, 0.1};
  const std::vector<double> factors = context.quick ? std::vector<double>{0.5, 1.0, 2.0}
                                                    : std::vector<double>{0.5, 0.63, 0.79, 1.0, 1.26, 1.59, 2.0};
  std::vector<double> inertias;
  for (const double f : factors) inertias.push_back(std::stod(roundedNumber(f * seed::kRigHubInertia, 5)));

  Section section{"robustness", "Robustness of the 20 g designs", "", {}, {}};
  Table design{"design_point", "Check at the design point (20 g, rig hub inertia)", "", {"controller", "spectral radius, report", "spectral radius, FMU"}, {}, {}};
  for (const Controller& c : kControllers) {
    master::SweepCommand sweep = studyOf(context, c.scenario);
    sweep.vary = {"plant.payloadMass=" + listOf(payloads), "plant.hubInertia=" + listOf(inertias)};
    sweep.metrics = {"settling", "residualVibration", "finalError", "overshoot"};
    const std::string file = std::string("robustness_") + c.id + ".csv";
    StudyResult study = runSweep(context, sweep, file);

    // The spectral radius of each case's loop, a column of the same table.
    study.table.header.push_back("spectralRadius");
    const std::vector<double> m = study.table.numbers("plant.payloadMass"), j = study.table.numbers("plant.hubInertia");
    for (std::size_t r = 0; r < study.table.rows.size(); ++r) {
      model::ArmParameters p;
      p.payloadMass = m[r];
      p.hubInertia = j[r];
      p.elementCount = 8;
      p.damping = model::DampingModel::Modal;
      p.modalDampingRatio = 0.01;
      const double rho = std::string(c.id) == "lqr" ? lqrSpectralRadius(p) : pdSpectralRadius(p, kProportionalGain, kDerivativeGain, kSamplePeriod);
      study.table.rows[r].push_back(shortestNumber(rho));
    }
    writeCsv(context.data(file), study.table);

    Figure figure{std::string("robustness_") + c.id, std::string("The 20 g ") + c.name + " design over payload and hub inertia", "",
                  "", {study.command}, {file}, {}, 3, {}};
    const std::vector<std::array<std::string, 3>> maps = {
        {"spectralRadius", "closed-loop spectral radius", "1"},
        {"settling", "settling time (s)", "1"},
        {"residualVibration", "residual vibration (mm)", "1000"}};
    for (const auto& [z, label, scale] : maps) {
      ContourMap map{file, "plant.payloadMass", "plant.hubInertia", z, 1e3, 1.0, std::stod(scale), "plant payload (g)",
                     "plant hub inertia (kg m^2)", label, false, {{20.0, seed::kRigHubInertia, "design"}}};
      figure.maps.push_back(map);
    }
    figure.caption = std::string(c.id) == "lqr"
        ? "The LQR with its Kalman observer, designed on the 20 g arm reduced to the rigid mode and two flexible "
          "modes; spectral radius of the sampled loop with the full 8-element plant (saturation and quantisation "
          "left out). Settling: into two encoder counts for good (blank: never within the run). Residual "
          "vibration: peak-to-peak end-point deflection from t = 1 s on, so where the move lasts longer it "
          "includes the move's own deflection."
        : "Computed torque with its bounded braking torque, planned on the 20 g arm, with the scenario's PD "
          "feedback (kp = 2 N m/rad, kd = 0.6 N m s/rad); spectral radius of that feedback's sampled loop "
          "(the feedforward does not enter it). Settling: into two encoder counts for good (blank: never within the run).";
    section.figures.push_back(figure);
    double atDesign = 0.0;
    for (std::size_t r = 0; r < study.table.rows.size(); ++r)
      if (m[r] == 0.02 && std::abs(j[r] - seed::kRigHubInertia) < 1e-9) atDesign = std::stod(study.table.rows[r].back());
    if (std::string(c.id) == "lqr") {
      master::SweepCommand fmu = studyOf(context, c.scenario);
      fmu.noSimulation = true;
      fmu.metrics = {"rho=value(controller.closedLoopSpectralRadius)"};
      const StudyResult fromFmu = runSweep(context, fmu, "lqr_design_radius.csv");
      design.rows.push_back({c.name, cell(atDesign, 10), cell(fromFmu.table.numbers("rho").at(0), 10)});
      design.commands.push_back(fromFmu.command);
    }
  }
  design.caption = "The report's design reproduces the LqrController FMU's (its calculated parameter "
                   "closedLoopSpectralRadius, the same loop on the design arm).";
  section.tables.push_back(design);
  return section;
}

}  // namespace flexarm::report
