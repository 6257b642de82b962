#include "model/two_link/static_deflection.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "model/two_link/arm.hpp"

namespace flexarm::model::two_link {
namespace {

// Deflection of a cantilever by the unit-load method, u(x0) = -int_0^x0 M(x) (x0 - x) / EI dx, with
// the bending moment M(x) of the loads beyond x (composite Simpson): independent of eqs 1-4.
double unitLoadDeflection(double x0, double ei, const std::function<double(double)>& moment) {
  const int n = 4000;
  const double h = x0 / n;
  double sum = 0.0;
  for (int k = 0; k <= n; ++k) {
    const double x = k * h, w = (k == 0 || k == n) ? 1.0 : (k % 2 == 1 ? 4.0 : 2.0);
    sum += w * moment(x) * (x0 - x);
  }
  return -sum * h / 3.0 / ei;
}

// Both shipped parameter sets: the fitted arm (the defaults) and the aluminium strip.
const TwoLinkParameters kArms[] = {TwoLinkParameters{}, aluminiumStripArm()};

TEST(TwoLinkStaticDeflection, TipDeflectionsAreTheCantileverFormulasOfEqs4_34_35) {
  for (const TwoLinkParameters& p : kArms) {
    const double g = p.gravity, l = p.link1.length;
    const double ei1 = p.link1.flexuralRigidity(), ei2 = p.link2.flexuralRigidity();
    const double m1 = p.link1.mass(), m2 = p.link2.mass(), mt = p.payloadMass, ma = p.actuatorMass;
    // Seed eq 34 (link 2) and eq 35 (link 1), written out: the same length for both links and each
    // link's own EI (the seed takes one EI for both; the fitted arm has two).
    const double eq34 = -l * l * l * g / (2.0 * ei2) * (m2 / 4.0 + 2.0 * mt / 3.0);
    const double eq35 = -l * l * l * g / (2.0 * ei1) * (m1 / 4.0 + 2.0 * (mt + m2 + ma) / 3.0);
    const CantileverLoad one = link1Load(p), two = link2Load(p);
    EXPECT_NEAR(staticDeflection(two, l), eq34, 1e-15);
    EXPECT_NEAR(staticDeflection(one, l), eq35, 1e-15);
    // And both equal w l^4 / 8EI + P l^3 / 3EI, by the unit-load integral.
    for (const CantileverLoad& c : {one, two}) {
      const double rhoAg = c.linkMass / c.length * g, ei = c.flexuralRigidity;
      auto moment = [&](double x) { return rhoAg * (l - x) * (l - x) / 2.0 + c.tipMass * g * (l - x); };
      EXPECT_NEAR(staticDeflection(c, l) / unitLoadDeflection(l, ei, moment), 1.0, 1e-10);
      EXPECT_NEAR(staticDeflection(c, l), -(rhoAg * std::pow(l, 4) / 8.0 + c.tipMass * g * l * l * l / 3.0) / ei,
                  1e-14);
    }
  }
}

TEST(TwoLinkStaticDeflection, DeflectionAndSlopeAlongTheLinkFollowEqs46And49) {
  const TwoLinkParameters p;
  const CantileverLoad c = link1Load(p);
  const double g = p.gravity, l = c.length, rhoAg = c.linkMass / l * g;
  auto moment = [&](double x) { return rhoAg * (l - x) * (l - x) / 2.0 + c.tipMass * g * (l - x); };
  for (double x : {0.1, 0.25, 0.4}) {
    EXPECT_NEAR(staticDeflection(c, x) / unitLoadDeflection(x, c.flexuralRigidity, moment), 1.0, 1e-10) << x;
    const double d = 1e-5;
    EXPECT_NEAR(staticSlope(c, x), (staticDeflection(c, x + d) - staticDeflection(c, x - d)) / (2 * d), 1e-9);
  }
  // Eq 4: the slope at the tip.
  EXPECT_NEAR(staticSlope(c, l), -l * l * g / (2.0 * c.flexuralRigidity) * (c.linkMass / 3.0 + c.tipMass), 1e-15);
}

TEST(TwoLinkStaticDeflection, CompensationTurnsEachLinkUpByItsTipAngle) {
  for (const TwoLinkParameters& p : kArms) {
    const StaticCompensation comp = staticCompensation(p);
    EXPECT_NEAR(std::tan(comp.link1) * p.link1.length, -staticDeflection(link1Load(p), p.link1.length), 1e-15);
    EXPECT_GT(comp.link2, 0.0);
  }
  // On the aluminium arm link 1, which carries more, turns up more; on the fitted arm link 2, the
  // softer (3.06 against 14.4 GPa), does.
  const StaticCompensation strip = staticCompensation(aluminiumStripArm()), fitted = staticCompensation({});
  EXPECT_GT(strip.link1, strip.link2);
  EXPECT_LT(fitted.link1, fitted.link2);
}

TEST(TwoLinkStaticDeflection, TheCoupledArmSagsAsACantileverUnderTheLoadsItReallyCarries) {
  // Horizontal arm: link 2 sags as eq 34; link 1 carries link 2's weight and, unlike eq 35, its
  // moment about the elbow, m2 g l2/2 + m_t g l2. Four assumed modes reach these within 0.5 %.
  // The aluminium arm only (sags of 5 and 30 mm): the fitted arm's link 2 sags by 113 mm and is
  // turned by link 1's tip slope, beyond the small deflections this cantilever reference assumes.
  TwoLinkParameters p = aluminiumStripArm();
  p.modeCount = 4;
  const TwoLinkArm arm(p);
  const Observation o = arm.observe(arm.equilibriumState(Eigen::Vector2d::Zero()));
  const double g = p.gravity, l = p.link1.length, ei = p.link1.flexuralRigidity();
  EXPECT_NEAR(o.tipDeflection(1) / staticDeflection(link2Load(p), l), 1.0, 5e-3);
  const double rhoAg = p.link1.massPerLength() * g, tip = p.link1TipMass() * g;
  const double elbowMoment = g * (p.link2.mass() * l / 2.0 + p.payloadMass * l) * std::cos(o.link2AbsoluteAngle);
  auto moment = [&](double x) { return rhoAg * (l - x) * (l - x) / 2.0 + tip * (l - x) + elbowMoment; };
  EXPECT_NEAR(o.tipDeflection(0) / unitLoadDeflection(l, ei, moment), 1.0, 5e-3);
}

TEST(TwoLinkStaticDeflection, TheDecoupledArmAtRestShowsTheSeedStaticDeflection) {
  for (TwoLinkParameters p : kArms) {
    p.formulation = Formulation::Decoupled;
    const TwoLinkArm arm(p);
    const Observation o = arm.observe(arm.equilibriumState(Eigen::Vector2d::Zero()));
    EXPECT_DOUBLE_EQ(o.tipDeflection(0), staticDeflection(link1Load(p), p.link1.length));
    EXPECT_DOUBLE_EQ(o.tipDeflection(1), staticDeflection(link2Load(p), p.link2.length));
  }
}

}  // namespace
}  // namespace flexarm::model::two_link
