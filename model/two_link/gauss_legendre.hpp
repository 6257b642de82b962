#pragma once
// Gauss-Legendre quadrature on [a, b]: exact for polynomials of degree 2n-1, and to round-off for
// the smooth mode-shape products of a link with n = 24.
#include <vector>

namespace flexarm::model::two_link {

struct QuadratureRule {
  std::vector<double> nodes;
  std::vector<double> weights;
};

// n points on [a, b]; throws for n < 1 or a >= b.
QuadratureRule gaussLegendre(int n, double a, double b);

}  // namespace flexarm::model::two_link
