// The Riccati solvers' input checks: shapes, finiteness, symmetry, definiteness of R and of the
// cost, with messages that name the matrix and the requirement.
#include "controllers/riccati_detail.hpp"

#include <Eigen/Eigenvalues>
#include <sstream>
#include <string>

namespace flexarm::control::riccati_detail {

namespace {

// Smallest eigenvalue of D M D with D = diag(M_ii^-1/2) (1 where M_ii = 0): a scale-free
// definiteness test, so that a PSD matrix whose entries span many orders still passes.
double smallestScaledEigenvalue(const MatrixXd& M) {
  VectorXd s(M.rows());
  for (Index i = 0; i < M.rows(); ++i) s(i) = M(i, i) > 0.0 ? 1.0 / std::sqrt(M(i, i)) : 1.0;
  const MatrixXd scaled = s.asDiagonal() * M * s.asDiagonal();
  Eigen::SelfAdjointEigenSolver<MatrixXd> eig(scaled, Eigen::EigenvaluesOnly);
  if (eig.info() != Eigen::Success) return -kInf;
  return eig.eigenvalues().minCoeff();
}

}  // namespace

std::string format(double value) {
  std::ostringstream s;
  s.precision(6);
  s << value;
  return s.str();
}

std::string format(std::complex<double> value) {
  std::ostringstream s;
  s.precision(6);
  s << value.real() << (value.imag() < 0 ? " - " : " + ") << std::abs(value.imag()) << "i";
  return s.str();
}

[[noreturn]] void fail(ErrorCode code, const std::string& where, const std::string& what) {
  throw Error(code, where + ": " + what);
}

// ---------------------------------------------------------------------------------------------
// Input checks
// ---------------------------------------------------------------------------------------------

std::string shapeOf(Eigen::Ref<const MatrixXd> M) {
  return std::to_string(M.rows()) + " x " + std::to_string(M.cols());
}

void requireFinite(const std::string& where, const char* name, Eigen::Ref<const MatrixXd> M) {
  if (!M.allFinite()) fail(ErrorCode::InvalidArgument, where, std::string(name) + " has non-finite entries (NaN or inf)");
}

void requireShape(const std::string& where, const char* name, Eigen::Ref<const MatrixXd> M, Index rows, Index cols,
                  const char* expected) {
  if (M.rows() != rows || M.cols() != cols)
    fail(ErrorCode::InvalidArgument, where,
         std::string(name) + " is " + shapeOf(M) + " but must be " + expected + " = " + std::to_string(rows) + " x " +
             std::to_string(cols));
}

void requireSymmetric(const std::string& where, const char* name, Eigen::Ref<const MatrixXd> M) {
  const double asymmetry = (M - M.transpose()).norm();
  if (asymmetry > 1e-10 * M.norm())
    fail(ErrorCode::InvalidArgument, where,
         std::string(name) + " is not symmetric: ||" + name + " - " + name + "'||_F / ||" + name +
             "||_F = " + format(asymmetry / M.norm()));
}

void checkOptions(const std::string& where, const RiccatiOptions& o) {
  const auto positive = [](double v) { return v > 0.0 && std::isfinite(v); };
  if (!positive(o.residualTolerance) || !positive(o.iterationTolerance) || !(o.boundaryTolerance >= 0.0) ||
      !(o.rankTolerance >= 0.0) || o.refinementSteps < 0 || o.maxIterations < 1)
    fail(ErrorCode::InvalidArgument, where,
         "invalid RiccatiOptions: residualTolerance and iterationTolerance must be positive and finite, "
         "boundaryTolerance and rankTolerance non-negative, refinementSteps >= 0, maxIterations >= 1");
}

Problem checkedProblem(const std::string& where, Eigen::Ref<const MatrixXd> A, Eigen::Ref<const MatrixXd> B,
                       Eigen::Ref<const MatrixXd> Q, Eigen::Ref<const MatrixXd> R, Eigen::Ref<const MatrixXd> N) {
  if (A.rows() == 0 || A.rows() != A.cols())
    fail(ErrorCode::InvalidArgument, where, "A is " + shapeOf(A) + " but must be square and non-empty (n x n)");
  const Index n = A.rows();
  if (B.rows() != n || B.cols() == 0)
    fail(ErrorCode::InvalidArgument, where,
         "B is " + shapeOf(B) + " but must be n x m with n = " + std::to_string(n) + " (the size of A) and m >= 1");
  const Index m = B.cols();
  requireShape(where, "Q", Q, n, n, "n x n");
  requireShape(where, "R", R, m, m, "m x m");
  requireShape(where, "N", N, n, m, "n x m");
  requireFinite(where, "A", A);
  requireFinite(where, "B", B);
  requireFinite(where, "Q", Q);
  requireFinite(where, "R", R);
  requireFinite(where, "N", N);
  requireSymmetric(where, "Q", Q);
  requireSymmetric(where, "R", R);

  Problem p;
  p.A = A;
  p.B = B;
  p.Q = symmetricPart(Q);
  p.R = symmetricPart(R);
  p.N = N;
  Eigen::SelfAdjointEigenSolver<MatrixXd> rEig(p.R, Eigen::EigenvaluesOnly);
  const double rMin = rEig.eigenvalues().minCoeff();
  const double rMax = rEig.eigenvalues().maxCoeff();
  if (!(rMin > 1e3 * kEps * rMax) || !(rMax > 0.0))
    fail(ErrorCode::InvalidArgument, where,
         "R is not positive definite: its eigenvalues lie in [" + format(rMin) + ", " + format(rMax) +
             "] (the control weight must be symmetric positive definite and not numerically singular)");
  p.rFactor.compute(p.R);
  if (p.rFactor.info() != Eigen::Success)
    fail(ErrorCode::InvalidArgument, where, "R is not positive definite (Cholesky factorisation failed)");
  const MatrixXd rInvNt = p.rFactor.solve(p.N.transpose());
  p.At = p.A - p.B * rInvNt;
  p.Qt = symmetricPart(p.Q - p.N * rInvNt);
  // The stage cost x'Qx + 2x'Nu + u'Ru must be non-negative: [Q N; N' R] >= 0, i.e. (R > 0) the
  // Schur complement Q - N R^-1 N' >= 0.
  const double qMin = smallestScaledEigenvalue(p.Qt);
  if (!(qMin >= -1e-10))
    fail(ErrorCode::InvalidArgument, where,
         N.norm() > 0.0
             ? "the cost is not positive semi-definite: Q - N R^-1 N' has a negative eigenvalue (" + format(qMin) +
                   " after diagonal scaling)"
             : "Q is not positive semi-definite: it has a negative eigenvalue (" + format(qMin) +
                   " after diagonal scaling)");
  const MatrixXd W = p.rFactor.matrixL().solve(p.B.transpose());  // L^-1 B'
  p.G = W.transpose() * W;
  return p;
}

}  // namespace flexarm::control::riccati_detail
