#include "controllers/two_link_seed_figures.hpp"

#include "controllers/two_link_joint_servo.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <ostream>
#include <vector>

namespace flexarm::control {
namespace {

std::vector<std::complex<double>> upperHalf(const Eigen::VectorXcd& poles) {
  std::vector<std::complex<double>> out;
  for (Eigen::Index i = 0; i < poles.size(); ++i)
    if (poles(i).imag() > 0) out.push_back(poles(i));
  std::sort(out.begin(), out.end(), [](auto a, auto b) { return a.imag() < b.imag(); });
  return out;
}

}  // namespace

void writeRootLoci(std::ostream& out, const model::two_link::TwoLinkArm& arm, const TwoLinkLqrWeights& base) {
  out << "link,mode,curve,mu,real,imaginary\n";
  char line[160];
  for (int link = 1; link <= 2; ++link) {
    const auto row = [&](double mu, const Eigen::VectorXcd& poles) {
      const std::vector<std::complex<double>> upper = upperHalf(poles);
      for (std::size_t i = 0; i < upper.size(); ++i) {
        std::snprintf(line, sizeof line, "%d,%zu,%zu,%.6g,%.8g,%.8g\n", link, i + 1, 10 * link + i + 1, mu,
                      upper[i].real(), upper[i].imag());
        out << line;
      }
    };
    const LinkLqrDesign open = designLinkLqr(arm, link, base);
    row(0.0, open.openLoopPoles);
    for (int k = -32; k <= 16; ++k) {
      TwoLinkLqrWeights w = base;
      w.tipDeflection = base.tipDeflection * std::pow(10.0, k / 8.0);
      row(w.tipDeflection, designLinkLqr(arm, link, w).closedLoopPoles);
    }
  }
}

void writeNyquist(std::ostream& out, const model::two_link::TwoLinkArm& arm) {
  out << "link,frequency,real,imaginary\n";
  char line[160];
  for (int link = 1; link <= 2; ++link) {
    const FlexibleSubsystem s = flexibleSubsystem(arm, link);
    const Eigen::Index n = s.A.rows();
    for (int k = 0; k < 2000; ++k) {
      const double w = 0.1 * std::pow(1e4, k / 1999.0);
      const Eigen::MatrixXcd m = std::complex<double>(0.0, w) * Eigen::MatrixXcd::Identity(n, n) -
                                 s.A.cast<std::complex<double>>();
      const Eigen::VectorXcd x = m.partialPivLu().solve(s.B.cast<std::complex<double>>());
      const std::complex<double> g = s.C.transpose().cast<std::complex<double>>().cwiseProduct(x).sum();
      std::snprintf(line, sizeof line, "%d,%.8g,%.8g,%.8g\n", link, w, g.real(), g.imag());
      out << line;
    }
  }
}

void writeEq62Spectra(std::ostream& out, const model::two_link::TwoLinkArm& arm,
                      const TwoLinkComputedTorqueSpecification& spec) {
  TwoLinkComputedTorqueSpecification uncontrolled = spec;
  uncontrolled.boundBraking = false;
  const TwoLinkComputedTorqueDesign design = designTwoLinkComputedTorque(arm, uncontrolled);
  out << "link,frequency,spectrum,bound\n";
  char line[160];
  for (int link = 1; link <= 2; ++link) {
    const model::two_link::LinkModes& modes = arm.modes(link);
    const double top = 3.0 * modes.frequency(modes.count - 1);
    for (int k = 0; k < 1500; ++k) {
      const double w = 0.5 * std::pow(top / 0.5, k / 1499.0);
      std::snprintf(line, sizeof line, "%d,%.8g,%.8g,%.8g\n", link, w, eq62Spectrum(arm, link, design.moves, w),
                    spec.vibrationBound(link - 1));
      out << line;
    }
  }
}

void writeJointServo(std::ostream& out, const model::two_link::TwoLinkArm& arm, const Eigen::Vector2d& proportionalGain,
                     const Eigen::Vector2d& derivativeGain) {
  out << "link,frequency,magnitude,phase\n";
  char line[160];
  for (int link = 1; link <= 2; ++link) {
    const double design = 1.0 / flexibleSubsystem(arm, link).jointInertia;
    for (int k = 0; k < 1000; ++k) {
      const double w = std::pow(100.0, k / 999.0);
      const std::complex<double> g =
          jointServoBaseAcceleration(arm.parameters(), link, w, proportionalGain, derivativeGain);
      std::snprintf(line, sizeof line, "%d,%.8g,%.8g,%.8g\n", link, w, std::abs(g) / design,
                    std::arg(g) * 180.0 / 3.141592653589793);
      out << line;
    }
  }
}

void writeFirstModes(std::ostream& out, const model::two_link::TwoLinkArm& arm) {
  out << "link,frequency\n";
  char line[80];
  for (int link = 1; link <= 2; ++link) {
    std::snprintf(line, sizeof line, "%d,%.8g\n", link, arm.modes(link).frequency(0));
    out << line;
  }
}

}  // namespace flexarm::control
