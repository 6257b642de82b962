#include "model/two_link/coupled_dynamics.hpp"

#include <cmath>
#include <limits>

#include "common/error.hpp"
#include "model/two_link/gauss_legendre.hpp"

namespace flexarm::model::two_link {
namespace {

constexpr int kQuadraturePoints = 24;

LinkMoments linkMoments(const LinkParameters& link, const LinkModes& modes, double tipMass) {
  LinkMoments s;
  const int n = modes.count;
  s.shapeSum = ModeVector::Zero(n);
  s.shapeMoment = ModeVector::Zero(n);
  s.shapeGram = ModeMatrix::Zero(n, n);
  auto add = [&](double x, double m) {
    const Eigen::VectorXd phi = modes.shape(x);
    s.mass += m;
    s.firstMoment += m * x;
    s.secondMoment += m * x * x;
    s.shapeSum += m * phi;
    s.shapeMoment += m * x * phi;
    s.shapeGram += m * phi * phi.transpose();
  };
  const QuadratureRule rule = gaussLegendre(kQuadraturePoints, 0.0, link.length);
  for (std::size_t k = 0; k < rule.nodes.size(); ++k) add(rule.nodes[k], rule.weights[k] * link.massPerLength());
  if (tipMass > 0.0) add(link.length, tipMass);
  return s;
}

// Solves M a = b for the symmetric positive definite M (its upper triangle is read) by a Cholesky
// factorisation written out for a size known at compile time: a third of the instructions of
// Eigen's LLT at these sizes (8 x 8 for three modes). A matrix that is not positive definite gives
// NaN, which the integrators report.
template <int K>
Eigen::Matrix<double, K, 1> choleskySolve(const Eigen::Matrix<double, K, K>& m, const Eigen::Matrix<double, K, 1>& b) {
  double l[K][K];
  double inverseDiagonal[K];
#pragma GCC unroll 16
  for (int j = 0; j < K; ++j) {
    double d = m(j, j);
#pragma GCC unroll 16
    for (int k = 0; k < j; ++k) d -= l[j][k] * l[j][k];
    const double root = d > 0.0 ? std::sqrt(d) : std::numeric_limits<double>::quiet_NaN();
    inverseDiagonal[j] = 1.0 / root;
#pragma GCC unroll 16
    for (int i = j + 1; i < K; ++i) {
      double v = m(j, i);
  #pragma GCC unroll 16
    for (int k = 0; k < j; ++k) v -= l[i][k] * l[j][k];
      l[i][j] = v * inverseDiagonal[j];
    }
  }
  double y[K];
#pragma GCC unroll 16
  for (int i = 0; i < K; ++i) {
    double v = b(i);
#pragma GCC unroll 16
    for (int k = 0; k < i; ++k) v -= l[i][k] * y[k];
    y[i] = v * inverseDiagonal[i];
  }
  Eigen::Matrix<double, K, 1> x;
#pragma GCC unroll 16
  for (int i = K - 1; i >= 0; --i) {
    double v = y[i];
#pragma GCC unroll 16
    for (int k = i + 1; k < K; ++k) v -= l[k][i] * x(k);
    x(i) = v * inverseDiagonal[i];
  }
  return x;
}

}  // namespace

CoupledDynamics::CoupledDynamics(const TwoLinkParameters& p, const LinkModes& link1, const LinkModes& link2)
    : modeCount_(p.modeCount), link1Length_(p.link1.length), gravity_(p.gravity) {
  if (p.modeCount < 1 || p.modeCount > kMaxModes || link1.count != p.modeCount || link2.count != p.modeCount)
    throw Error(ErrorCode::InvalidArgument, "CoupledDynamics: the mode count must be 1..4 and the same on both links");
  link1_ = linkMoments(p.link1, link1, p.actuatorMass);
  link2_ = linkMoments(p.link2, link2, p.payloadMass);
  tipShape1_ = link1.shape(p.link1.length);
  tipSlope1_ = link1.slope(p.link1.length);
  // Bodies that only turn: J a a^T with a the gradient of their angle (linear in q: no h term).
  const int n = modeCount_, size = 2 + 2 * n;
  turningBodies_ = CoordinateMatrix::Zero(size, size);
  CoordinateVector angle = CoordinateVector::Zero(size);
  angle(0) = 1.0;
  turningBodies_ += p.hub1Inertia * angle * angle.transpose();
  angle.segment(2, n) = tipSlope1_;
  turningBodies_ += p.actuatorInertia * angle * angle.transpose();
  angle(1) = 1.0;
  turningBodies_ += p.hub2Inertia * angle * angle.transpose();
  angle.segment(2 + n, n) = link2.slope(p.link2.length);
  turningBodies_ += p.payloadInertia * angle * angle.transpose();
  // Seed eq 39 times m_ij: m q'' + c_j q' + k q.
  stiffness_ = CoordinateVector::Zero(size);
  damping_ = CoordinateVector::Zero(size);
  stiffness_.segment(2, n) = link1.modalStiffness;
  stiffness_.segment(2 + n, n) = link2.modalStiffness;
  damping_.segment(2, n).setConstant(p.link1.dampingCoefficient);
  damping_.segment(2 + n, n).setConstant(p.link2.dampingCoefficient);
}

// A point of link 1 at x is at R1 r, r = (x, phi.d1); of link 2 at R1 re + R2 s, re = (l1, u1),
// s = (x, phi.d2), R2 = R(alpha), alpha = theta1 + beta. Its Jacobian columns are, with
// a = R2 S s, b = R1 S re, c = R1 e_y, e = R2 e_y (S the quarter turn):
//   theta1: b + a,  theta2: a,  d1: c T1^T + a S1^T,  d2: e phi^T        (T1, S1: link 1's tip shape, slope)
// and the dot products among a, b, c, e depend only on beta, x, phi.d2 and re, never on theta1.
template <int N>
void CoupledDynamics::evaluateFixed(const double* qData, const double* qDotData, Fixed<N>& out) const {
  constexpr int kSize = 2 + 2 * N;
  using ModeVec = Eigen::Matrix<double, N, 1>;
  using ModeMat = Eigen::Matrix<double, N, N>;
  const Eigen::Map<const Eigen::Matrix<double, kSize, 1>> q(qData), qDot(qDotData);
  const auto d1 = q.template segment<N>(2), d2 = q.template segment<N>(2 + N);
  const auto d1Dot = qDot.template segment<N>(2), d2Dot = qDot.template segment<N>(2 + N);
  const Eigen::Map<const ModeVec> t1(tipShape1_.data()), sl1(tipSlope1_.data());
  const Eigen::Map<const ModeVec> shapeSum1(link1_.shapeSum.data()), shapeMoment1(link1_.shapeMoment.data());
  const Eigen::Map<const ModeVec> shapeSum2(link2_.shapeSum.data()), shapeMoment2(link2_.shapeMoment.data());
  const Eigen::Map<const ModeMat> gram1(link1_.shapeGram.data()), gram2(link2_.shapeGram.data());
  const LinkMoments& one = link1_;
  const LinkMoments& two = link2_;
  const double g = gravity_, l1 = link1Length_;
  const double w1 = qDot(0);
  const double u1 = t1.dot(d1), u1Dot = t1.dot(d1Dot);
  const double beta = sl1.dot(d1) + q(1);  // seed section 3.2.2
  const double alphaDot = w1 + sl1.dot(d1Dot) + qDot(1);
  const double c1 = std::cos(q(0)), s1 = std::sin(q(0));
  const double cb = std::cos(beta), sb = std::sin(beta);
  const double ca = c1 * cb - s1 * sb, sa = s1 * cb + c1 * sb;  // alpha = theta1 + beta

  const ModeVec gram1d = gram1 * d1, gram2d = gram2 * d2;
  const double y1 = shapeSum1.dot(d1);  // sum m phi.d1 over link 1
  const double y2 = shapeSum2.dot(d2), y2Dot = shapeSum2.dot(d2Dot);
  const double yy2 = d2.dot(gram2d);    // sum m (phi.d2)^2 over link 2

  auto& m = out.mass;
  m = Eigen::Map<const Eigen::Matrix<double, kSize, kSize>>(turningBodies_.data());
  auto& h = out.velocity;
  h.setZero();
  auto& gr = out.gravity;
  gr.setZero();

  // Link 1: |S r|^2 = x^2 + (phi.d1)^2, (S r).e_y = x; h from p'' = R1 (-w1^2 r + 2 w1 S r').
  m(0, 0) += one.secondMoment + d1.dot(gram1d);
  m.template block<1, N>(0, 2) += shapeMoment1.transpose();
  m.template block<N, N>(2, 2) += gram1;
  h(0) += 2.0 * w1 * d1Dot.dot(gram1d);
  h.template segment<N>(2) -= (w1 * w1) * gram1d;
  gr(0) += g * (one.firstMoment * c1 - y1 * s1);
  gr.template segment<N>(2) += (g * c1) * shapeSum1;
  out.gravityEnergy = g * (one.firstMoment * s1 + c1 * y1);

  // Link 2, summed over its points: a.a, a.b, b.b, a.c with rho = R(-beta) re (re in link 2's frame).
  const double rhoX = cb * l1 + sb * u1, rhoY = -sb * l1 + cb * u1;
  const double aa = two.secondMoment + yy2;
  const double ab = rhoX * two.firstMoment + rhoY * y2;
  const double bb = two.mass * (l1 * l1 + u1 * u1);
  const double ac = cb * two.firstMoment - sb * y2;
  const double bc = two.mass * l1;
  const double be = u1 * sb + l1 * cb;  // b.e of every point
  m(0, 0) += bb + 2.0 * ab + aa;
  m(0, 1) += ab + aa;
  m(1, 1) += aa;
  m.template block<1, N>(0, 2) += ((bc + ac) * t1 + (ab + aa) * sl1).transpose();
  m.template block<1, N>(1, 2) += (ac * t1 + aa * sl1).transpose();
  m.template block<N, N>(2, 2) += two.mass * t1 * t1.transpose() + ac * (t1 * sl1.transpose() + sl1 * t1.transpose()) +
                                  aa * sl1 * sl1.transpose();
  m.template block<1, N>(0, 2 + N) += (be * shapeSum2 + shapeMoment2).transpose();
  m.template block<1, N>(1, 2 + N) += shapeMoment2.transpose();
  m.template block<N, N>(2, 2 + N) += cb * t1 * shapeSum2.transpose() + sl1 * shapeMoment2.transpose();
  m.template block<N, N>(2 + N, 2 + N) += gram2;

  // p'' = R1 w + R2 z with w = -w1^2 re + 2 w1 S re' (link 1's frame, the same for every point)
  // and z = -alpha'^2 s + 2 alpha' S s' (link 2's frame).
  const double wx = -w1 * w1 * l1 - 2.0 * w1 * u1Dot, wy = -w1 * w1 * u1;
  const double w2x = cb * wx + sb * wy, w2y = -sb * wx + cb * wy;  // w in link 2's frame
  const double zx = -alphaDot * alphaDot * two.firstMoment - 2.0 * alphaDot * y2Dot;  // sum m z
  const double zy = -alphaDot * alphaDot * y2;
  const double zInLink1X = cb * zx - sb * zy, zInLink1Y = sb * zx + cb * zy;  // R(beta) sum m z
  const double av = -y2 * w2x + two.firstMoment * w2y + 2.0 * alphaDot * d2Dot.dot(gram2d);
  const double bv = two.mass * (-u1 * wx + l1 * wy) + (-u1 * zInLink1X + l1 * zInLink1Y);
  const double cv = two.mass * wy + zInLink1Y;
  h(0) += bv + av;
  h(1) += av;
  h.template segment<N>(2) += cv * t1 + av * sl1;
  h.template segment<N>(2 + N) += w2y * shapeSum2 - (alphaDot * alphaDot) * gram2d;

  // Gravity: the y components a_y = cos(alpha) x - sin(alpha) phi.d2, b_y = cos(theta1) l1 - sin(theta1) u1.
  const double ay = ca * two.firstMoment - sa * y2;
  const double by = c1 * l1 - s1 * u1;
  gr(0) += g * (two.mass * by + ay);
  gr(1) += g * ay;
  gr.template segment<N>(2) += g * (two.mass * c1 * t1 + ay * sl1);
  gr.template segment<N>(2 + N) += (g * ca) * shapeSum2;
  out.gravityEnergy += g * (two.mass * (s1 * l1 + c1 * u1) + sa * two.firstMoment + ca * y2);

  for (int j = 0; j < kSize; ++j)
    for (int i = j + 1; i < kSize; ++i) m(i, j) = m(j, i);
}

template <int N>
void CoupledDynamics::derivativeFixed(const double* stateData, const Eigen::Vector2d& torque, double* stateDotData) const {
  constexpr int kSize = 2 + 2 * N;
  const Eigen::Map<const Eigen::Matrix<double, 2 * kSize, 1>> state(stateData);
  Eigen::Map<Eigen::Matrix<double, 2 * kSize, 1>> stateDot(stateDotData);
  Fixed<N> t;
  evaluateFixed<N>(stateData, stateData + kSize, t);
  const Eigen::Map<const Eigen::Matrix<double, kSize, 1>> k(stiffness_.data()), c(damping_.data());
  const auto q = state.template head<kSize>(), qDot = state.template tail<kSize>();
  Eigen::Matrix<double, kSize, 1> force = -t.velocity - t.gravity - k.cwiseProduct(q) - c.cwiseProduct(qDot);
  force.template head<2>() += torque;
  stateDot.template head<kSize>() = qDot;
  stateDot.template tail<kSize>() = choleskySolve<kSize>(t.mass, force);
}

void CoupledDynamics::evaluate(const Eigen::Ref<const Eigen::VectorXd>& q,
                               const Eigen::Ref<const Eigen::VectorXd>& qDot, CoupledEvaluation& out) const {
  const int size = 2 + 2 * modeCount_;
  if (q.size() != size || qDot.size() != size)
    throw Error(ErrorCode::InvalidArgument, "CoupledDynamics::evaluate: coordinates have the wrong size");
  auto run = [&](auto fixed) {
    evaluateFixed(q.data(), qDot.data(), fixed);
    out.mass = fixed.mass;
    out.velocity = fixed.velocity;
    out.gravity = fixed.gravity;
    out.gravityEnergy = fixed.gravityEnergy;
  };
  switch (modeCount_) {
    case 1: run(Fixed<1>{}); break;
    case 2: run(Fixed<2>{}); break;
    case 3: run(Fixed<3>{}); break;
    default: run(Fixed<4>{}); break;
  }
}

void CoupledDynamics::derivative(const Eigen::Ref<const Eigen::VectorXd>& state, const Eigen::Vector2d& torque,
                                 Eigen::Ref<Eigen::VectorXd> stateDot) const {
  const int size = 4 + 4 * modeCount_;
  if (state.size() != size || stateDot.size() != size)
    throw Error(ErrorCode::InvalidArgument, "CoupledDynamics::derivative: state has the wrong size");
  switch (modeCount_) {
    case 1: derivativeFixed<1>(state.data(), torque, stateDot.data()); break;
    case 2: derivativeFixed<2>(state.data(), torque, stateDot.data()); break;
    case 3: derivativeFixed<3>(state.data(), torque, stateDot.data()); break;
    default: derivativeFixed<4>(state.data(), torque, stateDot.data()); break;
  }
}

void CoupledDynamics::energies(const Eigen::Ref<const Eigen::VectorXd>& state, double& kinetic,
                               double& gravity) const {
  const int size = 2 + 2 * modeCount_;
  if (state.size() != 2 * size)
    throw Error(ErrorCode::InvalidArgument, "CoupledDynamics::energies: state has the wrong size");
  auto run = [&](auto fixed) {
    evaluateFixed(state.data(), state.data() + size, fixed);
    const auto rates = state.tail(size);
    kinetic = 0.5 * rates.dot(fixed.mass * rates);
    gravity = fixed.gravityEnergy;
  };
  switch (modeCount_) {
    case 1: run(Fixed<1>{}); break;
    case 2: run(Fixed<2>{}); break;
    case 3: run(Fixed<3>{}); break;
    default: run(Fixed<4>{}); break;
  }
}

}  // namespace flexarm::model::two_link
