// Ordered real Schur and generalized real Schur (QZ) forms: the stable eigenvalues first, by
// swaps of adjacent diagonal blocks (Bai & Demmel; Kagstrom & Poromaa), for the Schur methods of
// the Riccati solvers.
#include "controllers/riccati_detail.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>

namespace flexarm::control {
namespace riccati_detail {

SmallVector solveSmall(const SmallMatrix& M, const SmallVector& rhs, const char* where, const char* what) {
  Eigen::FullPivLU<SmallMatrix> lu(M);
  if (!(lu.rcond() > 10.0 * kEps)) fail(ErrorCode::SolverFailure, where, what);
  return lu.solve(rhs);
}

// Zeroes the entries below the quasi-triangular structure (left over as rounding by the
// decompositions), so that block boundaries can be read off the subdiagonal.
void cleanBelowSubdiagonal(MatrixXd& T) {
  for (Index j = 0; j < T.cols(); ++j)
    for (Index i = j + 2; i < T.rows(); ++i) T(i, j) = 0.0;
}

int blockSizeAt(const MatrixXd& T, Index i) { return (i + 1 < T.rows() && T(i + 1, i) != 0.0) ? 2 : 1; }

}  // namespace riccati_detail

namespace {

using namespace riccati_detail;

// Largest accepted residual of one block swap, relative to the swapped blocks: LAPACK's weak
// stability test uses 20 eps, which rejects swaps of the nearly equal eigenvalues a fast-sampled
// plant gives (lambda ~ 1 + lambda_c h for both the stable and the unstable member of a pair). A
// thousand eps (2e-13) is still of the order of the backward error of the QR / QZ iteration on
// matrices of the sizes used here, and every solution is checked by its residual at the end.
constexpr double kSwapTolerance = 1e3 * std::numeric_limits<double>::epsilon();

// Orthogonal m x m matrix whose first q columns span the columns of the m x q matrix `basis`.
SmallMatrix orthogonalCompletion(const SmallMatrix& basis) {
  Eigen::HouseholderQR<SmallMatrix> qr(basis);
  SmallMatrix full = qr.householderQ();
  return full;
}

// Rotation [c -s; s c] whose first column is (x, y) / |(x, y)|.
Eigen::Matrix2d rotationWithFirstColumn(double x, double y) {
  const double r = std::hypot(x, y);
  if (r == 0.0) return Eigen::Matrix2d::Identity();
  const double c = x / r, s = y / r;
  Eigen::Matrix2d G;
  G << c, -s, s, c;
  return G;
}

// Applies the orthogonal W (size m) to rows/columns k..k+m-1 of the n x n matrix M as W' M W,
// touching only the parts that can be non-zero in a quasi-triangular matrix.
template <typename Small>
void applySimilarity(MatrixXd& M, Index k, const Small& W) {
  const Index n = M.rows(), m = W.rows();
  M.block(k, k, m, n - k) = W.transpose() * M.block(k, k, m, n - k);
  M.block(0, k, k + m, m) = M.block(0, k, k + m, m) * W;
}

// Left transform W' on rows k..k+m-1 (columns k..n-1) and right transform V on columns k..k+m-1
// (rows 0..k+m-1): the equivalence W' M V of a quasi-triangular matrix.
template <typename Small>
void applyEquivalence(MatrixXd& M, Index k, const Small& W, const Small& V) {
  const Index n = M.rows(), m = W.rows();
  M.block(k, k, m, n - k) = W.transpose() * M.block(k, k, m, n - k);
  M.block(0, k, k + m, m) = M.block(0, k, k + m, m) * V;
}

// Repeatedly swaps adjacent (unselected, selected) block pairs until every selected block comes
// first. Block sizes are re-read after every swap because a swap may split a 2x2 block whose
// eigenvalues became real in rounding. Each pass moves every unselected block at least one place
// down, so at most n passes are needed.
template <typename IsSelected, typename Swap>
void bubbleSelectedFirst(const MatrixXd& T, IsSelected isSelected, Swap swap, const char* where) {
  const Index n = T.rows();
  for (Index pass = 0; pass <= n + 1; ++pass) {
    bool swapped = false;
    Index i = 0;
    while (i < n) {
      const int first = blockSizeAt(T, i);
      const Index next = i + first;
      if (next >= n) break;
      const int second = blockSizeAt(T, next);
      if (!isSelected(i, first) && isSelected(next, second)) {
        swap(i, first, second);
        swapped = true;
        i += blockSizeAt(T, i);  // the selected block now at i; continue with the unselected one
        // (when the moved block split, both halves are selected and the next pass handles it)
      } else {
        i = next;
      }
    }
    if (!swapped) return;
  }
  fail(ErrorCode::SolverFailure, where, "eigenvalue reordering did not settle (eigenvalues on the stability boundary?)");
}

// ---------------------------------------------------------------------------------------------
// Ordered real Schur form
// ---------------------------------------------------------------------------------------------

// If the 2x2 block at i has real eigenvalues, rotates it to upper triangular form (the step
// Eigen's RealSchur takes when it deflates a real pair).
void splitRealPair(MatrixXd& T, MatrixXd& U, Index i) {
  const double a = T(i, i), b = T(i, i + 1), c = T(i + 1, i), d = T(i + 1, i + 1);
  const double p = 0.5 * (a - d);
  const double discriminant = p * p + b * c;
  if (discriminant < 0.0) return;
  // Eigenvector (z, c) of the eigenvalue d + z, z = p + sign(p) sqrt(disc) (no cancellation).
  const double z = p + std::copysign(std::sqrt(discriminant), p);
  const Eigen::Matrix2d G = rotationWithFirstColumn(z, c);
  applySimilarity(T, i, G);
  U.middleCols(i, 2) = U.middleCols(i, 2) * G;
  T(i + 1, i) = 0.0;
}

std::complex<double> schurBlockEigenvalue(const MatrixXd& T, Index i, int size) {
  if (size == 1) return T(i, i);
  const double a = T(i, i), b = T(i, i + 1), c = T(i + 1, i), d = T(i + 1, i + 1);
  const double p = 0.5 * (a - d);
  const double discriminant = p * p + b * c;
  const double mean = 0.5 * (a + d);
  if (discriminant >= 0.0) return mean + std::sqrt(discriminant);
  return {mean, std::sqrt(-discriminant)};
}

// Swaps the adjacent diagonal blocks of sizes p (at k) and q (at k + p) of the quasi-triangular T,
// keeping U T U' unchanged: the direct swapping method of Bai & Demmel (1993), LAPACK dlaexc.
// X solves T11 X - X T22 = -T12, so that [X; I] spans the invariant subspace of T22; an orthogonal
// W with first q columns spanning [X; I] brings that block to the top. The swap is rejected
// (SolverFailure) when the new (2,1) block is not negligible, i.e. the blocks' eigenvalues are too
// close for a stable swap.
void swapSchurBlocks(MatrixXd& T, MatrixXd& U, Index k, int p, int q) {
  constexpr const char* kWhere = "ordered Schur form";
  const int m = p + q;
  const SmallMatrix block = T.block(k, k, m, m);
  const int unknowns = p * q;
  SmallMatrix system = SmallMatrix::Zero(unknowns, unknowns);
  SmallVector rhs(unknowns);
  for (int c = 0; c < q; ++c) {
    for (int r = 0; r < p; ++r) {
      const int row = c * p + r;  // equation for X(r, c), vec() is column-major
      for (int j = 0; j < p; ++j) system(row, c * p + j) += block(r, j);       // (T11 X)(r, c)
      for (int j = 0; j < q; ++j) system(row, j * p + r) -= block(p + j, p + c);  // (X T22)(r, c)
      rhs(row) = -block(r, p + c);
    }
  }
  const SmallVector x =
      solveSmall(system, rhs, kWhere, "cannot swap two diagonal blocks with (numerically) equal eigenvalues");
  SmallMatrix basis(m, q);
  for (int c = 0; c < q; ++c)
    for (int r = 0; r < p; ++r) basis(r, c) = x(c * p + r);
  basis.bottomRows(q).setIdentity();
  const SmallMatrix W = orthogonalCompletion(basis);

  applySimilarity(T, k, W);
  U.middleCols(k, m) = U.middleCols(k, m) * W;
  const double lowerLeft = T.block(k + q, k, p, q).norm();
  if (lowerLeft > kSwapTolerance * std::max(block.norm(), std::numeric_limits<double>::min()))
    fail(ErrorCode::SolverFailure, kWhere,
         "an eigenvalue swap would not be backward stable (residual " + format(lowerLeft / block.norm()) +
             "): eigenvalues too close to reorder");
  T.block(k + q, k, p, q).setZero();
  if (q == 2) splitRealPair(T, U, k);
  if (p == 2) splitRealPair(T, U, k + q);
}

// ---------------------------------------------------------------------------------------------
// Ordered generalized real Schur (QZ) form
// ---------------------------------------------------------------------------------------------

// Rotates rows (i, i+1) from the left so that T(i+1, i) = 0 (T's diagonal blocks triangular).
void triangulariseTBlock(MatrixXd& S, MatrixXd& T, MatrixXd& Q, Index i) {
  const Eigen::Matrix2d G = rotationWithFirstColumn(T(i, i), T(i + 1, i));
  const Index n = S.rows();
  S.block(i, i, 2, n - i) = G.transpose() * S.block(i, i, 2, n - i);
  T.block(i, i, 2, n - i) = G.transpose() * T.block(i, i, 2, n - i);
  Q.middleCols(i, 2) = Q.middleCols(i, 2) * G;
  T(i + 1, i) = 0.0;
}

// Coefficients of det(S_b - lambda T_b) = a lambda^2 + b lambda + c for the 2x2 block at i.
struct Quadratic {
  double a, b, c;
};
Quadratic pencilQuadratic(const MatrixXd& S, const MatrixXd& T, Index i) {
  const double s11 = S(i, i), s12 = S(i, i + 1), s21 = S(i + 1, i), s22 = S(i + 1, i + 1);
  const double t11 = T(i, i), t12 = T(i, i + 1), t21 = T(i + 1, i), t22 = T(i + 1, i + 1);
  return {t11 * t22 - t12 * t21, -(s11 * t22 + s22 * t11 - s12 * t21 - s21 * t12), s11 * s22 - s12 * s21};
}

// If the 2x2 block at i of the pencil has real eigenvalues, splits it into two 1x1 blocks.
void splitRealPencilPair(MatrixXd& S, MatrixXd& T, MatrixXd& Q, MatrixXd& Z, Index i) {
  const Quadratic f = pencilQuadratic(S, T, i);
  const double discriminant = f.b * f.b - 4.0 * f.a * f.c;
  if (discriminant < 0.0) return;
  // One eigenvalue as the homogeneous pair (alpha, beta), lambda = alpha / beta, without division.
  const double root = -f.b - std::copysign(std::sqrt(discriminant), f.b);
  double alpha = root, beta = 2.0 * f.a;  // lambda = root / (2a)
  if (std::abs(root) == 0.0 && std::abs(f.a) == 0.0) {
    if (f.c == 0.0) fail(ErrorCode::SolverFailure, "ordered QZ form", "the pencil is singular (det(F - lambda E) = 0)");
    alpha = 1.0;  // both eigenvalues infinite
    beta = 0.0;
  }
  const Eigen::Matrix2d Sb = S.block<2, 2>(i, i), Tb = T.block<2, 2>(i, i);
  const Eigen::Matrix2d M = beta * Sb - alpha * Tb;  // singular: right null vector v
  const Index row = M.row(0).norm() >= M.row(1).norm() ? 0 : 1;
  Eigen::Vector2d v(-M(row, 1), M(row, 0));
  if (v.norm() == 0.0) v = Eigen::Vector2d(1.0, 0.0);
  const Eigen::Matrix2d V = rotationWithFirstColumn(v(0), v(1));
  const Eigen::Vector2d sv = Sb * V.col(0), tv = Tb * V.col(0);
  const Eigen::Vector2d w = sv.norm() >= tv.norm() ? sv : tv;
  const Eigen::Matrix2d W = rotationWithFirstColumn(w(0), w(1));
  applyEquivalence(S, i, W, V);
  applyEquivalence(T, i, W, V);
  Q.middleCols(i, 2) = Q.middleCols(i, 2) * W;
  Z.middleCols(i, 2) = Z.middleCols(i, 2) * V;
  S(i + 1, i) = 0.0;
  T(i + 1, i) = 0.0;
}

// |lambda| of a 1x1 block, or sqrt(|lambda1 lambda2|) of a complex 2x2 block (both have that
// modulus); +inf for an infinite eigenvalue.
double pencilBlockModulus(const MatrixXd& S, const MatrixXd& T, Index i, int size) {
  if (size == 1) return T(i, i) == 0.0 ? kInf : std::abs(S(i, i) / T(i, i));
  const Quadratic f = pencilQuadratic(S, T, i);
  return f.a == 0.0 ? kInf : std::sqrt(std::abs(f.c / f.a));
}

std::complex<double> pencilBlockEigenvalue(const MatrixXd& S, const MatrixXd& T, Index i, int size) {
  if (size == 1) return T(i, i) == 0.0 ? std::complex<double>(kInf, 0.0) : std::complex<double>(S(i, i) / T(i, i));
  const Quadratic f = pencilQuadratic(S, T, i);
  const double discriminant = f.b * f.b - 4.0 * f.a * f.c;
  if (discriminant >= 0.0) return (-f.b + std::sqrt(discriminant)) / (2.0 * f.a);
  return {-f.b / (2.0 * f.a), std::sqrt(-discriminant) / (2.0 * std::abs(f.a))};
}

// Swaps adjacent blocks of sizes p (at k) and q (at k + p) of the pencil (S, T), keeping
// Q S Z' and Q T Z' unchanged: the direct method of Kagstrom & Poromaa (LAPACK dtgex2). (R, L)
// solve the generalized Sylvester equation
//   S11 R - L S22 = -S12,  T11 R - L T22 = -T12,
// so that (S, T) [R; I] = [L; I] (S22, T22): [R; I] spans the right and [L; I] the left deflating
// subspace of the second block. Orthogonal V, W whose first q columns span them move that block to
// the top; T's new diagonal blocks are then re-triangularised. Rejected like the standard swap
// when the new (2,1) blocks are not negligible.
void swapQzBlocks(MatrixXd& S, MatrixXd& T, MatrixXd& Q, MatrixXd& Z, Index k, int p, int q) {
  constexpr const char* kWhere = "ordered QZ form";
  const int m = p + q;
  const SmallMatrix sBlock = S.block(k, k, m, m), tBlock = T.block(k, k, m, m);
  const int pq = p * q;
  SmallMatrix system = SmallMatrix::Zero(2 * pq, 2 * pq);
  SmallVector rhs(2 * pq);
  for (int c = 0; c < q; ++c) {
    for (int r = 0; r < p; ++r) {
      const int row = c * p + r;
      for (int j = 0; j < p; ++j) {
        system(row, c * p + j) += sBlock(r, j);       // (S11 R)(r, c)
        system(pq + row, c * p + j) += tBlock(r, j);  // (T11 R)(r, c)
      }
      for (int j = 0; j < q; ++j) {
        system(row, pq + j * p + r) -= sBlock(p + j, p + c);       // (L S22)(r, c)
        system(pq + row, pq + j * p + r) -= tBlock(p + j, p + c);  // (L T22)(r, c)
      }
      rhs(row) = -sBlock(r, p + c);
      rhs(pq + row) = -tBlock(r, p + c);
    }
  }
  const SmallVector x =
      solveSmall(system, rhs, kWhere, "cannot swap two diagonal blocks with (numerically) equal eigenvalues");
  SmallMatrix right(m, q), left(m, q);
  for (int c = 0; c < q; ++c) {
    for (int r = 0; r < p; ++r) {
      right(r, c) = x(c * p + r);
      left(r, c) = x(pq + c * p + r);
    }
  }
  right.bottomRows(q).setIdentity();
  left.bottomRows(q).setIdentity();
  const SmallMatrix V = orthogonalCompletion(right);
  const SmallMatrix W = orthogonalCompletion(left);

  applyEquivalence(S, k, W, V);
  applyEquivalence(T, k, W, V);
  Q.middleCols(k, m) = Q.middleCols(k, m) * W;
  Z.middleCols(k, m) = Z.middleCols(k, m) * V;
  const double scale = std::max(std::hypot(sBlock.norm(), tBlock.norm()), std::numeric_limits<double>::min());
  const double lowerLeft = std::hypot(S.block(k + q, k, p, q).norm(), T.block(k + q, k, p, q).norm());
  if (lowerLeft > kSwapTolerance * scale)
    fail(ErrorCode::SolverFailure, kWhere,
         "an eigenvalue swap would not be backward stable (residual " + format(lowerLeft / scale) +
             "): eigenvalues too close to reorder");
  S.block(k + q, k, p, q).setZero();
  T.block(k + q, k, p, q).setZero();
  for (const auto& [start, size] : {std::pair<Index, int>{k, q}, std::pair<Index, int>{k + q, p}}) {
    if (size != 2) continue;
    triangulariseTBlock(S, T, Q, start);
    splitRealPencilPair(S, T, Q, Z, start);
  }
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Ordered Schur forms
// ---------------------------------------------------------------------------------------------

OrderedSchur orderedRealSchur(Eigen::Ref<const Eigen::MatrixXd> M) {
  const std::string where = "orderedRealSchur";
  if (M.rows() != M.cols() || M.rows() == 0) fail(ErrorCode::InvalidArgument, where, "M is " + shapeOf(M) + " but must be square and non-empty");
  requireFinite(where, "M", M);
  Eigen::RealSchur<MatrixXd> schur(M);
  if (schur.info() != Eigen::Success) fail(ErrorCode::SolverFailure, where, "the real Schur (QR) iteration did not converge");
  OrderedSchur out;
  out.T = schur.matrixT();
  out.U = schur.matrixU();
  cleanBelowSubdiagonal(out.T);
  const Index n = out.T.rows();
  for (Index i = 0; i + 1 < n; ++i) {
    if (out.T(i + 1, i) == 0.0) continue;
    splitRealPair(out.T, out.U, i);  // Eigen already splits real pairs; this only makes sure
    ++i;
  }
  const auto isStable = [&](Index i, int size) { return out.T(i, i) + (size == 2 ? out.T(i + 1, i + 1) : out.T(i, i)) < 0.0; };
  bubbleSelectedFirst(
      out.T, isStable, [&](Index k, int p, int q) { swapSchurBlocks(out.T, out.U, k, p, q); }, where.c_str());
  out.eigenvalues.resize(n);
  for (Index i = 0; i < n;) {
    const int size = blockSizeAt(out.T, i);
    const std::complex<double> lambda = schurBlockEigenvalue(out.T, i, size);
    out.eigenvalues(i) = lambda;
    if (size == 2) out.eigenvalues(i + 1) = std::conj(lambda);
    if (isStable(i, size) && out.stableCount == i) out.stableCount += size;
    i += size;
  }
  return out;
}

OrderedQz orderedRealQz(Eigen::Ref<const Eigen::MatrixXd> F, Eigen::Ref<const Eigen::MatrixXd> E) {
  const std::string where = "orderedRealQz";
  if (F.rows() != F.cols() || F.rows() == 0) fail(ErrorCode::InvalidArgument, where, "F is " + shapeOf(F) + " but must be square and non-empty");
  requireShape(where, "E", E, F.rows(), F.cols(), "the shape of F");
  requireFinite(where, "F", F);
  requireFinite(where, "E", E);
  Eigen::RealQZ<MatrixXd> qz(F, E);
  if (qz.info() != Eigen::Success) fail(ErrorCode::SolverFailure, where, "the QZ iteration did not converge");
  OrderedQz out;
  out.S = qz.matrixS();
  out.T = qz.matrixT();
  out.Q = qz.matrixQ();
  out.Z = qz.matrixZ().transpose();  // Eigen: F = Q S Z; here F = Q S Z'
  cleanBelowSubdiagonal(out.S);
  const Index n = out.S.rows();
  for (Index j = 0; j < n; ++j)
    for (Index i = j + 1; i < n; ++i) out.T(i, j) = 0.0;
  for (Index i = 0; i + 1 < n; ++i) {
    if (out.S(i + 1, i) == 0.0) continue;
    splitRealPencilPair(out.S, out.T, out.Q, out.Z, i);
    ++i;
  }
  const auto isStable = [&](Index i, int size) { return pencilBlockModulus(out.S, out.T, i, size) < 1.0; };
  bubbleSelectedFirst(
      out.S, isStable, [&](Index k, int p, int q) { swapQzBlocks(out.S, out.T, out.Q, out.Z, k, p, q); },
      where.c_str());
  out.eigenvalues.resize(n);
  for (Index i = 0; i < n;) {
    const int size = blockSizeAt(out.S, i);
    const std::complex<double> lambda = pencilBlockEigenvalue(out.S, out.T, i, size);
    out.eigenvalues(i) = lambda;
    if (size == 2) out.eigenvalues(i + 1) = std::conj(lambda);
    if (isStable(i, size) && out.stableCount == i) out.stableCount += size;
    i += size;
  }
  return out;
}

}  // namespace flexarm::control
