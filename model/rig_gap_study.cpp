#include "model/rig_gap_study.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>
#include <numbers>
#include <ostream>
#include <sstream>

#include "common/error.hpp"
#include "model/compliant_drive.hpp"
#include "model/flexible_arm.hpp"
#include "model/modal_analysis.hpp"

namespace flexarm::model {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kRadToDeg = 180.0 / std::numbers::pi;

struct CandidateInfo {
  const char* parameter;
  const char* unit;
  double searchLow, searchHigh;  // the bisection range, SI
};

CandidateInfo info(RigGapCandidate c, const RigGapSettings& s) {
  switch (c) {
    case RigGapCandidate::None: return {"-", "-", 0, 0};
    case RigGapCandidate::MotorHubCoupling: return {"couplingStiffness", "N m/rad", 1e-2, 1e8};
    // Up to 0.06 N m s/rad mode 1 keeps zeta_1 < 0.1; beyond, it is no resonance the spectra of
    // figure 13 could show (and its damped frequency first rises, to 14.6 Hz at 0.2 N m s/rad).
    case RigGapCandidate::AmplifierBackEmf: return {"hubViscousFriction", "N m s/rad", 1e-6, 0.06};
    case RigGapCandidate::HubInertia: return {"hubInertia", "kg m2", s.arm.hubInertia, 1.0};
    case RigGapCandidate::TipAccelerometerMass: return {"accelerometerMass", "kg", 1e-6, 1.0};
    case RigGapCandidate::RootClampCompliance: return {"rootStiffness", "N m/rad", 1e-2, 1e8};
    case RigGapCandidate::YoungsModulus: return {"youngsModulus", "N/m2", 1e9, s.arm.youngsModulus};
    case RigGapCandidate::HubRadius: return {"hubRadius", "m", 1e-5, 0.5};
  }
  return {"-", "-", 0, 0};
}

double nominal(RigGapCandidate c, const RigGapSettings& s) {
  switch (c) {
    case RigGapCandidate::MotorHubCoupling:
    case RigGapCandidate::RootClampCompliance: return std::numeric_limits<double>::infinity();
    case RigGapCandidate::AmplifierBackEmf: return s.arm.hubViscousFriction;
    case RigGapCandidate::HubInertia: return s.arm.hubInertia;
    case RigGapCandidate::TipAccelerometerMass: return 0.0;
    case RigGapCandidate::YoungsModulus: return s.arm.youngsModulus;
    case RigGapCandidate::HubRadius:
    case RigGapCandidate::None: break;
  }
  return 0.0;
}

// Undamped flexible frequencies of M, K (the rigid-body eigenvalue 0 dropped), first three.
std::array<double, 3> firstThreeHz(const StructuralMatrices& matrices) {
  const Eigen::VectorXd f = analyseModes(matrices).flexibleFrequenciesHz();
  return {f(0), f(1), f(2)};
}

// Newton's inverse iteration on P(lambda) = lambda^2 M + lambda C + K: y = P^-1 P' x,
// lambda <- lambda - (e' x) / (e' y), x <- y / (e' y). The QR eigenvalues of the state matrix
// M^-1 K spread over ~10 decades at 32 elements and keep only ~1e-4 of the lowest modes; a few
// steps restore them to rounding.
std::complex<double> refineEigenvalue(const StructuralMatrices& mk, const Eigen::MatrixXd& damping,
                                      std::complex<double> lambda) {
  using Matrix = Eigen::MatrixXcd;
  const Matrix M = mk.mass.cast<std::complex<double>>(), C = damping.cast<std::complex<double>>(),
               K = mk.stiffness.cast<std::complex<double>>();
  Eigen::VectorXcd x = Eigen::VectorXcd::Constant(M.rows(), 1.0 / static_cast<double>(M.rows()));  // e' x = 1
  for (int iteration = 0; iteration < 50; ++iteration) {
    const Matrix P = lambda * lambda * M + lambda * C + K;
    Eigen::VectorXcd y = P.partialPivLu().solve((2.0 * lambda * M + C) * x);
    const std::complex<double> ey = y.sum(), step = x.sum() / ey;
    lambda -= step;
    x = y / ey;
    if (std::abs(step) < 1e-14 * std::abs(lambda)) break;
  }
  return lambda;
}

// Damped modes with hub damping: the eigenvalues of xDot = A x with Im > 0 in ascending Im, then
// refined; the real ones (the rigid-body pair, the hub's pole once damping is strong) are skipped.
void dampedModes(const FlexibleArm& arm, RigGapEvaluation& out) {
  Eigen::EigenSolver<Eigen::MatrixXd> solver(arm.stateMatrix(), false);
  if (solver.info() != Eigen::Success) throw Error(ErrorCode::SolverFailure, "rig gap: state-matrix eigenvalues failed");
  std::vector<std::complex<double>> oscillatory;
  for (const auto& lambda : solver.eigenvalues())
    if (lambda.imag() > 1e-6 * std::max(1.0, std::abs(lambda))) oscillatory.push_back(lambda);
  std::sort(oscillatory.begin(), oscillatory.end(), [](auto a, auto b) { return a.imag() < b.imag(); });
  if (oscillatory.size() < 3) throw Error(ErrorCode::SolverFailure, "rig gap: fewer than three oscillatory modes");
  for (int i = 0; i < 3; ++i) {
    const std::complex<double> lambda = refineEigenvalue(arm.structuralMatrices(), arm.dampingMatrix(), oscillatory[i]);
    if (!(std::abs(lambda - oscillatory[i]) < 1e-2 * std::abs(oscillatory[i])))
      throw Error(ErrorCode::SolverFailure, "rig gap: inverse iteration left the damped mode it started from");
    out.modesHz[i] = lambda.imag() / kTwoPi;
    if (i == 0) out.mode1DampingRatio = -lambda.real() / std::abs(lambda);
  }
}

// Hub angle after t = c of a rigid body J thetaDDot + b thetaDot = u(t), u of seed eq 17: over each
// constant-torque phase of length d, with x = d b / J, omega relaxes towards u/b,
//   omega_end = omega e^-x + (u/b)(1 - e^-x),  dtheta = omega (J/b)(1 - e^-x) + u J/b^2 (x - 1 + e^-x),
// and after c the hub coasts, omega(c) (J/b)(1 - e^-(t-c) b/J) by time t. The series of x - 1 + e^-x
// keeps small b exact. Any b > 0 brings the hub back to 0 in the end (b theta(inf) = int u dt = 0),
// which is why the angle is read at a time, the seed's 4 s.
double rigidHubAngle(const BangBangTorque& torque, double inertia, double viscous, double time) {
  if (viscous == 0.0) return torque.rigidBodyAngle(inertia);
  const double timeConstant = inertia / viscous;
  auto excess = [](double x) { return x < 1e-3 ? x * x * (0.5 - x / 6.0 + x * x / 24.0) : x - 1.0 + std::exp(-x); };
  double angle = 0.0, omega = 0.0;
  const double phases[2][2] = {{torque.amplitude, torque.switchTime - torque.accelerationStart},
                               {-torque.amplitude, torque.stopTime - torque.switchTime}};
  for (const auto& [u, d] : phases) {
    const double x = d / timeConstant, relaxed = -std::expm1(-x);
    angle += omega * timeConstant * relaxed + u * timeConstant * timeConstant / inertia * excess(x);
    omega = omega * std::exp(-x) + u / viscous * relaxed;
  }
  return angle - omega * timeConstant * std::expm1(-(time - torque.stopTime) / timeConstant);
}

}  // namespace

const char* toString(RigGapCandidate candidate) {
  switch (candidate) {
    case RigGapCandidate::None: return "today's model";
    case RigGapCandidate::MotorHubCoupling: return "motor-hub coupling";
    case RigGapCandidate::AmplifierBackEmf: return "amplifier back-EMF";
    case RigGapCandidate::HubInertia: return "hub inertia";
    case RigGapCandidate::TipAccelerometerMass: return "tip accelerometer mass";
    case RigGapCandidate::RootClampCompliance: return "root clamp compliance";
    case RigGapCandidate::YoungsModulus: return "Young's modulus";
    case RigGapCandidate::HubRadius: return "hub radius";
  }
  return "?";
}

const std::vector<RigGapCandidate>& allRigGapCandidates() {
  static const std::vector<RigGapCandidate> all = {
      RigGapCandidate::MotorHubCoupling,     RigGapCandidate::AmplifierBackEmf,
      RigGapCandidate::HubInertia,           RigGapCandidate::TipAccelerometerMass,
      RigGapCandidate::RootClampCompliance,  RigGapCandidate::YoungsModulus,
      RigGapCandidate::HubRadius};
  return all;
}

RigGapEvaluation evaluateRigGapCandidate(const RigGapSettings& s, RigGapCandidate candidate, double value,
                                         double payloadMass) {
  ArmParameters p = s.arm;
  p.payloadMass = payloadMass;
  RigGapEvaluation out;
  switch (candidate) {
    case RigGapCandidate::None: break;
    case RigGapCandidate::MotorHubCoupling:
      out.modesHz = firstThreeHz(assembleCompliantDriveMatrices(p, {s.rotorInertia, value}));
      break;
    case RigGapCandidate::RootClampCompliance:
      out.modesHz = firstThreeHz(assembleCompliantDriveMatrices(p, {p.hubInertia, value}));
      break;
    case RigGapCandidate::AmplifierBackEmf: p.hubViscousFriction = value; break;
    case RigGapCandidate::HubInertia: p.hubInertia = value; break;
    case RigGapCandidate::TipAccelerometerMass: p.payloadMass += value; break;
    case RigGapCandidate::YoungsModulus: p.youngsModulus = value; break;
    case RigGapCandidate::HubRadius: p.hubRadius = value; break;
  }
  if (candidate == RigGapCandidate::AmplifierBackEmf) {
    dampedModes(FlexibleArm(p), out);
  } else if (candidate != RigGapCandidate::MotorHubCoupling && candidate != RigGapCandidate::RootClampCompliance) {
    out.modesHz = firstThreeHz(assembleStructuralMatrices(p));
  }
  // The coupling and the clamp split I_H without changing it, so the rigid-body inertia is p's.
  out.hubAngleDeg = rigidHubAngle(s.torque, p.totalHubAxisInertia(), p.hubViscousFriction, s.hubAngleTime) * kRadToDeg;
  return out;
}

RigGapFit fitRigGapCandidate(const RigGapSettings& s, RigGapCandidate candidate) {
  const CandidateInfo c = info(candidate, s);
  if (candidate == RigGapCandidate::None) throw Error(ErrorCode::InvalidArgument, "rig gap: nothing to fit");
  auto miss = [&](double logValue) {
    return evaluateRigGapCandidate(s, candidate, std::exp(logValue), 0.0).modesHz[0] - s.targetFrequencyHz;
  };
  double lo = std::log(c.searchLow), hi = std::log(c.searchHigh);
  const double missLo = miss(lo), missHi = miss(hi);
  if ((missLo < 0.0) == (missHi < 0.0)) {
    std::ostringstream msg;
    msg << "rig gap: " << toString(candidate) << ": mode 1 does not reach " << s.targetFrequencyHz << " Hz for "
        << c.parameter << " in [" << c.searchLow << ", " << c.searchHigh << "] " << c.unit;
    throw Error(ErrorCode::SolverFailure, msg.str());
  }
  const bool lowIsBelow = missLo < 0.0;
  // 200 halvings of at most ~40 in log space reach the double resolution long before the cap.
  for (int i = 0; i < 200 && hi - lo > 1e-14 * std::max(1.0, std::abs(hi)); ++i) {
    const double mid = 0.5 * (lo + hi);
    if ((miss(mid) < 0.0) == lowIsBelow) lo = mid; else hi = mid;
  }
  RigGapFit fit;
  fit.value = std::exp(0.5 * (lo + hi));
  fit.bracketLow = std::exp(lo);
  fit.bracketHigh = std::exp(hi);
  fit.mode1Hz = evaluateRigGapCandidate(s, candidate, fit.value, 0.0).modesHz[0];
  return fit;
}

namespace {

// Why the fitted value is, or is not, believable: the figures it is compared with are stated.
const char* plausibility(RigGapCandidate candidate) {
  switch (candidate) {
    case RigGapCandidate::None:
      return "the seed's model; its rigid-body hub angle matches the rig's 38 deg at 0 g";
    case RigGapCandidate::MotorHubCoupling:
      return "no: the rotor on the spring is a new mode between modes 1 and 2 the spectra do not show, and a "
             "0.28 N m/rad coupling would wind up 60 deg under the 0.3 N m torque";
    case RigGapCandidate::AmplifierBackEmf:
      return "no fit: while mode 1 stays a resonance (zeta_1 < 0.1) hub damping raises it; it reaches 11.72 Hz "
             "only over-damped (zeta ~ 0.5); the LA5600 is a current amplifier (seed section 5): no back-EMF term";
    case RigGapCandidate::HubInertia:
      return "no: 2.75 x the seed's I_H puts 20 g mode 1 on 10.3 Hz but pulls mode 2 down 22 %: modes 2-3 "
             "depend more on I_H than mode 1";
    case RigGapCandidate::TipAccelerometerMass:
      return "no: 15 g where a miniature 303A03 weighs about 2 g; modes 2-3 fall 8-9 % and the 0 g hub angle to 29 deg";
    case RigGapCandidate::RootClampCompliance:
      return "no: the hub on the clamp spring takes mode 2's place (17 Hz); 0.06 rad of root rotation per 0.3 N m "
             "would be plain to see";
    case RigGapCandidate::YoungsModulus:
      return "no: every mode scales with sqrt(E) (or with the thickness), so modes 2-3 fall 12-13 %; E = 55 GPa "
             "is no aluminium alloy";
    case RigGapCandidate::HubRadius:
      return "best rms, mode 2 within 1 %, but mode 3 +7 % and the 0 g hub angle 30 deg; the seed gives no hub "
             "size; offered as ArmParameters::hubRadius, off by default";
  }
  return "";
}

RigGapRow makeRow(const RigGapSettings& s, RigGapCandidate candidate) {
  const CandidateInfo c = info(candidate, s);
  RigGapRow row;
  row.candidate = toString(candidate);
  row.parameter = c.parameter;
  row.unit = c.unit;
  row.nominalValue = nominal(candidate, s);
  row.fittedValue = row.evaluatedValue = row.nominalValue;
  if (candidate != RigGapCandidate::None) {
    try {
      row.fittedValue = row.evaluatedValue = fitRigGapCandidate(s, candidate).value;
    } catch (const Error&) {
      row.fittedValue = std::numeric_limits<double>::quiet_NaN();
      auto miss = [&](double v) {
        return std::abs(evaluateRigGapCandidate(s, candidate, v, 0.0).modesHz[0] - s.targetFrequencyHz);
      };
      row.evaluatedValue = miss(c.searchLow) < miss(c.searchHigh) ? c.searchLow : c.searchHigh;
    }
  }
  for (int load = 0; load < 3; ++load) {
    const RigGapEvaluation e = evaluateRigGapCandidate(s, candidate, row.evaluatedValue, kRigPayloadsKg[load]);
    row.modesHz[load] = e.modesHz;
    row.hubAngleDeg[load] = e.hubAngleDeg;
    if (load == 0) row.mode1DampingRatio = e.mode1DampingRatio;
  }
  for (int mode = 0; mode < 3; ++mode) {
    row.relativeError[0][mode] = row.modesHz[0][mode] / kRigModesNoPayloadHz[mode] - 1.0;
    row.relativeError[1][mode] = row.modesHz[1][mode] / kRigModes20gHz[mode] - 1.0;
  }
  double sum = 0.0;
  int count = 0;
  for (const auto& load : row.relativeError)
    for (double e : load)
      if (&e != &row.relativeError[0][0] || candidate == RigGapCandidate::None) sum += e * e, ++count;
  row.rmsError = std::sqrt(sum / count);
  row.plausibility = plausibility(candidate);
  return row;
}

}  // namespace

std::vector<RigGapRow> rigGapStudy(const RigGapSettings& settings) {
  std::vector<RigGapRow> rows{makeRow(settings, RigGapCandidate::None)};
  for (RigGapCandidate candidate : allRigGapCandidates()) rows.push_back(makeRow(settings, candidate));
  return rows;
}

void writeRigGapTable(std::ostream& out, const std::vector<RigGapRow>& rows) {
  out << "candidate,parameter,unit,nominal,fitted,evaluated";
  for (const char* load : {"0g", "20g", "60g"})
    for (int mode = 1; mode <= 3; ++mode) out << ",f" << mode << "_" << load << "_Hz";
  for (const char* load : {"0g", "20g"})
    for (int mode = 1; mode <= 3; ++mode) out << ",err" << mode << "_" << load;
  out << ",rmsError,hubAngle_0g_deg,hubAngle_20g_deg,hubAngle_60g_deg,zeta1_0g,plausibility\n";
  char buffer[64];
  auto number = [&](double v, const char* format) {
    std::snprintf(buffer, sizeof buffer, format, v);
    out << ',' << buffer;
  };
  for (const RigGapRow& r : rows) {
    out << r.candidate << ',' << r.parameter << ',' << r.unit;
    number(r.nominalValue, "%.6g");
    number(r.fittedValue, "%.6g");
    number(r.evaluatedValue, "%.6g");
    for (const auto& load : r.modesHz)
      for (double f : load) number(f, "%.3f");
    for (const auto& load : r.relativeError)
      for (double e : load) number(e, "%+.4f");
    number(r.rmsError, "%.4f");
    for (double a : r.hubAngleDeg) number(a, "%.2f");
    number(r.mode1DampingRatio, "%.3f");
    out << ",\"" << r.plausibility << "\"\n";
  }
}

}  // namespace flexarm::model
