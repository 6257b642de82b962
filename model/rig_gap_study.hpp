#pragma once
// The gap to the rig (issue 14): the converged model puts mode 1 at 13.3 Hz without payload where
// the rig of seed 000 measured 11.72 Hz, while modes 2 and 3 agree within a few per cent. For each
// physically plausible addition this study finds the parameter value that brings mode 1 at 0 g to
// the measured 11.72 Hz, then evaluates modes 1-3 at 0, 20 and 60 g and the hub angle after the
// bang-bang move against the rig's figures (seed 000 section 5, figures 13 and 14).
#include <array>
#include <iosfwd>
#include <string>
#include <vector>

#include "model/arm_parameters.hpp"
#include "model/bang_bang_torque.hpp"

namespace flexarm::model {

// The rig's measurements, seed 000 section 5 (text of figures 13 and 14). The seed gives no modes
// at 60 g, only the hub-angle level.
inline constexpr std::array<double, 3> kRigPayloadsKg = {0.0, 0.02, 0.06};
inline constexpr std::array<double, 3> kRigModesNoPayloadHz = {11.72, 35.15, 65.60};  // figure 13
inline constexpr std::array<double, 3> kRigModes20gHz = {10.3, 33.0, 59.4};           // figure 14
inline constexpr std::array<double, 3> kRigHubAngleDeg = {38.0, 31.0, 24.0};          // 0, 20, 60 g

enum class RigGapCandidate {
  None,                  // today's model, for reference
  MotorHubCoupling,      // torsional spring k between the motor rotor (J_r) and the hub
  AmplifierBackEmf,      // back-EMF damping b = K_t K_e / R a voltage amplifier would add at the hub
  HubInertia,            // a larger hub inertia I_H
  TipAccelerometerMass,  // the accelerometer's mass m_a at the tip
  RootClampCompliance,   // rotational spring k between the whole hub and the beam root
  YoungsModulus,         // an effective E (or, equivalently, thickness): scales every mode
  HubRadius,             // the beam clamped at a radius r from the motor axis
};
const char* toString(RigGapCandidate candidate);
const std::vector<RigGapCandidate>& allRigGapCandidates();  // every candidate but None

struct RigGapSettings {
  ArmParameters arm = convergedRigArm();
  BangBangTorque torque;                 // seed eq 17, section 4
  double rotorInertia = 5.0e-5;          // kg m^2, J_r of the printed-disc rotor: assumed, not in the seed
  double hubAngleTime = 4.0;             // s, where the seed reads its "steady state" (figures 10-11)
  double targetFrequencyHz = kRigModesNoPayloadHz[0];
  // 32 elements: the fits move by less than 2e-5 from 16 to 64 elements, and mode 1 is within
  // 2e-7 of the exact continuous arm (tests/model/rig_gap_study_test.cpp).
  static ArmParameters convergedRigArm() {
    ArmParameters arm;
    arm.elementCount = 32;
    return arm;
  }
};

struct RigGapEvaluation {
  std::array<double, 3> modesHz{};  // first three flexible (damped, for the back-EMF) frequencies
  double mode1DampingRatio = 0.0;   // nonzero only for the back-EMF candidate
  double hubAngleDeg = 0.0;         // rigid-body hub angle at hubAngleTime after the bang-bang move (deg)
};

// The candidate at parameter `value` (SI, see parameterName) with payload M_p.
RigGapEvaluation evaluateRigGapCandidate(const RigGapSettings& settings, RigGapCandidate candidate, double value,
                                         double payloadMass);

struct RigGapFit {
  double value = 0.0;           // the parameter value that puts mode 1 at 0 g on target
  double mode1Hz = 0.0;         // mode 1 there
  double bracketLow = 0.0, bracketHigh = 0.0;  // final bisection bracket
};
// Bisection in log(value) on the search range of the candidate; throws flexarm::Error(SolverFailure)
// when mode 1 does not cross the target in that range.
RigGapFit fitRigGapCandidate(const RigGapSettings& settings, RigGapCandidate candidate);

struct RigGapRow {
  std::string candidate, parameter, unit;
  double nominalValue = 0.0;  // the value in today's model (infinity for a rigid coupling)
  double fittedValue = 0.0;     // NaN when no value in the search range reaches the target
  double evaluatedValue = 0.0;  // the value the modes are for: the fit, else the closest end of the range
  std::array<std::array<double, 3>, 3> modesHz{};        // [payload 0/20/60 g][mode 1-3]
  std::array<std::array<double, 3>, 2> relativeError{};  // [0 g, 20 g][mode]: model/rig - 1
  std::array<double, 3> hubAngleDeg{};                   // 0/20/60 g
  double mode1DampingRatio = 0.0;
  // Root mean square of the relative errors of the five measured modes not fitted (0 g modes 2-3,
  // 20 g modes 1-3); for today's model all six.
  double rmsError = 0.0;
  std::string plausibility;
};

std::vector<RigGapRow> rigGapStudy(const RigGapSettings& settings = {});
// The study as CSV, one row per candidate (the first row is today's model).
void writeRigGapTable(std::ostream& out, const std::vector<RigGapRow>& rows);

}  // namespace flexarm::model
