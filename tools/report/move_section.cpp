// The second seed's controllers (figures 6-12 in spirit) on the first seed's rig: the 30 degree
// move under the LQR (with its observer) and under computed torque, through the rig adapter, on
// shared axes, with the move's figures.
#include <numbers>

#include "tools/report/report_sections.hpp"
#include "tools/report/section_support.hpp"

namespace flexarm::report {
namespace {


struct Controller {
  const char* name;
  const char* scenario;
  const char* file;
};
constexpr std::array<Controller, 2> kControllers{{{"LQR", "lqr_30deg.ssd", "move_lqr.csv"},
                                                  {"computed torque", "computed_torque_30deg.ssd", "move_computed_torque.csv"}}};

}  // namespace

Section controllerSection(const ReportContext& context) {
  Figure figure{"moves", "The 30 degree move under LQR and computed torque, M_p = 20 g", "seed 002 figures 6-12",
                "Hub angle, end-point deflection w(L) and motor torque of the two controllers through the rig "
                "adapter (12-bit converters, encoder, tachometer, accelerometer, noise), the plant with 1 % modal "
                "damping.",
                {}, {}, {}, 3, {}};
  Panel hub{"hub angle", "time (s)", "hub angle (deg)", false, false, {}};
  Panel tip{"end-point deflection", "time (s)", "w(L) (mm)", false, false, {}};
  Panel torque{"torque", "time (s)", "torque (N m)", false, false, {}};
  Table table{"move_metrics", "The move's figures", "",
              {"controller", "rise (s)", "settling (s)", "overshoot (deg)", "final error (deg)",
               "residual vibration (mm)", "peak torque (N m)", "control energy (N^2 m^2 s)"}, {}, {}};
  for (const Controller& c : kControllers) {
    master::RunOptions run = runOf(context, c.scenario);
    run.record = "plant.hubAngle,plant.tipDeflection,rig.torque";
    const RunResult result = runScenario(context, run, c.file);
    figure.commands.push_back(result.command);
    figure.dataFiles.push_back(c.file);
    table.commands.push_back(result.command);
    const std::string style = c.file == kControllers[0].file ? "line" : "dashed";
    hub.series.push_back({c.file, "time", "plant.hubAngle", c.name, style, 1.0, kDeg});
    tip.series.push_back({c.file, "time", "plant.tipDeflection", c.name, style, 1.0, 1e3});
    torque.series.push_back({c.file, "time", "rig.torque", c.name, style == "line" ? "steps" : "dashed", 1.0, 1.0});
    if (result.report.metrics) {
      const master::MoveMetrics& m = *result.report.metrics;
      table.rows.push_back({c.name, cell(m.riseTime, 3), cell(m.settlingTime, 3), cell(m.overshoot * kDeg, 3),
                            cell(m.finalError * kDeg, 3), cell(m.residualVibration * 1e3, 3), cell(m.peakTorque, 3),
                            cell(m.controlEnergy, 3)});
    }
  }
  figure.panels = {hub, tip, torque};
  table.caption = "Rise: 10-90 % of the move; settling: into a band of two encoder counts for good; residual "
                  "vibration: peak-to-peak end-point deflection from t = 1 s on (docs/master.md).";
  Section section{"controllers", "The controllers' moves", "", {figure}, {table}};
  return section;
}

}  // namespace flexarm::report
