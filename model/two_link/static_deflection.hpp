#pragma once
// Static deflection of a horizontal cantilever link under its own weight and a tip load, small
// deflections, upward positive (seed 002 eqs 1-4; eq 34 for link 2, eq 35 for link 1, eqs 46 and 49
// along the link), and the compensation of seed eq 51.
#include "model/two_link/parameters.hpp"

namespace flexarm::model::two_link {

struct CantileverLoad {
  double length;            // m, l
  double linkMass;          // kg, m = rho A l
  double tipMass;           // kg, m_t
  double flexuralRigidity;  // N m^2, EI
  double gravity;           // m/s^2, g
};

// u(x) of seed eq 3 (eqs 46 and 49 are this with the tip load of each link).
double staticDeflection(const CantileverLoad& load, double x);
// du/dx of seed eq 3.
double staticSlope(const CantileverLoad& load, double x);

// The loads of each link of the arm as the seed takes them: link 2 carries the payload (eq 34);
// link 1 carries link 2, actuator 2 and the payload as a point mass at its tip (eqs 35, 42).
CantileverLoad link1Load(const TwoLinkParameters& p);
CantileverLoad link2Load(const TwoLinkParameters& p);

// Seed eq 51: the angle by which each link is turned up so that its statically deflected tip lies
// on the line of its rigid counterpart, -atan(u(l) / l) (the seed's eq 51 is their sum for the arm).
struct StaticCompensation {
  double link1 = 0.0;  // rad
  double link2 = 0.0;  // rad
};
StaticCompensation staticCompensation(const TwoLinkParameters& p);

}  // namespace flexarm::model::two_link
