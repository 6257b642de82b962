// What every Riccati solver does with its candidate: residuals in the scaled and the caller's
// coordinates, the closed-loop and definiteness checks, the Newton refinement's pieces, and the
// graph X = U2 U1^-1 of the stable subspace.
#include "controllers/riccati_detail.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace flexarm::control::riccati_detail {

namespace {

// Relative residual in the caller's coordinates from terms computed in the scaled ones:
// every term T_s = D T D maps back as T = D^-1 T_s D^-1, exactly.
double unscaledRelative(const ResidualTerms& scaledTerms, const std::vector<MatrixXd>& scaledParts, const VectorXd& d) {
  const VectorXd dInv = d.cwiseInverse();
  const auto back = [&](const MatrixXd& M) { return (dInv.asDiagonal() * M * dInv.asDiagonal()).norm(); };
  double normalisation = 0.0;
  for (const MatrixXd& part : scaledParts) normalisation += back(part);
  return relative(back(scaledTerms.residual), normalisation);
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Residuals (in whatever coordinates the matrices are given)
// ---------------------------------------------------------------------------------------------

ResidualTerms careTerms(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const Eigen::LLT<MatrixXd>& rFactor,
                        const MatrixXd& N, const MatrixXd& X) {
  const MatrixXd AtX = A.transpose() * X;
  const MatrixXd XBN = X * B + N;
  const MatrixXd quadratic = XBN * rFactor.solve(XBN.transpose());
  ResidualTerms t;
  t.residual = AtX + AtX.transpose() - quadratic + Q;
  t.normalisation = Q.norm() + 2.0 * AtX.norm() + quadratic.norm();
  return t;
}

ResidualTerms dareTerms(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R, const MatrixXd& N,
                        const MatrixXd& X) {
  const MatrixXd XA = X * A;
  const MatrixXd AtXA = A.transpose() * XA;
  const MatrixXd BtXA = B.transpose() * XA + N.transpose();
  const MatrixXd inner = R + B.transpose() * X * B;
  const MatrixXd quadratic = BtXA.transpose() * inner.llt().solve(BtXA);
  ResidualTerms t;
  t.residual = AtXA - X - quadratic + Q;
  t.normalisation = Q.norm() + X.norm() + AtXA.norm() + quadratic.norm();
  return t;
}

// Both relative residuals of a scaled CARE solution.
void fillCareResiduals(const ScaledProblem& s, const Eigen::LLT<MatrixXd>& rFactor, const MatrixXd& Xs,
                       RiccatiSolution& out) {
  const ResidualTerms t = careTerms(s.A, s.B, s.Q, rFactor, s.N, Xs);
  out.scaledRelativeResidual = relative(t.residual.norm(), t.normalisation);
  const MatrixXd AtX = s.A.transpose() * Xs;
  const MatrixXd XBN = Xs * s.B + s.N;
  const MatrixXd quadratic = XBN * rFactor.solve(XBN.transpose());
  out.relativeResidual = unscaledRelative(t, {s.Q, AtX, AtX, quadratic}, s.d);
}

void fillDareResiduals(const ScaledProblem& s, const MatrixXd& R, const MatrixXd& Xs, RiccatiSolution& out) {
  const ResidualTerms t = dareTerms(s.A, s.B, s.Q, R, s.N, Xs);
  out.scaledRelativeResidual = relative(t.residual.norm(), t.normalisation);
  const MatrixXd XA = Xs * s.A;
  const MatrixXd AtXA = s.A.transpose() * XA;
  const MatrixXd BtXA = s.B.transpose() * XA + s.N.transpose();
  const MatrixXd inner = R + s.B.transpose() * Xs * s.B;
  const MatrixXd quadratic = BtXA.transpose() * inner.llt().solve(BtXA);
  out.relativeResidual = unscaledRelative(t, {s.Q, Xs, AtXA, quadratic}, s.d);
}

// ---------------------------------------------------------------------------------------------
// Checks shared by all solvers, then the transformation back to the caller's coordinates
// ---------------------------------------------------------------------------------------------

void finishSolution(const std::string& where, const ScaledProblem& s, const MatrixXd& Xs, const MatrixXd& Ks,
                    Domain domain, const RiccatiOptions& options, RiccatiSolution& out) {
  // Closed loop, computed independently of the Hamiltonian's eigenvalues.
  const MatrixXd closedLoop = s.A - s.B * Ks;
  Eigen::EigenSolver<MatrixXd> eig(closedLoop, false);
  if (eig.info() != Eigen::Success) fail(ErrorCode::SolverFailure, where, "closed-loop eigenvalues did not converge");
  out.closedLoopEigenvalues = eig.eigenvalues();
  if (domain == Domain::Continuous) {
    out.stabilityMargin = -out.closedLoopEigenvalues.real().maxCoeff();
    if (!(out.stabilityMargin > 100.0 * kEps * closedLoop.norm()))
      fail(ErrorCode::SolverFailure, where,
           "the computed closed loop A - B K is not stable (max Re lambda = " + format(-out.stabilityMargin) +
               "): no stabilising solution was found (ill-conditioned or unstabilisable problem)");
  } else {
    out.stabilityMargin = 1.0 - out.closedLoopEigenvalues.cwiseAbs().maxCoeff();
    if (!(out.stabilityMargin > 100.0 * kEps))
      fail(ErrorCode::SolverFailure, where,
           "the computed closed loop A - B K is not stable (spectral radius " + format(1.0 - out.stabilityMargin) +
               "): no stabilising solution was found (ill-conditioned or unstabilisable problem)");
  }
  // X >= 0 (it is the cost-to-go matrix of a non-negative cost). Tested on Xs: congruent, so the
  // inertia is the same, and better scaled.
  Eigen::SelfAdjointEigenSolver<MatrixXd> xEig(Xs, Eigen::EigenvaluesOnly);
  const double xMax = std::max(xEig.eigenvalues().cwiseAbs().maxCoeff(), std::numeric_limits<double>::min());
  const double xMin = xEig.eigenvalues().minCoeff();
  if (!(xMin >= -std::sqrt(kEps) * xMax))
    fail(ErrorCode::SolverFailure, where,
         "the computed X is not positive semi-definite (smallest eigenvalue " + format(xMin / xMax) +
             " relative): the problem is too ill-conditioned for this method");
  if (!(out.relativeResidual <= options.residualTolerance))
    fail(ErrorCode::NotConverged, where,
         "relative residual " + format(out.relativeResidual) + " (scaled coordinates: " +
             format(out.scaledRelativeResidual) + ") exceeds the tolerance " + format(options.residualTolerance) +
             "; U11 condition estimate " + format(out.subspaceCondition));
  const VectorXd dInv = s.d.cwiseInverse();
  out.X = dInv.asDiagonal() * Xs * dInv.asDiagonal();
  out.K = Ks * dInv.asDiagonal();
  out.stateScaling = s.d;
}

// Newton steps from a Schur solution (see RiccatiOptions::refinementSteps): the gain of the current
// X, then the cost-to-go of that gain, from the closed loop's Lyapunov (CARE, Kleinman) or Stein
// (DARE, Hewer) equation.
MatrixXd stageCost(const ScaledProblem& s, const MatrixXd& R, const MatrixXd& Ks) {
  const MatrixXd NK = s.N * Ks;
  return symmetricPart(s.Q - NK - NK.transpose() + Ks.transpose() * R * Ks);
}

MatrixXd careGain(const ScaledProblem& s, const Problem& p, const MatrixXd& Xs) {
  return p.rFactor.solve(s.B.transpose() * Xs + s.N.transpose());
}

MatrixXd dareGain(const ScaledProblem& s, const Problem& p, const MatrixXd& Xs) {
  const MatrixXd inner = p.R + s.B.transpose() * Xs * s.B;
  return inner.llt().solve(s.B.transpose() * Xs * s.A + s.N.transpose());
}

// X = U2 U1^-1 from a basis [U1; U2] of the stable subspace (solve, never invert), symmetrised.
MatrixXd graphOfSubspace(const std::string& where, const MatrixXd& basis, RiccatiSolution& out) {
  const Index n = basis.cols();
  const MatrixXd U1 = basis.topRows(n), U2 = basis.bottomRows(n);
  Eigen::PartialPivLU<MatrixXd> lu(U1.transpose());
  const double rcond = lu.rcond();
  out.subspaceCondition = rcond > 0.0 ? 1.0 / rcond : kInf;
  if (!(rcond > 10.0 * kEps))
    fail(ErrorCode::InvalidArgument, where,
         "the stable subspace is not the graph of a matrix (U11 singular, rcond = " + format(rcond) +
             "): (A, B) is not stabilisable, or the problem is too ill-conditioned");
  MatrixXd X = lu.solve(U2.transpose()).transpose();  // X U1 = U2
  const double normX = X.norm();
  out.asymmetry = normX > 0.0 ? (X - X.transpose()).norm() / normX : 0.0;
  return symmetricPart(X);
}

}  // namespace flexarm::control::riccati_detail
