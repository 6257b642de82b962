#include "model/two_link/parameters.hpp"

#include <cmath>
#include <sstream>

#include "common/error.hpp"
#include "common/range_checks.hpp"

namespace flexarm::model::two_link {
namespace {

void requireRange(const std::string& field, double value, double lo, double hi, bool loInclusive, const char* unit) {
  requireInRange("TwoLinkParameters", field, value, lo, hi, loInclusive, unit);
}

void validateLink(const std::string& name, const LinkParameters& link) {
  requireRange(name + ".length", link.length, 0.01, 10.0, true, "m");
  requireRange(name + ".width", link.width, 0.0, 0.5, false, "m");
  requireRange(name + ".thickness", link.thickness, 0.0, 0.5, false, "m");
  requireRange(name + ".youngsModulus", link.youngsModulus, 1e6, 1e13, true, "N/m2");
  requireRange(name + ".density", link.density, 1.0, 1e5, true, "kg/m3");
  requireRange(name + ".shearModulus", link.shearModulus, 1e5, 1e13, true, "N/m2");
  requireRange(name + ".dampingCoefficient", link.dampingCoefficient, 0.0, 1e4, true, "kg/s");
}

}  // namespace

void TwoLinkParameters::validate() const {
  validateLink("link1", link1);
  validateLink("link2", link2);
  requireRange("hub1Inertia", hub1Inertia, 0.0, 1e3, true, "kg m2");
  requireRange("actuatorMass", actuatorMass, 0.0, 1e3, true, "kg");
  requireRange("actuatorInertia", actuatorInertia, 0.0, 1e3, true, "kg m2");
  requireRange("hub2Inertia", hub2Inertia, 0.0, 1e3, true, "kg m2");
  requireRange("payloadMass", payloadMass, 0.0, 1e3, true, "kg");
  requireRange("payloadInertia", payloadInertia, 0.0, 1e3, true, "kg m2");
  requireRange("gravity", gravity, 0.0, 100.0, true, "m/s2");
  if (modeCount < 1 || modeCount > 4) {
    std::ostringstream msg;
    msg << "TwoLinkParameters.modeCount = " << modeCount << " is out of range: allowed 1 <= modeCount <= 4";
    throw Error(ErrorCode::InvalidArgument, msg.str());
  }
  if (tipLoad != TipLoad::PointMass && tipLoad != TipLoad::RigidBody)
    throw Error(ErrorCode::InvalidArgument, "TwoLinkParameters.tipLoad is unknown: allowed pointMass, rigidBody");
  if (formulation != Formulation::Decoupled && formulation != Formulation::Coupled)
    throw Error(ErrorCode::InvalidArgument, "TwoLinkParameters.formulation is unknown: allowed decoupled, coupled");
}

TipBody TwoLinkParameters::link1TipBody() const {
  if (tipLoad == TipLoad::PointMass) return {.mass = link1TipMass()};
  const double l2 = link2.length, m2 = link2.mass();
  return {.mass = link1TipMass(),
          .firstMoment = 0.5 * m2 * l2 + payloadMass * l2,
          .inertia = actuatorInertia + hub2Inertia + payloadInertia + m2 * l2 * l2 / 3.0 + payloadMass * l2 * l2};
}

TipBody TwoLinkParameters::link2TipBody() const {
  if (tipLoad == TipLoad::PointMass) return {.mass = link2TipMass()};
  return {.mass = payloadMass, .inertia = payloadInertia};
}

TwoLinkParameters aluminiumStripArm() {
  TwoLinkParameters p;
  p.link1 = LinkParameters{};
  p.link2 = LinkParameters{};
  return p;
}

const char* toString(Formulation formulation) {
  return formulation == Formulation::Decoupled ? "decoupled" : "coupled";
}

Formulation formulationFromString(const std::string& name) {
  if (name == "decoupled") return Formulation::Decoupled;
  if (name == "coupled") return Formulation::Coupled;
  throw Error(ErrorCode::InvalidArgument, "formulation '" + name + "' is unknown: allowed decoupled, coupled");
}

}  // namespace flexarm::model::two_link
