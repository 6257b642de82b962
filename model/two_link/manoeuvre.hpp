#pragma once
// The seed 002 manoeuvre (section 4.2.2: link 1 by +30 degrees, link 2 by -30 degrees) on either
// formulation: a quintic joint trajectory, its rigid inverse dynamics (seed eq 33) as feedforward
// and a weak joint PD that keeps the flexible arm, whose gravity the rigid model does not match
// exactly, on the path. Held torques over fixed steps, integrated by either two-link solver.
#include <Eigen/Dense>
#include <vector>

#include "model/stepper.hpp"
#include "model/two_link/stepper.hpp"
#include "model/two_link/parameters.hpp"

namespace flexarm::model::two_link {

// theta(t) from start to target in `duration`, zero velocity and acceleration at both ends.
struct QuinticTrajectory {
  Eigen::Vector2d start = Eigen::Vector2d::Zero();
  Eigen::Vector2d target = Eigen::Vector2d::Zero();
  double duration = 1.0;  // s
  void at(double t, Eigen::Vector2d& position, Eigen::Vector2d& velocity, Eigen::Vector2d& acceleration) const;
};

struct ManoeuvreOptions {
  QuinticTrajectory trajectory{Eigen::Vector2d::Zero(), Eigen::Vector2d(0.5235987755982988, -0.5235987755982988),
                               1.18};  // seed section 4.2.2: 30 degrees in 1.18 s
  double endTime = 3.0;                                     // s
  double step = 1e-3;                                       // s, torque hold interval
  Eigen::Vector2d proportionalGain = Eigen::Vector2d(30.0, 4.0);   // N m/rad
  Eigen::Vector2d derivativeGain = Eigen::Vector2d(3.0, 0.4);      // N m s/rad
  CvodeOptions cvode{1e-9, 1e-11, 500000, 5};
  TwoLinkSolver solver = TwoLinkSolver::Cvode;  // at the tolerances of `cvode`
};

struct ManoeuvreTrace {
  std::vector<double> time;
  std::vector<Eigen::Vector2d> theta, tipDeflection, endEffector, torque;
};

ManoeuvreTrace runManoeuvre(const TwoLinkParameters& parameters, const ManoeuvreOptions& options);

// Largest |a - b| over the common samples of two traces of the same options.
double largestEndEffectorGap(const ManoeuvreTrace& a, const ManoeuvreTrace& b);
// Half the peak-to-peak tip deflection of link j (0 or 1) after time `from`.
double residualAmplitude(const ManoeuvreTrace& trace, int link, double from);

}  // namespace flexarm::model::two_link
