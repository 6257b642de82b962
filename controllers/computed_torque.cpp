#include "controllers/computed_torque.hpp"

#include <cmath>
#include <complex>
#include <sstream>

#include "common/error.hpp"
#include "model/structural_matrices.hpp"

namespace flexarm::control {

BangBangMove BangBangMove::plan(double start, double angle, double inertia, double tauA, double tauB) {
  BangBangMove m;
  m.start = start;
  m.inertia = inertia;
  const double sign = angle >= 0 ? 1.0 : -1.0;
  m.accelerationTorque = sign * tauA;
  m.brakingTorque = sign * tauB;
  // angle = (tau_a T_a^2 / 2J)(1 + tau_a / tau_b)  =>  T_a = sqrt(2 J |angle| / (tau_a (1 + tau_a/tau_b))).
  m.accelerationDuration = std::sqrt(2.0 * inertia * std::abs(angle) / (tauA * (1.0 + tauA / tauB)));
  m.brakingDuration = m.accelerationDuration * tauA / tauB;
  return m;
}

double BangBangMove::angle() const {
  return accelerationTorque * accelerationDuration / (2.0 * inertia) * (accelerationDuration + brakingDuration);
}

double BangBangMove::desiredAngle(double t) const {
  const double s = t - start, ta = accelerationDuration, tb = brakingDuration;
  if (s <= 0) return 0.0;
  const double aa = accelerationTorque / inertia, ab = brakingTorque / inertia;
  if (s <= ta) return 0.5 * aa * s * s;
  const double peak = aa * ta;
  const double u = std::min(s - ta, tb);
  return 0.5 * aa * ta * ta + peak * u - 0.5 * ab * u * u;
}

double BangBangMove::desiredVelocity(double t) const {
  const double s = t - start, ta = accelerationDuration, tb = brakingDuration;
  if (s <= 0) return 0.0;
  const double aa = accelerationTorque / inertia, ab = brakingTorque / inertia;
  if (s <= ta) return aa * s;
  if (s >= ta + tb) return 0.0;
  return aa * ta - ab * (s - ta);
}

double BangBangMove::feedforwardTorque(double t) const {
  const double s = t - start;
  // The same convention as the bang-bang source: a switch counts from its instant on.
  const double eps = 1e-9 * std::max(1.0, std::abs(t));
  if (s < -eps) return 0.0;
  if (s < accelerationDuration - eps) return accelerationTorque;
  if (s < accelerationDuration + brakingDuration - eps) return -brakingTorque;
  return 0.0;
}

ModalGains modalGains(const model::FlexibleArm& arm, int modes) {
  const int available = arm.dofCount() - 1;
  if (modes < 1 || modes > available)
    throw Error(ErrorCode::InvalidArgument, "designModes = " + std::to_string(modes) +
                                                " is out of range: allowed 1 <= designModes <= " + std::to_string(available));
  const auto& m = arm.modes();
  const int wn = model::deflectionDof(arm.elementCount());
  const double L = arm.parameters().tipRadius();  // L + r, the tip from the motor axis
  ModalGains g;
  g.omega = m.flexibleFrequenciesRadPerSecond().head(modes);
  g.product.resize(modes);
  for (int i = 0; i < modes; ++i) {
    const double b = m.modes(model::kHubAngleDof, i + 1);
    const double c = L * m.modes(model::kHubAngleDof, i + 1) + m.modes(wn, i + 1);
    g.product(i) = b * c;
  }
  return g;
}

double residualVibrationAmplitude(const ModalGains& gains, const BangBangMove& move) {
  const double t0 = move.start, t1 = t0 + move.accelerationDuration, t2 = t1 + move.brakingDuration;
  const double jumps[3] = {move.accelerationTorque, -(move.accelerationTorque + move.brakingTorque), move.brakingTorque};
  const double times[3] = {t0, t1, t2};
  double total = 0.0;
  for (Eigen::Index i = 0; i < gains.omega.size(); ++i) {
    std::complex<double> sum = 0.0;
    for (int j = 0; j < 3; ++j) sum += jumps[j] * std::exp(std::complex<double>(0.0, -gains.omega(i) * times[j]));
    total += std::abs(gains.product(i)) / (gains.omega(i) * gains.omega(i)) * std::abs(sum);
  }
  return total;
}

void ComputedTorqueSpecification::validate() const {
  auto fail = [](const std::string& m) { throw Error(ErrorCode::InvalidArgument, m); };
  if (!std::isfinite(moveAngle) || moveAngle == 0.0 || std::abs(moveAngle) > 100.0)
    fail("moveAngle = " + std::to_string(moveAngle) + " rad is out of range: allowed 0 < |moveAngle| <= 100 rad");
  if (!std::isfinite(moveStart) || moveStart < 0.0) fail("moveStart = " + std::to_string(moveStart) + " s: allowed >= 0");
  if (!std::isfinite(accelerationTorque) || accelerationTorque <= 0.0 || accelerationTorque > 1e4)
    fail("accelerationTorque = " + std::to_string(accelerationTorque) + " N m is out of range: allowed 0 < tau_a <= 1e4");
  if (!std::isfinite(vibrationBound) || vibrationBound <= 0.0 || vibrationBound > 10.0)
    fail("vibrationBound = " + std::to_string(vibrationBound) + " m is out of range: allowed 0 < bound <= 10 m");
}

ComputedTorqueDesign designComputedTorque(const model::FlexibleArm& arm, const ComputedTorqueSpecification& spec) {
  spec.validate();
  const ModalGains gains = modalGains(arm, spec.designModes);
  const double j = arm.parameters().totalHubAxisInertia();
  const double tauA = spec.accelerationTorque;
  auto amplitude = [&](double tauB) {
    return residualVibrationAmplitude(gains, BangBangMove::plan(spec.moveStart, spec.moveAngle, j, tauA, tauB));
  };
  ComputedTorqueDesign d;
  d.symmetricResidual = amplitude(tauA);
  // Scan tau_b downward from tau_a (the fastest stop) for the first value that meets the bound,
  // then bisect between it and the failing neighbour. A(tau_b) is not monotone: the scan finds the
  // largest admissible tau_b on its grid (steps of 0.05 % of tau_a), which is what the seed's
  // "stretch the rotation time until the condition holds" does by trial and error.
  constexpr int kGrid = 1960;
  const double lowest = tauA / 50.0;
  double best = 1e300, bestTau = tauA;
  double previous = tauA;
  for (int k = 0; k <= kGrid; ++k) {
    const double tauB = tauA - (tauA - lowest) * k / kGrid;
    const double a = amplitude(tauB);
    if (a < best) {
      best = a;
      bestTau = tauB;
    }
    if (a <= spec.vibrationBound) {
      double ok = tauB, bad = previous;
      if (k > 0) {
        for (int it = 0; it < 60 && bad - ok > 1e-12 * tauA; ++it) {
          const double mid = 0.5 * (ok + bad);
          (amplitude(mid) <= spec.vibrationBound ? ok : bad) = mid;
        }
      }
      d.move = BangBangMove::plan(spec.moveStart, spec.moveAngle, j, tauA, ok);
      d.predictedResidual = amplitude(ok);
      return d;
    }
    previous = tauB;
  }
  std::ostringstream msg;
  msg << "vibrationBound = " << spec.vibrationBound << " m cannot be met: the smallest residual amplitude reachable with "
      << "accelerationTorque = " << tauA << " N m is " << best << " m (brakingTorque " << bestTau
      << " N m); raise vibrationBound or lower accelerationTorque";
  throw Error(ErrorCode::InvalidArgument, msg.str());
}

ComputedTorqueDesign alignToSamples(const model::FlexibleArm& arm, const ComputedTorqueSpecification& spec,
                                    const ComputedTorqueDesign& design, double startTime, double period) {
  if (!(std::isfinite(period) && period > 0.0))
    throw Error(ErrorCode::InvalidArgument, "samplePeriod = " + std::to_string(period) + " s: allowed 0 < samplePeriod");
  auto onGrid = [&](double duration) { return std::max(1.0, std::ceil(duration / period - 1e-9)) * period; };
  ComputedTorqueDesign aligned = design;
  BangBangMove& m = aligned.move;
  m.start = startTime + std::max(0.0, std::ceil((spec.moveStart - startTime) / period - 1e-9)) * period;
  m.accelerationDuration = onGrid(design.move.accelerationDuration);
  m.brakingDuration = onGrid(design.move.brakingDuration);
  const double sign = spec.moveAngle >= 0 ? 1.0 : -1.0;
  const double tauA = 2.0 * m.inertia * std::abs(spec.moveAngle) / (m.accelerationDuration * (m.accelerationDuration + m.brakingDuration));
  m.accelerationTorque = sign * tauA;
  m.brakingTorque = sign * tauA * m.accelerationDuration / m.brakingDuration;
  aligned.predictedResidual = residualVibrationAmplitude(modalGains(arm, spec.designModes), m);
  return aligned;
}

}  // namespace flexarm::control
