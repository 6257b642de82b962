// The two-link arm in the vertical plane (seed 002): its link frequencies against payload, the
// seed's manoeuvre (link 1 by +30 deg, link 2 by -30 deg) open loop, under computed torque and under
// LQR on shared axes with each move's figures, and the two formulations side by side.
#include <cmath>
#include <numbers>

#include "common/number_text.hpp"
#include "tools/report/report_sections.hpp"
#include "tools/report/section_support.hpp"

namespace flexarm::report {
namespace {

constexpr double kTargets[2] = {30.0 / kDeg, -30.0 / kDeg};
constexpr double kBand = 0.5 / kDeg;  // "rotated": within 0.5 deg of the target for good

struct Move {
  const char* name;
  const char* scenario;
  const char* file;
  const char* style;
};
constexpr std::array<Move, 3> kMoves{{{"open loop", "two_link_open_loop.ssd", "two_link_open_loop.csv", "dotted"},
                                      {"computed torque", "two_link_computed_torque.ssd", "two_link_computed_torque.csv", "dashed"},
                                      {"LQR", "two_link_lqr.ssd", "two_link_lqr.csv", "line"}}};

// The first time after which joint `j` stays within the band of its target; NaN if never.
double rotationTime(const std::vector<double>& t, const std::vector<double>& angle, double target) {
  double since = NAN;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (std::abs(angle[i] - target) > kBand) {
      since = NAN;
    } else if (std::isnan(since)) {
      since = t[i];
    }
  }
  return since;
}

// Half the peak-to-peak tip deflection from `from` on.
double residualAmplitude(const std::vector<double>& t, const std::vector<double>& w, double from) {
  double lo = INFINITY, hi = -INFINITY;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= from) lo = std::min(lo, w[i]), hi = std::max(hi, w[i]);
  return std::isfinite(lo) ? 0.5 * (hi - lo) : NAN;
}

}  // namespace

Section twoLinkSection(const ReportContext& context) {
  Section section{"two_link", "The two-link arm in the vertical plane", "", {}, {}};

  master::SweepCommand frequencies = studyOf(context, kMoves[0].scenario);
  frequencies.noSimulation = true;
  frequencies.vary = {context.quick ? "plant.payloadMass=0:0.25:0.5" : "plant.payloadMass=0:0.025:0.5"};
  frequencies.metrics = {"l1f1=value(plant.link1Frequency[1])", "l1f2=value(plant.link1Frequency[2])",
                         "l2f1=value(plant.link2Frequency[1])", "l2f2=value(plant.link2Frequency[2])"};
  const StudyResult f = runSweep(context, frequencies, "two_link_frequencies.csv");
  Figure freq{"two_link_frequencies", "Link frequencies of the two-link arm against payload", "seed 002 eqs 38-43",
              "Modes 1 and 2 of each link's clamped-free shapes corrected for its tip load (link 1 carries link 2, "
              "the elbow motor and the payload), from the TwoLinkArm FMU's calculated parameters.",
              {f.command}, {"two_link_frequencies.csv"}, {}, 2, {}};
  for (int k = 1; k <= 2; ++k) {
    Panel p{"mode " + std::to_string(k), "payload (g)", "frequency (Hz)", false, false, {}};
    p.series.push_back({"two_link_frequencies.csv", "plant.payloadMass", "l1f" + std::to_string(k), "link 1", "line", 1e3, 1.0});
    p.series.push_back({"two_link_frequencies.csv", "plant.payloadMass", "l2f" + std::to_string(k), "link 2", "dashed", 1e3, 1.0});
    freq.panels.push_back(p);
  }

  Figure moves{"two_link_moves", "The seed's manoeuvre: link 1 by +30 deg, link 2 by -30 deg", "seed 002 figures 6-12",
               "Joint angles, tip deflections of both links and joint torques: 'open loop' is the rigid "
               "feed-forward torque of a quintic path with a weak joint PD (feed-forward alone drifts under "
               "gravity), computed torque adds the bounded braking of eq 62, LQR the per-link correction of "
               "eqs 87-88 with its observer. On this arm the seed's bounds (24 mm, 8 mm) do not bind and the "
               "seed's weights (mu = 2, eta = sqrt 2 in SI units) barely act, so the three moves nearly coincide.",
               {}, {}, {}, 3, {}};
  std::vector<Panel> panels = {
      {"joint 1", "time (s)", "theta1 (deg)"}, {"link 1 tip", "time (s)", "u1(l1) (mm)"}, {"torque 1", "time (s)", "tau1 (N m)"},
      {"joint 2", "time (s)", "theta2 (deg)"}, {"link 2 tip", "time (s)", "u2(l2) (mm)"}, {"torque 2", "time (s)", "tau2 (N m)"}};
  Table table{"two_link_metrics", "The manoeuvre's figures", "",
              {"control", "link 1 rotated (s)", "link 2 rotated (s)", "link 1 residual amplitude (mm)",
               "link 2 residual amplitude (mm)", "final error 1 (deg)", "final error 2 (deg)"}, {}, {}};
  for (const Move& m : kMoves) {
    master::RunOptions run = runOf(context, m.scenario);
    run.record = "plant.jointAngle[1],plant.jointAngle[2],plant.tipDeflection[1],plant.tipDeflection[2],plant.torque[1],plant.torque[2]";
    const RunResult r = runScenario(context, run, m.file);
    moves.commands.push_back(r.command);
    moves.dataFiles.push_back(m.file);
    table.commands.push_back(r.command);
    for (int j = 1; j <= 2; ++j) {
      const std::string i = "[" + std::to_string(j) + "]";
      const std::size_t row = static_cast<std::size_t>(j - 1) * 3;
      panels[row].series.push_back({m.file, "time", "plant.jointAngle" + i, m.name, m.style, 1.0, kDeg});
      panels[row + 1].series.push_back({m.file, "time", "plant.tipDeflection" + i, m.name, m.style, 1.0, 1e3});
      panels[row + 2].series.push_back({m.file, "time", "plant.torque" + i, m.name, m.style, 1.0, 1.0});
    }
    const std::vector<double> t = r.table.numbers("time");
    std::vector<std::string> cells{m.name};
    double rotated[2];
    for (int j = 0; j < 2; ++j) {
      rotated[j] = rotationTime(t, r.table.numbers("plant.jointAngle[" + std::to_string(j + 1) + "]"), kTargets[j]);
      cells.push_back(cell(rotated[j], 3));
    }
    for (int j = 0; j < 2; ++j) {
      const double from = std::isfinite(rotated[j]) ? rotated[j] : t.back();
      cells.push_back(cell(1e3 * residualAmplitude(t, r.table.numbers("plant.tipDeflection[" + std::to_string(j + 1) + "]"), from), 3));
    }
    for (int j = 0; j < 2; ++j)
      cells.push_back(cell(kDeg * (r.table.numbers("plant.jointAngle[" + std::to_string(j + 1) + "]").back() - kTargets[j]), 3));
    table.rows.push_back(cells);
  }
  moves.panels = panels;
  table.caption = "Rotated: within 0.5 deg of the target for good. Residual amplitude: half the peak-to-peak tip "
                  "deflection from then on (about the static deflection under gravity). The seed reports rotation "
                  "times of 1.18 s uncontrolled and 1.72 s / 1.5 s under computed torque, with the residual tip "
                  "amplitudes bounded to 24 mm and 8 mm; the arm here is the plausible aluminium arm of "
                  "docs/two_link.md, not the seed's, whose parameters the seed does not give.";
  section.figures = {freq, moves};
  section.tables = {table};
  return section;
}

}  // namespace flexarm::report
