#pragma once
// Seed 002's printed results (sections 4.2.2, 4.3.2, 4.4; figures 6-13) beside the project's on the fitted
// arm (model/two_link/seed_pole_fit.hpp), with the seed's settings: the move of 30 deg in 1.18 s, the bounds
// 24 mm and 8 mm, the LQR weights mu = 2 and eta = sqrt 2 in the units of seedLqrWeights(). docs/two_link.md
// "The seed's results" prints the table and explains each gap over 10 %.
#include <array>
#include <iosfwd>
#include <string>
#include <vector>

#include "controllers/two_link_seed_loop.hpp"

namespace flexarm::control {

// mu = 2 per dm^2 of tip deflection and eta = sqrt 2 per (N m)^2: of the decimal units of length the one in
// which the seed's weights move link 1's first pole as the seed's do (-1.12 -> -1.29, +15 % in the decay
// rate; here -1.1431 -> -1.3143, +15.0 %), docs/two_link.md. In SI: mu =
// 200 /m^2.
TwoLinkLqrWeights seedLqrWeights();

// The shipped scenarios' settings (tools/scenarios/two_link_*.ssd): the loop defaults with the seed's LQR
// weights above.
TwoLinkSeedLoopOptions seedLoopOptions();

// The three scenario runs (open loop, computed torque, LQR) on one arm, designed on the same arm.
struct TwoLinkSeedRuns {
  TwoLinkSeedTrace openLoop, computedTorque, lqr;
};
TwoLinkSeedRuns runTwoLinkSeedScenarios(const model::two_link::TwoLinkParameters& arm,
                                        const TwoLinkSeedLoopOptions& base = seedLoopOptions());

// The seed's "two phases" (figures 11b, 12b: a joint turns part of the way, stops briefly, then completes):
// the first time, once the joint has run at over half the move's planned peak speed, that its speed (over
// +-10 ms) falls below a fifth of that peak while it is still more than a tenth of the move short, if it
// then speeds up again past three tenths of the peak; none when it slows down only at the end.
struct JointPhase {
  bool found = false;
  double time = 0.0;   // s from the move's start
  double angle = 0.0;  // rad, from the start angle
};
JointPhase firstPause(const TwoLinkSeedTrace& trace, int joint, double moveStart);

// Half the peak-to-peak tip deflection of link j (0 or 1) from `from` on.
double residualTipAmplitude(const TwoLinkSeedTrace& trace, int link, double from);
// Largest |torque_j|.
double peakTorque(const TwoLinkSeedTrace& trace, int joint);
// The angle of link 1's tip seen from joint 1, theta1 + atan(u1(l) / l) (figures 9a, 13a), at t_k.
double link1TipAngle(const TwoLinkSeedTrace& trace, const model::two_link::TwoLinkParameters& arm, std::size_t k);

struct SeedComparisonRow {
  std::string quantity, unit;
  double seed = 0.0, model = 0.0;
  double gap() const { return seed != 0.0 ? model / seed - 1.0 : 0.0; }  // relative
  std::string note;                                                      // how the project's number is obtained
};
std::vector<SeedComparisonRow> seedComparison(const model::two_link::TwoLinkParameters& arm,
                                              const TwoLinkSeedRuns& runs);
void writeSeedComparison(std::ostream& out, const std::vector<SeedComparisonRow>& rows);  // CSV

// The seed's qualitative claims (sections 4.2.2, 4.4) as inequalities "left < right" on the runs.
struct SeedClaim {
  std::string claim;        // what the seed says, where
  std::string left, right;  // the two sides
  double leftValue = 0.0, rightValue = 0.0;
  bool holds() const { return leftValue < rightValue; }
};
std::vector<SeedClaim> seedClaims(const model::two_link::TwoLinkParameters& arm, const TwoLinkSeedRuns& runs);
void writeSeedClaims(std::ostream& out, const std::vector<SeedClaim>& claims);  // CSV

}  // namespace flexarm::control
