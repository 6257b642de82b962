// The seed's decoupled formulation (eqs 33, 52-59) against the coupled Lagrangian one.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "model/two_link/manoeuvre.hpp"

namespace flexarm::model::two_link {
namespace {

// The aluminium-strip arm (docs/two_link.md quotes these figures for it), with the rigid-body tip.
// The joints' PD is sampled and held over the 2 ms step; with the manoeuvre's derivative gains
// (3 and 0.4 N m s/rad) that sampled velocity feedback is unstable on the coupled arm's fast modes
// at most stiffness factors (CVODE then runs out of steps as the oscillation grows; at half the
// gains still at some), so the loop here has no derivative gain, which runs at every factor: the
// comparison is of the formulations, not of the tracking loop.
double gapFor(double stiffnessFactor, double duration) {
  TwoLinkParameters p = aluminiumStripArm();
  p.link1.youngsModulus *= stiffnessFactor;
  p.link2.youngsModulus *= stiffnessFactor;
  ManoeuvreOptions options;
  options.trajectory.duration = duration;
  options.endTime = duration + 0.5;
  options.step = 2e-3;
  options.derivativeGain.setZero();  // a stable sampled loop at every factor (see above)
  p.formulation = Formulation::Coupled;
  const ManoeuvreTrace coupled = runManoeuvre(p, options);
  p.formulation = Formulation::Decoupled;
  const ManoeuvreTrace decoupled = runManoeuvre(p, options);
  return largestEndEffectorGap(coupled, decoupled);
}

TEST(TwoLinkFormulations, AgreeInTheSlowStiffLimitAndTheGapShrinksWithStiffness) {
  const double stiff = gapFor(10.0, 4.0), stiffer = gapFor(100.0, 4.0);
  std::cout << "end-effector gap, slow 4 s manoeuvre: EI x10 " << stiff * 1e3 << " mm, EI x100 "
            << stiffer * 1e3 << " mm\n";
  EXPECT_LT(stiff, 5e-3);               // millimetres on a 1 m arm
  EXPECT_LT(stiffer, 0.2 * stiff);      // and about 1/EI: both tend to the rigid arm
}

TEST(TwoLinkFormulations, SeedManoeuvreGapIsReported) {
  // Not a pass/fail figure beyond sanity: docs/two_link.md quotes what this prints.
  ManoeuvreOptions options;
  TwoLinkParameters p = aluminiumStripArm();
  p.formulation = Formulation::Coupled;
  const ManoeuvreTrace coupled = runManoeuvre(p, options);
  p.formulation = Formulation::Decoupled;
  const ManoeuvreTrace decoupled = runManoeuvre(p, options);
  const double gap = largestEndEffectorGap(coupled, decoupled);
  const double after = options.trajectory.duration;
  std::cout << "seed manoeuvre (+30/-30 deg in 1.18 s, 3 s): end-effector gap " << gap * 1e3 << " mm\n"
            << "  residual tip amplitude after 1.18 s, coupled: link1 " << residualAmplitude(coupled, 0, after) * 1e3
            << " mm, link2 " << residualAmplitude(coupled, 1, after) * 1e3 << " mm\n"
            << "  decoupled: link1 " << residualAmplitude(decoupled, 0, after) * 1e3 << " mm, link2 "
            << residualAmplitude(decoupled, 1, after) * 1e3 << " mm\n"
            << "  final tip deflections coupled " << coupled.tipDeflection.back().transpose() * 1e3
            << " mm, decoupled " << decoupled.tipDeflection.back().transpose() * 1e3 << " mm\n";
  EXPECT_GT(gap, 0.0);
  EXPECT_LT(gap, 0.1);  // the same arm, the same manoeuvre: within 10 cm
  // Both reach the target joint angles.
  for (const ManoeuvreTrace* t : {&coupled, &decoupled}) {
    EXPECT_NEAR(t->theta.back()(0), options.trajectory.target(0), 0.02);
    EXPECT_NEAR(t->theta.back()(1), options.trajectory.target(1), 0.02);
  }
}

}  // namespace
}  // namespace flexarm::model::two_link
