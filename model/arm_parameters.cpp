#include "model/arm_parameters.hpp"

#include <cmath>
#include <sstream>

#include "common/error.hpp"
#include "common/range_checks.hpp"

namespace flexarm::model {
namespace {

void requireRange(const char* field, double value, double lo, double hi, bool loInclusive, const char* unit) {
  requireInRange("ArmParameters", field, value, lo, hi, loInclusive, unit);
}

}  // namespace

void ArmParameters::validate() const {
  requireRange("length", length, 0.0, 100.0, false, "m");
  requireRange("width", width, 0.0, 1.0, false, "m");
  requireRange("thickness", thickness, 0.0, 1.0, false, "m");
  requireRange("youngsModulus", youngsModulus, 0.0, 1e13, false, "N/m2");
  requireRange("density", density, 0.0, 1e5, false, "kg/m3");
  requireRange("hubInertia", hubInertia, 0.0, 1e3, true, "kg m2");
  requireRange("payloadMass", payloadMass, 0.0, 1e3, true, "kg");
  requireRange("payloadRotaryInertia", payloadRotaryInertia, 0.0, 1e3, true, "kg m2");
  requireRange("hubRadius", hubRadius, 0.0, 100.0, true, "m");
  if (elementCount < 1 || elementCount > 200) {
    std::ostringstream msg;
    msg << "ArmParameters.elementCount = " << elementCount
        << " is out of range: allowed 1 <= elementCount <= 200";
    throw Error(ErrorCode::InvalidArgument, msg.str());
  }
  requireRange("rayleighMassCoefficient", rayleighMassCoefficient, 0.0, 1e6, true, "1/s");
  requireRange("rayleighStiffnessCoefficient", rayleighStiffnessCoefficient, 0.0, 1.0, true, "s");
  requireRange("modalDampingRatio", modalDampingRatio, 0.0, 1.0, true, "");
  requireRange("hubViscousFriction", hubViscousFriction, 0.0, 1e3, true, "N m s/rad");
  requireRange("hubCoulombFriction", hubCoulombFriction, 0.0, 1e3, true, "N m");
  requireRange("coulombVelocityScale", coulombVelocityScale, 0.0, 1e3, false, "rad/s");
}

double ArmParameters::totalHubAxisInertia() const {
  // Written so that r = 0 gives exactly the seed's I_H + rho A L^3 / 3 + M_p L^2 + J_p.
  const double tip = tipRadius();
  return hubInertia + massPerLength() * tip * tip * tip / 3.0 - massPerLength() * hubRadius * hubRadius * hubRadius / 3.0 +
         payloadMass * tip * tip + payloadRotaryInertia;
}

const char* toString(DampingModel model) {
  switch (model) {
    case DampingModel::None: return "none";
    case DampingModel::Rayleigh: return "rayleigh";
    case DampingModel::Modal: return "modal";
  }
  return "none";
}

DampingModel dampingModelFromString(const std::string& name) {
  if (name == "none") return DampingModel::None;
  if (name == "rayleigh") return DampingModel::Rayleigh;
  if (name == "modal") return DampingModel::Modal;
  throw Error(ErrorCode::InvalidArgument,
              "damping model '" + name + "' is unknown: allowed none, rayleigh, modal");
}

}  // namespace flexarm::model
