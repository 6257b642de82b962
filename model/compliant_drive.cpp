#include "model/compliant_drive.hpp"

#include <cmath>
#include <sstream>

#include "common/error.hpp"

namespace flexarm::model {

StructuralMatrices assembleCompliantDriveMatrices(const ArmParameters& parameters, const CompliantDrive& drive) {
  if (!(std::isfinite(drive.driveInertia) && drive.driveInertia > 0.0 &&
        drive.driveInertia <= parameters.hubInertia) ||
      !(std::isfinite(drive.couplingStiffness) && drive.couplingStiffness > 0.0)) {
    std::ostringstream msg;
    msg << "CompliantDrive: need 0 < driveInertia <= hubInertia (" << parameters.hubInertia
        << " kg m2) and couplingStiffness > 0, got " << drive.driveInertia << " kg m2 and "
        << drive.couplingStiffness << " N m/rad";
    throw Error(ErrorCode::InvalidArgument, msg.str());
  }
  ArmParameters beamSide = parameters;
  beamSide.hubInertia = parameters.hubInertia - drive.driveInertia;  // I_H - J_d stays on the beam side
  const StructuralMatrices rigid = assembleStructuralMatrices(beamSide);
  const int size = driveAngleDof(parameters) + 1;
  const int phi = size - 1;
  StructuralMatrices out;
  out.mass = Eigen::MatrixXd::Zero(size, size);
  out.stiffness = Eigen::MatrixXd::Zero(size, size);
  out.mass.topLeftCorner(phi, phi) = rigid.mass;
  out.stiffness.topLeftCorner(phi, phi) = rigid.stiffness;
  out.mass(phi, phi) = drive.driveInertia;
  const double k = drive.couplingStiffness;
  out.stiffness(kHubAngleDof, kHubAngleDof) += k;
  out.stiffness(kHubAngleDof, phi) -= k;
  out.stiffness(phi, kHubAngleDof) -= k;
  out.stiffness(phi, phi) += k;
  return out;
}

}  // namespace flexarm::model
