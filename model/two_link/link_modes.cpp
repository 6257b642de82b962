#include "model/two_link/link_modes.hpp"

#include <cmath>

#include "common/error.hpp"
#include "model/two_link/gauss_legendre.hpp"

namespace flexarm::model::two_link {
namespace {

// The frequency equation divided by cosh(lambda), which keeps it of order one.
double frequencyFunction(double lambda, double mu) {
  const double co = std::cos(lambda), si = std::sin(lambda), th = std::tanh(lambda);
  return 1.0 / std::cosh(lambda) + co + mu * lambda * (co * th - si);
}

}  // namespace

Eigen::VectorXd clampedFreeRoots(int count, double tipMassRatio) {
  if (count < 1 || !(tipMassRatio >= 0.0) || !std::isfinite(tipMassRatio))
    throw Error(ErrorCode::InvalidArgument, "clampedFreeRoots: need count >= 1 and a finite tip mass ratio >= 0");
  Eigen::VectorXd roots(count);
  int found = 0;
  const double step = 1e-2;
  double a = 1e-3, fa = frequencyFunction(a, tipMassRatio);
  while (found < count) {
    const double b = a + step, fb = frequencyFunction(b, tipMassRatio);
    if ((fa < 0.0) != (fb < 0.0)) {
      double lo = a, hi = b, flo = fa;
      while (hi - lo > 1e-15 * hi) {
        const double mid = 0.5 * (lo + hi), fm = frequencyFunction(mid, tipMassRatio);
        if ((fm < 0.0) == (flo < 0.0)) {
          lo = mid;
          flo = fm;
        } else {
          hi = mid;
        }
      }
      roots(found++) = 0.5 * (lo + hi);
    }
    a = b;
    fa = fb;
    if (a > 100.0) throw Error(ErrorCode::NotConverged, "clampedFreeRoots: roots not found below beta l = 100");
  }
  return roots;
}

double shearCorrectedFrequency(double omega, double beta, const LinkParameters& link) {
  const double ratio = link.flexuralRigidity() * beta * beta /
                       (kRectangularShearFactor * link.area() * link.shearModulus);
  return omega * (1.0 - 0.5 * ratio);
}

Eigen::VectorXd LinkModes::shape(double x) const {
  Eigen::VectorXd v(count);
  for (int i = 0; i < count; ++i) {
    const double b = lambda(i) / length, z = b * x;
    v(i) = scale(i) * ((std::cosh(z) - std::cos(z)) - shapeRatio(i) * (std::sinh(z) - std::sin(z)));
  }
  return v;
}

Eigen::VectorXd LinkModes::slope(double x) const {
  Eigen::VectorXd v(count);
  for (int i = 0; i < count; ++i) {
    const double b = lambda(i) / length, z = b * x;
    v(i) = scale(i) * b * ((std::sinh(z) + std::sin(z)) - shapeRatio(i) * (std::cosh(z) - std::cos(z)));
  }
  return v;
}

Eigen::VectorXd LinkModes::curvature(double x) const {
  Eigen::VectorXd v(count);
  for (int i = 0; i < count; ++i) {
    const double b = lambda(i) / length, z = b * x;
    v(i) = scale(i) * b * b * ((std::cosh(z) + std::cos(z)) - shapeRatio(i) * (std::sinh(z) + std::sin(z)));
  }
  return v;
}

LinkModes computeLinkModes(const LinkParameters& link, double tipMass, int count, bool shearCorrection) {
  LinkModes modes;
  modes.count = count;
  modes.length = link.length;
  modes.tipMass = tipMass;
  const double rhoA = link.massPerLength(), l = link.length, ei = link.flexuralRigidity();
  modes.lambda = clampedFreeRoots(count, tipMass / (rhoA * l));
  modes.shapeRatio.resize(count);
  modes.scale = Eigen::VectorXd::Ones(count);
  for (int i = 0; i < count; ++i) {
    // phi''(l) = 0 (no moment at the free end) fixes the ratio of the two shape terms (seed eq 15).
    const double lam = modes.lambda(i);
    modes.shapeRatio(i) = (std::cosh(lam) + std::cos(lam)) / (std::sinh(lam) + std::sin(lam));
  }
  modes.scale = modes.shape(l).cwiseInverse();  // phi_i(l) = 1
  const QuadratureRule rule = gaussLegendre(24, 0.0, l);
  modes.modalMass = tipMass * Eigen::VectorXd::Ones(count);  // M phi(l)^2 with phi(l) = 1 (seed eq 42)
  modes.modalStiffness = Eigen::VectorXd::Zero(count);
  modes.rotationCoupling = tipMass * l * Eigen::VectorXd::Ones(count);
  for (std::size_t k = 0; k < rule.nodes.size(); ++k) {
    const double x = rule.nodes[k], w = rule.weights[k];
    const Eigen::VectorXd phi = modes.shape(x), phi2 = modes.curvature(x);
    modes.modalMass += w * rhoA * phi.cwiseProduct(phi);
    modes.modalStiffness += w * ei * phi2.cwiseProduct(phi2);  // seed eq 43
    modes.rotationCoupling += w * rhoA * x * phi;
  }
  modes.frequency = modes.modalStiffness.cwiseQuotient(modes.modalMass).cwiseSqrt();
  if (shearCorrection) {
    for (int i = 0; i < count; ++i) {
      modes.frequency(i) = shearCorrectedFrequency(modes.frequency(i), modes.lambda(i) / l, link);
      modes.modalStiffness(i) = modes.modalMass(i) * modes.frequency(i) * modes.frequency(i);
    }
  }
  return modes;
}

}  // namespace flexarm::model::two_link
