// Seed 000 figures 2-5: the flexible frequencies against payload and hub inertia, for one element
// (the seed's symbolic model, eq 16) and for the converged element count, from the plant FMU's
// calculated parameters (`flexarm sweep --no-simulation`).
#include <cmath>
#include <cstdio>
#include <string>

#include "common/number_text.hpp"
#include "tools/report/report_sections.hpp"
#include "tools/report/section_support.hpp"
#include "tools/report/seed_figures.hpp"

namespace flexarm::report {
namespace {

constexpr double kConvergenceTolerance = 1e-3;  // modes 1-3 within 0.1 % of the finest mesh

const std::vector<std::string> kFrequencyMetrics = {"f1=value(plant.flexibleFrequency[1])",
                                                    "f2=value(plant.flexibleFrequency[2])",
                                                    "f3=value(plant.flexibleFrequency[3])"};

master::SweepCommand frequencyStudy(const ReportContext& context) {
  master::SweepCommand sweep = studyOf(context, "bang_bang_open_loop.ssd");
  sweep.noSimulation = true;
  sweep.metrics = kFrequencyMetrics;
  return sweep;
}

Series modeSeries(const std::string& data, const std::string& x, int mode, int elements, double xScale,
                  const std::string& style) {
  return {data, x, "f" + std::to_string(mode), "mode " + std::to_string(mode) + ", n = " + std::to_string(elements),
          style, xScale, 1.0, "plant.elementCount", double(elements)};
}

void writeSeedPoints(const ReportContext& context) {
  CsvTable measured{{"plant.payloadMass", "f1", "f2", "f3"}, {}};
  for (const auto& m : seed::kMeasuredModes)
    measured.rows.push_back({shortestNumber(m.payloadMass), shortestNumber(m.modes[0]), shortestNumber(m.modes[1]),
                             shortestNumber(m.modes[2])});
  writeCsv(context.data("seed_measured_modes.csv"), measured);
  CsvTable single{{"plant.payloadMass", "f1", "f2"}, {}};
  for (const auto& m : seed::kSingleElementModes)
    single.rows.push_back({shortestNumber(m.payloadMass), shortestNumber(m.modes[0]), shortestNumber(m.modes[1])});
  writeCsv(context.data("seed_single_element.csv"), single);
}

}  // namespace

Section frequencySection(const ReportContext& context, int& convergedElements) {
  Section section;
  section.id = "frequencies";
  section.title = "Flexible frequencies against payload and hub inertia";

  // Convergence: the mode frequencies at 0 g against the element count.
  master::SweepCommand convergence = frequencyStudy(context);
  convergence.run.systemFile = context.scenario("bang_bang_0g.ssd");
  const std::vector<double> counts = context.quick ? std::vector<double>{1, 2, 4, 8, 16}
                                                   : std::vector<double>{1, 2, 3, 4, 6, 8, 12, 16, 24, 32};
  convergence.vary = {"plant.elementCount=" + listOf(counts)};
  const StudyResult conv = runSweep(context, convergence, "convergence.csv");
  const double finest = counts.back();
  convergedElements = static_cast<int>(finest);
  Table convTable{"convergence", "Convergence in the element count (0 g, rig hub inertia)", "", {"n", "mode 1 (Hz)", "mode 2 (Hz)", "mode 3 (Hz)", "largest difference to n = " + cell(finest)}, {}, {conv.command}};
  for (const double n : counts) {
    double worst = 0.0;
    std::vector<std::string> row{cell(n)};
    for (int k = 1; k <= 3; ++k) {
      const double f = valueAt(conv.table, {{"plant.elementCount", n}}, "f" + std::to_string(k));
      const double ref = valueAt(conv.table, {{"plant.elementCount", finest}}, "f" + std::to_string(k));
      row.push_back(f > 0.0 ? cell(f, 5) : "-");
      worst = std::max(worst, f > 0.0 ? std::abs(f - ref) / ref : INFINITY);
    }
    char text[32];
    std::snprintf(text, sizeof text, "%.3f %%", 100.0 * worst);
    row.push_back(std::isfinite(worst) ? std::string(text) : "mode 3 missing");
    convTable.rows.push_back(row);
    if (worst < kConvergenceTolerance && convergedElements == static_cast<int>(finest)) convergedElements = static_cast<int>(n);
  }
  const int nc = convergedElements;
  convTable.caption = "Converged: n = " + std::to_string(nc) +
                      ", the fewest elements whose modes 1-3 lie within 0.1 % of those of n = " + cell(finest) +
                      " (the plant FMU's default is 8). The single element of the seed's symbolic model has two "
                      "flexible modes only.";

  // Figure 2: against payload at the rig's hub inertia.
  master::SweepCommand payload = frequencyStudy(context);
  payload.vary = {"plant.elementCount=1," + std::to_string(nc),
                  context.quick ? "plant.payloadMass=0:0.02:0.1" : "plant.payloadMass=0:0.005:0.1"};
  const StudyResult pay = runSweep(context, payload, "frequencies_vs_payload.csv");
  writeSeedPoints(context);
  Figure fig2{"frequencies_vs_payload", "Flexible frequencies against payload, I_H = 5.8598e-4 kg m^2",
              "seed 000 figure 2",
              "Modes 1-3 of the plant FMU for one element (dashed: the seed's symbolic model, which has two "
              "flexible modes) and for n = " + std::to_string(nc) + " (solid); squares: the rig's measured modes at "
              "0 g and 20 g; crosses: the seed's single-element figures.",
              {pay.command}, {"frequencies_vs_payload.csv", "seed_measured_modes.csv", "seed_single_element.csv"}, {}, 3, {}};
  for (int k = 1; k <= 3; ++k) {
    Panel p{"mode " + std::to_string(k), "payload (g)", "frequency (Hz)", false, false, {}};
    p.series.push_back(modeSeries("frequencies_vs_payload.csv", "plant.payloadMass", k, nc, 1e3, "line"));
    if (k < 3) p.series.push_back(modeSeries("frequencies_vs_payload.csv", "plant.payloadMass", k, 1, 1e3, "dashed"));
    p.series.push_back({"seed_measured_modes.csv", "plant.payloadMass", "f" + std::to_string(k), "rig, measured", "squares", 1e3});
    if (k < 3) p.series.push_back({"seed_single_element.csv", "plant.payloadMass", "f" + std::to_string(k), "seed, one element", "crosses", 1e3});
    fig2.panels.push_back(p);
  }

  // Figure 3: against hub inertia at 30 g.
  master::SweepCommand hub = frequencyStudy(context);
  hub.run.assignments = {"plant.payloadMass=0.03"};
  hub.vary = {"plant.elementCount=1," + std::to_string(nc),
              "plant.hubInertia=" + listOf(logSpaced(1e-4, 1e-1, context.quick ? 4 : 16))};
  const StudyResult hubRun = runSweep(context, hub, "frequencies_vs_hub_inertia.csv");
  Figure fig3{"frequencies_vs_hub_inertia", "Flexible frequencies against hub inertia, M_p = 30 g", "seed 000 figure 3",
              "Modes 1-3 for one element (dashed) and n = " + std::to_string(nc) +
                  " (solid) from 1e-4 to 0.1 kg m^2: from a light hub, where the arm swings about its centre of "
                  "mass, to a heavy one, where it vibrates as a cantilever. The rig's hub is 5.86e-4 kg m^2.",
              {hubRun.command}, {"frequencies_vs_hub_inertia.csv"}, {}, 3, {}};
  for (int k = 1; k <= 3; ++k) {
    Panel p{"mode " + std::to_string(k), "hub inertia (kg m^2)", "frequency (Hz)", true, false, {}};
    p.series.push_back(modeSeries("frequencies_vs_hub_inertia.csv", "plant.hubInertia", k, nc, 1.0, "line"));
    if (k < 3) p.series.push_back(modeSeries("frequencies_vs_hub_inertia.csv", "plant.hubInertia", k, 1, 1.0, "dashed"));
    fig3.panels.push_back(p);
  }

  // Figures 4 and 5: maps over payload x hub inertia.
  master::SweepCommand grid = frequencyStudy(context);
  grid.run.assignments = {"plant.elementCount=" + std::to_string(nc)};
  grid.vary = {context.quick ? "plant.payloadMass=0:0.025:0.1" : "plant.payloadMass=0:0.005:0.1",
               "plant.hubInertia=" + listOf(logSpaced(1e-4, 1e-2, context.quick ? 4 : 17))};
  const StudyResult gridRun = runSweep(context, grid, "frequency_map.csv");
  std::vector<Figure> maps;
  for (int k = 1; k <= 2; ++k) {
    ContourMap map{"frequency_map.csv", "plant.payloadMass", "plant.hubInertia", "f" + std::to_string(k), 1e3, 1.0, 1.0,
                   "payload (g)", "hub inertia (kg m^2)", "mode " + std::to_string(k) + " (Hz)", true, {}};
    map.marks = {{0.0, seed::kRigHubInertia, "rig, 0 g"}, {20.0, seed::kRigHubInertia, "rig, 20 g"}};
    Figure f{"mode" + std::to_string(k) + "_map", "Mode " + std::to_string(k) + " over payload and hub inertia",
             k == 1 ? "seed 000 figure 4" : "seed 000 figure 5",
             "Mode " + std::to_string(k) + " of n = " + std::to_string(nc) +
                 " elements; the frequency falls with both payload and hub inertia.",
             {gridRun.command}, {"frequency_map.csv"}, {}, 1, {map}};
    maps.push_back(f);
  }

  // The key table: one element, the seed's one element, converged, measured.
  Table key{"frequency_table", "Single-element, converged and measured frequencies", "", {"payload (g)", "mode", "one element (Hz)", "seed, one element (Hz)", "one element vs seed", "n = " + std::to_string(nc) + " (Hz)", "measured (Hz)", "n = " + std::to_string(nc) + " vs measured", "one element vs measured"}, {}, {pay.command}};
  for (const auto& m : seed::kMeasuredModes) {
    for (int k = 1; k <= 3; ++k) {
      const std::string f = "f" + std::to_string(k);
      const double one = k < 3 ? valueAt(pay.table, {{"plant.elementCount", 1}, {"plant.payloadMass", m.payloadMass}}, f) : NAN;
      const double converged = valueAt(pay.table, {{"plant.elementCount", double(nc)}, {"plant.payloadMass", m.payloadMass}}, f);
      double seedOne = NAN;
      for (const auto& s : seed::kSingleElementModes)
        if (s.payloadMass == m.payloadMass && k < 3) seedOne = s.modes[static_cast<std::size_t>(k - 1)];
      const double measured = m.modes[static_cast<std::size_t>(k - 1)];
      key.rows.push_back({cell(m.payloadMass * 1e3), std::to_string(k), cell(one), cell(seedOne, 3), percent(one, seedOne),
                          cell(converged), cell(measured), percent(converged, measured), percent(one, measured)});
    }
  }
  const double gap = valueAt(pay.table, {{"plant.elementCount", double(nc)}, {"plant.payloadMass", 0.0}}, "f1");
  key.caption = "Relative differences are to the right-hand reference of each pair. The converged model puts "
                "mode 1 at 0 g " + percent(gap, seed::kMeasuredModes[0].modes[0]) +
                " from the rig's measurement while modes 2 and 3 agree within a few per cent (see the gap to the "
                "rig).";

  section.text = "The plant FMU's flexible frequencies (its calculated parameters flexibleFrequency[1..3]), read "
                 "after initialisation by a study without simulation.";
  section.tables = {key, convTable};
  section.figures = {fig2, fig3, maps[0], maps[1]};
  return section;
}

}  // namespace flexarm::report
