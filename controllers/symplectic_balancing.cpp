// Symplectic diagonal balancing of the Riccati problem (the state scaling x = D xs).
#include "controllers/riccati_detail.hpp"

#include <algorithm>
#include <cmath>

namespace flexarm::control::riccati_detail {

// Why: the arm's state mixes hub angle (rad), nodal deflections (m) and slopes, and their
// velocities; in those units A = [0 I; -M^-1 K 0] has entries from 1 to ~1e10 (omega^2 of the
// highest element mode), and X, Q span as many orders. A backward-stable eigensolver then makes
// errors of eps ||H|| that swamp the small entries.
//
// How: the state transformation x = D xs with D = diag(d) maps the problem to
//   As = D^-1 A D, Bs = D^-1 B, Qs = D Q D, Ns = D N,  Xs = D X D,  Ks = K D,
// which is the symplectic similarity diag(D^-1, D) H diag(D, D^-1) of the Hamiltonian (and the
// same equivalence of the symplectic pencil). We choose d to minimise the Frobenius norm of the
// scaled Hamiltonian H = [A, -G; -Q, -A'] (G = B R^-1 B') over such symplectic diagonal scalings:
// Osborne / Parlett-Reinsch balancing with the constraint d_{n+i} = 1/d_i (Benner 2000,
// "Symplectic balancing of Hamiltonian matrices"). For index i, with the others fixed, the squared
// norm as a function of s = f^2 (f the factor applied to d_i) is
//   phi(s) = alpha s + beta / s + gamma s^2 + delta / s^2,
//   alpha = 2 sum_{j!=i} (As_ji^2 + Qs_ij^2), beta = 2 sum_{k!=i} (As_ik^2 + Gs_ik^2),
//   gamma = Qs_ii^2, delta = Gs_ii^2,
// convex in log s with phi' increasing, so the minimiser is found by bisection; f is rounded to a
// power of two so the scaling is exact in floating point. Sweeps stop when no factor changes (or
// after a fixed count: balancing is only a similarity, an unfinished sweep costs accuracy at most,
// never correctness). The same d serves the discrete pencil, whose blocks A, G, Q carry the same
// scales. For the arm this makes the position and velocity scales differ by roughly the modal
// frequencies, so that As has entries of the order of omega instead of 1 and omega^2.
VectorXd symplecticScaling(const MatrixXd& A, const MatrixXd& G, const MatrixXd& Q) {
  const Index n = A.rows();
  VectorXd logScale = VectorXd::Zero(n);  // d_i = 2^logScale_i
  constexpr int kMaxSweeps = 60;
  constexpr double kMaxLog2 = 200.0;
  for (int sweep = 0; sweep < kMaxSweeps; ++sweep) {
    bool changed = false;
    for (Index i = 0; i < n; ++i) {
      double alpha = 0.0, beta = 0.0;
      for (Index j = 0; j < n; ++j) {
        if (j == i) continue;
        const double ratio = std::exp2(logScale(i) - logScale(j));  // d_i / d_j
        const double product = std::exp2(logScale(i) + logScale(j));
        const double aji = A(j, i) * ratio, aij = A(i, j) / ratio;
        const double qij = Q(i, j) * product, gij = G(i, j) / product;
        alpha += 2.0 * (aji * aji + qij * qij);
        beta += 2.0 * (aij * aij + gij * gij);
      }
      const double qii = Q(i, i) * std::exp2(2.0 * logScale(i));
      const double gii = G(i, i) * std::exp2(-2.0 * logScale(i));
      const double gamma = qii * qii, delta = gii * gii;
      const bool grows = alpha > 0.0 || gamma > 0.0;   // terms that grow with s
      const bool shrinks = beta > 0.0 || delta > 0.0;  // terms that shrink with s
      if (!grows || !shrinks) continue;                // unbounded or flat: leave this index
      const auto slope = [&](double logS) {
        const double s = std::exp2(logS);
        return alpha + 2.0 * gamma * s - beta / (s * s) - 2.0 * delta / (s * s * s);
      };
      double lo = -kMaxLog2, hi = kMaxLog2;
      for (int k = 0; k < 100 && hi - lo > 0.25; ++k) {
        const double mid = 0.5 * (lo + hi);
        (slope(mid) > 0.0 ? hi : lo) = mid;
      }
      const double bestLogS = 0.5 * (lo + hi);
      const double step = std::round(0.5 * bestLogS);  // log2 f, f^2 = s
      if (step == 0.0) continue;
      // Accept only a clear decrease (as LAPACK's balancing does) so that sweeps terminate.
      const auto phi = [&](double logS) {
        const double s = std::exp2(logS);
        return alpha * s + beta / s + gamma * s * s + delta / (s * s);
      };
      if (phi(2.0 * step) >= 0.95 * phi(0.0)) continue;
      const double updated = std::clamp(logScale(i) + step, -kMaxLog2, kMaxLog2);
      if (updated != logScale(i)) {
        logScale(i) = updated;
        changed = true;
      }
    }
    if (!changed) break;
  }
  VectorXd d(n);
  for (Index i = 0; i < n; ++i) d(i) = std::exp2(logScale(i));
  return d;
}

ScaledProblem scaledProblem(const Problem& p, bool balance) {
  ScaledProblem s;
  s.d = balance ? symplecticScaling(p.At, p.G, p.Qt) : VectorXd::Ones(p.A.rows());
  const VectorXd dInv = s.d.cwiseInverse();
  s.A = dInv.asDiagonal() * p.A * s.d.asDiagonal();
  s.At = dInv.asDiagonal() * p.At * s.d.asDiagonal();
  s.B = dInv.asDiagonal() * p.B;
  s.Q = s.d.asDiagonal() * p.Q * s.d.asDiagonal();
  s.Qt = s.d.asDiagonal() * p.Qt * s.d.asDiagonal();
  s.N = s.d.asDiagonal() * p.N;
  s.G = dInv.asDiagonal() * p.G * dInv.asDiagonal();
  return s;
}

}  // namespace flexarm::control::riccati_detail
