#pragma once
// Exact frequencies of the continuous Bernoulli-Euler arm with the rig-gap additions, derived here
// independently of the finite-element code (extends continuous_beam.hpp):
//   - the beam root clamped at radius r from the motor axis: Y(0) = r Y'(0), theta = Y'(0);
//   - the torque side of the hub (inertia J_d) joined to the beam side (I_b) by a spring k.
// Hamilton's principle with y(0,t) = r theta, y'(0,t) = theta gives the hub balance
//   omega^2 I(omega) Y'(0) + EI Y''(0) - r EI Y'''(0) = 0,
// and the drive, -omega^2 J_d phi = k (theta - phi), makes I(omega) = I_b + J_d k / (k - J_d omega^2).
// Multiplying that row by c = 1 - J_d omega^2 / k keeps the determinant free of the pole at
// omega^2 = k / J_d. With Y = A1 cosh bx + A2 sinh bx + A3 cos bx + A4 sin bx, lambda = b L,
// rho_r = r / L, iota = I / (rho A L^3), mu = M_p / (rho A L), the rows are
//   [1, -rho_r l, 1, -rho_r l]
//   [c, -c rho_r l + (iota_b c + iota_d) l^3, -c, c rho_r l + (iota_b c + iota_d) l^3]
//   [ch, sh, -co, -si]                          (no tip rotary inertia)
//   [sh + mu l ch, ch + mu l sh, si + mu l co, -co + mu l si]
#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

namespace flexarm::test {

struct ContinuousRigBeam {
  double length, massPerLength, flexuralRigidity;
  double beamSideHubInertia, tipMass = 0.0, hubRadius = 0.0;
  double driveInertia = 0.0, couplingStiffness = std::numeric_limits<double>::infinity();

  double omegaSquared(double lambda) const {
    const double beta = lambda / length;
    return flexuralRigidity * beta * beta * beta * beta / massPerLength;
  }

  double determinant(double lambda) const {
    const double rhoAL3 = massPerLength * length * length * length;
    const double iotaB = beamSideHubInertia / rhoAL3, iotaD = driveInertia / rhoAL3;
    const double mu = tipMass / (massPerLength * length), rr = hubRadius / length;
    const double c = std::isinf(couplingStiffness) ? 1.0 : 1.0 - driveInertia * omegaSquared(lambda) / couplingStiffness;
    const double l3 = lambda * lambda * lambda, hub = (iotaB * c + iotaD) * l3;
    const double ch = std::cosh(lambda), sh = std::sinh(lambda), co = std::cos(lambda), si = std::sin(lambda);
    Eigen::Matrix4d m;
    m << 1, -rr * lambda, 1, -rr * lambda,
        c, -c * rr * lambda + hub, -c, c * rr * lambda + hub,
        ch, sh, -co, -si,
        sh + mu * lambda * ch, ch + mu * lambda * sh, si + mu * lambda * co, -co + mu * lambda * si;
    return m.determinant() / (ch * ch);
  }

  // The lowest root lambda > 0, by scanning for a sign change and bisecting.
  double firstRoot() const {
    const double step = 1e-3;
    double a = 0.05, fa = determinant(a);
    for (; a < 60.0; a += step) {
      const double b = a + step, fb = determinant(b);
      if ((fa < 0) != (fb < 0)) {
        double lo = a, hi = b, flo = fa;
        for (int i = 0; i < 200 && hi - lo > 1e-15; ++i) {
          const double mid = 0.5 * (lo + hi), fm = determinant(mid);
          if ((fm < 0) == (flo < 0)) { lo = mid; flo = fm; } else { hi = mid; }
        }
        return 0.5 * (lo + hi);
      }
      fa = fb;
    }
    return std::numeric_limits<double>::quiet_NaN();
  }

  double firstFrequencyHz() const { return std::sqrt(omegaSquared(firstRoot())) / (2.0 * std::numbers::pi); }
};

}  // namespace flexarm::test
