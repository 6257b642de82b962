#include "model/two_link/exponential_stepper.hpp"

#include <cmath>
#include <numbers>
#include <sstream>
#include <vector>

#include "common/error.hpp"
#include "common/range_checks.hpp"
#include "model/two_link/coupled_dynamics.hpp"
#include "model/two_link/phi_functions.hpp"

namespace flexarm::model::two_link {

ExponentialOptions ExponentialOptions::fromTolerance(double relativeTolerance, long maxSubsteps) {
  ExponentialOptions o;
  o.maxInternalStep = 1e-3 * std::sqrt(relativeTolerance / 1e-8);
  o.maxSubsteps = maxSubsteps;
  return o;
}

void ExponentialOptions::validate() const {
  auto fail = [](const std::string& what) { throw Error(ErrorCode::InvalidArgument, what); };
  if (!(maxInternalStep > 0.0) || !std::isfinite(maxInternalStep))
    fail("ExponentialOptions.maxInternalStep = " + std::to_string(maxInternalStep) + " s: allowed 0 < maxInternalStep < inf");
  if (!(poseGrid > 0.0 && poseGrid <= 1.0))
    fail("ExponentialOptions.poseGrid = " + std::to_string(poseGrid) + " rad: allowed 0 < poseGrid <= 1");
  if (maxSubsteps < 1 || maxSubsteps > 100000000)
    fail("ExponentialOptions.maxSubsteps = " + std::to_string(maxSubsteps) + ": allowed 1 <= maxSubsteps <= 1e8");
}

// One size-independent face of the method, so that the stepper can hold the one of its state size.
class TwoLinkExponentialStepper::Core {
 public:
  virtual ~Core() = default;
  // Advances `state` by `substeps` steps of `h`; returns false when the result is not finite.
  virtual bool advance(Eigen::Ref<Eigen::VectorXd> state, const Eigen::Vector2d& torque, double h, long substeps) = 0;
  long linearisations = 0;
};

namespace {

// The nearest grid pose of an angle, as an integer index of its wrapped value (the arm's equations
// depend on the angles only through their sines and cosines).
long gridIndex(double angle, double grid) {
  const double wrapped = std::remainder(angle, 2.0 * std::numbers::pi);
  return std::lround(wrapped / grid);
}

// The arm at rest at `theta` and the torques that hold it: its static equilibrium where the fixed
// point of K q = -g_q(q) converges; else (a flexible arm under a heavy payload, far from the
// horizontal) the first-order sag q = -K^-1 g_q(theta, 0) and the joint torques of gravity there.
// L is only the linearisation the method runs about: it need not be exact, only near.
std::pair<Eigen::VectorXd, Eigen::Vector2d> restAt(const TwoLinkArm& arm, const Eigen::Vector2d& theta) {
  try {
    return {arm.equilibriumState(theta), arm.holdingTorque(theta)};
  } catch (const Error& e) {
    if (e.code() != ErrorCode::NotConverged) throw;
  }
  const Eigen::Index n = arm.modeCount(), size = arm.coordinateCount();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(size);
  q.head<2>() = theta;
  const Eigen::VectorXd still = Eigen::VectorXd::Zero(size);
  const Eigen::VectorXd g = arm.coupledTerms(q, still).gravity;
  q.segment(2, n) = -g.segment(2, n).cwiseQuotient(arm.modes(1).modalStiffness);
  q.segment(2 + n, n) = -g.segment(2 + n, n).cwiseQuotient(arm.modes(2).modalStiffness);
  Eigen::VectorXd state = Eigen::VectorXd::Zero(2 * size);
  state.head(size) = q;
  return {state, arm.coupledTerms(q, still).gravity.head<2>()};
}

// df/dx by central differences at the arm's rest pose `theta` under its holding torques. L need not
// be the exact Jacobian (the method is consistent for any L); it must only be near it.
Eigen::MatrixXd linearisation(const TwoLinkArm& arm, const Eigen::Vector2d& theta) {
  const auto [rest, holding] = restAt(arm, theta);
  const Eigen::Index n = arm.stateSize();
  Eigen::MatrixXd jacobian(n, n);
  Eigen::VectorXd up(n), down(n), x = rest;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double e = 1e-6 * std::max(std::abs(rest(i)), 1e-3);
    x(i) = rest(i) + e;
    arm.derivative(x, holding, up);
    x(i) = rest(i) - e;
    arm.derivative(x, holding, down);
    x(i) = rest(i);
    jacobian.col(i) = (up - down) / (2.0 * e);
  }
  // The position rows of f are the rates: exactly [0 I] (the differences above give it only to
  // round-off, and the stepper applies this half of L as it is).
  const Eigen::Index half = n / 2;
  jacobian.topRows(half).setZero();
  jacobian.block(0, half, half, half).setIdentity();
  return jacobian;
}

template <int S>
class CoreOf final : public TwoLinkExponentialStepper::Core {
  using Vec = Eigen::Matrix<double, S, 1>;
  using Mat = Eigen::Matrix<double, S, S>;
  // The products of one step, stacked so that each stage vector meets one matrix:
  //   f0 -> [h/2 phi1(hL/2); h phi1(hL)],  D2 -> [h phi1(hL); B2],  D3 -> B3,
  // B2 = h (16 phi3 - 48 phi4), B3 = h (-2 phi3 + 12 phi4) (all of hL), and the lower half of L (its
  // upper half is [0 I]: positions change with the rates).
  struct Entry {
    long index1 = 0, index2 = 0;
    double h = 0.0;
    unsigned long lastUse = 0;
    Eigen::Matrix<double, 2 * S, S> first;
    Eigen::Matrix<double, 2 * S, S> second;
    Mat third;
    Eigen::Matrix<double, S / 2, S> acceleration;  // rows S/2.. of L
  };

 public:
  CoreOf(const TwoLinkArm& arm, double poseGrid) : arm_(arm), poseGrid_(poseGrid) { cache_.reserve(kCacheSize); }

  bool advance(Eigen::Ref<Eigen::VectorXd> state, const Eigen::Vector2d& torque, double h, long substeps) override {
    Vec x = state;
    for (long k = 0; k < substeps; ++k) {
      const Entry& e = entryFor(x(0), x(1), h);
      step(e, x, torque);
      if (!x.allFinite()) return false;
    }
    state = x;
    return true;
  }

 private:
  static constexpr std::size_t kCacheSize = 8;
  const TwoLinkArm& arm_;
  double poseGrid_;
  std::vector<Entry> cache_;
  unsigned long uses_ = 0;

  void rightHandSide(const Vec& x, const Eigen::Vector2d& torque, Vec& xDot) const {
    arm_.derivative(x, torque, xDot);
  }

  // L v for the L of `e`: [v_rates; A v].
  static Vec timesL(const Entry& e, const Vec& v) {
    Vec out;
    out.template head<S / 2>() = v.template tail<S / 2>();
    out.template tail<S / 2>().noalias() = e.acceleration * v;
    return out;
  }

  // exprb43 (D_i = g(U_i) - g(x) = f(U_i) - f(x) - L (U_i - x), the remainder's change):
  //   U2 = x + h/2 phi1(hL/2) f0,      U3 = x + h phi1(hL) (f0 + D2),
  //   x+ = x + h phi1(hL) f0 + B2 D2 + B3 D3.
  void step(const Entry& e, Vec& x, const Eigen::Vector2d& torque) const {
    Vec f0, f2, f3;
    rightHandSide(x, torque, f0);
    Eigen::Matrix<double, 2 * S, 1> a;
    a.noalias() = e.first * f0;
    const Vec u2 = x + a.template head<S>();
    rightHandSide(u2, torque, f2);
    const Vec d2 = f2 - f0 - timesL(e, a.template head<S>());
    Eigen::Matrix<double, 2 * S, 1> b;
    b.noalias() = e.second * d2;
    const Vec toU3 = a.template tail<S>() + b.template head<S>();
    rightHandSide(x + toU3, torque, f3);
    const Vec d3 = f3 - f0 - timesL(e, toU3);
    x += a.template tail<S>() + b.template tail<S>();
    x.noalias() += e.third * d3;
  }

  const Entry& entryFor(double theta1, double theta2, double h) {
    const long i1 = gridIndex(theta1, poseGrid_), i2 = gridIndex(theta2, poseGrid_);
    ++uses_;
    for (Entry& e : cache_)
      if (e.index1 == i1 && e.index2 == i2 && e.h == h) {
        e.lastUse = uses_;
        return e;
      }
    Entry fresh = build(i1, i2, h);
    fresh.lastUse = uses_;
    if (cache_.size() < kCacheSize) {
      cache_.push_back(std::move(fresh));
      return cache_.back();
    }
    Entry* oldest = &cache_.front();
    for (Entry& e : cache_)
      if (e.lastUse < oldest->lastUse) oldest = &e;
    *oldest = std::move(fresh);
    return *oldest;
  }

  Entry build(long i1, long i2, double h) {
    const Eigen::Vector2d pose(static_cast<double>(i1) * poseGrid_, static_cast<double>(i2) * poseGrid_);
    const Eigen::MatrixXd l = linearisation(arm_, pose);
    const PhiFunctions phi = phiFunctions(h * l);
    ++linearisations;
    Entry e;
    e.index1 = i1;
    e.index2 = i2;
    e.h = h;
    e.first << (0.5 * h) * phi.ofHalf[1], h * phi.of[1];
    e.second << h * phi.of[1], h * (16.0 * phi.of[3] - 48.0 * phi.of[4]);
    e.third = h * (-2.0 * phi.of[3] + 12.0 * phi.of[4]);
    e.acceleration = l.bottomRows(S / 2);
    return e;
  }
};

std::unique_ptr<TwoLinkExponentialStepper::Core> makeCore(const TwoLinkArm& arm, double poseGrid) {
  switch (arm.stateSize()) {
    case 8: return std::make_unique<CoreOf<8>>(arm, poseGrid);
    case 12: return std::make_unique<CoreOf<12>>(arm, poseGrid);
    case 16: return std::make_unique<CoreOf<16>>(arm, poseGrid);
    case 20: return std::make_unique<CoreOf<20>>(arm, poseGrid);
    default:
      throw Error(ErrorCode::InvalidArgument, "two-link exponential stepper: state size " +
                                                  std::to_string(arm.stateSize()) + ", allowed 8, 12, 16, 20 (1 to 4 modes)");
  }
}

}  // namespace

TwoLinkExponentialStepper::TwoLinkExponentialStepper(const TwoLinkArm& arm, const ExponentialOptions& options)
    : arm_(arm), options_(options) {
  options_.validate();
  core_ = makeCore(arm, options_.poseGrid);
}

TwoLinkExponentialStepper::~TwoLinkExponentialStepper() = default;

long TwoLinkExponentialStepper::linearisationCount() const { return core_->linearisations; }

void TwoLinkExponentialStepper::advance(Eigen::Ref<Eigen::VectorXd> state, const Eigen::Vector2d& torque,
                                        double stepSize) {
  requireStepSize("two-link exponential stepper", stepSize);
  if (state.size() != arm_.stateSize())
    throw Error(ErrorCode::InvalidArgument, "two-link exponential stepper: state has the wrong size");
  if (!state.allFinite() || !torque.allFinite())
    throw Error(ErrorCode::InvalidArgument, "two-link exponential stepper: state or torque is not finite");
  // Equal substeps of at most maxInternalStep; the ratio is rounded first, so that a step that is a
  // multiple of it up to round-off is not cut once more.
  const double ratio = stepSize / options_.maxInternalStep;
  const double count = std::max(1.0, std::ceil(ratio * (1.0 - 1e-12)));
  if (count > static_cast<double>(options_.maxSubsteps)) {
    std::ostringstream msg;
    msg << "two-link exponential stepper: a step of " << stepSize << " s needs " << count
        << " substeps, more than maxSubsteps = " << options_.maxSubsteps;
    throw Error(ErrorCode::SolverFailure, msg.str());
  }
  const long substeps = static_cast<long>(count);
  const double h = stepSize / static_cast<double>(substeps);
  try {
    if (!core_->advance(state, torque, h, substeps))
      throw Error(ErrorCode::SolverFailure, "two-link exponential stepper: the state is no longer finite");
  } catch (const Error& e) {
    if (e.code() == ErrorCode::NotConverged)
      throw Error(ErrorCode::SolverFailure, std::string("two-link exponential stepper: linearisation failed: ") + e.what());
    throw;
  }
  lastSubsteps_ = substeps;
}

}  // namespace flexarm::model::two_link
