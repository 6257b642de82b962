// Seed 000 figures 13 and 14: the bang-bang torque through the rig adapter at 0, 20 and 60 g, the
// measured hub angle, hub velocity and end-point acceleration (encoder counts, 12-bit A/D
// converters, sensor noise), their power spectral densities (Welch) and the modes read off them
// beside the plant FMU's frequencies and the rig's measured modes.
#include <cmath>
#include <numbers>

#include "common/number_text.hpp"
#include "tools/report/report_sections.hpp"
#include "tools/report/rig_spectra.hpp"
#include "tools/report/section_support.hpp"
#include "tools/report/seed_figures.hpp"

namespace flexarm::report {
namespace {

constexpr std::array<double, 3> kPayloads{0.0, 0.02, 0.06};

struct Signal {
  const char* column;
  const char* title;
  const char* unit;
  double scale;
};
const std::array<Signal, 3> kSignals{{{"rig.measuredHubAngle", "hub angle", "deg", kDeg},
                                      {"rig.measuredHubVelocity", "hub velocity", "rad/s", 1.0},
                                      {"rig.measuredTipAcceleration", "end-point acceleration", "m/s^2", 1.0}}};

std::string grams(double kg) { return roundedNumber(kg * 1e3, 3) + "g"; }

}  // namespace

Section rigSpectraSection(const ReportContext& context) {
  const RigSpectraSettings settings = rigSpectraSettings(context.quick);
  master::SweepCommand modes = studyOf(context, "bang_bang_rig.ssd");
  modes.noSimulation = true;
  modes.vary = {"plant.payloadMass=0,0.02,0.06"};
  modes.metrics = {"f1=value(plant.flexibleFrequency[1])", "f2=value(plant.flexibleFrequency[2])",
                   "f3=value(plant.flexibleFrequency[3])"};
  const StudyResult model = runSweep(context, modes, "rig_model_modes.csv");
  CsvTable modeLines{{"plant.payloadMass", "frequency"}, {}};

  Table table{"rig_modes", "Modes read off the simulated rig's spectra", "",
              {"payload (g)", "signal", "mode 1 (Hz)", "mode 2 (Hz)", "mode 3 (Hz)", "model (Hz)", "rig, measured (Hz)"}, {}, {}};
  Table levels{"rig_levels", "Hub-angle level after the bang-bang torque", "",
               {"payload (g)", "simulated, mean over 2-3 s (deg)", "rig, measured (deg)", "difference (deg)"}, {}, {}};
  std::vector<Figure> figures;
  Figure zero{"rig_0g", "The rig's measured signals without payload, with their spectra", "seed 000 figure 13", "", {}, {}, {}, 2, {}};
  Figure loaded{"rig_20g_60g", "The rig's measured signals with 20 g and 60 g, with their spectra", "seed 000 figure 14", "", {}, {}, {}, 4, {}};
  std::vector<std::vector<Panel>> rows(3);
  double zeroGMode1 = NAN;
  for (const double payload : kPayloads) {
    master::RunOptions run = runOf(context, "bang_bang_rig.ssd");
    run.stopTime = settings.stopTime();
    run.assignments = {"plant.payloadMass=" + shortestNumber(payload)};
    run.record = "bangBang.torque,rig.torque,plant.hubAngle,rig.measuredHubAngle,rig.measuredHubVelocity,rig.measuredTipAcceleration";
    const std::string file = "rig_" + grams(payload) + ".csv";
    const RunResult result = runScenario(context, run, file);
    const RigSpectra spectra = analyseRigRun(result.table, settings);
    const std::string psdFile = "rig_" + grams(payload) + "_psd.csv";
    writeCsv(context.data(psdFile), spectraTable(spectra));

    std::array<double, 3> f{};
    for (int k = 0; k < 3; ++k) {
      f[static_cast<std::size_t>(k)] = valueAt(model.table, {{"plant.payloadMass", payload}}, "f" + std::to_string(k + 1));
      modeLines.rows.push_back({shortestNumber(payload), shortestNumber(f[static_cast<std::size_t>(k)])});
    }
    if (payload == 0.0) zeroGMode1 = f[0];
    std::string measured = "-";
    for (const auto& m : seed::kMeasuredModes)
      if (m.payloadMass == payload) measured = cell(m.modes[0]) + ", " + cell(m.modes[1]) + ", " + cell(m.modes[2]);
    for (std::size_t s = 0; s < kSignals.size(); ++s) {
      std::vector<std::string> row{cell(payload * 1e3), kSignals[s].title};
      for (int k = 0; k < 3; ++k) {
        if (k >= static_cast<int>(spectra.peaks[s].size())) {
          row.push_back("-");
          continue;
        }
        // A peak farther than one bin from every model mode is marked: not a mode of the arm.
        const double peak = spectra.peaks[s][static_cast<std::size_t>(k)].frequency;
        bool mode = false;
        for (const double fm : f) mode = mode || std::abs(peak - fm) <= settings.resolution();
        row.push_back(cell(peak) + (mode ? "" : " *"));
      }
      row.push_back(cell(f[0]) + ", " + cell(f[1]) + ", " + cell(f[2]));
      row.push_back(measured);
      table.rows.push_back(row);
    }
    const std::vector<double> hub = result.table.numbers("rig.measuredHubAngle");
    const std::vector<double> t = result.table.numbers("time");
    double sum = 0.0;
    int count = 0;
    for (std::size_t i = 0; i < t.size(); ++i)
      if (t[i] >= 2.0 && t[i] <= 3.0) sum += hub[i], ++count;
    const double level = sum / count * kDeg;
    for (const auto& l : seed::kHubAngleLevels)
      if (l.payloadMass == payload) levels.rows.push_back({cell(payload * 1e3), cell(level, 3), cell(l.degrees, 3), cell(level - l.degrees, 2)});

    Figure& figure = payload == 0.0 ? zero : loaded;
    figure.commands.push_back(result.command);
    figure.dataFiles.push_back(file);
    figure.dataFiles.push_back(psdFile);
    for (std::size_t s = 0; s < kSignals.size(); ++s) {
      const std::string label = std::string(kSignals[s].title) + ", " + grams(payload);
      Panel time{label, "time (s)", std::string(kSignals[s].title) + " (" + kSignals[s].unit + ")", false, false,
                 {{file, "time", kSignals[s].column, "measured", "line", 1.0, kSignals[s].scale}}, 3.0};
      const std::string unit2 = std::string("(") + kSignals[s].unit + ")^2/Hz";
      Panel psd{"spectrum, " + label, "frequency (Hz)", unit2, false, true,
                {{psdFile, "frequency", kSignals[s].column, "Welch PSD", "line", 1.0, kSignals[s].scale * kSignals[s].scale},
                 {"rig_model_mode_lines.csv", "frequency", "frequency", "model modes", "vlines", 1.0, 1.0, "plant.payloadMass", payload}},
                100.0};
      rows[s].push_back(time);
      rows[s].push_back(psd);
    }
  }
  writeCsv(context.data("rig_model_mode_lines.csv"), modeLines);
  for (std::size_t s = 0; s < 3; ++s) {
    zero.panels.push_back(rows[s][0]);
    zero.panels.push_back(rows[s][1]);
    for (std::size_t i = 2; i < 6; ++i) loaded.panels.push_back(rows[s][i]);
  }
  zero.dataFiles.push_back("rig_model_mode_lines.csv");
  loaded.dataFiles.push_back("rig_model_mode_lines.csv");
  const std::string how = "Welch power spectral densities of the free vibration after the torque, " +
                          shortestNumber(settings.start) + " s to " + shortestNumber(settings.stopTime()) + " s sampled at " +
                          shortestNumber(settings.sampleRate) + " Hz, " + std::to_string(settings.segment) +
                          "-sample Hann segments overlapping by half (resolution " + roundedNumber(settings.resolution(), 3) +
                          " Hz); vertical lines: the plant FMU's flexible frequencies.";
  zero.caption = "The torque of eq 17 asked of the rig adapter; the encoder, tachometer and accelerometer through "
                 "the 12-bit A/D converter with their noise. " + how;
  loaded.caption = zero.caption;
  table.caption = "The three highest peaks (each at least 10 times the higher of its two valleys) between " +
                  shortestNumber(settings.fromHz) + " and " + shortestNumber(settings.toHz) +
                  " Hz of each measured signal's spectrum, refined by a parabola through the log-density; " + how;
  table.caption += " *: farther than one bin from every mode of the model: intermodulation of the modes by the "
                   "rig's nonlinearities (the accelerometer's A/D clips at +-10 V, 98 m/s^2, the encoder quantises). "
                   "Without payload the model's mode 1 makes " + roundedNumber(zeroGMode1 * 0.3, 3) +
                   " periods in each 0.3 s phase of the torque, which therefore leaves it almost unexcited after "
                   "the move; the rig's 11.72 Hz makes 3.5 periods and is excited most.";
  table.commands = {model.command};
  levels.caption = "The rigid-body level r (c - b)^2 / J of the bang-bang torque falls as 1 / J; the rig's levels "
                   "fall faster with the payload, which the seed ascribes to gravity on the payload and its rotary "
                   "inertia, both left out of the model.";
  Section section{"rig", "The rig's signals and their spectra", "", {zero, loaded}, {table, levels}};
  return section;
}

}  // namespace flexarm::report
