// The two-link arm in the vertical plane (seed 002), on the arm fitted to the seed's open-loop poles:
// the fit's residuals, the root loci and Nyquist curves of each link's subsystem (seed figures 4, 5),
// its link frequencies against payload, the seed's manoeuvre (link 1 by +30 deg, link 2 by -30 deg)
// open loop, under computed torque and under LQR on shared axes with the seed's printed numbers marked
// (figures 6-13), and the seed's numbers beside the model's (docs/two_link.md).
#include <cmath>
#include <fstream>
#include <numbers>

#include "common/number_text.hpp"
#include "controllers/two_link_seed_comparison.hpp"
#include "controllers/two_link_seed_figures.hpp"
#include "model/two_link/arm.hpp"
#include "model/two_link/seed_pole_fit.hpp"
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

constexpr const char* kSeedCommand = "flexarm-model --two-link-seed   # the fit, the loci and the Nyquist data as CSV";

// The three scenario runs as the comparison's traces: the CSV's columns, the designs of the FMUs'
// design arm (the fitted one) with the scenarios' settings.
control::TwoLinkSeedTrace traceOf(const CsvTable& table, const control::TwoLinkSeedController controller) {
  const model::two_link::TwoLinkParameters arm;
  const model::two_link::TwoLinkArm designArm(arm);
  const control::TwoLinkSeedLoopOptions options = control::seedLoopOptions();
  control::TwoLinkComputedTorqueSpecification spec = options.move;
  spec.boundBraking = controller != control::TwoLinkSeedController::OpenLoop;
  control::TwoLinkSeedTrace trace;
  trace.design = control::designTwoLinkComputedTorque(designArm, spec);
  trace.lqr = {control::designLinkLqr(designArm, 1, options.weights), control::designLinkLqr(designArm, 2, options.weights)};
  trace.time = table.numbers("time");
  const auto column = [&](const std::string& name) { return table.numbers(name); };
  const auto a1 = column("plant.jointAngle[1]"), a2 = column("plant.jointAngle[2]");
  const auto u1 = column("plant.tipDeflection[1]"), u2 = column("plant.tipDeflection[2]");
  const auto t1 = column("plant.torque[1]"), t2 = column("plant.torque[2]");
  for (std::size_t k = 0; k < trace.time.size(); ++k) {
    trace.theta.emplace_back(a1[k], a2[k]);
    trace.tipDeflection.emplace_back(u1[k], u2[k]);
    trace.tipSlope.emplace_back(0.0, 0.0);
    trace.torque.emplace_back(t1[k], t2[k]);
    trace.feedforward.emplace_back(t1[k], t2[k]);
  }
  return trace;
}

// Seed figure 4 (root loci under the LQR's weight, open-loop poles and the seed's marked) and figure 5
// (Nyquist), from the library on the fitted arm; and the fit's residuals.
void addSubsystemFigures(const ReportContext& context, Section& section) {
  namespace tl = model::two_link;
  const tl::TwoLinkArm arm{tl::TwoLinkParameters{}};
  {
    std::ofstream out(context.data("two_link_root_loci.csv"), std::ios::binary);
    control::writeRootLoci(out, arm, control::seedLqrWeights());
  }
  {
    std::ofstream out(context.data("two_link_nyquist.csv"), std::ios::binary);
    control::writeNyquist(out, arm);
  }
  {
    // set = 10 link + 1 the seed's open-loop poles, + 2 the seed's closed-loop poles.
    std::ofstream out(context.data("two_link_seed_poles.csv"), std::ios::binary);
    out << "set,real,imaginary\n";
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 3; ++i) {
        out << 10 * (j + 1) + 1 << "," << tl::kSeedOpenLoopPoles[j][i].real() << "," << tl::kSeedOpenLoopPoles[j][i].imag() << "\n";
        out << 10 * (j + 1) + 2 << "," << tl::kSeedClosedLoopPoles[j][i].real() << "," << tl::kSeedClosedLoopPoles[j][i].imag() << "\n";
      }
  }
  Figure loci{"two_link_root_loci", "Root loci of each link's flexible subsystem under the LQR weight", "seed 002 figure 4",
              "Closed-loop poles of eq 93 as mu sweeps from 1e-4 to 100 times the seed's mu = 2 per dm^2 (eta = sqrt 2 "
              "per (N m)^2), open-loop poles at the start of each locus, the seed's open-loop (crosses) and closed-loop "
              "(squares) poles marked. The model's modes 2 and 3 lie at " + cell(arm.modes(1).frequency(1), 3) + " and " +
                  cell(arm.modes(1).frequency(2), 3) + " rad/s (link 1) where the seed has 53 and 124: no clamped "
              "link reaches the seed's mode ratios (docs/two_link.md).",
              {kSeedCommand}, {"two_link_root_loci.csv", "two_link_seed_poles.csv"}, {}, 2, {}};
  for (int j = 1; j <= 2; ++j) {
    Panel p{"link " + std::to_string(j), "real part (1/s)", "imaginary part (rad/s)", false, false, {}};
    for (int i = 1; i <= 3; ++i)
      p.series.push_back({"two_link_root_loci.csv", "real", "imaginary", "mode " + std::to_string(i), "line", 1.0, 1.0,
                          "curve", static_cast<double>(10 * j + i)});
    p.series.push_back({"two_link_seed_poles.csv", "real", "imaginary", "seed, open loop", "crosses", 1.0, 1.0, "set",
                        static_cast<double>(10 * j + 1)});
    p.series.push_back({"two_link_seed_poles.csv", "real", "imaginary", "seed, LQR", "squares", 1.0, 1.0, "set",
                        static_cast<double>(10 * j + 2)});
    loci.panels.push_back(p);
  }
  Figure nyquist{"two_link_nyquist", "Nyquist curves of each link's open-loop subsystem", "seed 002 figure 5",
                 "G_j(i w) = C_j (i w I - A_j)^-1 B_j of eq 58, tip deflection per N m at the joint, 0.1 to 1000 rad/s. "
                 "As in the seed, link 1's gain is the larger.",
                 {kSeedCommand}, {"two_link_nyquist.csv"}, {}, 1, {}};
  Panel np{"tip deflection per joint torque", "real part (mm/(N m))", "imaginary part (mm/(N m))", false, false, {}};
  np.series.push_back({"two_link_nyquist.csv", "real", "imaginary", "link 1", "line", 1e3, 1e3, "link", 1.0});
  np.series.push_back({"two_link_nyquist.csv", "real", "imaginary", "link 2", "dashed", 1e3, 1e3, "link", 2.0});
  nyquist.panels.push_back(np);
  section.figures.push_back(loci);
  section.figures.push_back(nyquist);

  // Why the controllers leave the seed's effects unseen (docs/two_link.md, "The seed's results").
  const control::TwoLinkSeedLoopOptions loop = control::seedLoopOptions();
  {
    std::ofstream out(context.data("two_link_eq62.csv"), std::ios::binary);
    control::writeEq62Spectra(out, arm, loop.move);
  }
  {
    std::ofstream out(context.data("two_link_joint_servo.csv"), std::ios::binary);
    control::writeJointServo(out, arm, loop.proportionalGain, loop.derivativeGain);
  }
  {
    std::ofstream out(context.data("two_link_first_modes.csv"), std::ios::binary);
    control::writeFirstModes(out, arm);
  }
  Figure eq62{"two_link_eq62", "Eq 62 read literally on the uncontrolled move", "seed 002 eq 62",
              "w |U_j(i w)| of each link's damped subsystem under the symmetric move of 30 deg in 1.18 s, against "
              "the seed's bound u_jmax (24 mm, 8 mm): for a constant bound L{u_max}(i w) = u_max / (i w). Link 1 stays "
              "just under its bound, link 2 is far over it near 6 rad/s, where joint 1's acceleration phase (which the "
              "seed's procedure keeps) drives it through the elbow; no braking of either joint brings it under 8 mm.",
              {kSeedCommand, "ctest --test-dir build -R TwoLinkEq62 -V"}, {"two_link_eq62.csv"}, {}, 2, {}};
  Figure servo{"two_link_joint_servo", "What the LQR torque does at a joint held by the scenarios' PD", "",
               "Base acceleration of each link per unit torque at its joint, relative to the design's 1 / I_j, under the "
               "joint PD (30 / 3 and 4 / 0.4 N m per rad, rad/s); the design of eqs 72 and 87 assumes magnitude 1 at "
               "phase 0. At the links' first modes (vertical lines) the phase is +88 and +70 deg: the LQR's rate "
               "feedback no longer damps.",
               {kSeedCommand, "ctest --test-dir build -R TwoLinkLqrServo -V"},
               {"two_link_joint_servo.csv", "two_link_first_modes.csv"}, {}, 2, {}};
  for (int j = 1; j <= 2; ++j) {
    const double link = static_cast<double>(j);
    Panel p{"link " + std::to_string(j), "frequency (rad/s)", "w |U(i w)| (mm)", true, false, {}};
    p.series.push_back({"two_link_eq62.csv", "frequency", "spectrum", "uncontrolled move", "line", 1.0, 1e3, "link", link});
    p.series.push_back({"two_link_eq62.csv", "frequency", "bound", "u_max", "dashed", 1.0, 1e3, "link", link});
    eq62.panels.push_back(p);
    Panel q{"link " + std::to_string(j), "frequency (rad/s)", "phase (deg)", true, false, {}};
    q.series.push_back({"two_link_joint_servo.csv", "frequency", "phase", "phase", "line", 1.0, 1.0, "link", link});
    q.series.push_back({"two_link_first_modes.csv", "frequency", "frequency", "first mode", "vlines", 1.0, 1.0, "link", link});
    servo.panels.push_back(q);
  }
  section.figures.push_back(eq62);
  section.figures.push_back(servo);

  const tl::SeedPoleFit fit{tl::TwoLinkParameters{}, tl::seedPoleObjective(tl::TwoLinkParameters{}), 0.0, 0,
                            tl::seedPoleResiduals(tl::TwoLinkParameters{})};
  Table poles{"two_link_seed_fit", "The arm fitted to the seed's open-loop poles (section 4.2.1)", "",
              {"link", "mode", "seed pole", "fitted arm's pole", "ln(Im / Im seed)", "ln(Re / Re seed)", "weight"},
              {}, {kSeedCommand, "ctest --test-dir build -R TwoLinkSeedFit -V"}};
  for (const tl::SeedPoleResidual& r : fit.residuals)
    poles.rows.push_back({std::to_string(r.link), std::to_string(r.mode),
                          cell(r.seed.real(), 3) + " +- " + cell(r.seed.imag(), 5) + "i",
                          cell(r.model.real(), 4) + " +- " + cell(r.model.imag(), 5) + "i", cell(r.frequencyResidual, 4),
                          cell(r.decayResidual, 4), cell(r.weight, 3)});
  poles.caption = "Free: E and c of each link (E_1 = " + cell(tl::kSeedLink1YoungsModulus / 1e9, 5) +
                  " GPa, E_2 = " + cell(tl::kSeedLink2YoungsModulus / 1e9, 5) + " GPa, c_1 = " +
                  cell(tl::kSeedLink1Damping, 5) + " kg/s, c_2 = " + cell(tl::kSeedLink2Damping, 5) +
                  " kg/s), the loads beyond each tip as a rigid body; J = " + cell(fit.objective, 5) +
                  ". The first modes are matched within 2 % in frequency and 12 % in decay, link 1's second within "
                  "25 % and 3 %; the rest are out of any clamped link's reach (docs/two_link.md).";
  section.tables.push_back(poles);
}

// The seed's marks on the manoeuvre's panels (display units: s, deg).
void writeSeedMarks(const ReportContext& context) {
  std::ofstream out(context.data("two_link_seed_marks.csv"), std::ios::binary);
  out << "panel,time,value\n";
  // Joint 1: 30 deg at 1.18 s uncontrolled, 1.72 s under computed torque, the LQR's first phase 20 deg at 0.6 s.
  out << "1,1.28,30\n1,1.82,30\n1,0.7,20\n";
  // Joint 2: -30 deg at 1.18 s and 1.5 s, the LQR's first phase -23.6 deg at 0.64 s.
  out << "2,1.28,-30\n2,1.6,-30\n2,0.74,-23.6\n";
}

}  // namespace

Section twoLinkSection(const ReportContext& context) {
  Section section{"two_link", "The two-link arm in the vertical plane", "", {}, {}};
  double firstPole[2] = {0.0, 0.0};  // damped frequencies of each link's first pole, Hz
  for (const model::two_link::SeedPoleResidual& r : model::two_link::seedPoleResiduals(model::two_link::TwoLinkParameters{}))
    if (r.mode == 1) firstPole[r.link - 1] = r.model.imag() / (2.0 * std::numbers::pi);
  section.text = "The arm is the one fitted to the seed's open-loop poles (docs/two_link.md): the aluminium strip of "
                 "the first two-link work with each link's stiffness and damping fitted, first poles at " +
                 cell(firstPole[0], 4) + " and " + cell(firstPole[1], 4) +
                 " Hz against the seed's 1.63 and 1.60 Hz. The strip itself is the parameter set "
                 "build/scenarios/two_link_aluminium_arm.ssv.";
  addSubsystemFigures(context, section);
  writeSeedMarks(context);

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
               "feed-forward torque (eq 60) of the symmetric bang-bang move in 1.18 s with a weak joint PD "
               "(feed-forward alone drifts under gravity), computed torque adds the bounded braking of eq 62, LQR the per-link correction of "
               "eqs 87-88 with its observer (mu = 2 per dm^2, eta = sqrt 2 per (N m)^2). Crosses: the seed's "
               "printed numbers (30 deg at 1.18 s uncontrolled, at 1.72 s and 1.5 s under computed torque; the LQR's "
               "first phases, 20 deg at 0.6 s and -23.6 deg at 0.64 s). On this arm too the seed's bounds (24 mm, "
               "8 mm) do not bind, so open loop and computed torque coincide (docs/two_link.md explains why).",
               {}, {}, {}, 3, {}};
  std::vector<Panel> panels = {
      {"joint 1", "time (s)", "theta1 (deg)"}, {"link 1 tip", "time (s)", "u1(l1) (mm)"}, {"torque 1", "time (s)", "tau1 (N m)"},
      {"joint 2", "time (s)", "theta2 (deg)"}, {"link 2 tip", "time (s)", "u2(l2) (mm)"}, {"torque 2", "time (s)", "tau2 (N m)"}};
  Table table{"two_link_metrics", "The manoeuvre's figures", "",
              {"control", "link 1 rotated (s)", "link 2 rotated (s)", "link 1 residual amplitude (mm)",
               "link 2 residual amplitude (mm)", "final error 1 (deg)", "final error 2 (deg)"}, {}, {}};
  std::vector<CsvTable> runs;
  for (const Move& m : kMoves) {
    master::RunOptions run = runOf(context, m.scenario);
    run.record = "plant.jointAngle[1],plant.jointAngle[2],plant.tipDeflection[1],plant.tipDeflection[2],plant.torque[1],plant.torque[2]";
    const RunResult r = runScenario(context, run, m.file);
    runs.push_back(r.table);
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
  panels[0].series.push_back({"two_link_seed_marks.csv", "time", "value", "seed", "crosses", 1.0, 1.0, "panel", 1.0});
  panels[3].series.push_back({"two_link_seed_marks.csv", "time", "value", "seed", "crosses", 1.0, 1.0, "panel", 2.0});
  moves.dataFiles.push_back("two_link_seed_marks.csv");
  moves.panels = panels;
  table.caption = "Rotated: within 0.5 deg of the target for good. Residual amplitude: half the peak-to-peak tip "
                  "deflection from then on (about the static deflection under gravity). The seed reports rotation "
                  "times of 1.18 s uncontrolled and 1.72 s / 1.5 s under computed torque, with the residual tip "
                  "amplitudes bounded to 24 mm and 8 mm; the arm here is the one fitted to the seed's poles.";
  section.figures.push_back(freq);
  section.figures.push_back(moves);
  section.tables.push_back(table);

  // The seed's numbers beside the model's, and its qualitative claims, from the three runs above.
  const control::TwoLinkSeedRuns seedRuns{traceOf(runs[0], control::TwoLinkSeedController::OpenLoop),
                                          traceOf(runs[1], control::TwoLinkSeedController::ComputedTorque),
                                          traceOf(runs[2], control::TwoLinkSeedController::Lqr)};
  const model::two_link::TwoLinkParameters fitted;
  Table numbers{"two_link_seed_numbers", "The seed's numbers and the model's", "",
                {"quantity", "seed", "model", "relative gap", "how"}, {}, table.commands};
  for (const control::SeedComparisonRow& r : control::seedComparison(fitted, seedRuns))
    numbers.rows.push_back({r.quantity + (r.unit.empty() ? "" : " (" + r.unit + ")"), cell(r.seed, 4), cell(r.model, 4),
                            std::isfinite(r.model) ? cell(100.0 * r.gap(), 3) + " %" : "-", r.note});
  numbers.caption = "Gaps over 10 % are explained in docs/two_link.md, \"The seed's results\".";
  Table claims{"two_link_seed_claims", "The seed's qualitative claims on the model", "",
               {"claim", "left", "value", "right", "value", "holds"}, {}, table.commands};
  for (const control::SeedClaim& c : control::seedClaims(fitted, seedRuns))
    claims.rows.push_back({c.claim, c.left, cell(c.leftValue, 4), c.right, cell(c.rightValue, 4), c.holds() ? "yes" : "no"});
  claims.caption = "Each claim as 'left < right'; where it does not hold, docs/two_link.md shows why.";
  section.tables.push_back(numbers);
  section.tables.push_back(claims);
  return section;
}

}  // namespace flexarm::report
