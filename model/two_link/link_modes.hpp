#pragma once
// Assumed modes of one link: the clamped beam under the body it carries at its tip (seed 002 eqs 9-16
// and 42, where that body is a point mass; here also its first moment and rotary inertia about the
// tip, the refinement of docs/two_link.md "The seed's arm"), normalised to a unit tip deflection,
// phi_i(l) = 1, so that a modal coordinate q_i is in metres and the tip deflection is sum q_i.
#include <Eigen/Dense>

#include "model/two_link/parameters.hpp"

namespace flexarm::model::two_link {

struct LinkModes {
  int count = 0;
  double length = 0.0;
  double tipMass = 0.0;          // kg, tip.mass
  TipBody tip;
  Eigen::VectorXd lambda;        // beta_i l, the roots of the frequency equation (seed eq 16 without a tip body)
  Eigen::VectorXd shapeRatio;    // s_i in phi = (cosh - cos) - s (sinh - sin), before normalisation
  Eigen::VectorXd scale;         // 1 / raw phi_i(l)
  // kg, m_i = int rho A phi^2 dx + M phi(l)^2 + 2 S phi(l) phi'(l) + J phi'(l)^2 (seed eq 42: S = J = 0)
  Eigen::VectorXd modalMass;
  Eigen::VectorXd modalStiffness;// N/m, k_i = int EI phi''^2 dx (seed eq 43), shear-corrected if asked
  Eigen::VectorXd frequency;     // rad/s, omega_i = sqrt(k_i / m_i)
  // kg m, sigma_i = int rho A x phi dx + M l phi(l) + S (phi(l) + l phi'(l)) + J phi'(l): the modal force
  // per unit angular acceleration of the link's base (the inertia forces of the rigid rotation).
  Eigen::VectorXd rotationCoupling;
  // kg, P_i = int rho A phi dx + M phi(l) + S phi'(l): the same per unit acceleration of the base across
  // the link (a translation, as the elbow gives link 2).
  Eigen::VectorXd translationCoupling;
  // kg m, rho_i = S + J phi'(l): the part of sigma_i from the tip body's own rotation, which follows the
  // joint beyond the tip when that joint turns (link 1: theta2'' drives its modes by rho_i theta2'').
  Eigen::VectorXd tipRotationCoupling;

  // phi_i(x), phi_i'(x), phi_i''(x) for all modes at x in [0, l].
  Eigen::VectorXd shape(double x) const;
  Eigen::VectorXd slope(double x) const;
  Eigen::VectorXd curvature(double x) const;
};

// The roots lambda = beta l of the clamped-free frequency equation with tip mass ratio
// mu = M / (rho A l): 1 + cos(lambda) cosh(lambda) + mu lambda (cos(lambda) sinh(lambda)
// - sin(lambda) cosh(lambda)) = 0, by a sign scan and bisection. mu = 0 gives seed eq 16.
Eigen::VectorXd clampedFreeRoots(int count, double tipMassRatio);

// The same for a tip body, mu = M / (rho A l), sigma = S / (rho A l^2), iota = J / (rho A l^3). With
// phi = a (cosh bx - cos bx) + b (sinh bx - sin bx) the tip's shear and moment conditions (Hamilton's
// principle with the body's kinetic energy above)
//   EI phi'''(l) = -omega^2 (M phi(l) + S phi'(l)),   EI phi''(l) = omega^2 (S phi(l) + J phi'(l))
// are two rows in (a, b); their determinant vanishes at the roots. sigma = iota = 0: clampedFreeRoots.
Eigen::VectorXd clampedTipBodyRoots(int count, double massRatio, double firstMomentRatio, double inertiaRatio);

// Shear correction of a frequency, seed eq 29: omega_c = omega (1 - EI beta^2 / (2 K A G)), with the
// numerical factor K = 3/2 of a rectangular section (seed eq 24: A Q / (I d)).
double shearCorrectedFrequency(double omega, double beta, const LinkParameters& link);
constexpr double kRectangularShearFactor = 1.5;

// The modes of `link` with `tip` at its tip; modal integrals by 24-point Gauss-Legendre.
LinkModes computeLinkModes(const LinkParameters& link, const TipBody& tip, int count, bool shearCorrection);
// A point mass at the tip (seed eq 42).
LinkModes computeLinkModes(const LinkParameters& link, double tipMass, int count, bool shearCorrection);

}  // namespace flexarm::model::two_link
