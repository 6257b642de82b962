#include "model/two_link/manoeuvre.hpp"

#include <algorithm>
#include <cmath>

#include "common/error.hpp"
#include "model/two_link/arm.hpp"
#include "model/two_link/rigid_dynamics.hpp"

namespace flexarm::model::two_link {

void QuinticTrajectory::at(double t, Eigen::Vector2d& position, Eigen::Vector2d& velocity,
                           Eigen::Vector2d& acceleration) const {
  const double s = std::clamp(t / duration, 0.0, 1.0);
  const double shape = s * s * s * (10.0 - 15.0 * s + 6.0 * s * s);
  const double rate = 30.0 * s * s * (1.0 - s) * (1.0 - s) / duration;
  const double curve = 60.0 * s * (1.0 - s) * (1.0 - 2.0 * s) / (duration * duration);
  const Eigen::Vector2d span = target - start;
  position = start + shape * span;
  velocity = rate * span;
  acceleration = curve * span;
}

ManoeuvreTrace runManoeuvre(const TwoLinkParameters& parameters, const ManoeuvreOptions& options) {
  if (!(options.step > 0.0) || !(options.endTime > 0.0) || !(options.trajectory.duration > 0.0))
    throw Error(ErrorCode::InvalidArgument, "runManoeuvre: step, endTime and duration must be positive");
  const TwoLinkArm arm(parameters);
  const auto stepper = makeTwoLinkStepper(options.solver, arm, options.cvode);
  Eigen::VectorXd state = arm.equilibriumState(options.trajectory.start);
  const Eigen::Index size = arm.coordinateCount();
  ManoeuvreTrace trace;
  const auto steps = static_cast<long>(std::llround(options.endTime / options.step));
  for (long k = 0; k <= steps; ++k) {
    const double t = static_cast<double>(k) * options.step;
    Eigen::Vector2d position, velocity, acceleration;
    options.trajectory.at(t, position, velocity, acceleration);
    const Eigen::Vector2d theta = state.head<2>(), thetaDot = state.segment(size, 2);
    const Eigen::Vector2d torque = rigidTorque(parameters, position, velocity, acceleration) +
                                   options.proportionalGain.cwiseProduct(position - theta) +
                                   options.derivativeGain.cwiseProduct(velocity - thetaDot);
    const Observation o = arm.observe(state);
    trace.time.push_back(t);
    trace.theta.push_back(theta);
    trace.tipDeflection.push_back(o.tipDeflection);
    trace.endEffector.push_back(o.endEffector);
    trace.torque.push_back(torque);
    if (k < steps) stepper->advance(state, torque, options.step);
  }
  return trace;
}

double largestEndEffectorGap(const ManoeuvreTrace& a, const ManoeuvreTrace& b) {
  double gap = 0.0;
  for (std::size_t k = 0; k < std::min(a.time.size(), b.time.size()); ++k)
    gap = std::max(gap, (a.endEffector[k] - b.endEffector[k]).norm());
  return gap;
}

double residualAmplitude(const ManoeuvreTrace& trace, int link, double from) {
  double lo = INFINITY, hi = -INFINITY;
  for (std::size_t k = 0; k < trace.time.size(); ++k)
    if (trace.time[k] >= from) {
      lo = std::min(lo, trace.tipDeflection[k](link));
      hi = std::max(hi, trace.tipDeflection[k](link));
    }
  return hi >= lo ? 0.5 * (hi - lo) : 0.0;
}

}  // namespace flexarm::model::two_link
