#include "model/two_link/link_modes.hpp"

#include <cmath>

#include "common/error.hpp"
#include "model/two_link/gauss_legendre.hpp"

namespace flexarm::model::two_link {
namespace {

// The tip's two boundary rows in (a, b) of phi = a (cosh - cos) + b (sinh - sin), each divided by
// cosh(lambda), which keeps them of order one (link_modes.hpp, clampedTipBodyRoots).
struct TipRows {
  double shearA, shearB, momentA, momentB;
};
TipRows tipRows(double lambda, double mu, double sigma, double iota) {
  const double c = std::cos(lambda) / std::cosh(lambda), s = std::sin(lambda) / std::cosh(lambda);
  const double ch = 1.0, sh = std::tanh(lambda), l2 = lambda * lambda, l3 = l2 * lambda;
  return {(sh - s) + lambda * mu * (ch - c) + l2 * sigma * (sh + s),
          (ch + c) + lambda * mu * (sh - s) + l2 * sigma * (ch - c),
          (ch + c) - l2 * sigma * (ch - c) - l3 * iota * (sh + s),
          (sh + s) - l2 * sigma * (sh - s) - l3 * iota * (ch - c)};
}

double frequencyFunction(double lambda, double mu, double sigma, double iota) {
  const TipRows r = tipRows(lambda, mu, sigma, iota);
  return r.shearA * r.momentB - r.shearB * r.momentA;
}

}  // namespace

Eigen::VectorXd clampedTipBodyRoots(int count, double massRatio, double firstMomentRatio, double inertiaRatio) {
  const bool valid = std::isfinite(massRatio) && std::isfinite(firstMomentRatio) && std::isfinite(inertiaRatio) &&
                     massRatio >= 0.0 && inertiaRatio >= 0.0 &&
                     firstMomentRatio * firstMomentRatio <= massRatio * inertiaRatio * (1.0 + 1e-12);
  if (count < 1 || !valid)
    throw Error(ErrorCode::InvalidArgument,
                "clampedTipBodyRoots: need count >= 1 and a physical tip body: finite M, J >= 0 and S^2 <= M J");
  const auto f = [&](double lambda) { return frequencyFunction(lambda, massRatio, firstMomentRatio, inertiaRatio); };
  Eigen::VectorXd roots(count);
  int found = 0;
  const double step = 1e-2;
  double a = 1e-3, fa = f(a);
  while (found < count) {
    const double b = a + step, fb = f(b);
    if ((fa < 0.0) != (fb < 0.0)) {
      double lo = a, hi = b, flo = fa;
      while (hi - lo > 1e-15 * hi) {
        const double mid = 0.5 * (lo + hi), fm = f(mid);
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
    if (a > 100.0) throw Error(ErrorCode::NotConverged, "clampedTipBodyRoots: roots not found below beta l = 100");
  }
  return roots;
}

Eigen::VectorXd clampedFreeRoots(int count, double tipMassRatio) {
  if (count < 1 || !(tipMassRatio >= 0.0) || !std::isfinite(tipMassRatio))
    throw Error(ErrorCode::InvalidArgument, "clampedFreeRoots: need count >= 1 and a finite tip mass ratio >= 0");
  return clampedTipBodyRoots(count, tipMassRatio, 0.0, 0.0);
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
  return computeLinkModes(link, TipBody{.mass = tipMass}, count, shearCorrection);
}

LinkModes computeLinkModes(const LinkParameters& link, const TipBody& tip, int count, bool shearCorrection) {
  LinkModes modes;
  modes.count = count;
  modes.length = link.length;
  modes.tipMass = tip.mass;
  modes.tip = tip;
  const double rhoA = link.massPerLength(), l = link.length, ei = link.flexuralRigidity();
  const double mu = tip.mass / (rhoA * l), sigma = tip.firstMoment / (rhoA * l * l),
               iota = tip.inertia / (rhoA * l * l * l);
  modes.lambda = clampedTipBodyRoots(count, mu, sigma, iota);
  modes.shapeRatio.resize(count);
  modes.scale = Eigen::VectorXd::Ones(count);
  for (int i = 0; i < count; ++i) {
    // Either tip row fixes the ratio of the two shape terms at a root (the moment row alone, phi''(l) = 0,
    // is seed eq 15); the larger one is the better conditioned. phi = a (cosh - cos) + b (sinh - sin) with
    // a = 1 is (cosh - cos) - s (sinh - sin), s = -b/a.
    const TipRows r = tipRows(modes.lambda(i), mu, sigma, iota);
    modes.shapeRatio(i) = std::abs(r.momentB) >= std::abs(r.shearB) ? r.momentA / r.momentB : r.shearA / r.shearB;
  }
  modes.scale = modes.shape(l).cwiseInverse();  // phi_i(l) = 1
  const Eigen::VectorXd tipSlope = modes.slope(l);
  const QuadratureRule rule = gaussLegendre(24, 0.0, l);
  // The tip body's shares with phi(l) = 1 (seed eq 42 has the mass term only).
  modes.modalMass = (tip.mass * Eigen::VectorXd::Ones(count) + 2.0 * tip.firstMoment * tipSlope +
                     tip.inertia * tipSlope.cwiseProduct(tipSlope));
  modes.modalStiffness = Eigen::VectorXd::Zero(count);
  modes.rotationCoupling = (tip.mass * l + tip.firstMoment) * Eigen::VectorXd::Ones(count) +
                           (tip.firstMoment * l + tip.inertia) * tipSlope;
  modes.translationCoupling = tip.mass * Eigen::VectorXd::Ones(count) + tip.firstMoment * tipSlope;
  modes.tipRotationCoupling = tip.firstMoment * Eigen::VectorXd::Ones(count) + tip.inertia * tipSlope;
  for (std::size_t k = 0; k < rule.nodes.size(); ++k) {
    const double x = rule.nodes[k], w = rule.weights[k];
    const Eigen::VectorXd phi = modes.shape(x), phi2 = modes.curvature(x);
    modes.modalMass += w * rhoA * phi.cwiseProduct(phi);
    modes.modalStiffness += w * ei * phi2.cwiseProduct(phi2);  // seed eq 43
    modes.rotationCoupling += w * rhoA * x * phi;
    modes.translationCoupling += w * rhoA * phi;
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
