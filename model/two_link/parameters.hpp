#pragma once
// Parameters of the two-flexible-link arm of seed 002 (Morris & Madani 1995), moving in the
// vertical plane under gravity. The seed gives no table of values. The defaults are the seed's arm
// as far as its open-loop poles (section 4.2.1) determine it: the aluminium-strip arm below with
// each link's stiffness and damping fitted to those poles (seed_pole_fit.hpp, docs/two_link.md).
#include <string>

namespace flexarm::model::two_link {

// A rigid body fixed to a link's tip section, moving with the tip's deflection w(l) and slope w'(l):
// a point of it at distance s along the tip's tangent moves across the link by w(l) + s w'(l), so its
// kinetic energy is 1/2 (M wDot^2 + 2 S wDot wDot' + J wDot'^2) at the tip.
struct TipBody {
  double mass = 0.0;         // kg, M
  double firstMoment = 0.0;  // kg m, S = int s dm: M times the body's mass centre beyond the tip
  double inertia = 0.0;      // kg m^2, J = int s^2 dm plus the bodies that only turn, about the tip
  bool operator==(const TipBody&) const = default;
};

// Which equations of motion the arm integrates.
enum class Formulation {
  Decoupled,  // seed 002 eqs 33 and 52-59: rigid Lagrange-Euler motion, each link's modes driven by it
  Coupled,    // one Lagrangian over joint angles and modal coordinates (De Luca & Siciliano 1991)
};

// What each link's assumed modes see at its tip (link_modes.hpp): the body it carries, with the joint
// beyond it held.
enum class TipLoad {
  PointMass,  // seed eq 42: link 1 carries motor 2, link 2 and the payload as one point mass at its tip
  RigidBody,  // the same bodies as one rigid body: their mass, first moment and rotary inertia about the
              // tip (link 2 turns with link 1's tip slope), the refinement of docs/two_link.md
};

// One uniform aluminium strip that bends in the vertical plane across its thickness.
struct LinkParameters {
  double length = 0.5;          // m, l
  double width = 40e-3;         // m, horizontal extent (stiff direction)
  double thickness = 4e-3;      // m, vertical extent (bending plane)
  double youngsModulus = 70e9;  // N/m^2, E
  double density = 2700.0;      // kg/m^3
  double shearModulus = 26e9;   // N/m^2, G (seed eq 25), used by the shear correction only
  double dampingCoefficient = 0.5;  // kg/s, c_j of seed eq 39, the same on every mode of the link

  double area() const { return width * thickness; }                                     // m^2, A
  double secondMomentOfArea() const { return width * thickness * thickness * thickness / 12.0; }  // m^4
  double massPerLength() const { return density * area(); }                              // kg/m, rho A
  double mass() const { return massPerLength() * length; }                               // kg
  double flexuralRigidity() const { return youngsModulus * secondMomentOfArea(); }       // N m^2, EI
  bool operator==(const LinkParameters&) const = default;
};

// The fitted values (fitSeedPoles from aluminiumStripArm(), seed_pole_fit.hpp), 5 digits: the poles
// fix EI_j and c_j, carried here on the strip's section as an effective Young's modulus.
inline constexpr double kSeedLink1YoungsModulus = 38.663e9, kSeedLink2YoungsModulus = 3.0592e9;  // N/m^2
inline constexpr double kSeedLink1Damping = 4.6530, kSeedLink2Damping = 0.76466;                 // kg/s

struct TwoLinkParameters {
  LinkParameters link1{.youngsModulus = kSeedLink1YoungsModulus, .dampingCoefficient = kSeedLink1Damping};
  LinkParameters link2{.youngsModulus = kSeedLink2YoungsModulus, .dampingCoefficient = kSeedLink2Damping};
  double hub1Inertia = 0.02;       // kg m^2, motor 1 rotor and gearbox seen at joint 1
  double actuatorMass = 0.4;       // kg, m_m: motor 2 housing at the tip of link 1 (seed eq 35)
  double actuatorInertia = 2.5e-4; // kg m^2, motor 2 housing about its axis (turns with link 1's tip)
  double hub2Inertia = 5e-3;       // kg m^2, motor 2 rotor and gearbox seen at joint 2 (turns with link 2)
  double payloadMass = 0.1;        // kg, m_t at the tip of link 2
  double payloadInertia = 0.0;     // kg m^2 about the tip; the seed ignores it
  double gravity = 9.81;           // m/s^2, along -y
  int modeCount = 3;               // assumed modes per link, 1..4 (seed section 3: three)
  Formulation formulation = Formulation::Coupled;
  bool shearCorrection = false;    // seed eqs 23-30 on the modal frequencies
  TipLoad tipLoad = TipLoad::RigidBody;  // the tip condition of the assumed modes

  // Throws flexarm::Error(InvalidArgument) naming the first offending field and its allowed range.
  void validate() const;
  bool operator==(const TwoLinkParameters&) const = default;

  // What link 1 carries at its tip (seed eq 42: m_a + rho l + m_t).
  double link1TipMass() const { return actuatorMass + link2.mass() + payloadMass; }
  double link2TipMass() const { return payloadMass; }
  // The bodies at each link's tip as its modes see them (tipLoad): for link 1, with joint 2 held and link
  // 2 straight along link 1's tip (theta2 = 0), motor 2, link 2 and the payload with S = m2 l2 / 2 + m_t l2
  // and J = J_a + J_h2 + J_t + m2 l2^2 / 3 + m_t l2^2; for link 2 the payload (J = J_t).
  TipBody link1TipBody() const;
  TipBody link2TipBody() const;
};

// The arm of the first two-link work (docs/two_link.md, "the aluminium-strip arm"): the same
// geometry, masses and hubs with the strip's own E = 70 GPa and c_j = 0.5 kg/s on both links; first
// modes 3.44 Hz and 7.74 Hz. Shipped as tools/scenarios/two_link_aluminium_arm.ssv.
TwoLinkParameters aluminiumStripArm();

const char* toString(Formulation formulation);
// Parses "decoupled" or "coupled"; throws naming the allowed values otherwise.
Formulation formulationFromString(const std::string& name);

}  // namespace flexarm::model::two_link
