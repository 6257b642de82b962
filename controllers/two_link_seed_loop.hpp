#pragma once
// The loops of the shipped two-link scenarios (tools/scenarios/two_link_*.ssd) on the libraries, without FMI:
// the seed 002 manoeuvre (link 1 by +30 deg, link 2 by -30 deg from rest on the horizontal) under the
// open-loop feed-forward, the computed-torque controller (section 4.2.2) or computed torque plus the per-link
// LQR with its observer (section 4.3), each with the scenarios' weak joint PD. The torques are computed at
// each t_k = k h from the state at t_k and held over the step, as the master's Jacobi propagation does, so a
// scenario run equals this loop to the CSV's digits (tests/master/two_link_scenarios_test.cpp).
#include <Eigen/Core>
#include <array>
#include <vector>

#include "controllers/two_link_computed_torque.hpp"
#include "controllers/two_link_lqr.hpp"
#include "model/stepper.hpp"
#include "model/two_link/parameters.hpp"
#include "model/two_link/stepper.hpp"

namespace flexarm::control {

enum class TwoLinkSeedController {
  OpenLoop,        // two_link_open_loop.ssd: the uncontrolled symmetric move
                   // (boundBraking = false)
  ComputedTorque,  // two_link_computed_torque.ssd: braking bounded by u_max (eq
                   // 62)
  Lqr,             // two_link_lqr.ssd: the computed-torque feed-forward minus K_j qhat_j
                   // (eq 88)
};
const char* toString(TwoLinkSeedController controller);

struct TwoLinkSeedLoopOptions {
  TwoLinkSeedController controller = TwoLinkSeedController::ComputedTorque;
  TwoLinkComputedTorqueSpecification move;                        // boundBraking is set from `controller`
  Eigen::Vector2d proportionalGain = Eigen::Vector2d(30.0, 4.0);  // N m/rad, the scenarios' PD
  Eigen::Vector2d derivativeGain = Eigen::Vector2d(3.0, 0.4);     // N m s/rad
  TwoLinkLqrWeights weights;                                      // the LQR FMU's defaults
  // Diagnosis only (docs/two_link.md "The seed's results"): the LQR acts on the plant's own modal
  // coordinates instead of the observer's estimate. Decoupled plants only, where they are the
  // subsystems' states (deviations from the static deflection); refused on the coupled formulation.
  bool lqrOnPlantModes = false;
  double step = 1e-3;                                             // s
  double endTime = 3.0;                                           // s
  model::two_link::TwoLinkSolver solver = model::two_link::TwoLinkSolver::Exponential;  // the TwoLinkArm FMU's
  model::CvodeOptions cvode{1e-8, 1e-10, 500000, 5};              // the TwoLinkArm FMU's tolerances
};

struct TwoLinkSeedTrace {
  std::vector<double> time;                    // t_k, k = 0..N
  std::vector<Eigen::Vector2d> theta;          // rad, joint angles at t_k
  std::vector<Eigen::Vector2d> tipDeflection;  // m
  std::vector<Eigen::Vector2d> tipSlope;       // rad, du_j/dx at the tip
  std::vector<Eigen::Vector2d> torque;         // N m, applied over [t_k, t_k+1) (the last one repeated)
  std::vector<Eigen::Vector2d> feedforward;    // N m, eq 60 plus PD (equal to torque but under LQR)
  TwoLinkComputedTorqueDesign design;
  std::array<LinkLqrDesign, 2> lqr;  // designed also when unused (the same weights)
};

// `plant`: the simulated arm (its formulation included); `design`: the arm both controllers are designed on
// (the controller FMUs' design arm).
TwoLinkSeedTrace runTwoLinkSeedLoop(const model::two_link::TwoLinkParameters& plant,
                                    const model::two_link::TwoLinkParameters& design,
                                    const TwoLinkSeedLoopOptions& options);

}  // namespace flexarm::control
