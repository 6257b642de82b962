#include "model/two_link/phi_functions.hpp"

#include <cmath>

#include "common/error.hpp"

namespace flexarm::model::two_link {
namespace {

constexpr int kTaylorDegree = 16;  // ||W|| <= 1/4: the first omitted term is below 4^-17 / 17! ~ 1e-25

// Diagonal d (powers of two) with D^-1 Z D of rows and columns of similar norms (the scaling half
// of LAPACK's dgebal, without permutations).
Eigen::VectorXd balancingScale(const Eigen::MatrixXd& z) {
  const Eigen::Index n = z.rows();
  Eigen::VectorXd d = Eigen::VectorXd::Ones(n);
  Eigen::MatrixXd b = z;
  for (int sweep = 0; sweep < 40; ++sweep) {
    bool changed = false;
    for (Eigen::Index i = 0; i < n; ++i) {
      const double column = b.col(i).cwiseAbs().sum() - std::abs(b(i, i));
      const double row = b.row(i).cwiseAbs().sum() - std::abs(b(i, i));
      if (column == 0.0 || row == 0.0) continue;
      double f = 1.0, c = column, r = row;
      const double s = c + r;
      while (c < r / 2.0) { c *= 2.0; r /= 2.0; f *= 2.0; }
      while (c >= r * 2.0) { c /= 2.0; r *= 2.0; f /= 2.0; }
      if (c + r < 0.95 * s) {
        changed = true;
        d(i) *= f;
        b.col(i) *= f;  // D^-1 Z D with D(i) multiplied by f
        b.row(i) /= f;
      }
    }
    if (!changed) break;
  }
  return d;
}

}  // namespace

PhiFunctions phiFunctions(const Eigen::Ref<const Eigen::MatrixXd>& z) {
  if (z.rows() != z.cols() || z.rows() == 0)
    throw Error(ErrorCode::InvalidArgument, "phiFunctions: the matrix must be square and not empty");
  if (!z.allFinite()) throw Error(ErrorCode::InvalidArgument, "phiFunctions: the matrix is not finite");
  const Eigen::Index n = z.rows();
  const Eigen::VectorXd d = balancingScale(z);
  const Eigen::MatrixXd balanced = d.cwiseInverse().asDiagonal() * z * d.asDiagonal();
  const double norm = balanced.cwiseAbs().colwise().sum().maxCoeff();
  int s = 1;  // at least one doubling, so that the functions of Z / 2 are an intermediate result
  while (norm / std::ldexp(1.0, s) > 0.25) ++s;
  const Eigen::MatrixXd w = balanced / std::ldexp(1.0, s);
  const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(n, n);
  const double factorial[] = {1.0, 1.0, 2.0, 6.0, 24.0};

  // phi_4(W) = sum_j W^j / (j + 4)! by Horner, then phi_k = I/k! + W phi_{k+1}.
  std::array<Eigen::MatrixXd, 5> phi;
  double coefficient = 1.0;
  for (int j = 0; j <= kTaylorDegree + 4; ++j) coefficient /= (j == 0 ? 1.0 : j);  // 1 / (degree + 4)!
  Eigen::MatrixXd horner = coefficient * identity;
  for (int j = kTaylorDegree - 1; j >= 0; --j) {
    coefficient *= static_cast<double>(j + 5);  // 1 / (j + 4)!
    horner = w * horner + coefficient * identity;
  }
  phi[4] = horner;
  for (int k = 3; k >= 0; --k) phi[static_cast<std::size_t>(k)] = identity / factorial[k] + w * phi[static_cast<std::size_t>(k + 1)];

  PhiFunctions out;
  out.doublings = s;
  for (int doubling = 1; doubling <= s; ++doubling) {
    if (doubling == s) out.ofHalf = phi;
    std::array<Eigen::MatrixXd, 5> next;
    for (int k = 0; k <= 4; ++k) {
      Eigen::MatrixXd sum = phi[0] * phi[static_cast<std::size_t>(k)];
      for (int j = 1; j <= k; ++j) sum += phi[static_cast<std::size_t>(j)] / factorial[k - j];
      next[static_cast<std::size_t>(k)] = sum / std::ldexp(1.0, k);
    }
    phi = std::move(next);
  }
  out.of = phi;
  // Undo the balancing: phi(Z) = D phi(D^-1 Z D) D^-1.
  for (auto* set : {&out.of, &out.ofHalf})
    for (Eigen::MatrixXd& m : *set) m = d.asDiagonal() * m * d.cwiseInverse().asDiagonal();
  return out;
}

}  // namespace flexarm::model::two_link
