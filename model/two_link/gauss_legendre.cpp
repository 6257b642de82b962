#include "model/two_link/gauss_legendre.hpp"

#include <cmath>
#include <numbers>

#include "common/error.hpp"

namespace flexarm::model::two_link {

QuadratureRule gaussLegendre(int n, double a, double b) {
  if (n < 1 || !(a < b)) throw Error(ErrorCode::InvalidArgument, "gaussLegendre: need n >= 1 and a < b");
  QuadratureRule rule;
  rule.nodes.resize(static_cast<std::size_t>(n));
  rule.weights.resize(static_cast<std::size_t>(n));
  const double half = 0.5 * (b - a), mid = 0.5 * (a + b);
  for (int i = 0; i < n; ++i) {
    // Newton on P_n from the Chebyshev-like first guess; P_n by the three-term recurrence.
    double x = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
    double derivative = 1.0;
    for (int iteration = 0; iteration < 100; ++iteration) {
      double p0 = 1.0, p1 = x;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      derivative = n * (x * p1 - p0) / (x * x - 1.0);
      const double dx = p1 / derivative;
      x -= dx;
      if (std::abs(dx) < 1e-16) break;
    }
    const auto k = static_cast<std::size_t>(i);
    rule.nodes[k] = mid - half * x;
    rule.weights[k] = 2.0 * half / ((1.0 - x * x) * derivative * derivative);
  }
  return rule;
}

}  // namespace flexarm::model::two_link
