// Seed 000 figure 6: the zeros of the hub-angle transfer function (eq 11, G_2) against payload.
// Computed by the model library (the transmission zeros of the Rosenbrock pencil): the plant FMU
// publishes its poles as frequencies but not its zeros.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/number_text.hpp"
#include "model/frequency_response.hpp"
#include "tools/report/report_sections.hpp"
#include "tools/report/section_support.hpp"

namespace flexarm::report {

// The first three zero frequencies (Hz) of torque -> hub angle; NaN where the mesh has fewer.
std::vector<double> hubAngleZeroFrequencies(const model::ArmParameters& parameters) {
  const Eigen::VectorXcd z = model::zeros(model::FlexibleArm(parameters), model::ArmOutput::HubAngle);
  std::vector<double> hz;
  for (const auto& s : z)
    if (s.imag() > 1e-9) hz.push_back(s.imag() / (2.0 * std::numbers::pi));
  std::sort(hz.begin(), hz.end());
  hz.resize(3, NAN);
  return hz;
}

Section zerosSection(const ReportContext& context, int convergedElements) {
  CsvTable table{{"plant.elementCount", "plant.payloadMass", "z1", "z2", "z3", "status"}, {}};
  const int steps = context.quick ? 5 : 20;
  for (const int n : {1, convergedElements}) {
    for (int i = 0; i <= steps; ++i) {
      model::ArmParameters p;
      p.elementCount = n;
      p.payloadMass = 0.1 * i / steps;
      const std::vector<double> z = hubAngleZeroFrequencies(p);
      table.rows.push_back({std::to_string(n), shortestNumber(p.payloadMass), shortestNumber(z[0]), shortestNumber(z[1]),
                            shortestNumber(z[2]), "ok"});
    }
  }
  writeCsv(context.data("hub_angle_zeros.csv"), table);
  Figure fig{"hub_angle_zeros", "Zeros of the hub-angle transfer function against payload", "seed 000 figure 6",
             "The zeros lie on the imaginary axis (the hub angle is collocated with the torque: minimum phase); "
             "plotted is their frequency, for n = " + std::to_string(convergedElements) +
                 " (solid) and one element (dashed). They are the natural frequencies of the arm with its hub held "
                 "still (a cantilever with the payload at its tip), so they do not depend on the hub inertia and "
                 "fall with the payload.",
             {"flexarm report (model::zeros of the hub-angle output, the rig's arm, payload 0-100 g)"},
             {"hub_angle_zeros.csv"}, {}, 3, {}};
  for (int k = 1; k <= 3; ++k) {
    Panel p{"zero " + std::to_string(k), "payload (g)", "zero frequency (Hz)", false, false, {}};
    const std::string z = "z" + std::to_string(k);
    p.series.push_back({"hub_angle_zeros.csv", "plant.payloadMass", z, "n = " + std::to_string(convergedElements), "line",
                        1e3, 1.0, "plant.elementCount", double(convergedElements)});
    if (k < 3)
      p.series.push_back({"hub_angle_zeros.csv", "plant.payloadMass", z, "n = 1", "dashed", 1e3, 1.0, "plant.elementCount", 1.0});
    fig.panels.push_back(p);
  }
  Section section{"zeros", "Zeros of the hub-angle response", "", {fig}, {}};
  return section;
}

}  // namespace flexarm::report
