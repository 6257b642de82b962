#pragma once
// The pieces the Riccati and Lyapunov solvers share (controllers/riccati.hpp is the interface):
// input checks (riccati_input_checks.cpp), symplectic balancing (symplectic_balancing.cpp), the
// PBH tests (pbh_tests.cpp), the small dense helpers of the block swaps (ordered_schur.cpp) and
// the checks of a candidate solution (riccati_solution_checks.cpp). Internal to flexarm_control.
#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <complex>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "common/error.hpp"
#include "controllers/riccati.hpp"

namespace flexarm::control::riccati_detail {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;
// The Kronecker systems of the 1x1 / 2x2 block swaps and Sylvester steps have at most 8 unknowns.
using SmallMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 8, 8>;
using SmallVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 8, 1>;

inline constexpr double kEps = std::numeric_limits<double>::epsilon();
inline constexpr double kInf = std::numeric_limits<double>::infinity();

enum class Domain { Continuous, Discrete };

// Input checks (riccati_input_checks.cpp); every failure throws flexarm::Error naming `where`.
std::string format(double value);
std::string format(std::complex<double> value);
[[noreturn]] void fail(ErrorCode code, const std::string& where, const std::string& what);
std::string shapeOf(Eigen::Ref<const MatrixXd> M);
void requireFinite(const std::string& where, const char* name, Eigen::Ref<const MatrixXd> M);
void requireShape(const std::string& where, const char* name, Eigen::Ref<const MatrixXd> M, Index rows, Index cols,
                  const char* expected);
void requireSymmetric(const std::string& where, const char* name, Eigen::Ref<const MatrixXd> M);
inline MatrixXd symmetricPart(Eigen::Ref<const MatrixXd> M) { return 0.5 * (M + M.transpose()); }

// The problem after the checks: symmetrised weights, the cross term eliminated.
struct Problem {
  MatrixXd A, B, Q, R, N;
  MatrixXd At, Qt;  // A - B R^-1 N',  Q - N R^-1 N' (the cross-term-free equivalent problem)
  MatrixXd G;       // B R^-1 B', formed from the Cholesky factor so that it is exactly PSD
  Eigen::LLT<MatrixXd> rFactor;
};
void checkOptions(const std::string& where, const RiccatiOptions& o);
Problem checkedProblem(const std::string& where, Eigen::Ref<const MatrixXd> A, Eigen::Ref<const MatrixXd> B,
                       Eigen::Ref<const MatrixXd> Q, Eigen::Ref<const MatrixXd> R, Eigen::Ref<const MatrixXd> N);

// Symplectic balancing (symplectic_balancing.cpp): x = diag(d) xs, d in powers of two.
struct ScaledProblem {
  VectorXd d;
  MatrixXd A, B, Q, N, At, Qt, G;
};
VectorXd symplecticScaling(const MatrixXd& A, const MatrixXd& G, const MatrixXd& Q);
ScaledProblem scaledProblem(const Problem& p, bool balance);

// Popov-Belevitch-Hautus tests of the modes on or beyond the stability boundary (pbh_tests.cpp).
void checkStabilisableAndDetectable(const std::string& where, const ScaledProblem& s, Domain domain,
                                    double rankTolerance);

// Small dense helpers of the block swaps and the Bartels-Stewart steps (ordered_schur.cpp).
SmallVector solveSmall(const SmallMatrix& M, const SmallVector& rhs, const char* where, const char* what);
void cleanBelowSubdiagonal(MatrixXd& T);
int blockSizeAt(const MatrixXd& T, Index i);

// A candidate solution's residuals and checks (riccati_solution_checks.cpp).
struct ResidualTerms {
  MatrixXd residual;
  double normalisation;
};
inline double relative(double value, double normalisation) { return normalisation > 0.0 ? value / normalisation : value; }
ResidualTerms careTerms(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const Eigen::LLT<MatrixXd>& rFactor,
                        const MatrixXd& N, const MatrixXd& X);
ResidualTerms dareTerms(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R, const MatrixXd& N,
                        const MatrixXd& X);
void fillCareResiduals(const ScaledProblem& s, const Eigen::LLT<MatrixXd>& rFactor, const MatrixXd& Xs,
                       RiccatiSolution& out);
void fillDareResiduals(const ScaledProblem& s, const MatrixXd& R, const MatrixXd& Xs, RiccatiSolution& out);
void finishSolution(const std::string& where, const ScaledProblem& s, const MatrixXd& Xs, const MatrixXd& Ks,
                    Domain domain, const RiccatiOptions& options, RiccatiSolution& out);
MatrixXd stageCost(const ScaledProblem& s, const MatrixXd& R, const MatrixXd& Ks);
MatrixXd careGain(const ScaledProblem& s, const Problem& p, const MatrixXd& Xs);
MatrixXd dareGain(const ScaledProblem& s, const Problem& p, const MatrixXd& Xs);
MatrixXd graphOfSubspace(const std::string& where, const MatrixXd& basis, RiccatiSolution& out);

// Applies up to maxSteps Newton steps to Xs, keeping each only while max(relative, scaled
// residual) decreases; returns the number kept. A step whose Lyapunov solve fails ends the
// refinement (the unrefined solution is still checked in full afterwards).
template <typename Step, typename FillResiduals>
int refine(MatrixXd& Xs, RiccatiSolution& out, int maxSteps, Step step, FillResiduals fillResiduals) {
  int kept = 0;
  for (int k = 0; k < maxSteps; ++k) {
    MatrixXd candidate;
    try {
      candidate = step(Xs);
    } catch (const Error&) {
      break;
    }
    if (!candidate.allFinite()) break;
    RiccatiSolution trial;
    fillResiduals(candidate, trial);
    const double before = std::max(out.relativeResidual, out.scaledRelativeResidual);
    const double after = std::max(trial.relativeResidual, trial.scaledRelativeResidual);
    if (!(after < before)) break;
    Xs = std::move(candidate);
    out.relativeResidual = trial.relativeResidual;
    out.scaledRelativeResidual = trial.scaledRelativeResidual;
    ++kept;
  }
  return kept;
}

}  // namespace flexarm::control::riccati_detail
