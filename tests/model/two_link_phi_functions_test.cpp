#include "model/two_link/phi_functions.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <unsupported/Eigen/MatrixFunctions>

#include "common/error.hpp"
#include "model/two_link/arm.hpp"

namespace flexarm::model::two_link {
namespace {

// phi_k(z) = (e^z - sum_{j<k} z^j / j!) / z^k for a scalar z far enough from 0.
double scalarPhi(int k, double z) {
  double sum = std::exp(z), term = 1.0;
  for (int j = 0; j < k; ++j) {
    sum -= term;
    term *= z / (j + 1);
  }
  return sum / std::pow(z, k);
}

// The block matrix [[Z, I, 0...], [0, 0, I...], ...] of size (k + 1) n, whose exponential holds
// phi_1(Z)..phi_k(Z) in its first block row (Saad 1992): a second method, by Eigen's Pade-based exp.
// `d` scales the rates (phi(D^-1 Z D) = D^-1 phi(Z) D), without which the squarings of a matrix of
// norm 3e5 lose digits in the reference itself.
std::array<Eigen::MatrixXd, 5> byAugmentedExponential(const Eigen::MatrixXd& z, const Eigen::VectorXd& d) {
  const Eigen::Index n = z.rows();
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(5 * n, 5 * n);
  b.topLeftCorner(n, n) = d.cwiseInverse().asDiagonal() * z * d.asDiagonal();
  for (int k = 0; k < 4; ++k) b.block(k * n, (k + 1) * n, n, n).setIdentity();
  const Eigen::MatrixXd e = b.exp();
  std::array<Eigen::MatrixXd, 5> out;
  for (int k = 0; k <= 4; ++k)
    out[static_cast<std::size_t>(k)] = d.asDiagonal() * e.block(0, k * n, n, n) * d.cwiseInverse().asDiagonal();
  return out;
}

double relativeGap(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

TEST(PhiFunctions, OfADiagonalMatrixAreTheScalarFunctionsOfItsEntries) {
  const Eigen::Vector3d d(-3.0, 0.7, 2.5);
  const PhiFunctions phi = phiFunctions(d.asDiagonal().toDenseMatrix());
  for (int k = 0; k <= 4; ++k)
    for (int i = 0; i < 3; ++i) {
      // The doublings lose a few bits: up to ~1e-13 relative.
      EXPECT_NEAR(phi.of[static_cast<std::size_t>(k)](i, i), scalarPhi(k, d(i)), 5e-13 * scalarPhi(k, d(i))) << k;
      EXPECT_NEAR(phi.ofHalf[static_cast<std::size_t>(k)](i, i), scalarPhi(k, d(i) / 2), 5e-13 * scalarPhi(k, d(i) / 2))
          << k;
    }
}

TEST(PhiFunctions, OfAnOscillatorAreItsRotationAndItsIntegrals) {
  // Z = [0 w; -w 0]: e^Z = [cos w, sin w; -sin w, cos w] and phi_1(Z) = Z^-1 (e^Z - I).
  const double w = 1.25;
  Eigen::Matrix2d z;
  z << 0, w, -w, 0;
  const PhiFunctions phi = phiFunctions(z);
  Eigen::Matrix2d rotation;
  rotation << std::cos(w), std::sin(w), -std::sin(w), std::cos(w);
  EXPECT_LT((phi.of[0] - rotation).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT((phi.of[1] - z.inverse() * (rotation - Eigen::Matrix2d::Identity())).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(PhiFunctions, OfTheArmsStepMatrixEqualTheAugmentedExponential) {
  // h L of the default arm (rates up to 1250 rad/s against positions of millimetres: row sums
  // from 1e-3 to 1e5, which the balancing evens out), against a second method.
  const TwoLinkArm arm{TwoLinkParameters{}};
  const Eigen::VectorXd rest = arm.equilibriumState(Eigen::Vector2d(0.2, -0.3));
  const Eigen::Vector2d holding = arm.holdingTorque(Eigen::Vector2d(0.2, -0.3));
  const Eigen::Index n = arm.stateSize();
  Eigen::MatrixXd l(n, n);
  Eigen::VectorXd up(n), down(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    Eigen::VectorXd x = rest;
    const double e = 1e-7 * std::max(std::abs(rest(i)), 1e-3);
    x(i) += e;
    arm.derivative(x, holding, up);
    x(i) -= 2 * e;
    arm.derivative(x, holding, down);
    l.col(i) = (up - down) / (2 * e);
  }
  const Eigen::MatrixXd z = 1e-3 * l;
  const PhiFunctions phi = phiFunctions(z);
  Eigen::VectorXd rates = Eigen::VectorXd::Ones(n);
  rates.tail(n / 2).setConstant(1000.0);  // about the fastest mode's 1250 rad/s
  const auto expected = byAugmentedExponential(z, rates), expectedHalf = byAugmentedExponential(z / 2, rates);
  for (std::size_t k = 0; k <= 4; ++k) {
    EXPECT_LT(relativeGap(phi.of[k], expected[k]), 1e-12) << "phi_" << k;
    EXPECT_LT(relativeGap(phi.ofHalf[k], expectedHalf[k]), 1e-12) << "phi_" << k << "(Z/2)";
  }
}

TEST(PhiFunctions, ANonSquareOrNonFiniteMatrixIsRefused) {
  EXPECT_THROW(phiFunctions(Eigen::MatrixXd::Zero(2, 3)), Error);
  Eigen::Matrix2d z = Eigen::Matrix2d::Zero();
  z(0, 1) = std::nan("");
  EXPECT_THROW(phiFunctions(z), Error);
}

}  // namespace
}  // namespace flexarm::model::two_link
