#include "controllers/two_link_seed_comparison.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <ostream>

#include "model/two_link/seed_pole_fit.hpp"

namespace flexarm::control {

namespace tl = model::two_link;

namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The closed-loop (or open-loop) pole of mode i (0-based) of a design: upper half plane, by increasing
// imaginary part.
std::complex<double> pole(const Eigen::VectorXcd& poles, int i) {
  std::vector<std::complex<double>> upper;
  for (Eigen::Index k = 0; k < poles.size(); ++k)
    if (poles(k).imag() > 0) upper.push_back(poles(k));
  std::sort(upper.begin(), upper.end(), [](auto a, auto b) { return a.imag() < b.imag(); });
  return i < static_cast<int>(upper.size()) ? upper[static_cast<std::size_t>(i)] : std::complex<double>(kNaN, kNaN);
}

}  // namespace

TwoLinkLqrWeights seedLqrWeights() {
  TwoLinkLqrWeights w;
  w.tipDeflection = 2.0 / (0.1 * 0.1);  // mu = 2 per dm^2
  w.torque = std::sqrt(2.0);            // eta = sqrt 2 per (N m)^2
  return w;
}

TwoLinkSeedLoopOptions seedLoopOptions() {
  TwoLinkSeedLoopOptions o;
  o.weights = seedLqrWeights();
  return o;
}

TwoLinkSeedRuns runTwoLinkSeedScenarios(const tl::TwoLinkParameters& arm, const TwoLinkSeedLoopOptions& base) {
  TwoLinkSeedRuns runs;
  TwoLinkSeedLoopOptions o = base;
  o.controller = TwoLinkSeedController::OpenLoop;
  runs.openLoop = runTwoLinkSeedLoop(arm, arm, o);
  o.controller = TwoLinkSeedController::ComputedTorque;
  runs.computedTorque = runTwoLinkSeedLoop(arm, arm, o);
  o.controller = TwoLinkSeedController::Lqr;
  runs.lqr = runTwoLinkSeedLoop(arm, arm, o);
  return runs;
}

JointPhase firstPause(const TwoLinkSeedTrace& trace, int joint, double moveStart) {
  const JointMove& move = trace.design.moves[static_cast<std::size_t>(joint)];
  const double plannedPeak = move.accelerationMagnitude * move.accelerationDuration;  // rad/s
  const double target = std::abs(move.angle);
  JointPhase phase;
  bool moving = false;
  const std::size_t span = 10;  // samples either side: the speed over +-10 ms at 1 ms, above the ripple
  for (std::size_t k = span; k + span < trace.time.size(); ++k) {
    if (trace.time[k] <= moveStart) continue;
    const double speed = std::abs(trace.theta[k + span](joint) - trace.theta[k - span](joint)) /
                         (trace.time[k + span] - trace.time[k - span]);
    const double moved = std::abs(trace.theta[k](joint) - trace.theta.front()(joint));
    if (speed > 0.5 * plannedPeak) moving = true;
    if (moved >= 0.9 * target) break;  // the move ends: no pause before it
    if (moving && !phase.found && speed < 0.2 * plannedPeak) {  // a candidate: it must move on again
      phase.found = true;
      phase.time = trace.time[k] - moveStart;
      phase.angle = trace.theta[k](joint) - trace.theta.front()(joint);
    }
    if (phase.found && speed > 0.3 * plannedPeak) return phase;  // it did: a pause, then the rest
  }
  return JointPhase{};
}

double residualTipAmplitude(const TwoLinkSeedTrace& trace, int link, double from) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t k = 0; k < trace.time.size(); ++k)
    if (trace.time[k] >= from) {
      lo = std::min(lo, trace.tipDeflection[k](link));
      hi = std::max(hi, trace.tipDeflection[k](link));
    }
  return 0.5 * (hi - lo);
}

double peakTorque(const TwoLinkSeedTrace& trace, int joint) {
  double peak = 0.0;
  for (const Eigen::Vector2d& t : trace.torque) peak = std::max(peak, std::abs(t(joint)));
  return peak;
}

double link1TipAngle(const TwoLinkSeedTrace& trace, const tl::TwoLinkParameters& arm, std::size_t k) {
  return trace.theta[k](0) + std::atan(trace.tipDeflection[k](0) / arm.link1.length);
}

std::vector<SeedComparisonRow> seedComparison(const tl::TwoLinkParameters& arm, const TwoLinkSeedRuns& runs) {
  std::vector<SeedComparisonRow> rows;
  const auto& ol = runs.openLoop.design.moves;
  const auto& ct = runs.computedTorque.design.moves;
  rows.push_back({"link 1 rotation, uncontrolled (figure 6a)", "s", 1.18, ol[0].duration(),
                  "the move's plan: a = 4 angle / T^2 with the seed's T"});
  rows.push_back({"link 2 rotation, uncontrolled (figure 7a)", "s", 1.18, ol[1].duration(), "likewise"});
  rows.push_back({"link 1 rotation, computed torque (figure 6a)", "s", 1.72, ct[0].duration(),
                  "the braking bounded by 24 mm (eq 62)"});
  rows.push_back(
      {"link 2 rotation, computed torque (figure 7a)", "s", 1.5, ct[1].duration(), "the braking bounded by 8 mm"});
  const std::array<LinkLqrDesign, 2>& lqr = runs.lqr.lqr;
  const auto& open = tl::kSeedOpenLoopPoles;
  const auto& closed = tl::kSeedClosedLoopPoles;
  for (int link = 0; link < 2; ++link)
    for (int mode = 0; mode < 2; ++mode) {
      const double before = -pole(lqr[static_cast<std::size_t>(link)].openLoopPoles, mode).real();
      const double after = -pole(lqr[static_cast<std::size_t>(link)].closedLoopPoles, mode).real();
      const double seedShift = closed[static_cast<std::size_t>(link)][static_cast<std::size_t>(mode)].real() /
                                   open[static_cast<std::size_t>(link)][static_cast<std::size_t>(mode)].real() -
                               1.0;
      char what[96];
      std::snprintf(what, sizeof what, "link %d mode %d decay rate, LQR over open loop - 1 (section 4.3.2)", link + 1,
                    mode + 1);
      char note[96];
      std::snprintf(note, sizeof note, "%.4f -> %.4f 1/s", before, after);
      rows.push_back({what, "", seedShift, after / before - 1.0, note});
    }
  const double start = runs.lqr.design.moves[0].start;
  const JointPhase p1 = firstPause(runs.lqr, 0, start), p2 = firstPause(runs.lqr, 1, start);
  const std::string none = "no pause: the joint speed rises and falls once";
  rows.push_back({"LQR: link 2 first phase, angle (figure 12b)", "deg", -23.6, p2.found ? p2.angle * kDeg : kNaN,
                  p2.found ? "at the first dip of the joint speed" : none});
  rows.push_back({"LQR: link 2 first phase, duration (figure 12b)", "s", 0.64, p2.found ? p2.time : kNaN,
                  p2.found ? "from the move's start" : none});
  rows.push_back({"LQR: link 1 first phase, angle (figure 11b)", "deg", 20.0, p1.found ? p1.angle * kDeg : kNaN,
                  p1.found ? "at the first dip of the joint speed" : none});
  rows.push_back({"LQR: link 1 first phase, duration (figure 11b)", "s", 0.6, p1.found ? p1.time : kNaN,
                  p1.found ? "from the move's start" : none});
  (void)arm;
  return rows;
}

void writeSeedComparison(std::ostream& out, const std::vector<SeedComparisonRow>& rows) {
  out << "quantity,unit,seed,model,relative gap,note\n";
  char line[512];
  for (const SeedComparisonRow& r : rows) {
    std::snprintf(line, sizeof line, "\"%s\",%s,%.4g,%.4g,%.3f,\"%s\"\n", r.quantity.c_str(), r.unit.c_str(), r.seed,
                  r.model, r.gap(), r.note.c_str());
    out << line;
  }
}

std::vector<SeedClaim> seedClaims(const tl::TwoLinkParameters& arm, const TwoLinkSeedRuns& runs) {
  std::vector<SeedClaim> claims;
  const auto& ct = runs.computedTorque.design.moves;
  const double after = 1.5;  // s: 0.22 s after the uncontrolled move's end (the scenarios' figure)
  claims.push_back({"computed torque stretches link 1's rotation beyond 1.18 s (4.2.2, figure 6a)", "1.18 s",
                    "link 1 rotation", 1.18, ct[0].duration()});
  claims.push_back({"link 1 rotates more slowly than link 2 (4.2.2)", "link 2 rotation", "link 1 rotation",
                    ct[1].duration(), ct[0].duration()});
  for (int link = 0; link < 2; ++link) {
    const double bound = TwoLinkComputedTorqueSpecification{}.vibrationBound(link);  // the seed's 24 and 8 mm
    const std::string j = std::to_string(link + 1);
    claims.push_back({"computed torque leaves less residual vibration than open loop, link " + j + " (figure 8)",
                      "computed torque residual (m)", "open-loop residual (m)",
                      residualTipAmplitude(runs.computedTorque, link, after),
                      residualTipAmplitude(runs.openLoop, link, after)});
    claims.push_back({"the residual vibration stays under u_max, link " + j + " (4.2.2)",
                      "computed torque residual (m)", "u_max (m)",
                      residualTipAmplitude(runs.computedTorque, link, after), bound});
    claims.push_back({"LQR leaves less residual vibration than open loop, link " + j + " (figure 10)",
                      "LQR residual (m)", "open-loop residual (m)", residualTipAmplitude(runs.lqr, link, after),
                      residualTipAmplitude(runs.openLoop, link, after)});
    claims.push_back({"the LQR torque is smaller than the uncontrolled one, joint " + j + " (figures 11a, 12a)",
                      "LQR peak torque (N m)", "open-loop peak torque (N m)", peakTorque(runs.lqr, link),
                      peakTorque(runs.openLoop, link)});
  }
  // Figure 13 against figure 9: "during the first 0.6 seconds the computed torque gives a relatively delayed
  // response": link 1's tip angle turned, averaged over the first 0.6 s of the move.
  const double start = runs.lqr.design.moves[0].start;
  double sumCt = 0.0, sumLqr = 0.0;
  int count = 0;
  for (std::size_t k = 0; k < runs.lqr.time.size(); ++k)
    if (runs.lqr.time[k] > start && runs.lqr.time[k] <= start + 0.6) {
      sumCt += link1TipAngle(runs.computedTorque, arm, k) - link1TipAngle(runs.computedTorque, arm, 0);
      sumLqr += link1TipAngle(runs.lqr, arm, k) - link1TipAngle(runs.lqr, arm, 0);
      ++count;
    }
  claims.push_back({"LQR turns link 1's tip faster than computed torque over the first 0.6 s (4.4, figure 13a)",
                    "computed torque, mean tip angle turned (deg)", "LQR, mean tip angle turned (deg)",
                    sumCt / count * kDeg, sumLqr / count * kDeg});
  return claims;
}

void writeSeedClaims(std::ostream& out, const std::vector<SeedClaim>& claims) {
  out << "claim,left,left value,right,right value,holds\n";
  char line[512];
  for (const SeedClaim& c : claims) {
    std::snprintf(line, sizeof line, "\"%s\",\"%s\",%.5g,\"%s\",%.5g,%s\n", c.claim.c_str(), c.left.c_str(),
                  c.leftValue, c.right.c_str(), c.rightValue, c.holds() ? "yes" : "no");
    out << line;
  }
}

}  // namespace flexarm::control
