#pragma once
// Assumed modes of one link: the clamped-free beam corrected for the point mass at its tip
// (seed 002 eqs 9-16 and 42), normalised to a unit tip deflection, phi_i(l) = 1, so that a modal
// coordinate q_i is in metres and the tip deflection is sum q_i.
#include <Eigen/Dense>

#include "model/two_link/parameters.hpp"

namespace flexarm::model::two_link {

struct LinkModes {
  int count = 0;
  double length = 0.0;
  double tipMass = 0.0;
  Eigen::VectorXd lambda;        // beta_i l, the roots of the frequency equation (seed eq 16 when tipMass = 0)
  Eigen::VectorXd shapeRatio;    // s_i in phi = (cosh - cos) - s (sinh - sin), before normalisation
  Eigen::VectorXd scale;         // 1 / raw phi_i(l)
  Eigen::VectorXd modalMass;     // kg, m_i = int rho A phi^2 dx + M phi(l)^2 (seed eq 42)
  Eigen::VectorXd modalStiffness;// N/m, k_i = int EI phi''^2 dx (seed eq 43), shear-corrected if asked
  Eigen::VectorXd frequency;     // rad/s, omega_i = sqrt(k_i / m_i)
  Eigen::VectorXd rotationCoupling;  // kg m, sigma_i = int rho A x phi dx + M l phi(l)

  // phi_i(x), phi_i'(x), phi_i''(x) for all modes at x in [0, l].
  Eigen::VectorXd shape(double x) const;
  Eigen::VectorXd slope(double x) const;
  Eigen::VectorXd curvature(double x) const;
};

// The roots lambda = beta l of the clamped-free frequency equation with tip mass ratio
// mu = M / (rho A l): 1 + cos(lambda) cosh(lambda) + mu lambda (cos(lambda) sinh(lambda)
// - sin(lambda) cosh(lambda)) = 0, by a sign scan and bisection. mu = 0 gives seed eq 16.
Eigen::VectorXd clampedFreeRoots(int count, double tipMassRatio);

// Shear correction of a frequency, seed eq 29: omega_c = omega (1 - EI beta^2 / (2 K A G)), with the
// numerical factor K = 3/2 of a rectangular section (seed eq 24: A Q / (I d)).
double shearCorrectedFrequency(double omega, double beta, const LinkParameters& link);
constexpr double kRectangularShearFactor = 1.5;

// The modes of `link` with `tipMass` at its tip; modal integrals by 24-point Gauss-Legendre.
LinkModes computeLinkModes(const LinkParameters& link, double tipMass, int count, bool shearCorrection);

}  // namespace flexarm::model::two_link
