#include "model/two_link/arm.hpp"

#include <cmath>

#include "common/error.hpp"
#include "model/two_link/rigid_dynamics.hpp"
#include "model/two_link/static_deflection.hpp"

namespace flexarm::model::two_link {
namespace {

Eigen::Matrix2d rotation(double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  Eigen::Matrix2d r;
  r << c, -s, s, c;
  return r;
}

}  // namespace

TwoLinkArm::TwoLinkArm(const TwoLinkParameters& parameters) : parameters_(parameters) {
  parameters_.validate();
  const int n = parameters_.modeCount;
  const auto& p = parameters_;
  modes1_ = computeLinkModes(p.link1, p.link1TipBody(), n, p.shearCorrection);  // seed eq 42, refined
  modes2_ = computeLinkModes(p.link2, p.link2TipBody(), n, p.shearCorrection);
  // In the coupled formulation link 2 is a distributed body, not a tip mass: link 1 carries only
  // actuator 2 as a lumped mass. The tip-mass modes remain a good basis (De Luca & Siciliano 1991).
  coupled_ = CoupledDynamics(p, modes1_, modes2_);
  tipShape1_ = modes1_.shape(p.link1.length);
  tipSlope1_ = modes1_.slope(p.link1.length);
  tipShape2_ = modes2_.shape(p.link2.length);
  tipSlope2_ = modes2_.slope(p.link2.length);
}

CoupledTerms TwoLinkArm::coupledTerms(const Eigen::Ref<const Eigen::VectorXd>& q,
                                      const Eigen::Ref<const Eigen::VectorXd>& qDot) const {
  const Eigen::Index size = coordinateCount();
  if (q.size() != size || qDot.size() != size)
    throw Error(ErrorCode::InvalidArgument, "TwoLinkArm::coupledTerms: coordinates have the wrong size");
  CoupledEvaluation e;
  coupled_.evaluate(q, qDot, e);
  return {e.mass, e.velocity, e.gravity, e.gravityEnergy};
}

Eigen::VectorXd TwoLinkArm::elasticForce(const Eigen::Ref<const Eigen::VectorXd>& q,
                                         const Eigen::Ref<const Eigen::VectorXd>& qDot) const {
  const Eigen::Index n = modeCount();
  Eigen::VectorXd f = Eigen::VectorXd::Zero(coordinateCount());
  // Seed eq 39 times m_ij: m q'' + c_j q' + k q.
  f.segment(2, n) = modes1_.modalStiffness.cwiseProduct(q.segment(2, n)) +
                    parameters_.link1.dampingCoefficient * qDot.segment(2, n);
  f.segment(2 + n, n) = modes2_.modalStiffness.cwiseProduct(q.segment(2 + n, n)) +
                        parameters_.link2.dampingCoefficient * qDot.segment(2 + n, n);
  return f;
}

void TwoLinkArm::coupledDerivative(const Eigen::Ref<const Eigen::VectorXd>& state, const Eigen::Vector2d& torque,
                                   Eigen::Ref<Eigen::VectorXd> stateDot) const {
  coupled_.derivative(state, torque, stateDot);
}

void TwoLinkArm::decoupledDerivative(const Eigen::Ref<const Eigen::VectorXd>& state, const Eigen::Vector2d& torque,
                                     Eigen::Ref<Eigen::VectorXd> stateDot) const {
  const Eigen::Index n = modeCount(), size = coordinateCount();
  const auto q = state.head(size), qDot = state.tail(size);
  // Rigid motion by seed eq 33, unaffected by the elastic motion (seed section 3).
  const Eigen::Vector2d thetaDDot = rigidAcceleration(parameters_, q.head<2>(), qDot.head<2>(), torque);
  // Each link's modes, seed eq 52: q'' + (c_j/m_ij) q' + omega_ij^2 q = b_ij tau_j, with the torque
  // taken as the one that turns the link's base, b_ij tau_j = -(sigma_ij / m_ij) alpha_j'' (the
  // seed's b = -phi(l)/k of eq 44 is not dimensionally a gain on a torque). Link 2's base turns with
  // theta1'' + theta2'' and, carried by link 1's tip (seed eq 50 drives it by tau1 + tau2), moves
  // across link 2 with the rigid elbow's acceleration l1 theta1'' cos theta2 + l1 theta1'^2 sin theta2,
  // which drives its modes through P_i2 = int rho A phi + M phi(l) (link_modes.hpp).
  const Eigen::Vector2d baseAcceleration(thetaDDot(0), thetaDDot(0) + thetaDDot(1));
  const double l1 = parameters_.link1.length, w1 = qDot(0);
  const double elbowAcross = l1 * (thetaDDot(0) * std::cos(q(1)) + w1 * w1 * std::sin(q(1)));
  const Eigen::VectorXd elastic = elasticForce(q, qDot);
  stateDot.head(size) = qDot;
  stateDot.segment(size, 2) = thetaDDot;
  // Joint 2 turns the body beyond link 1's tip relative to it (rho_i1 theta2'', link_modes.hpp).
  stateDot.segment(size + 2, n) = (-modes1_.rotationCoupling * baseAcceleration(0) -
                                   modes1_.tipRotationCoupling * thetaDDot(1) - elastic.segment(2, n))
                                      .cwiseQuotient(modes1_.modalMass);
  stateDot.segment(size + 2 + n, n) = (-modes2_.rotationCoupling * baseAcceleration(1) -
                                       modes2_.translationCoupling * elbowAcross - elastic.segment(2 + n, n))
                                          .cwiseQuotient(modes2_.modalMass);
}

void TwoLinkArm::derivative(const Eigen::Ref<const Eigen::VectorXd>& state, const Eigen::Vector2d& torque,
                            Eigen::Ref<Eigen::VectorXd> stateDot) const {
  if (state.size() != stateSize() || stateDot.size() != stateSize())
    throw Error(ErrorCode::InvalidArgument, "TwoLinkArm::derivative: state has the wrong size");
  if (parameters_.formulation == Formulation::Coupled) coupledDerivative(state, torque, stateDot);
  else decoupledDerivative(state, torque, stateDot);
}

Observation TwoLinkArm::observe(const Eigen::Ref<const Eigen::VectorXd>& state, bool withEnergies) const {
  if (state.size() != stateSize()) throw Error(ErrorCode::InvalidArgument, "TwoLinkArm::observe: wrong state size");
  const Eigen::Index n = modeCount(), size = coordinateCount();
  const auto q = state.head(size), qDot = state.tail(size);
  const auto d1 = q.segment(2, n), d2 = q.segment(2 + n, n);
  Observation o;
  o.tipDeflection << tipShape1_.dot(d1), tipShape2_.dot(d2);
  o.tipSlope << tipSlope1_.dot(d1), tipSlope2_.dot(d2);
  const double e1 = 0.5 * (modes1_.modalStiffness.cwiseProduct(d1).dot(d1));
  const double e2 = 0.5 * (modes2_.modalStiffness.cwiseProduct(d2).dot(d2));
  o.elasticEnergy = e1 + e2;
  if (parameters_.formulation == Formulation::Coupled) {
    if (withEnergies) coupled_.energies(state, o.kineticEnergy, o.gravityEnergy);
  } else {
    // Seed eqs 45 and 48: the static deflection added to the dynamic one, for the gravity normal
    // to each link at its present angle.
    const CantileverLoad one = link1Load(parameters_), two = link2Load(parameters_);
    const double c1 = std::cos(q(0)), c2 = std::cos(q(0) + q(1));
    o.tipDeflection += Eigen::Vector2d(c1 * staticDeflection(one, one.length), c2 * staticDeflection(two, two.length));
    o.tipSlope += Eigen::Vector2d(c1 * staticSlope(one, one.length), c2 * staticSlope(two, two.length));
    const RigidTerms rigid = rigidTerms(parameters_, q.head<2>(), qDot.head<2>());
    const Eigen::Vector2d w = qDot.head<2>();
    o.kineticEnergy = 0.5 * w.dot(rigid.inertia * w) +
                      0.5 * modes1_.modalMass.cwiseProduct(qDot.segment(2, n)).dot(qDot.segment(2, n)) +
                      0.5 * modes2_.modalMass.cwiseProduct(qDot.segment(2 + n, n)).dot(qDot.segment(2 + n, n));
    const RigidInertia r = rigidInertia(parameters_);
    o.gravityEnergy = parameters_.gravity * (r.gravity1 * std::sin(q(0)) + r.gravity2 * std::sin(q(0) + q(1)));
  }
  o.elbow = rotation(q(0)) * Eigen::Vector2d(parameters_.link1.length, o.tipDeflection(0));
  o.link2AbsoluteAngle = q(0) + o.tipSlope(0) + q(1);  // seed section 3.2.2
  o.endEffector = o.elbow + rotation(o.link2AbsoluteAngle) * Eigen::Vector2d(parameters_.link2.length, o.tipDeflection(1));
  return o;
}

double TwoLinkArm::totalEnergy(const Eigen::Ref<const Eigen::VectorXd>& state) const {
  const Observation o = observe(state);
  return o.kineticEnergy + o.gravityEnergy + o.elasticEnergy;
}

Eigen::VectorXd TwoLinkArm::equilibriumState(const Eigen::Vector2d& theta) const {
  Eigen::VectorXd state = Eigen::VectorXd::Zero(stateSize());
  state.head<2>() = theta;
  if (parameters_.formulation == Formulation::Decoupled) return state;
  const Eigen::Index n = modeCount(), size = coordinateCount();
  Eigen::VectorXd stiffness(2 * n);
  stiffness << modes1_.modalStiffness, modes2_.modalStiffness;
  const Eigen::VectorXd rest = Eigen::VectorXd::Zero(size);
  // K q = -g_q(q): a contraction, gravity's dependence on q being weak beside K.
  for (int iteration = 0; iteration < 200; ++iteration) {
    const CoupledTerms t = coupledTerms(state.head(size), rest);
    const Eigen::VectorXd next = -t.gravity.tail(2 * n).cwiseQuotient(stiffness);
    const double change = (next - state.segment(2, 2 * n)).cwiseAbs().maxCoeff();
    state.segment(2, 2 * n) = next;
    if (change <= 1e-15 * (1.0 + next.cwiseAbs().maxCoeff())) return state;
  }
  throw Error(ErrorCode::NotConverged, "TwoLinkArm::equilibriumState: static deflection did not converge");
}

Eigen::Vector2d TwoLinkArm::holdingTorque(const Eigen::Vector2d& theta) const {
  if (parameters_.formulation == Formulation::Decoupled)
    return rigidTerms(parameters_, theta, Eigen::Vector2d::Zero()).gravity;
  const Eigen::VectorXd state = equilibriumState(theta);
  const Eigen::Index size = coordinateCount();
  return coupledTerms(state.head(size), Eigen::VectorXd::Zero(size)).gravity.head<2>();
}

}  // namespace flexarm::model::two_link
