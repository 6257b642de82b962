// The two-link arm's figures of docs/performance.md and docs/two_link.md:
//   - twoLinkScenario: the shipped two_link_lqr.ssd and two_link_computed_torque.ssd as a user runs
//     them (their CSV of every connected variable and output), real time over the steps;
//   - twoLinkIntegrator: the integrators compared on the seed's manoeuvre (model/two_link/manoeuvre.hpp):
//     microseconds per 1 ms step and the largest gaps of joint angle and tip deflection to CVODE at
//     rtol 1e-12. The exponential stepper and CVODE restarted at each step are the plant FMU's two
//     solvers; the same exprb43 about the exact Jacobian of every step, CVODE continued through the
//     torque changes and ARKODE's explicit Runge-Kutta pairs (the step carried from one
//     communication point to the next) are written out here;
//   - twoLinkSweep: a 1000-case payload sweep of two_link_lqr.ssd with two workers.
// The arm: the TwoLinkArm start values, or FLEXARM_TWO_LINK_PARAMETERS=FILE.ssv on top of them: an
// ssv:ParameterSet for `flexarm run --parameters` (names plant.<TwoLinkArm variable>, SI values),
// given to the scenarios and, its plant parameters, to the library's arm alike.
// build/tests/bench/two_link_bench [--benchmark_filter=...]
#include <arkode/arkode_erkstep.h>
#include <benchmark/benchmark.h>
#include <cvode/cvode.h>
#include <cvode/cvode_ls.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <map>

#include "common/error.hpp"
#include "model/two_link/arm.hpp"
#include "model/two_link/manoeuvre.hpp"
#include "model/two_link/phi_functions.hpp"
#include "model/two_link/rigid_dynamics.hpp"
#include "model/two_link/stepper.hpp"
#include "tools/master/run.hpp"
#include "tools/ssp/ssv_reader.hpp"
#include "tools/sweep/study.hpp"
#include "tools/sweep/sweep_command.hpp"

namespace fs = std::filesystem;
using namespace flexarm;
namespace tl = flexarm::model::two_link;

namespace {

fs::path scenario(const std::string& name) { return fs::path(FLEXARM_SCENARIO_DIR) / name; }

std::optional<fs::path> parameterFile() {
  const char* file = std::getenv("FLEXARM_TWO_LINK_PARAMETERS");
  if (file == nullptr || *file == '\0') return std::nullopt;
  return fs::path(file);
}

// The TwoLinkArm variables that are parameters of the library's arm.
tl::TwoLinkParameters armParameters() {
  tl::TwoLinkParameters p;
  const auto file = parameterFile();
  if (!file) return p;
  std::map<std::string, double*> real = {
      {"link1Length", &p.link1.length}, {"link1Width", &p.link1.width}, {"link1Thickness", &p.link1.thickness},
      {"link1YoungsModulus", &p.link1.youngsModulus}, {"link1Density", &p.link1.density},
      {"link1ShearModulus", &p.link1.shearModulus}, {"link1Damping", &p.link1.dampingCoefficient},
      {"link2Length", &p.link2.length}, {"link2Width", &p.link2.width}, {"link2Thickness", &p.link2.thickness},
      {"link2YoungsModulus", &p.link2.youngsModulus}, {"link2Density", &p.link2.density},
      {"link2ShearModulus", &p.link2.shearModulus}, {"link2Damping", &p.link2.dampingCoefficient},
      {"hub1Inertia", &p.hub1Inertia}, {"actuatorMass", &p.actuatorMass}, {"actuatorInertia", &p.actuatorInertia},
      {"hub2Inertia", &p.hub2Inertia}, {"payloadMass", &p.payloadMass}, {"payloadInertia", &p.payloadInertia},
      {"gravity", &p.gravity}};
  for (ssp::ParameterValue v : ssp::readParameterSetFile(*file).values) {
    if (!v.name.starts_with("plant.")) continue;  // the scenarios' other components
    v.name = v.name.substr(6);
    if (auto it = real.find(v.name); it != real.end() && std::holds_alternative<double>(v.value))
      *it->second = std::get<double>(v.value);
    else if (v.name == "modeCount" && std::holds_alternative<int>(v.value)) p.modeCount = std::get<int>(v.value);
    else if (v.name == "formulation" && std::holds_alternative<int>(v.value))
      p.formulation = std::get<int>(v.value) == 1 ? tl::Formulation::Decoupled : tl::Formulation::Coupled;
    else if (v.name != "initialJointAngle[1]" && v.name != "initialJointAngle[2]")
      throw Error(ErrorCode::InvalidArgument, file->string() + ": '" + v.name + "' is not a parameter of the arm here");
  }
  p.validate();
  return p;
}

master::RunReport run(master::RunOptions options) {
  if (const auto file = parameterFile()) options.parameterFiles.push_back(*file);
  master::RunHooks hooks;
  hooks.fmuLog = [](const importer::LogMessage&) {};
  return master::runSystem(options, hooks);
}

// The shipped scenario with its default output (a row of every connected variable and output per 1 ms).
void twoLinkScenario(benchmark::State& state, const char* name) {
  const fs::path csv = fs::temp_directory_path() / ("flexarm_bench_two_link_" + std::to_string(getpid()) + ".csv");
  master::RunOptions o;
  o.systemFile = scenario(name);
  o.outputFile = csv;
  for (auto _ : state) {
    const master::RunReport r = run(o);
    state.counters["real time over the steps"] = (r.stopTime - r.startTime) / (r.wallSeconds - r.setupSeconds);
    state.counters["real time, whole run"] = (r.stopTime - r.startTime) / r.wallSeconds;
  }
  fs::remove(csv);
}
BENCHMARK_CAPTURE(twoLinkScenario, lqr, "two_link_lqr.ssd")->Unit(benchmark::kMillisecond)->Iterations(5);
BENCHMARK_CAPTURE(twoLinkScenario, computedTorque, "two_link_computed_torque.ssd")
    ->Unit(benchmark::kMillisecond)->Iterations(5);

// ---- The integrators on the seed's manoeuvre ----

using Advance = std::function<void(Eigen::VectorXd& state, const Eigen::Vector2d& torque, double h)>;

struct Trace {
  std::vector<Eigen::Vector2d> theta, tip;
  double seconds = 0.0;  // in the integrator only
};

// runManoeuvre's loop (rigid feed-forward plus the weak PD at each t_k, held), with any integrator.
Trace manoeuvre(const tl::TwoLinkArm& arm, const Advance& advance) {
  const tl::ManoeuvreOptions o;
  const tl::TwoLinkParameters& p = arm.parameters();
  Eigen::VectorXd x = arm.equilibriumState(o.trajectory.start);
  const Eigen::Index size = arm.coordinateCount();
  const auto steps = static_cast<long>(std::llround(o.endTime / o.step));
  Trace trace;
  for (long k = 0; k <= steps; ++k) {
    Eigen::Vector2d position, velocity, acceleration;
    o.trajectory.at(static_cast<double>(k) * o.step, position, velocity, acceleration);
    const Eigen::Vector2d theta = x.head<2>(), rate = x.segment(size, 2);
    const Eigen::Vector2d torque = tl::rigidTorque(p, position, velocity, acceleration) +
                                   o.proportionalGain.cwiseProduct(position - theta) +
                                   o.derivativeGain.cwiseProduct(velocity - rate);
    trace.theta.push_back(theta);
    trace.tip.push_back(arm.observe(x).tipDeflection);
    if (k == steps) break;
    const auto start = std::chrono::steady_clock::now();
    advance(x, torque, o.step);
    trace.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  return trace;
}

struct SolverData {
  const tl::TwoLinkArm* arm = nullptr;
  Eigen::Vector2d torque = Eigen::Vector2d::Zero();
  long evaluations = 0;
};

int rightHandSide(realtype, N_Vector y, N_Vector yDot, void* user) {
  auto* d = static_cast<SolverData*>(user);
  const auto n = static_cast<Eigen::Index>(N_VGetLength(y));
  d->arm->derivative(Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(y), n), d->torque,
                     Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(yDot), n));
  ++d->evaluations;
  return 0;
}

// CVODE created once and never restarted: a torque change is a kink the BDF history runs through
// (its error test then cuts the step), the difference-quotient Jacobian refreshed as CVODE decides.
class ContinuedCvode {
 public:
  ContinuedCvode(const tl::TwoLinkArm& arm, const Eigen::VectorXd& start) : state_(start) {
    SUNContext_Create(nullptr, &context_);
    data_.arm = &arm;
    const auto n = static_cast<sunindextype>(start.size());
    vector_ = N_VMake_Serial(n, state_.data(), context_);
    matrix_ = SUNDenseMatrix(n, n, context_);
    solver_ = SUNLinSol_Dense(vector_, matrix_, context_);
    memory_ = CVodeCreate(CV_BDF, context_);
    CVodeInit(memory_, rightHandSide, 0.0, vector_);
    CVodeSetUserData(memory_, &data_);
    CVodeSStolerances(memory_, 1e-8, 1e-10);
    CVodeSetLinearSolver(memory_, solver_, matrix_);
    CVodeSetMaxNumSteps(memory_, 500000);
  }
  ~ContinuedCvode() {
    CVodeFree(&memory_);
    SUNLinSolFree(solver_);
    SUNMatDestroy(matrix_);
    N_VDestroy(vector_);
    SUNContext_Free(&context_);
  }
  void advance(Eigen::VectorXd& x, const Eigen::Vector2d& torque, double h) {
    data_.torque = torque;
    time_ += h;
    CVodeSetStopTime(memory_, time_);
    realtype reached = 0.0;
    if (CVode(memory_, time_, vector_, &reached, CV_NORMAL) < 0) throw Error(ErrorCode::SolverFailure, "CVode");
    x = state_;
  }
  long steps() const {
    long s = 0;
    CVodeGetNumSteps(memory_, &s);
    return s;
  }
  long evaluations() const { return data_.evaluations; }

 private:
  SUNContext context_ = nullptr;
  SolverData data_;
  Eigen::VectorXd state_;
  N_Vector vector_ = nullptr;
  SUNMatrix matrix_ = nullptr;
  SUNLinearSolver solver_ = nullptr;
  void* memory_ = nullptr;
  double time_ = 0.0;
};

// An ARKODE explicit pair, restarted at every communication point (a torque change is a
// discontinuity) from the step size it last took.
class RestartedErk {
 public:
  RestartedErk(const tl::TwoLinkArm& arm, ARKODE_ERKTableID table) : table_(table) {
    SUNContext_Create(nullptr, &context_);
    data_.arm = &arm;
    state_ = Eigen::VectorXd::Zero(arm.stateSize());
    vector_ = N_VMake_Serial(static_cast<sunindextype>(state_.size()), state_.data(), context_);
    memory_ = ERKStepCreate(rightHandSide, 0.0, vector_, context_);
    ERKStepSetUserData(memory_, &data_);
    ERKStepSStolerances(memory_, 1e-8, 1e-10);
    ERKStepSetTableNum(memory_, table_);
    ERKStepSetMaxNumSteps(memory_, 500000);
  }
  ~RestartedErk() {
    ERKStepFree(&memory_);
    N_VDestroy(vector_);
    SUNContext_Free(&context_);
  }
  void advance(Eigen::VectorXd& x, const Eigen::Vector2d& torque, double h) {
    data_.torque = torque;
    state_ = x;
    ERKStepReset(memory_, 0.0, vector_);
    if (lastStep_ > 0.0) ERKStepSetInitStep(memory_, lastStep_);
    ERKStepSetStopTime(memory_, h);
    realtype reached = 0.0;
    if (ERKStepEvolve(memory_, h, vector_, &reached, ARK_NORMAL) < 0) throw Error(ErrorCode::SolverFailure, "ERKStep");
    ERKStepGetLastStep(memory_, &lastStep_);
    ERKStepGetNumSteps(memory_, &steps_);  // counted since creation: a reset keeps the counters
    x = state_;
  }
  long steps() const { return steps_; }
  long evaluations() const { return data_.evaluations; }

 private:
  ARKODE_ERKTableID table_;
  SUNContext context_ = nullptr;
  SolverData data_;
  Eigen::VectorXd state_;
  N_Vector vector_ = nullptr;
  void* memory_ = nullptr;
  double lastStep_ = 0.0;
  long steps_ = 0;
};

// exprb43 as the product's stepper takes it, but about the exact Jacobian at every step (by central
// differences) and its phi functions computed every step: what the frozen linearisation gives up.
class ExactJacobianExprb43 {
 public:
  explicit ExactJacobianExprb43(const tl::TwoLinkArm& arm) : arm_(arm) {}
  void advance(Eigen::VectorXd& x, const Eigen::Vector2d& u, double h) {
    const Eigen::Index n = x.size();
    Eigen::MatrixXd l(n, n);
    Eigen::VectorXd up(n), down(n), y = x;
    for (Eigen::Index i = 0; i < n; ++i) {
      const double e = 1e-6 * std::max(std::abs(x(i)), 1e-3);
      y(i) = x(i) + e;
      arm_.derivative(y, u, up);
      y(i) = x(i) - e;
      arm_.derivative(y, u, down);
      y(i) = x(i);
      l.col(i) = (up - down) / (2.0 * e);
    }
    const tl::PhiFunctions phi = tl::phiFunctions(h * l);
    Eigen::VectorXd f0(n), f2(n), f3(n);
    arm_.derivative(x, u, f0);
    const Eigen::VectorXd u2 = x + 0.5 * h * phi.ofHalf[1] * f0;
    arm_.derivative(u2, u, f2);
    const Eigen::VectorXd d2 = f2 - f0 - l * (u2 - x);
    const Eigen::VectorXd base = x + h * phi.of[1] * f0, u3 = base + h * phi.of[1] * d2;
    arm_.derivative(u3, u, f3);
    const Eigen::VectorXd d3 = f3 - f0 - l * (u3 - x);
    x = base + h * (16.0 * phi.of[3] - 48.0 * phi.of[4]) * d2 + h * (-2.0 * phi.of[3] + 12.0 * phi.of[4]) * d3;
  }

 private:
  const tl::TwoLinkArm& arm_;
};

const Trace& reference(const tl::TwoLinkArm& arm) {
  static std::map<const tl::TwoLinkArm*, Trace> traces;
  auto it = traces.find(&arm);
  if (it == traces.end()) {
    const auto stepper = tl::makeTwoLinkStepper(tl::TwoLinkSolver::Cvode, arm, model::CvodeOptions{1e-12, 1e-14, 5000000, 5});
    it = traces.emplace(&arm, manoeuvre(arm, [&](Eigen::VectorXd& x, const Eigen::Vector2d& u, double h) {
      stepper->advance(x, u, h);
    })).first;
  }
  return it->second;
}

const tl::TwoLinkArm& benchArm() {
  static const tl::TwoLinkArm arm(armParameters());
  return arm;
}

void report(benchmark::State& state, const Trace& t, double evaluations, double internalSteps) {
  const Trace& ref = reference(benchArm());
  double angle = 0.0, tip = 0.0;
  for (std::size_t k = 0; k < t.theta.size(); ++k) {
    angle = std::max(angle, (t.theta[k] - ref.theta[k]).cwiseAbs().maxCoeff());
    tip = std::max(tip, (t.tip[k] - ref.tip[k]).cwiseAbs().maxCoeff());
  }
  const double steps = static_cast<double>(t.theta.size() - 1);
  state.counters["us per 1 ms step"] = t.seconds / steps * 1e6;
  state.counters["real time"] = steps * 1e-3 / t.seconds;
  state.counters["angle gap rad"] = angle;
  state.counters["tip gap m"] = tip;
  if (evaluations > 0) state.counters["rhs per 1 ms"] = evaluations / steps;
  if (internalSteps > 0) state.counters["steps per 1 ms"] = internalSteps / steps;
}

void twoLinkIntegrator(benchmark::State& state, const char* which) {
  const tl::TwoLinkArm& arm = benchArm();
  reference(arm);
  const std::string w = which;
  for (auto _ : state) {
    if (w == "exponential" || w == "cvodeRestarted") {
      const auto stepper = tl::makeTwoLinkStepper(w == "exponential" ? tl::TwoLinkSolver::Exponential : tl::TwoLinkSolver::Cvode,
                                                  arm, model::CvodeOptions{1e-8, 1e-10, 500000, 5});
      const Trace t = manoeuvre(arm, [&](Eigen::VectorXd& x, const Eigen::Vector2d& u, double h) { stepper->advance(x, u, h); });
      report(state, t, w == "exponential" ? 3.0 * static_cast<double>(t.theta.size() - 1) : 0.0, 0.0);
    } else if (w == "exponentialExactJacobian") {
      ExactJacobianExprb43 exact(arm);
      const Trace t = manoeuvre(arm, [&](Eigen::VectorXd& x, const Eigen::Vector2d& u, double h) { exact.advance(x, u, h); });
      report(state, t, (3.0 + 2.0 * static_cast<double>(arm.stateSize())) * static_cast<double>(t.theta.size() - 1), 0.0);
    } else if (w == "cvodeContinued") {
      ContinuedCvode cvode(arm, arm.equilibriumState(Eigen::Vector2d::Zero()));
      const Trace t = manoeuvre(arm, [&](Eigen::VectorXd& x, const Eigen::Vector2d& u, double h) { cvode.advance(x, u, h); });
      report(state, t, static_cast<double>(cvode.evaluations()), static_cast<double>(cvode.steps()));
    } else {
      const ARKODE_ERKTableID table = w == "dormandPrince5" ? ARKODE_DORMAND_PRINCE_7_4_5
                                      : w == "verner6"      ? ARKODE_VERNER_8_5_6
                                                            : ARKODE_FEHLBERG_13_7_8;
      RestartedErk erk(arm, table);
      const Trace t = manoeuvre(arm, [&](Eigen::VectorXd& x, const Eigen::Vector2d& u, double h) { erk.advance(x, u, h); });
      report(state, t, static_cast<double>(erk.evaluations()), static_cast<double>(erk.steps()));
    }
  }
}
BENCHMARK_CAPTURE(twoLinkIntegrator, exponential, "exponential")->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(twoLinkIntegrator, exponentialExactJacobian, "exponentialExactJacobian")
    ->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(twoLinkIntegrator, cvodeRestarted, "cvodeRestarted")->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(twoLinkIntegrator, cvodeContinued, "cvodeContinued")->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(twoLinkIntegrator, dormandPrince5, "dormandPrince5")->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(twoLinkIntegrator, verner6, "verner6")->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(twoLinkIntegrator, fehlberg8, "fehlberg8")->Unit(benchmark::kMillisecond)->Iterations(1);

// 1000 cases of two_link_lqr.ssd over the payload, 0 to 0.4995 kg, two worker threads (heavier
// payloads leave the seed-fitted arm without a static equilibrium the arm model finds).
void twoLinkSweep(benchmark::State& state) {
  const master::LoadedSystem system = master::loadSystem(scenario("two_link_lqr.ssd"));
  master::SweepCommand command;
  command.run.systemFile = scenario("two_link_lqr.ssd");
  if (const auto file = parameterFile()) command.run.parameterFiles.push_back(*file);
  command.vary = {"plant.payloadMass=0:0.0005:0.4995"};
  const fs::path out = fs::temp_directory_path() / ("flexarm_bench_two_link_sweep_" + std::to_string(getpid()) + ".csv");
  command.output = out;
  sweep::StudySpec spec = sweep::studySpecOf(command, system);
  spec.jobs = 2;
  for (auto _ : state) {
    fs::remove(out);
    const sweep::StudyReport r = sweep::runStudy(system, spec);
    state.counters["cases"] = static_cast<double>(r.ran);
    state.counters["failed"] = static_cast<double>(r.failed);
    state.counters["seconds"] = r.seconds;
    state.counters["cases/s"] = static_cast<double>(r.ran) / r.seconds;
  }
  fs::remove(out);
}
BENCHMARK(twoLinkSweep)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
