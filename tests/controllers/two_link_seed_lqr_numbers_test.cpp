// Seed 002's printed LQR numbers (section 4.3.2: the open-loop poles, P_1 and P_2 of eqs 94-95, K_11
// and K_12 of eqs 96-97, eta = sqrt 2, the closed-loop poles) checked against its own eq 87,
// K = B' P / eta, and the closed loop A - B K of eq 88; nothing of the project's model enters.
// docs/two_link.md "The seed's results" quotes the figures printed here.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstdio>
#include <vector>

namespace {

struct SeedLink {
  std::array<std::complex<double>, 3> openLoop, closedLoop;  // upper half-plane, mode by mode
  Eigen::Matrix<double, 6, 6> p;
  Eigen::Matrix<double, 1, 6> k;
};

SeedLink link1() {
  SeedLink s;
  s.openLoop = {{{-1.12, 10.24}, {-2.81, 52.65}, {-7.32, 124.33}}};
  s.closedLoop = {{{-1.29, 10.24}, {-2.90, 52.65}, {-7.32, 124.33}}};
  s.p << 6.90, 0.14, -0.05, -0.01, 0, 0,  //
      0.14, 0.06, 0.01, 0, 0, 0,           //
      -0.05, 0.01, 1.39, 0.01, 0, 0,       //
      -0.01, 0, 0.01, 0.01, 0, 0,          //
      0, 0, 0, 0, 1e-3, 0,                 //
      0, 0, 0, 0, 0, 2e-5;
  s.k << -4.85, -1.99, -0.27, -2e-3, 0, 0;
  return s;
}

SeedLink link2() {
  SeedLink s;
  s.openLoop = {{{-2.25, 10.06}, {-5.62, 52.42}, {-14.24, 123.40}}};
  s.closedLoop = {{{-2.48, 10.06}, {-5.83, 52.42}, {-7.32, 124.40}}};
  s.p << 3.93, 0.14, -0.10, -0.01, 0, 0,  //
      0.14, 0.03, 0.01, 0, 0, 0,           //
      -0.10, 0.01, 0.72, 2.8e-3, 0, 0,     //
      -0.01, 0, 2.8e-3, 2e-3, 0, 0,        //
      0, 0, 0, 0, 5e-4, 0,                 //
      0, 0, 0, 0, 0, 1e-5;
  s.k << -4.83, -1.05, -0.25, -2e-3, 0, 0;
  return s;
}

// Eq 72: blocks [0 1; -|s|^2 2 Re s] for the poles s.
Eigen::Matrix<double, 6, 6> systemMatrix(const std::array<std::complex<double>, 3>& poles) {
  Eigen::Matrix<double, 6, 6> a = Eigen::Matrix<double, 6, 6>::Zero();
  for (int i = 0; i < 3; ++i) {
    a(2 * i, 2 * i + 1) = 1.0;
    a(2 * i + 1, 2 * i) = -std::norm(poles[static_cast<std::size_t>(i)]);
    a(2 * i + 1, 2 * i + 1) = 2.0 * poles[static_cast<std::size_t>(i)].real();
  }
  return a;
}

std::vector<std::complex<double>> sortedPoles(const Eigen::Matrix<double, 6, 6>& m) {
  const Eigen::VectorXcd e = m.eigenvalues();
  std::vector<std::complex<double>> out(e.data(), e.data() + e.size());
  std::sort(out.begin(), out.end(), [](auto a, auto b) { return std::abs(a) < std::abs(b); });
  return out;
}

TEST(TwoLinkSeedLqrNumbers, ThePrintedGainsAndPolesDisagreeThroughEq87ByTwoOrdersOfMagnitude) {
  const double eta = std::sqrt(2.0);
  int link = 0;
  for (const SeedLink& s : {link1(), link2()}) {
    ++link;
    // Eq 87 is linear in B = [0 b1 0 b2 0 b3]': K' = P B / eta. Least squares for b.
    Eigen::Matrix<double, 6, 3> columns;
    for (int i = 0; i < 3; ++i) columns.col(i) = s.p.col(2 * i + 1) / eta;
    const Eigen::Vector3d b = columns.colPivHouseholderQr().solve(s.k.transpose());
    const double misfit = (columns * b - s.k.transpose()).norm() / s.k.norm();
    Eigen::Matrix<double, 6, 1> bb = Eigen::Matrix<double, 6, 1>::Zero();
    for (int i = 0; i < 3; ++i) bb(2 * i + 1) = b(i);
    const auto a = systemMatrix(s.openLoop);
    const auto closed = sortedPoles(a - bb * s.k);
    // The first mode alone: Re s moves by -b1 k2 / 2, so the printed shift needs b1 k2 = -2 dRe.
    const double printedShift = s.closedLoop[0].real() - s.openLoop[0].real();
    const double impliedProduct = -2.0 * printedShift, eq87Product = b(0) * s.k(1);
    std::printf("link %d: eq 87 gives b = [%.4g %.4g %.4g] (misfit %.1f %% of |K|); with it the printed K puts the "
                "first poles at %.4g%+.4gi and %.4g%+.4gi (printed %.2f%+.2fi); b1 k2 = %.4g where the printed shift "
                "needs %.4g (x %.0f)\n",
                link, b(0), b(1), b(2), 100 * misfit, closed[0].real(), closed[0].imag(), closed[1].real(),
                closed[1].imag(), s.closedLoop[0].real(), s.closedLoop[0].imag(), eq87Product, impliedProduct,
                eq87Product / impliedProduct);
    EXPECT_LT(misfit, 0.15) << "link " << link;  // the printed K is eq 87 of the printed P, to its rounding
    EXPECT_GT(eq87Product / impliedProduct, 100.0) << "link " << link;
    // ... and that feedback would not leave the first pole near the printed one.
    EXPECT_GT(std::abs(closed[0] - s.closedLoop[0]), 0.5 * std::abs(s.closedLoop[0])) << "link " << link;
  }
}

}  // namespace
