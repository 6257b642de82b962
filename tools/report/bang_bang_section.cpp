// Seed 000 figures 7-11: the open-loop bang-bang torque (eq 17) on the arm with 20 g, and the
// steady-state levels it leaves against payload (t = 4 s), through the plant and torque FMUs.
#include <cmath>
#include <numbers>

#include "common/number_text.hpp"
#include "tools/report/report_sections.hpp"
#include "tools/report/section_support.hpp"
#include "tools/report/seed_figures.hpp"

namespace flexarm::report {
namespace {


std::string runFile(int elements) { return "bang_bang_20g_n" + std::to_string(elements) + ".csv"; }

}  // namespace

Section bangBangSection(const ReportContext& context, int convergedElements) {
  const int nc = convergedElements;
  std::vector<std::string> commands;
  for (const int n : {1, nc}) {
    master::RunOptions run = runOf(context, "bang_bang_open_loop.ssd");
    run.stopTime = 3.0;
    run.assignments = {"plant.elementCount=" + std::to_string(n)};
    run.record = "bangBang.torque,plant.tipDisplacement,plant.hubAngle";
    commands.push_back(runScenario(context, run, runFile(n)).command);
  }
  Figure response{"bang_bang_20g", "Bang-bang torque and the arm's response, M_p = 20 g", "seed 000 figures 7, 8 and 9",
                  "The torque of eq 17 (0.3 N m from 0.2 s to 0.5 s, -0.3 N m to 0.8 s) and the end-point displacement "
                  "y(L) = L theta + w and hub angle it produces, for one element (dashed) and n = " + std::to_string(nc) +
                      " (solid). Without damping the vibration persists around the final position.",
                  commands, {runFile(1), runFile(nc)}, {}, 3, {}};
  response.panels.push_back({"torque", "time (s)", "torque (N m)", false, false,
                             {{runFile(nc), "time", "bangBang.torque", "eq 17", "steps"}}});
  Panel tip{"end-point displacement", "time (s)", "y(L) (mm)", false, false, {}};
  Panel hub{"hub angle", "time (s)", "hub angle (deg)", false, false, {}};
  for (const int n : {nc, 1}) {
    const std::string style = n == 1 ? "dashed" : "line";
    tip.series.push_back({runFile(n), "time", "plant.tipDisplacement", "n = " + std::to_string(n), style, 1.0, 1e3});
    hub.series.push_back({runFile(n), "time", "plant.hubAngle", "n = " + std::to_string(n), style, 1.0, kDeg});
  }
  response.panels.push_back(tip);
  response.panels.push_back(hub);

  master::SweepCommand levels = studyOf(context, "bang_bang_open_loop.ssd");
  levels.run.stopTime = 4.0;
  levels.vary = {"plant.elementCount=1," + std::to_string(nc),
                 context.quick ? "plant.payloadMass=0:0.05:0.1" : "plant.payloadMass=0:0.01:0.1"};
  levels.metrics = {"tipFinal=final(plant.tipDisplacement)", "hubFinal=final(plant.hubAngle)",
                    "tipMean=mean(plant.tipDisplacement,3,4)", "hubMean=mean(plant.hubAngle,3,4)"};
  const StudyResult study = runSweep(context, levels, "steady_state_vs_payload.csv");
  CsvTable rig{{"plant.payloadMass", "hubAngle"}, {}};
  for (const auto& l : seed::kHubAngleLevels)
    rig.rows.push_back({shortestNumber(l.payloadMass), shortestNumber(l.degrees / kDeg)});
  writeCsv(context.data("seed_hub_levels.csv"), rig);

  Figure steady{"steady_state_vs_payload", "Steady-state levels against payload (t = 4 s)", "seed 000 figures 10 and 11",
                "The end-point displacement and hub angle at t = 4 s (solid) and their means over 3-4 s (dotted), "
                "for n = " + std::to_string(nc) + " and one element; squares: the rig's hub-angle levels at 0, 20 "
                "and 60 g. Rigid-body motion alone gives theta = r (c - b)^2 / J with J = I_H + rho A L^3 / 3 + "
                "M_p L^2: the levels fall with the payload as 1 / J.",
                {study.command}, {"steady_state_vs_payload.csv", "seed_hub_levels.csv"}, {}, 2, {}};
  Panel tipLevel{"end-point displacement", "payload (g)", "y(L) (mm)", false, false, {}};
  Panel hubLevel{"hub angle", "payload (g)", "hub angle (deg)", false, false, {}};
  for (const int n : {nc, 1}) {
    const std::string label = "n = " + std::to_string(n);
    const double where = n;
    tipLevel.series.push_back({"steady_state_vs_payload.csv", "plant.payloadMass", "tipFinal", label + ", t = 4 s",
                               n == 1 ? "dashed" : "line", 1e3, 1e3, "plant.elementCount", where});
    tipLevel.series.push_back({"steady_state_vs_payload.csv", "plant.payloadMass", "tipMean", label + ", mean 3-4 s",
                               "dotted", 1e3, 1e3, "plant.elementCount", where});
    hubLevel.series.push_back({"steady_state_vs_payload.csv", "plant.payloadMass", "hubFinal", label + ", t = 4 s",
                               n == 1 ? "dashed" : "line", 1e3, kDeg, "plant.elementCount", where});
    hubLevel.series.push_back({"steady_state_vs_payload.csv", "plant.payloadMass", "hubMean", label + ", mean 3-4 s",
                               "dotted", 1e3, kDeg, "plant.elementCount", where});
  }
  hubLevel.series.push_back({"seed_hub_levels.csv", "plant.payloadMass", "hubAngle", "rig, measured", "squares", 1e3, kDeg});
  steady.panels = {tipLevel, hubLevel};

  Section section{"bang_bang", "The open-loop bang-bang response", "", {response, steady}, {}};
  return section;
}

}  // namespace flexarm::report
