#include "model/two_link/static_deflection.hpp"

#include <cmath>

namespace flexarm::model::two_link {

// Seed eqs 1 and 3 hold with m the mass per unit length (eq 1 is then the textbook uniform-load
// cantilever); eqs 3, 46 and 49 as printed mix it with the total mass rho l and so carry one factor
// l too many in every term. Written here with rho = m / l, they give the tip values of eqs 4, 34, 35.
double staticDeflection(const CantileverLoad& c, double x) {
  const double l = c.length, m = c.linkMass, mt = c.tipMass, rho = m / l;
  return -c.gravity / (2.0 * c.flexuralRigidity) *
         ((m + 2.0 * mt) * l * x * x / 2.0 - (m + mt) * x * x * x / 3.0 + rho * x * x * x * x / 12.0);
}

double staticSlope(const CantileverLoad& c, double x) {
  const double l = c.length, m = c.linkMass, mt = c.tipMass, rho = m / l;
  return -c.gravity / (2.0 * c.flexuralRigidity) * ((m + 2.0 * mt) * l * x - (m + mt) * x * x + rho * x * x * x / 3.0);
}

CantileverLoad link1Load(const TwoLinkParameters& p) {
  return {p.link1.length, p.link1.mass(), p.link1TipMass(), p.link1.flexuralRigidity(), p.gravity};
}

CantileverLoad link2Load(const TwoLinkParameters& p) {
  return {p.link2.length, p.link2.mass(), p.link2TipMass(), p.link2.flexuralRigidity(), p.gravity};
}

StaticCompensation staticCompensation(const TwoLinkParameters& p) {
  const CantileverLoad one = link1Load(p), two = link2Load(p);
  return {-std::atan(staticDeflection(one, one.length) / one.length),
          -std::atan(staticDeflection(two, two.length) / two.length)};
}

}  // namespace flexarm::model::two_link
