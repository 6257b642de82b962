#include "model/two_link/finite_element_arm.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>

#include "common/error.hpp"
#include "model/beam_element.hpp"
#include "model/two_link/gauss_legendre.hpp"

namespace flexarm::model::two_link {
namespace {

constexpr int kPointsPerElement = 4;  // exact for the cubic-times-cubic mass integrand

Eigen::Matrix2d rotation(double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  Eigen::Matrix2d r;
  r << c, -s, s, c;
  return r;
}

Eigen::Vector2d perpendicular(const Eigen::Vector2d& v) { return {-v(1), v(0)}; }

// Row vector over the 2n nodal values of a link clamped at node 0: the Hermite functions of the
// element holding x (value, slope or curvature).
enum class Derivative { Value, Slope, Curvature };
Eigen::RowVectorXd nodalRow(double x, double length, int elements, Derivative d) {
  const double h = length / elements;
  const int e = std::min(elements - 1, static_cast<int>(x / h));
  const double s = x - e * h;
  const Vector4 n = d == Derivative::Value ? hermiteShape(s, h)
                    : d == Derivative::Slope ? hermiteSlope(s, h)
                                             : hermiteCurvature(s, h);
  Eigen::RowVectorXd row = Eigen::RowVectorXd::Zero(2 * elements);
  for (int a = 0; a < 4; ++a) {
    const int node = e + a / 2, dof = 2 * (node - 1) + a % 2;  // node 0 is the clamp
    if (node > 0) row(dof) = n(a);
  }
  return row;
}

}  // namespace

FiniteElementTwoLinkArm::FiniteElementTwoLinkArm(const TwoLinkParameters& parameters, int elementsPerLink)
    : parameters_(parameters), elements_(elementsPerLink) {
  parameters_.validate();
  if (elementsPerLink < 1 || elementsPerLink > 64)
    throw Error(ErrorCode::InvalidArgument, "FiniteElementTwoLinkArm: elementsPerLink = " +
                                                std::to_string(elementsPerLink) + " is out of range: allowed 1..64");
  const auto particle = [&](double x, double mass, double length) {
    const double h = length / elements_;
    const int e = std::min(elements_ - 1, static_cast<int>(x / h));
    Particle p{x, mass, {}, hermiteShape(x - e * h, h)};
    for (int a = 0; a < 4; ++a) {
      const int node = e + a / 2;  // node 0 is the clamp
      p.dof[static_cast<std::size_t>(a)] = node > 0 ? 2 * (node - 1) + a % 2 : -1;
    }
    return p;
  };
  const auto build = [&](const LinkParameters& link, double tipMass, std::vector<Particle>& particles,
                         Eigen::MatrixXd& stiffness) {
    const double h = link.length / elements_;
    stiffness = Eigen::MatrixXd::Zero(2 * elements_, 2 * elements_);
    for (int e = 0; e < elements_; ++e) {
      const QuadratureRule rule = gaussLegendre(kPointsPerElement, e * h, (e + 1) * h);
      for (std::size_t k = 0; k < rule.nodes.size(); ++k) {
        const double x = rule.nodes[k];
        particles.push_back(particle(x, rule.weights[k] * link.massPerLength(), link.length));
        const Eigen::RowVectorXd b = nodalRow(x, link.length, elements_, Derivative::Curvature);
        stiffness += rule.weights[k] * link.flexuralRigidity() * b.transpose() * b;  // 1/2 int EI w''^2
      }
    }
    if (tipMass > 0.0) particles.push_back(particle(link.length, tipMass, link.length));
  };
  // As in the coupled TwoLinkArm: link 2 is a distributed body, link 1 carries motor 2 as a lumped mass.
  build(parameters_.link1, parameters_.actuatorMass, link1_, stiffness1_);
  build(parameters_.link2, parameters_.payloadMass, link2_, stiffness2_);
  const double l1 = parameters_.link1.length, l2 = parameters_.link2.length;
  tipShape1_ = nodalRow(l1, l1, elements_, Derivative::Value);
  tipSlope1_ = nodalRow(l1, l1, elements_, Derivative::Slope);
  tipShape2_ = nodalRow(l2, l2, elements_, Derivative::Value);
  tipSlope2_ = nodalRow(l2, l2, elements_, Derivative::Slope);
  const Eigen::Index size = coordinateCount();
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> whole(stiffnessMatrix(), massMatrix(Eigen::VectorXd::Zero(size)),
                                                                       Eigen::EigenvaluesOnly);
  highestFrequency_ = std::sqrt(std::max(0.0, whole.eigenvalues().maxCoeff()));
}

FiniteElementTwoLinkArm::Terms FiniteElementTwoLinkArm::terms(const Eigen::Ref<const Eigen::VectorXd>& q,
                                                              const Eigen::Ref<const Eigen::VectorXd>& qDot) const {
  const Eigen::Index m = 2 * elements_, size = coordinateCount();
  const auto w1 = q.segment(2, m), w2 = q.segment(2 + m, m), w1Dot = qDot.segment(2, m), w2Dot = qDot.segment(2 + m, m);
  const double omega1 = qDot(0);
  // Link 1's tip is its last node: its deflection and slope are the last two nodal values.
  const Eigen::Index tipW = 2 + m - 2, tipTheta = 2 + m - 1;
  const double alpha = q(0) + q(tipTheta) + q(1);  // link 2 turns with link 1's tip slope
  const double alphaDot = omega1 + qDot(tipTheta) + qDot(1);
  const Eigen::Matrix2d r1 = rotation(q(0)), r2 = rotation(alpha);
  const double g = parameters_.gravity;
  Terms t{Eigen::MatrixXd::Zero(size, size), Eigen::VectorXd::Zero(size), Eigen::VectorXd::Zero(size)};
  // Each particle at p(q): its kinetic energy 1/2 m |J qDot|^2 gives M += m J'J and the velocity terms
  // h += m J' (dJ/dt qDot); its weight gives g += m g dp_y/dq. J has the columns `index` only.
  std::array<Eigen::Index, 8> index{};
  Eigen::Matrix<double, 2, 8> j;
  int columns = 0;
  const auto add = [&](double mass, const Eigen::Vector2d& jDotQDot) {
    for (int a = 0; a < columns; ++a) {
      for (int b = 0; b < columns; ++b) t.mass(index[a], index[b]) += mass * j.col(a).dot(j.col(b));
      t.velocity(index[a]) += mass * j.col(a).dot(jDotQDot);
      t.gravity(index[a]) += mass * g * j(1, a);
    }
  };
  const auto elastic = [&](const Particle& p, Eigen::Index offset, const Eigen::Vector2d& normal) {
    for (std::size_t a = 0; a < 4; ++a)
      if (p.dof[a] >= 0) {
        index[static_cast<std::size_t>(columns)] = offset + p.dof[a];
        j.col(columns++) = normal * p.value(static_cast<Eigen::Index>(a));
      }
  };
  const auto deflection = [](const Particle& p, const auto& nodal) {
    double w = 0.0;
    for (std::size_t a = 0; a < 4; ++a)
      if (p.dof[a] >= 0) w += p.value(static_cast<Eigen::Index>(a)) * nodal(p.dof[a]);
    return w;
  };
  for (const Particle& p : link1_) {
    const Eigen::Vector2d local(p.x, deflection(p, w1)), localDot(0.0, deflection(p, w1Dot));
    columns = 0;
    index[0] = 0;
    j.col(columns++) = r1 * perpendicular(local);
    elastic(p, 2, r1.col(1));
    // d/dt (J qDot) - J qDDot = R1 (-omega1^2 local + 2 omega1 perp(localDot)).
    add(p.mass, r1 * (-omega1 * omega1 * local + 2.0 * omega1 * perpendicular(localDot)));
  }
  const Eigen::Vector2d elbowLocal(parameters_.link1.length, q(tipW)), elbowLocalDot(0.0, qDot(tipW));
  const Eigen::Vector2d elbowProduct =
      r1 * (-omega1 * omega1 * elbowLocal + 2.0 * omega1 * perpendicular(elbowLocalDot));
  for (const Particle& p : link2_) {
    const Eigen::Vector2d local(p.x, deflection(p, w2)), localDot(0.0, deflection(p, w2Dot));
    const Eigen::Vector2d turn = r2 * perpendicular(local);
    columns = 0;
    index[static_cast<std::size_t>(columns)] = 0;
    j.col(columns++) = r1 * perpendicular(elbowLocal) + turn;
    index[static_cast<std::size_t>(columns)] = 1;
    j.col(columns++) = turn;
    index[static_cast<std::size_t>(columns)] = tipW;
    j.col(columns++) = r1.col(1);
    index[static_cast<std::size_t>(columns)] = tipTheta;
    j.col(columns++) = turn;
    elastic(p, 2 + m, r2.col(1));
    add(p.mass, elbowProduct + r2 * (-alphaDot * alphaDot * local + 2.0 * alphaDot * perpendicular(localDot)));
  }
  // Bodies that only turn, J a a' with a the gradient of their angle.
  Eigen::VectorXd a = Eigen::VectorXd::Zero(size);
  a(0) = 1.0;
  t.mass += parameters_.hub1Inertia * a * a.transpose();
  a.segment(2, m) = tipSlope1_.transpose();
  t.mass += parameters_.actuatorInertia * a * a.transpose();
  a(1) = 1.0;
  t.mass += parameters_.hub2Inertia * a * a.transpose();
  a.segment(2 + m, m) = tipSlope2_.transpose();
  t.mass += parameters_.payloadInertia * a * a.transpose();
  return t;
}

CoupledTerms FiniteElementTwoLinkArm::coupledTerms(const Eigen::Ref<const Eigen::VectorXd>& q,
                                                   const Eigen::Ref<const Eigen::VectorXd>& qDot) const {
  Terms t = terms(q, qDot);
  CoupledTerms out;
  out.mass = std::move(t.mass);
  out.velocity = std::move(t.velocity);
  out.gravity = std::move(t.gravity);
  return out;
}

Eigen::MatrixXd FiniteElementTwoLinkArm::stiffnessMatrix() const {
  const Eigen::Index size = coordinateCount(), m = 2 * elements_;
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(size, size);
  k.block(2, 2, m, m) = stiffness1_;
  k.block(2 + m, 2 + m, m, m) = stiffness2_;
  return k;
}

Eigen::MatrixXd FiniteElementTwoLinkArm::massMatrix(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  return terms(q, Eigen::VectorXd::Zero(coordinateCount())).mass;
}

void FiniteElementTwoLinkArm::derivative(const Eigen::Ref<const Eigen::VectorXd>& state, const Eigen::Vector2d& torque,
                                         Eigen::Ref<Eigen::VectorXd> stateDot) const {
  const Eigen::Index size = coordinateCount(), m = 2 * elements_;
  const auto q = state.head(size), qDot = state.tail(size);
  const Terms t = terms(q, qDot);
  Eigen::VectorXd force = -t.velocity - t.gravity;
  force.head<2>() += torque;
  force.segment(2, m) -= stiffness1_ * q.segment(2, m);
  force.segment(2 + m, m) -= stiffness2_ * q.segment(2 + m, m);
  stateDot.head(size) = qDot;
  stateDot.tail(size) = t.mass.llt().solve(force);
}

Eigen::VectorXd FiniteElementTwoLinkArm::equilibriumState(const Eigen::Vector2d& theta) const {
  const Eigen::Index size = coordinateCount(), m = 2 * elements_;
  Eigen::VectorXd state = Eigen::VectorXd::Zero(stateSize());
  state.head<2>() = theta;
  const Eigen::LDLT<Eigen::MatrixXd> k1(stiffness1_), k2(stiffness2_);
  const Eigen::VectorXd rest = Eigen::VectorXd::Zero(size);
  for (int iteration = 0; iteration < 500; ++iteration) {
    const Terms t = terms(state.head(size), rest);
    Eigen::VectorXd next(2 * m);
    next << k1.solve(-t.gravity.segment(2, m)), k2.solve(-t.gravity.segment(2 + m, m));
    const double change = (next - state.segment(2, 2 * m)).cwiseAbs().maxCoeff();
    state.segment(2, 2 * m) = next;
    if (change <= 1e-15 * (1.0 + next.cwiseAbs().maxCoeff())) return state;
  }
  throw Error(ErrorCode::NotConverged, "FiniteElementTwoLinkArm::equilibriumState: static deflection did not converge");
}

Eigen::Vector2d FiniteElementTwoLinkArm::tipDeflection(const Eigen::Ref<const Eigen::VectorXd>& state) const {
  const Eigen::Index m = 2 * elements_;
  return {tipShape1_.dot(state.segment(2, m)), tipShape2_.dot(state.segment(2 + m, m))};
}

Eigen::VectorXd FiniteElementTwoLinkArm::lockedJointFrequencies(const Eigen::Vector2d& theta) const {
  const Eigen::Index size = coordinateCount(), m = 2 * elements_;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(size);
  q.head<2>() = theta;
  const Eigen::MatrixXd mass = massMatrix(q).bottomRightCorner(2 * m, 2 * m);
  Eigen::MatrixXd stiffness = Eigen::MatrixXd::Zero(2 * m, 2 * m);
  stiffness.topLeftCorner(m, m) = stiffness1_;
  stiffness.bottomRightCorner(m, m) = stiffness2_;
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(stiffness, mass);
  if (solver.info() != Eigen::Success)
    throw Error(ErrorCode::SolverFailure, "FiniteElementTwoLinkArm: the locked-joint eigenproblem failed");
  return solver.eigenvalues().cwiseMax(0.0).cwiseSqrt();
}

void integrate(const FiniteElementTwoLinkArm& arm, Eigen::Ref<Eigen::VectorXd> state, const Eigen::Vector2d& torque,
               double duration) {
  const int substeps = std::max(1, static_cast<int>(std::ceil(duration * arm.highestFrequency() / 1.8)));
  const double h = duration / substeps;
  const Eigen::Index n = state.size();
  Eigen::VectorXd k1(n), k2(n), k3(n), k4(n);
  for (int s = 0; s < substeps; ++s) {
    arm.derivative(state, torque, k1);
    arm.derivative(state + 0.5 * h * k1, torque, k2);
    arm.derivative(state + 0.5 * h * k2, torque, k3);
    arm.derivative(state + h * k3, torque, k4);
    state += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
}

}  // namespace flexarm::model::two_link
