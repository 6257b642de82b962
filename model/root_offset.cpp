#include "model/root_offset.hpp"

#include <cmath>

#include "common/error.hpp"

namespace flexarm::model {

void addRootOffset(StructuralMatrices& matrices, const ArmParameters& p, double r) {
  if (!(std::isfinite(r) && r >= 0.0 && r <= p.length))
    throw Error(ErrorCode::InvalidArgument, "addRootOffset: need 0 <= rootRadius <= length");
  const int n = p.elementCount;
  const double l = p.elementLength(), L = p.length, rhoA = p.massPerLength(), mp = p.payloadMass;
  Eigen::MatrixXd& m = matrices.mass;
  m(kHubAngleDof, kHubAngleDof) += rhoA * (L * L * r + L * r * r) + mp * (2.0 * L * r + r * r);
  // Assembled int N_j: w_j gets l/2 from each neighbouring element, theta_j +-l^2/12 (cancelling
  // inside the arm), so only the deflections and the tip slope couple.
  for (int node = 1; node <= n; ++node) {
    const double deflection = (node < n ? l : 0.5 * l) * rhoA * r + (node == n ? mp * r : 0.0);
    m(kHubAngleDof, deflectionDof(node)) += deflection;
    m(deflectionDof(node), kHubAngleDof) += deflection;
  }
  const double tipSlope = -r * rhoA * l * l / 12.0;
  m(kHubAngleDof, slopeDof(n)) += tipSlope;
  m(slopeDof(n), kHubAngleDof) += tipSlope;
}

}  // namespace flexarm::model
