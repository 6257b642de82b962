// Lyapunov and Stein equations by Bartels-Stewart (declared in riccati.hpp, used by the Riccati
// solvers' Newton steps and by the Gramian-based model reduction).
#include <Eigen/Eigenvalues>
#include <string>
#include <utility>
#include <vector>

#include "controllers/riccati.hpp"
#include "controllers/riccati_detail.hpp"

namespace flexarm::control {

using namespace riccati_detail;

// ---------------------------------------------------------------------------------------------
// Lyapunov and Stein equations: Bartels-Stewart
// ---------------------------------------------------------------------------------------------
//
// With A = U T U' (real Schur), Y = U' X U and C = -U' Q U, the equations become
//   T' Y + Y T = C          (continuous)
//   T' Y T - Y = C          (discrete)
// and are solved block by block (1x1 / 2x2 diagonal blocks of T), block column j outer, block row
// i inner: T quasi-upper-triangular makes block (i, j) depend only on blocks (k, j), k < i, and
// (i, l), l < j, already known. Each block is a Kronecker system of at most 4 unknowns.
namespace {

struct SchurOfA {
  MatrixXd T, U;
  std::vector<std::pair<Index, int>> blocks;
};

SchurOfA schurOfA(const std::string& where, Eigen::Ref<const MatrixXd> A, Eigen::Ref<const MatrixXd> Q) {
  if (A.rows() != A.cols() || A.rows() == 0) fail(ErrorCode::InvalidArgument, where, "A is " + shapeOf(A) + " but must be square and non-empty");
  requireShape(where, "Q", Q, A.rows(), A.rows(), "n x n");
  requireFinite(where, "A", A);
  requireFinite(where, "Q", Q);
  requireSymmetric(where, "Q", Q);
  Eigen::RealSchur<MatrixXd> schur(A);
  if (schur.info() != Eigen::Success) fail(ErrorCode::SolverFailure, where, "the real Schur (QR) iteration did not converge");
  SchurOfA out{schur.matrixT(), schur.matrixU(), {}};
  cleanBelowSubdiagonal(out.T);
  for (Index i = 0; i < out.T.rows();) {
    const int size = blockSizeAt(out.T, i);
    out.blocks.emplace_back(i, size);
    i += size;
  }
  return out;
}

}  // namespace

LyapunovSolution solveContinuousLyapunov(Eigen::Ref<const Eigen::MatrixXd> A, Eigen::Ref<const Eigen::MatrixXd> Q) {
  const std::string where = "solveContinuousLyapunov";
  const SchurOfA f = schurOfA(where, A, Q);
  const MatrixXd& T = f.T;
  const MatrixXd C = -(f.U.transpose() * symmetricPart(Q) * f.U);
  MatrixXd Y = MatrixXd::Zero(T.rows(), T.cols());
  for (const auto& [cj, q] : f.blocks) {
    for (const auto& [ri, p] : f.blocks) {
      // T_ii' Y_ij + Y_ij T_jj = C_ij - sum_{k<i} T_ki' Y_kj - sum_{l<j} Y_il T_lj
      const MatrixXd rhsBlock = C.block(ri, cj, p, q) - T.block(0, ri, ri, p).transpose() * Y.block(0, cj, ri, q) -
                                Y.block(ri, 0, p, cj) * T.block(0, cj, cj, q);
      SmallMatrix system = SmallMatrix::Zero(p * q, p * q);
      SmallVector rhs(p * q);
      for (int c = 0; c < q; ++c) {
        for (int r = 0; r < p; ++r) {
          const int row = c * p + r;
          for (int k = 0; k < p; ++k) system(row, c * p + k) += T(ri + k, ri + r);  // (T_ii' Y)(r, c)
          for (int l = 0; l < q; ++l) system(row, l * p + r) += T(cj + l, cj + c);  // (Y T_jj)(r, c)
          rhs(row) = rhsBlock(r, c);
        }
      }
      const SmallVector y = solveSmall(system, rhs, where.c_str(),
                                       "A has eigenvalues with lambda_i + lambda_j = 0 (numerically): the Lyapunov "
                                       "equation has no unique solution");
      for (int c = 0; c < q; ++c)
        for (int r = 0; r < p; ++r) Y(ri + r, cj + c) = y(c * p + r);
    }
  }
  LyapunovSolution out;
  out.X = symmetricPart(f.U * Y * f.U.transpose());
  const MatrixXd AtX = A.transpose() * out.X;
  out.relativeResidual = relative((AtX + AtX.transpose() + Q).norm(), 2.0 * AtX.norm() + Q.norm());
  return out;
}

LyapunovSolution solveDiscreteLyapunov(Eigen::Ref<const Eigen::MatrixXd> A, Eigen::Ref<const Eigen::MatrixXd> Q) {
  const std::string where = "solveDiscreteLyapunov";
  const SchurOfA f = schurOfA(where, A, Q);
  const MatrixXd& T = f.T;
  const Index n = T.rows();
  const MatrixXd C = -(f.U.transpose() * symmetricPart(Q) * f.U);
  MatrixXd Y = MatrixXd::Zero(n, n);
  for (const auto& [cj, q] : f.blocks) {
    // P = sum_{l<j} Y_:l T_lj (the known columns of Y times T), all rows.
    const MatrixXd P = Y.leftCols(cj) * T.block(0, cj, cj, q);
    const MatrixXd Tjj = T.block(cj, cj, q, q);
    for (const auto& [ri, p] : f.blocks) {
      // T_ii' Y_ij T_jj - Y_ij = C_ij - sum_{k<=i} T_ki' P_kj - (sum_{k<i} T_ki' Y_kj) T_jj
      const MatrixXd rhsBlock = C.block(ri, cj, p, q) - T.block(0, ri, ri + p, p).transpose() * P.topRows(ri + p) -
                                (T.block(0, ri, ri, p).transpose() * Y.block(0, cj, ri, q)) * Tjj;
      SmallMatrix system = SmallMatrix::Zero(p * q, p * q);
      SmallVector rhs(p * q);
      for (int c = 0; c < q; ++c) {
        for (int r = 0; r < p; ++r) {
          const int row = c * p + r;
          // (T_ii' Y T_jj)(r, c) = sum_{k,l} T_ii(k, r) Y(k, l) T_jj(l, c)
          for (int k = 0; k < p; ++k)
            for (int l = 0; l < q; ++l) system(row, l * p + k) += T(ri + k, ri + r) * Tjj(l, c);
          system(row, row) -= 1.0;
          rhs(row) = rhsBlock(r, c);
        }
      }
      const SmallVector y = solveSmall(system, rhs, where.c_str(),
                                       "A has eigenvalues with lambda_i lambda_j = 1 (numerically): the Stein "
                                       "equation has no unique solution");
      for (int c = 0; c < q; ++c)
        for (int r = 0; r < p; ++r) Y(ri + r, cj + c) = y(c * p + r);
    }
  }
  LyapunovSolution out;
  out.X = symmetricPart(f.U * Y * f.U.transpose());
  const MatrixXd AtXA = A.transpose() * out.X * A;
  out.relativeResidual = relative((AtXA - out.X + Q).norm(), AtXA.norm() + out.X.norm() + Q.norm());
  return out;
}

}  // namespace flexarm::control
