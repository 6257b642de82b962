#include "controllers/two_link_computed_torque.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <sstream>
#include <utility>
#include <vector>

#include "common/error.hpp"
#include "model/two_link/rigid_dynamics.hpp"

namespace flexarm::control {

JointMove JointMove::plan(double start, double angle, double a, double b) {
  if (!(a > 0.0) || !(b > 0.0) || !std::isfinite(a) || !std::isfinite(b) || !std::isfinite(angle))
    throw Error(ErrorCode::InvalidArgument, "JointMove::plan: accelerations must be positive and finite");
  JointMove m;
  m.start = start;
  m.angle = angle;
  m.accelerationMagnitude = a;
  m.brakingMagnitude = b;
  // Peak speed v: |angle| = v (T_a + T_b) / 2 with T_a = v / a, T_b = v / b.
  const double peak = std::sqrt(2.0 * std::abs(angle) / (1.0 / a + 1.0 / b));
  m.accelerationDuration = peak / a;
  m.brakingDuration = peak / b;
  return m;
}

double JointMove::acceleration(double t) const {
  const double s = angle < 0.0 ? -1.0 : 1.0, tau = t - start;
  if (tau < 0.0 || tau >= duration()) return 0.0;
  return tau < accelerationDuration ? s * accelerationMagnitude : -s * brakingMagnitude;
}

double JointMove::velocity(double t) const {
  const double s = angle < 0.0 ? -1.0 : 1.0, tau = t - start;
  const double peak = accelerationMagnitude * accelerationDuration;
  if (tau <= 0.0 || tau >= duration()) return 0.0;
  if (tau < accelerationDuration) return s * accelerationMagnitude * tau;
  return s * (peak - brakingMagnitude * (tau - accelerationDuration));
}

double JointMove::position(double t) const {
  const double s = angle < 0.0 ? -1.0 : 1.0, tau = t - start;
  const double peak = accelerationMagnitude * accelerationDuration;
  if (tau <= 0.0) return 0.0;
  if (tau >= duration()) return angle;
  if (tau < accelerationDuration) return s * 0.5 * accelerationMagnitude * tau * tau;
  const double tb = tau - accelerationDuration;
  return s * (0.5 * peak * accelerationDuration + peak * tb - 0.5 * brakingMagnitude * tb * tb);
}

void TwoLinkComputedTorqueSpecification::validate() const {
  auto fail = [](const std::string& what) { throw Error(ErrorCode::InvalidArgument, what); };
  if (!start.allFinite() || !move.allFinite() || move.cwiseAbs().maxCoeff() > 10.0)
    fail("TwoLinkComputedTorqueSpecification.move: allowed finite angles, |move| <= 10 rad");
  if (!(moveStart >= 0.0 && moveStart < 1e3)) fail("TwoLinkComputedTorqueSpecification.moveStart: allowed 0 <= moveStart < 1000 s");
  if (!(uncontrolledDuration > 0.0 && uncontrolledDuration < 1e3))
    fail("TwoLinkComputedTorqueSpecification.uncontrolledDuration: allowed 0 < uncontrolledDuration < 1000 s");
  if (!(vibrationBound.minCoeff() > 0.0) || !vibrationBound.allFinite())
    fail("TwoLinkComputedTorqueSpecification.vibrationBound: allowed > 0 m");
}

Eigen::Vector2d TwoLinkComputedTorqueDesign::desiredAngle(double t) const {
  return start + Eigen::Vector2d(moves[0].position(t), moves[1].position(t));
}
Eigen::Vector2d TwoLinkComputedTorqueDesign::desiredVelocity(double t) const {
  return {moves[0].velocity(t), moves[1].velocity(t)};
}
Eigen::Vector2d TwoLinkComputedTorqueDesign::desiredAcceleration(double t) const {
  return {moves[0].acceleration(t), moves[1].acceleration(t)};
}
Eigen::Vector2d TwoLinkComputedTorqueDesign::torque(const model::two_link::TwoLinkParameters& p, double t) const {
  return model::two_link::rigidTorque(p, desiredAngle(t), desiredVelocity(t), desiredAcceleration(t));  // eq 60
}

namespace {

struct Jump {
  double time, rotation, translation, tipRotation;
};

// The jumps of the base's angular acceleration (link 1 turns with joint 1, link 2 with both) and, for
// link 2, of the elbow's acceleration across it, l1 theta1'' (at theta2 = 0, the subsystems' design
// pose; the decoupled formulation of model/two_link/arm.cpp has l1 theta1'' cos theta2 and a centripetal
// term, which vanishes at rest).
// For link 1, joint 2 turns the body beyond its tip (link 2 and the payload) relative to link 1:
// theta2'' drives link 1's modes by rho_i theta2'' (link_modes.hpp; in the seed's move joint 2 turns
// back what joint 1 turns, so that body's rotation, which sigma_i assumes, largely cancels).
std::vector<Jump> accelerationJumps(const model::two_link::TwoLinkArm& arm, int link,
                                    const std::array<JointMove, 2>& moves) {
  std::vector<Jump> jumps;
  auto add = [&](const JointMove& m, double rotation, double translation, double tipRotation) {
    const double s = m.angle < 0.0 ? -1.0 : 1.0;
    for (const auto& [time, jump] : {std::pair{m.start, s * m.accelerationMagnitude},
                                     std::pair{m.start + m.accelerationDuration,
                                               -s * (m.accelerationMagnitude + m.brakingMagnitude)},
                                     std::pair{m.start + m.duration(), s * m.brakingMagnitude}})
      jumps.push_back({time, rotation * jump, translation * jump, tipRotation * jump});
  };
  if (link == 1) {
    add(moves[0], 1.0, 0.0, 0.0);
    add(moves[1], 0.0, 0.0, 1.0);
  } else {
    add(moves[0], 1.0, arm.parameters().link1.length, 0.0);
    add(moves[1], 1.0, 0.0, 0.0);
  }
  return jumps;
}

// sum_k (sigma_i d_k + P_i e_k + rho_i f_k) exp(-i w t_k) for mode i.
std::complex<double> modalForcingSpectrum(const model::two_link::LinkModes& modes, int i, const std::vector<Jump>& jumps,
                                          double w) {
  std::complex<double> sum = 0.0;
  for (const Jump& jump : jumps)
    sum += (modes.rotationCoupling(i) * jump.rotation + modes.translationCoupling(i) * jump.translation +
            modes.tipRotationCoupling(i) * jump.tipRotation) *
           std::exp(std::complex<double>(0.0, -w * jump.time));
  return sum;
}

}  // namespace

double residualTipAmplitude(const model::two_link::TwoLinkArm& arm, int link, const std::array<JointMove, 2>& moves) {
  const std::vector<Jump> jumps = accelerationJumps(arm, link, moves);
  const model::two_link::LinkModes& modes = arm.modes(link);
  double amplitude = 0.0;
  for (int i = 0; i < modes.count; ++i) {
    const double w = modes.frequency(i);
    amplitude += std::abs(modalForcingSpectrum(modes, i, jumps, w)) / (modes.modalMass(i) * w * w);
  }
  return amplitude;
}

namespace {

// i omega U(i omega): the jumps' spectrum through each damped mode of link `link`.
double eq62SpectrumOfJumps(const model::two_link::TwoLinkArm& arm, int link, const std::vector<Jump>& jumps,
                           double omega) {
  const model::two_link::LinkModes& modes = arm.modes(link);
  const double c = link == 1 ? arm.parameters().link1.dampingCoefficient : arm.parameters().link2.dampingCoefficient;
  std::complex<double> u = 0.0;
  for (int i = 0; i < modes.count; ++i) {
    const double w = modes.frequency(i), m = modes.modalMass(i);
    u -= modalForcingSpectrum(modes, i, jumps, omega) / (m * std::complex<double>(w * w - omega * omega, omega * c / m));
  }
  return std::abs(u);
}

}  // namespace

double eq62Spectrum(const model::two_link::TwoLinkArm& arm, int link, const std::array<JointMove, 2>& moves,
                    double omega) {
  return eq62SpectrumOfJumps(arm, link, accelerationJumps(arm, link, moves), omega);
}

double eq62Amplitude(const model::two_link::TwoLinkArm& arm, int link, const std::array<JointMove, 2>& moves) {
  const std::vector<Jump> jumps = accelerationJumps(arm, link, moves);
  const model::two_link::LinkModes& modes = arm.modes(link);
  double peak = 0.0;
  for (double w = 0.05 * modes.frequency(0); w < 3.0 * modes.frequency(modes.count - 1); w *= 1.001)
    peak = std::max(peak, eq62SpectrumOfJumps(arm, link, jumps, w));
  return peak;
}

TwoLinkComputedTorqueDesign designTwoLinkComputedTorque(const model::two_link::TwoLinkArm& arm,
                                                        const TwoLinkComputedTorqueSpecification& spec) {
  spec.validate();
  TwoLinkComputedTorqueDesign d;
  d.start = spec.start;
  const double T = spec.uncontrolledDuration;
  for (int j = 0; j < 2; ++j) {
    const double a = 4.0 * std::abs(spec.move(j)) / (T * T);  // symmetric move in T
    d.moves[static_cast<std::size_t>(j)] = JointMove::plan(spec.moveStart, spec.move(j), a, a);
  }
  if (spec.boundBraking) {
    for (int j = 0; j < 2; ++j) {
      // The acceleration phase stays; the largest braking b <= a (on a fine geometric scan down to
      // a/100, since A is not monotone in b) that keeps link j's residual vibration under its bound.
      auto& move = d.moves[static_cast<std::size_t>(j)];
      const double a = move.accelerationMagnitude;
      bool found = false;
      for (int k = 0; k <= 2000 && !found; ++k) {
        const double b = a * std::pow(0.01, k / 2000.0);
        auto trial = d.moves;
        trial[static_cast<std::size_t>(j)] = JointMove::plan(spec.moveStart, spec.move(j), a, b);
        if (residualTipAmplitude(arm, j + 1, trial) <= spec.vibrationBound(j)) {
          d.moves = trial;
          found = true;
        }
      }
      if (!found) {
        std::ostringstream msg;
        msg << "computed torque: no braking down to a/100 keeps link " << j + 1 << "'s residual vibration under "
            << spec.vibrationBound(j) << " m";
        throw Error(ErrorCode::NotConverged, msg.str());
      }
    }
  }
  d.residualAmplitude << residualTipAmplitude(arm, 1, d.moves), residualTipAmplitude(arm, 2, d.moves);
  return d;
}

}  // namespace flexarm::control
