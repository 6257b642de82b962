// The Riccati solvers: Laub's Schur method and Newton-Kleinman for the CARE, Van Dooren's
// generalized Schur method for the DARE, and the residuals for callers. Their shared pieces (input
// checks, balancing, PBH tests, solution checks) are in riccati_detail.hpp.
#include "controllers/riccati.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "controllers/riccati_detail.hpp"

namespace flexarm::control {

using namespace riccati_detail;

// ---------------------------------------------------------------------------------------------
// CARE: Laub's Schur method
// ---------------------------------------------------------------------------------------------
//
// The Hamiltonian H = [A, -G; -Q, -A'] (G = B R^-1 B', cross term eliminated) has its eigenvalues
// in pairs (lambda, -lambda). When (A, B) is stabilisable and no mode on the imaginary axis is
// unobservable from Q, exactly n lie in the open left half-plane, and the invariant subspace they
// span is the graph [I; X] of the stabilising solution. Reordering the real Schur form H = U T U'
// to put them first gives that subspace as the first n columns [U11; U21] of U, so X = U21 U11^-1.
// Everything runs in the balanced coordinates (symplecticScaling).
RiccatiSolution solveCare(Eigen::Ref<const Eigen::MatrixXd> A, Eigen::Ref<const Eigen::MatrixXd> B,
                          Eigen::Ref<const Eigen::MatrixXd> Q, Eigen::Ref<const Eigen::MatrixXd> R,
                          Eigen::Ref<const Eigen::MatrixXd> N, const RiccatiOptions& options) {
  const std::string where = "solveCare";
  checkOptions(where, options);
  const Problem p = checkedProblem(where, A, B, Q, R, N);
  const ScaledProblem s = scaledProblem(p, options.balance);
  checkStabilisableAndDetectable(where, s, Domain::Continuous, options.rankTolerance);
  const Index n = p.A.rows();

  MatrixXd H(2 * n, 2 * n);
  H << s.At, -s.G, -s.Qt, -s.At.transpose();
  const OrderedSchur schur = orderedRealSchur(H);
  RiccatiSolution out;
  const double normH = H.norm();
  out.boundaryDistance = schur.eigenvalues.real().cwiseAbs().minCoeff() / normH;
  if (out.boundaryDistance <= options.boundaryTolerance || schur.stableCount != n)
    fail(ErrorCode::InvalidArgument, where,
         "the Hamiltonian has eigenvalues on the imaginary axis (" + std::to_string(schur.stableCount) + " of " +
             std::to_string(2 * n) + " in the open left half-plane, nearest |Re lambda| / ||H|| = " +
             format(out.boundaryDistance) +
             "): (A, B) has an uncontrollable or (Q, A) an unobservable mode on the imaginary axis; no stabilising "
             "solution exists");
  MatrixXd Xs = graphOfSubspace(where, schur.U.leftCols(n), out);
  const auto fill = [&](const MatrixXd& X, RiccatiSolution& into) { fillCareResiduals(s, p.rFactor, X, into); };
  fill(Xs, out);
  out.iterations = refine(Xs, out, options.refinementSteps, [&](const MatrixXd& X) {
    const MatrixXd K = careGain(s, p, X);
    return solveContinuousLyapunov(s.A - s.B * K, stageCost(s, p.R, K)).X;
  }, fill);
  finishSolution(where, s, Xs, careGain(s, p, Xs), Domain::Continuous, options, out);
  return out;
}

RiccatiSolution solveCare(Eigen::Ref<const Eigen::MatrixXd> A, Eigen::Ref<const Eigen::MatrixXd> B,
                          Eigen::Ref<const Eigen::MatrixXd> Q, Eigen::Ref<const Eigen::MatrixXd> R,
                          const RiccatiOptions& options) {
  const MatrixXd noCrossTerm = MatrixXd::Zero(A.rows(), B.cols());
  return solveCare(A, B, Q, R, noCrossTerm, options);
}

// ---------------------------------------------------------------------------------------------
// DARE: Van Dooren's generalized Schur method
// ---------------------------------------------------------------------------------------------
//
// The symplectic pencil F - lambda E, F = [A 0; -Q I], E = [I G; 0 A'], has its eigenvalues in
// pairs (lambda, 1/lambda) (infinite ones when A is singular). Its stable deflating subspace,
// F [U1; U2] = E [U1; U2] Lambda with |Lambda| < 1, is the graph [I; X] of the stabilising
// solution: F [I; X] = E [I; X] (A - B K) is the DARE. The QZ form is used rather than the
// Schur form of E^-1 F because A (hence E) may be singular or ill-conditioned (delays, fast
// sampling of stiff modes); no inverse of A is ever formed.
RiccatiSolution solveDare(Eigen::Ref<const Eigen::MatrixXd> A, Eigen::Ref<const Eigen::MatrixXd> B,
                          Eigen::Ref<const Eigen::MatrixXd> Q, Eigen::Ref<const Eigen::MatrixXd> R,
                          Eigen::Ref<const Eigen::MatrixXd> N, const RiccatiOptions& options) {
  const std::string where = "solveDare";
  checkOptions(where, options);
  const Problem p = checkedProblem(where, A, B, Q, R, N);
  const ScaledProblem s = scaledProblem(p, options.balance);
  checkStabilisableAndDetectable(where, s, Domain::Discrete, options.rankTolerance);
  const Index n = p.A.rows();

  MatrixXd F = MatrixXd::Zero(2 * n, 2 * n), E = MatrixXd::Zero(2 * n, 2 * n);
  F.topLeftCorner(n, n) = s.At;
  F.bottomLeftCorner(n, n) = -s.Qt;
  F.bottomRightCorner(n, n).setIdentity();
  E.topLeftCorner(n, n).setIdentity();
  E.topRightCorner(n, n) = s.G;
  E.bottomRightCorner(n, n) = s.At.transpose();
  const OrderedQz qz = orderedRealQz(F, E);
  RiccatiSolution out;
  double nearest = kInf;
  for (Index i = 0; i < 2 * n; ++i) {
    const double modulus = std::abs(qz.eigenvalues(i));
    if (std::isfinite(modulus)) nearest = std::min(nearest, std::abs(modulus - 1.0) / std::max(modulus, 1.0));
  }
  out.boundaryDistance = nearest;
  if (out.boundaryDistance <= options.boundaryTolerance || qz.stableCount != n)
    fail(ErrorCode::InvalidArgument, where,
         "the symplectic pencil has eigenvalues on the unit circle (" + std::to_string(qz.stableCount) + " of " +
             std::to_string(2 * n) + " inside, nearest ||lambda| - 1| = " + format(out.boundaryDistance) +
             "): (A, B) has an uncontrollable or (Q, A) an unobservable mode on the unit circle; no stabilising "
             "solution exists");
  MatrixXd Xs = graphOfSubspace(where, qz.Z.leftCols(n), out);
  const auto fill = [&](const MatrixXd& X, RiccatiSolution& into) { fillDareResiduals(s, p.R, X, into); };
  fill(Xs, out);
  out.iterations = refine(Xs, out, options.refinementSteps, [&](const MatrixXd& X) {
    const MatrixXd K = dareGain(s, p, X);
    return solveDiscreteLyapunov(s.A - s.B * K, stageCost(s, p.R, K)).X;
  }, fill);
  finishSolution(where, s, Xs, dareGain(s, p, Xs), Domain::Discrete, options, out);
  return out;
}

RiccatiSolution solveDare(Eigen::Ref<const Eigen::MatrixXd> A, Eigen::Ref<const Eigen::MatrixXd> B,
                          Eigen::Ref<const Eigen::MatrixXd> Q, Eigen::Ref<const Eigen::MatrixXd> R,
                          const RiccatiOptions& options) {
  const MatrixXd noCrossTerm = MatrixXd::Zero(A.rows(), B.cols());
  return solveDare(A, B, Q, R, noCrossTerm, options);
}

// ---------------------------------------------------------------------------------------------
// CARE: Newton-Kleinman
// ---------------------------------------------------------------------------------------------
//
// With K_k stabilising, X_k solves the Lyapunov equation of the closed loop under u = -K_k x,
//   (A - B K_k)' X_k + X_k (A - B K_k) + Q - N K_k - K_k' N' + K_k' R K_k = 0,
// and K_k+1 = R^-1 (B' X_k + N'). Every K_k+1 stabilises and X_k decreases monotonically to X
// (Kleinman 1968), quadratically near it. Stops when the relative change of X falls below
// iterationTolerance, or when it stops decreasing once below 1e-8 (rounding level reached); the
// residual check then decides. Runs in the same balanced coordinates as the Schur method.
RiccatiSolution solveCareNewtonKleinman(Eigen::Ref<const Eigen::MatrixXd> A, Eigen::Ref<const Eigen::MatrixXd> B,
                                        Eigen::Ref<const Eigen::MatrixXd> Q, Eigen::Ref<const Eigen::MatrixXd> R,
                                        Eigen::Ref<const Eigen::MatrixXd> N, Eigen::Ref<const Eigen::MatrixXd> K0,
                                        const RiccatiOptions& options) {
  const std::string where = "solveCareNewtonKleinman";
  checkOptions(where, options);
  const Problem p = checkedProblem(where, A, B, Q, R, N);
  requireShape(where, "K0", K0, p.B.cols(), p.A.rows(), "m x n");
  requireFinite(where, "K0", K0);
  const ScaledProblem s = scaledProblem(p, options.balance);
  MatrixXd Ks = K0 * s.d.asDiagonal();
  {
    Eigen::EigenSolver<MatrixXd> eig(s.A - s.B * Ks, false);
    const double maxReal = eig.eigenvalues().real().maxCoeff();
    if (eig.info() != Eigen::Success || !(maxReal < 0.0))
      fail(ErrorCode::InvalidArgument, where,
           "the initial gain K0 does not stabilise A - B K0 (max Re lambda = " + format(maxReal) +
               "); Newton-Kleinman needs a stabilising start");
  }
  RiccatiSolution out;
  MatrixXd Xs;
  double previousChange = kInf;
  bool converged = false;
  for (int k = 1; k <= options.maxIterations; ++k) {
    MatrixXd next;
    try {
      next = solveContinuousLyapunov(s.A - s.B * Ks, stageCost(s, p.R, Ks)).X;
    } catch (const Error& e) {
      fail(ErrorCode::SolverFailure, where,
           "iteration " + std::to_string(k) + ": the closed-loop Lyapunov equation failed (" + e.what() + ")");
    }
    const double change = Xs.size() == 0 ? kInf : (next - Xs).norm() / std::max(next.norm(), std::numeric_limits<double>::min());
    Xs = std::move(next);
    Ks = careGain(s, p, Xs);
    out.iterations = k;
    if (change <= options.iterationTolerance || (change <= 1e-8 && change >= previousChange)) {
      converged = true;
      break;
    }
    previousChange = change;
  }
  fillCareResiduals(s, p.rFactor, Xs, out);
  if (!converged)
    fail(ErrorCode::NotConverged, where,
         "no convergence in " + std::to_string(options.maxIterations) + " iterations (last relative change " +
             format(previousChange) + ", relative residual " + format(out.relativeResidual) + ")");
  finishSolution(where, s, Xs, Ks, Domain::Continuous, options, out);
  return out;
}

RiccatiSolution solveCareNewtonKleinman(Eigen::Ref<const Eigen::MatrixXd> A, Eigen::Ref<const Eigen::MatrixXd> B,
                                        Eigen::Ref<const Eigen::MatrixXd> Q, Eigen::Ref<const Eigen::MatrixXd> R,
                                        Eigen::Ref<const Eigen::MatrixXd> K0, const RiccatiOptions& options) {
  const MatrixXd noCrossTerm = MatrixXd::Zero(A.rows(), B.cols());
  return solveCareNewtonKleinman(A, B, Q, R, noCrossTerm, K0, options);
}

// ---------------------------------------------------------------------------------------------
// Residuals for callers
// ---------------------------------------------------------------------------------------------

double careRelativeResidual(Eigen::Ref<const Eigen::MatrixXd> A, Eigen::Ref<const Eigen::MatrixXd> B,
                            Eigen::Ref<const Eigen::MatrixXd> Q, Eigen::Ref<const Eigen::MatrixXd> R,
                            Eigen::Ref<const Eigen::MatrixXd> N, Eigen::Ref<const Eigen::MatrixXd> X) {
  const std::string where = "careRelativeResidual";
  const Problem p = checkedProblem(where, A, B, Q, R, N);
  requireShape(where, "X", X, A.rows(), A.rows(), "n x n");
  const ResidualTerms t = careTerms(p.A, p.B, p.Q, p.rFactor, p.N, X);
  return relative(t.residual.norm(), t.normalisation);
}

double dareRelativeResidual(Eigen::Ref<const Eigen::MatrixXd> A, Eigen::Ref<const Eigen::MatrixXd> B,
                            Eigen::Ref<const Eigen::MatrixXd> Q, Eigen::Ref<const Eigen::MatrixXd> R,
                            Eigen::Ref<const Eigen::MatrixXd> N, Eigen::Ref<const Eigen::MatrixXd> X) {
  const std::string where = "dareRelativeResidual";
  const Problem p = checkedProblem(where, A, B, Q, R, N);
  requireShape(where, "X", X, A.rows(), A.rows(), "n x n");
  const ResidualTerms t = dareTerms(p.A, p.B, p.Q, p.R, p.N, X);
  return relative(t.residual.norm(), t.normalisation);
}

}  // namespace flexarm::control
