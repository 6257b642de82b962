// Stabilisability and detectability of the Riccati problem (Popov-Belevitch-Hautus tests).
#include "controllers/riccati_detail.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <algorithm>
#include <complex>
#include <limits>
#include <vector>

namespace flexarm::control::riccati_detail {

namespace {

double smallestSingularValue(const Eigen::MatrixXcd& M) {
  Eigen::JacobiSVD<Eigen::MatrixXcd> svd(M);
  return svd.singularValues().minCoeff();
}

}  // namespace

// The Schur methods would also fail on such problems (eigenvalues on the boundary, a singular
// U11, an unstable closed loop), but these tests name the cause. They examine the modes of the
// cross-term-free A~ = A - B R^-1 N' (stabilisability is invariant under that feedback) that lie
// on or beyond the stability boundary, within the rounding band 1e3 eps ||A|| of a simple
// eigenvalue, plus lambda = 0 (continuous) or 1 (discrete) exactly when an eigenvalue is near it:
// integrators and rigid-body modes form Jordan blocks whose computed eigenvalues are off by
// ~sqrt(eps) ||A||. The band is kept narrow on purpose: a lightly damped but stable mode that Q
// does not see is legitimate, and a boundary mode missed here is still caught by the later checks.
void checkStabilisableAndDetectable(const std::string& where, const ScaledProblem& s, Domain domain,
                                    double rankTolerance) {
  const Index n = s.At.rows(), m = s.B.cols();
  const double normA = std::max(s.At.norm(), std::numeric_limits<double>::min());
  Eigen::EigenSolver<MatrixXd> eig(s.At, false);
  if (eig.info() != Eigen::Success) fail(ErrorCode::SolverFailure, where, "eigenvalues of A did not converge");
  const double band = 1e3 * kEps * (domain == Domain::Continuous ? normA : 1.0);
  const auto distanceOutside = [&](std::complex<double> lambda) {  // > 0: unstable
    return domain == Domain::Continuous ? lambda.real() : std::abs(lambda) - 1.0;
  };
  std::vector<std::complex<double>> candidates;
  bool nearFixedPoint = false;
  const std::complex<double> fixedPoint = domain == Domain::Continuous ? 0.0 : 1.0;
  for (Index i = 0; i < n; ++i) {
    const std::complex<double> lambda = eig.eigenvalues()(i);
    if (distanceOutside(lambda) >= -band) candidates.push_back(lambda);
    const double nearby = 1e-5 * (domain == Domain::Continuous ? std::max(1.0, normA) : 1.0);
    if (std::abs(lambda - fixedPoint) <= nearby) nearFixedPoint = true;
  }
  if (nearFixedPoint) candidates.push_back(fixedPoint);

  // Q^1/2 for the observability test.
  Eigen::SelfAdjointEigenSolver<MatrixXd> qEig(s.Qt);
  const VectorXd qRoot = qEig.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  const MatrixXd qHalf = qEig.eigenvectors() * qRoot.asDiagonal() * qEig.eigenvectors().transpose();

  const Eigen::MatrixXcd identity = Eigen::MatrixXcd::Identity(n, n);
  for (const std::complex<double>& lambda : candidates) {
    const Eigen::MatrixXcd shifted = s.At.cast<std::complex<double>>() - lambda * identity;
    Eigen::MatrixXcd controllability(n, n + m);
    controllability << shifted, s.B.cast<std::complex<double>>();
    const double sigmaC = smallestSingularValue(controllability) / controllability.norm();
    if (sigmaC <= rankTolerance)
      fail(ErrorCode::InvalidArgument, where,
           "(A, B) is not stabilisable: the mode lambda = " + format(lambda) +
               (distanceOutside(lambda) > band ? " (unstable)" : " (on the stability boundary)") +
               " is not controllable (PBH test: sigma_min([A - lambda I, B]) / ||[A - lambda I, B]|| = " +
               format(sigmaC) + "); no stabilising solution exists");
    if (std::abs(distanceOutside(lambda)) <= band) {
      Eigen::MatrixXcd observability(2 * n, n);
      observability << shifted, qHalf.cast<std::complex<double>>();
      const double sigmaO = smallestSingularValue(observability) / observability.norm();
      if (sigmaO <= rankTolerance)
        fail(ErrorCode::InvalidArgument, where,
             "(Q, A) has an unobservable mode on the stability boundary: lambda = " + format(lambda) +
                 " is not seen by Q (PBH test: sigma_min([A - lambda I; Q^1/2]) relative = " + format(sigmaO) +
                 "); the Hamiltonian has eigenvalues on the " +
                 (domain == Domain::Continuous ? "imaginary axis" : "unit circle") +
                 " and no stabilising solution exists. Weight that mode in Q");
    }
  }
}

}  // namespace flexarm::control::riccati_detail
