// GCC 12 at -O2 takes the default-constructed variables struct in VariableTable's constructor
// (fmu/variable_table.hpp) as maybe uninitialised in the std::string branch of its std::visit,
// which this struct never takes: a false positive, silenced for this file only (before the
// headers, where the diagnostic is located).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include "fmu/two_link_plant/two_link_plant_slave.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

#include "common/error.hpp"
#include "model/two_link/static_deflection.hpp"

namespace flexarm::fmu {
namespace {

using V = TwoLinkPlantVariables;
namespace tl = model::two_link;

// Value references are explicit constants, never registration order.
namespace vr {
constexpr std::uint32_t kLink1 = 1, kLink2 = 11;  // + 0 length, 1 width, 2 thickness, 3 E, 4 density, 5 G, 6 damping
constexpr std::uint32_t kHub1Inertia = 20, kActuatorMass = 21, kActuatorInertia = 22, kHub2Inertia = 23,
                        kPayloadMass = 24, kPayloadInertia = 25, kGravity = 26, kRelativeTolerance = 27,
                        kAbsoluteTolerance = 28, kInitialAngle1 = 29, kInitialAngle2 = 30;
constexpr std::uint32_t kTorque1 = 40, kTorque2 = 41;
constexpr std::uint32_t kJointAngle1 = 50, kJointAngle2 = 51, kJointVelocity1 = 52, kJointVelocity2 = 53,
                        kTipDeflection1 = 54, kTipDeflection2 = 55, kTipSlope1 = 56, kTipSlope2 = 57,
                        kEndEffectorX = 58, kEndEffectorY = 59, kKineticEnergy = 60, kGravityEnergy = 61,
                        kElasticEnergy = 62;
constexpr std::uint32_t kFrequency = 70;  // 70..72 link 1, 73..75 link 2
constexpr std::uint32_t kStatic1 = 76, kStatic2 = 77, kHolding1 = 78, kHolding2 = 79;
// Integer / Enumeration space.
constexpr std::uint32_t kModeCount = 1, kFormulation = 2, kMaxSolverSteps = 3, kSolver = 4, kTipLoad = 5;
// Boolean space.
constexpr std::uint32_t kShearCorrection = 1;
}  // namespace vr

using Entry = VariableEntry<V>;

void addLink(std::vector<Entry>& table, int link, std::uint32_t base, double V::*length, double V::*width,
             double V::*thickness, double V::*modulus, double V::*density, double V::*shear, double V::*damping) {
  const std::string p = "link" + std::to_string(link);
  const std::string which = link == 1 ? "link 1 (shoulder to elbow)" : "link 2 (elbow to payload)";
  table.push_back(variable(p + "Length", base + 0, length).parameter().unit("m", "mm").range(0.01, 10)
                      .describe("Length l of " + which));
  table.push_back(variable(p + "Width", base + 1, width).parameter().unit("m", "mm").range(1e-6, 0.5)
                      .describe("Horizontal extent of the section of " + which + " (stiff direction)"));
  table.push_back(variable(p + "Thickness", base + 2, thickness).parameter().unit("m", "mm").range(1e-6, 0.5)
                      .describe("Vertical extent of the section of " + which + "; I = width thickness^3 / 12"));
  table.push_back(variable(p + "YoungsModulus", base + 3, modulus).parameter().unit("N/m2").range(1e6, 1e13)
                      .describe("Young's modulus E of " + which));
  table.push_back(variable(p + "Density", base + 4, density).parameter().unit("kg/m3").range(1, 1e5)
                      .describe("Mass density of " + which));
  table.push_back(variable(p + "ShearModulus", base + 5, shear).parameter().unit("N/m2").range(1e5, 1e13)
                      .describe("Shear modulus G of " + which + " (seed 002 eq 29, with shearCorrection)"));
  table.push_back(variable(p + "Damping", base + 6, damping).parameter().unit("kg/s").range(0, 1e4)
                      .describe("Damping coefficient c_j on every mode of " + which + " (seed 002 eq 39)"));
}

const std::vector<std::string> kStructure = {
    "link1Length", "link1Width", "link1Thickness", "link1YoungsModulus", "link1Density", "link2Length",
    "link2Width", "link2Thickness", "link2YoungsModulus", "link2Density", "actuatorMass", "payloadMass",
    "gravity", "modeCount", "formulation", "shearCorrection", "link1ShearModulus", "link2ShearModulus", "tipLoad"};

std::vector<std::string> with(std::vector<std::string> names, std::vector<std::string> more) {
  names.insert(names.end(), more.begin(), more.end());
  return names;
}

const VariableTable<V>& twoLinkTable() {
  static const VariableTable<V> table([] {
    std::vector<Entry> t;
    addLink(t, 1, vr::kLink1, &V::link1Length, &V::link1Width, &V::link1Thickness, &V::link1YoungsModulus,
            &V::link1Density, &V::link1ShearModulus, &V::link1Damping);
    addLink(t, 2, vr::kLink2, &V::link2Length, &V::link2Width, &V::link2Thickness, &V::link2YoungsModulus,
            &V::link2Density, &V::link2ShearModulus, &V::link2Damping);
    t.push_back(variable("hub1Inertia", vr::kHub1Inertia, &V::hub1Inertia).parameter().unit("kg.m2").range(0, 1e3)
                    .describe("Motor 1 rotor and gearbox inertia at joint 1"));
    t.push_back(variable("actuatorMass", vr::kActuatorMass, &V::actuatorMass).parameter().unit("kg").range(0, 1e3)
                    .describe("Mass m_m of motor 2 at the elbow (seed 002 eq 35)"));
    t.push_back(variable("actuatorInertia", vr::kActuatorInertia, &V::actuatorInertia).parameter().unit("kg.m2")
                    .range(0, 1e3).describe("Inertia of motor 2's housing, turning with the tip of link 1"));
    t.push_back(variable("hub2Inertia", vr::kHub2Inertia, &V::hub2Inertia).parameter().unit("kg.m2").range(0, 1e3)
                    .describe("Motor 2 rotor and gearbox inertia at joint 2, turning with link 2"));
    t.push_back(variable("payloadMass", vr::kPayloadMass, &V::payloadMass).parameter().unit("kg", "g").range(0, 1e3)
                    .describe("Payload m_t at the tip of link 2"));
    t.push_back(variable("payloadInertia", vr::kPayloadInertia, &V::payloadInertia).parameter().unit("kg.m2")
                    .range(0, 1e3).describe("Payload inertia about the tip (ignored by the seed)"));
    t.push_back(variable("gravity", vr::kGravity, &V::gravity).parameter().unit("m/s2").range(0, 100)
                    .describe("Gravitational acceleration, along -y"));
    t.push_back(variable("modeCount", vr::kModeCount, &V::modeCount).parameter().range(1, 4)
                    .describe("Assumed modes per link (seed 002: three)"));
    t.push_back(variable("formulation", vr::kFormulation, &V::formulation).parameter()
                    .enumeration("flexarm.Formulation").range(1, 2)
                    .describe("decoupled: seed 002 eqs 33, 52-59; coupled: one Lagrangian over angles and modes"));
    t.push_back(variable("tipLoad", vr::kTipLoad, &V::tipLoad).parameter().enumeration("flexarm.TipLoad").range(1, 2)
                    .describe("The tip condition of each link's modes: pointMass, seed 002 eq 42; rigidBody, the loads "
                              "beyond the tip as a rigid body with its first moment and rotary inertia"));
    t.push_back(variable("shearCorrection", vr::kShearCorrection, &V::shearCorrection).parameter()
                    .describe("Lower the modal frequencies by shear deformation (seed 002 eqs 23-30)"));
    t.push_back(variable("solver", vr::kSolver, &V::solver).parameter().enumeration("flexarm.TwoLinkSolver").range(1, 2)
                    .describe("exponential: exprb43 about the nearest grid pose, the fast modes exact; cvode: BDF"));
    t.push_back(variable("relativeTolerance", vr::kRelativeTolerance, &V::relativeTolerance).parameter()
                    .range(1e-14, 0.1).describe("Relative tolerance: CVODE's, or the exponential solver's substep "
                                                "1 ms sqrt(r / 1e-8) (the experiment's tolerance overrides it)"));
    t.push_back(variable("absoluteTolerance", vr::kAbsoluteTolerance, &V::absoluteTolerance).parameter()
                    .range(1e-20, 1).describe("CVODE absolute tolerance (solver = cvode)"));
    t.push_back(variable("maxSolverSteps", vr::kMaxSolverSteps, &V::maxSolverSteps).parameter().range(1, 100000000)
                    .describe("Internal steps allowed per communication step; beyond it the step is discarded"));
    t.push_back(variable("initialJointAngle[1]", vr::kInitialAngle1, &V::initialJointAngle1).parameter()
                    .unit("rad", "deg").range(-10, 10).describe("theta1 at the start (at rest, statically deflected)"));
    t.push_back(variable("initialJointAngle[2]", vr::kInitialAngle2, &V::initialJointAngle2).parameter()
                    .unit("rad", "deg").range(-10, 10).describe("theta2 at the start"));
    t.push_back(variable("torque[1]", vr::kTorque1, &V::torque1).input().unit("N.m").range(-1e4, 1e4)
                    .describe("Joint 1 torque tau1, held over each step"));
    t.push_back(variable("torque[2]", vr::kTorque2, &V::torque2).input().unit("N.m").range(-1e4, 1e4)
                    .describe("Joint 2 torque tau2, held over each step"));
    const auto initial = with(kStructure, {"initialJointAngle[1]", "initialJointAngle[2]"});
    auto output = [&](const char* name, std::uint32_t ref, double V::*m, const char* unit, const char* display,
                      std::vector<std::string> deps, const char* text) {
      t.push_back(variable(name, ref, m).output().unit(unit, display).dependsOn(std::move(deps)).describe(text));
    };
    output("jointAngle[1]", vr::kJointAngle1, &V::jointAngle1, "rad", "deg", {"initialJointAngle[1]"},
           "theta1: link 1 from the horizontal");
    output("jointAngle[2]", vr::kJointAngle2, &V::jointAngle2, "rad", "deg", {"initialJointAngle[2]"},
           "theta2: link 2 relative to the tangent at the tip of link 1");
    output("jointVelocity[1]", vr::kJointVelocity1, &V::jointVelocity1, "rad/s", "deg/s", {}, "dtheta1/dt");
    output("jointVelocity[2]", vr::kJointVelocity2, &V::jointVelocity2, "rad/s", "deg/s", {}, "dtheta2/dt");
    output("tipDeflection[1]", vr::kTipDeflection1, &V::tipDeflection1, "m", "mm", initial,
           "u1(l1): deflection of link 1's tip across the link, upward positive");
    output("tipDeflection[2]", vr::kTipDeflection2, &V::tipDeflection2, "m", "mm", initial,
           "u2(l2): deflection of link 2's tip across the link");
    output("tipSlope[1]", vr::kTipSlope1, &V::tipSlope1, "rad", "deg", initial,
           "du1/dx(l1), added to theta2 for link 2's direction (seed 002 section 3.2.2)");
    output("tipSlope[2]", vr::kTipSlope2, &V::tipSlope2, "rad", "deg", initial, "du2/dx(l2)");
    output("endEffectorX", vr::kEndEffectorX, &V::endEffectorX, "m", "mm", initial,
           "x of the tip of link 2 from joint 1");
    output("endEffectorY", vr::kEndEffectorY, &V::endEffectorY, "m", "mm", initial,
           "y of the tip of link 2 from joint 1 (up)");
    output("kineticEnergy", vr::kKineticEnergy, &V::kineticEnergy, "J", "", {}, "Kinetic energy");
    output("gravityEnergy", vr::kGravityEnergy, &V::gravityEnergy, "J", "", initial,
           "Gravitational potential energy, zero on the horizontal through joint 1");
    output("elasticEnergy", vr::kElasticEnergy, &V::elasticEnergy, "J", "", initial, "Strain energy 1/2 q' K q");
    double V::*frequencies[6] = {&V::link1Frequency1, &V::link1Frequency2, &V::link1Frequency3,
                                 &V::link2Frequency1, &V::link2Frequency2, &V::link2Frequency3};
    for (int i = 0; i < 6; ++i) {
      const int link = 1 + i / 3, mode = 1 + i % 3;
      const std::string name = "link" + std::to_string(link) + "Frequency[" + std::to_string(mode) + "]";
      t.push_back(variable(name, vr::kFrequency + static_cast<std::uint32_t>(i), frequencies[i])
                      .calculatedParameter().unit("Hz")
                      .dependsOn(with(kStructure, {"actuatorInertia", "hub2Inertia", "payloadInertia"}))
                      .describe("Natural frequency of mode " + std::to_string(mode) + " of link " + std::to_string(link) +
                                " clamped under its tip load (seed 002 eqs 16, 42, 43 and tipLoad; 0 beyond modeCount)"));
    }
    t.push_back(variable("link1StaticTipDeflection", vr::kStatic1, &V::link1StaticTipDeflection)
                    .calculatedParameter().unit("m", "mm").dependsOn(kStructure)
                    .describe("Static tip deflection of horizontal link 1, seed 002 eq 35"));
    t.push_back(variable("link2StaticTipDeflection", vr::kStatic2, &V::link2StaticTipDeflection)
                    .calculatedParameter().unit("m", "mm").dependsOn(kStructure)
                    .describe("Static tip deflection of horizontal link 2, seed 002 eq 34"));
    const auto holding = with(kStructure, {"initialJointAngle[1]", "initialJointAngle[2]", "hub1Inertia",
                                           "actuatorInertia", "hub2Inertia", "payloadInertia"});
    t.push_back(variable("holdingTorque[1]", vr::kHolding1, &V::holdingTorque1).calculatedParameter()
                    .unit("N.m").dependsOn(holding).describe("tau1 that holds the arm at its initial angles"));
    t.push_back(variable("holdingTorque[2]", vr::kHolding2, &V::holdingTorque2).calculatedParameter()
                    .unit("N.m").dependsOn(holding).describe("tau2 that holds the arm at its initial angles"));
    return t;
  }());
  return table;
}

const char* kDocumentation = R"(<h2>Model</h2>
<p>A two-flexible-link arm in the vertical plane (Morris &amp; Madani 1995, seed 002): joint 1 at the origin,
link 1, motor 2 at the elbow, link 2, payload at the tip; gravity along -y. Each link is an aluminium strip
bending in the vertical plane, described by <code>modeCount</code> assumed modes: the shapes of the link clamped
at its joint under the load it carries at its tip (link 1: motor 2, link 2 and the payload), normalised to a unit
tip deflection, with modal masses, stiffnesses and damping of eqs 39, 42 and 43. <code>tipLoad = rigidBody</code>
takes that load as one rigid body with joint 2 held (its mass, first moment and rotary inertia about the tip:
link 2 turns with link 1's tip slope); <code>pointMass</code> as the point mass of eq 42.</p>
<p><code>formulation = coupled</code>: one Lagrangian over the joint angles and modal coordinates, with the full
inertia coupling between rigid and elastic motion and the slope at link 1's tip turning link 2 (De Luca and
Siciliano 1991). <code>decoupled</code>: the seed's model, rigid Lagrange-Euler motion (eq 33) with each link's
modes driven by it (eqs 52-59) and the static deflection of eqs 46 and 49 added.</p>
<p>Integrated, the torques held over each step, by <code>solver = exponential</code> (the default): the
exponential Rosenbrock method exprb43 with its linear part frozen at the arm's linearisation about the nearest
pose of a 0.1 rad grid, which advances the fast modes exactly; or <code>cvode</code>: SUNDIALS CVODE (BDF,
Newton, dense, difference-quotient Jacobian) at the given tolerances. The arm starts at rest at <code>initialJointAngle</code>, statically deflected; <code>holdingTorque</code>
holds it there. State: joint angles, modal coordinates (m) and their rates; docs/two_link.md.</p>)";

md::ModelInfo twoLinkInfo(const std::vector<md::VariableDeclaration>& declarations) {
  md::ModelInfo info = projectModelInfo(
      "TwoLinkArm", "flexarm.TwoLinkArm",
      "Two-flexible-link arm in the vertical plane: rigid Lagrange-Euler motion and tip-load-corrected assumed "
      "modes per link, seed or coupled formulation (Morris & Madani 1995)",
      declarations);
  info.defaultExperiment.startTime = 0.0;
  info.defaultExperiment.stopTime = 3.0;
  info.defaultExperiment.stepSize = 1e-3;
  info.defaultExperiment.tolerance = 1e-8;
  md::SimpleType formulation;
  formulation.name = "flexarm.Formulation";
  formulation.type = md::VariableType::Enumeration;
  formulation.items = {{"decoupled", 1, "seed 002 eqs 33 and 52-59"},
                       {"coupled", 2, "one Lagrangian over joint angles and modal coordinates"}};
  md::SimpleType tipLoad;
  tipLoad.name = "flexarm.TipLoad";
  tipLoad.type = md::VariableType::Enumeration;
  tipLoad.items = {{"pointMass", 1, "seed 002 eq 42: a point mass at each link's tip"},
                   {"rigidBody", 2, "the loads beyond each tip as a rigid body: mass, first moment, rotary inertia"}};
  md::SimpleType solver;
  solver.name = "flexarm.TwoLinkSolver";
  solver.type = md::VariableType::Enumeration;
  solver.items = {{"exponential", 1, "exprb43 about the nearest grid pose, the fast modes advanced exactly"},
                  {"cvode", 2, "SUNDIALS CVODE BDF at relativeTolerance and absoluteTolerance"}};
  info.typeDefinitions = {formulation, tipLoad, solver};
  return info;
}

}  // namespace

const FmuDefinition& twoLinkArmFmu() {
  static const FmuDefinition definition(
      twoLinkInfo(twoLinkTable().declarations()), twoLinkTable().declarations(),
      [](const SlaveContext& context) { return std::make_unique<TwoLinkPlantSlave>(context); }, kDocumentation);
  return definition;
}

TwoLinkPlantSlave::TwoLinkPlantSlave(const SlaveContext& context)
    : SlaveWithVariables(twoLinkTable()), context_(context) {
  const auto& decls = twoLinkTable().declarations();
  for (std::size_t i = 0; i < decls.size(); ++i) {
    if (decls[i].name == "kineticEnergy") kineticEnergyIndex_ = i;
    if (decls[i].name == "gravityEnergy") gravityEnergyIndex_ = i;
  }
}

// The state the outputs describe: the arm's, or before initialisation its rest at the initial angles.
const Eigen::VectorXd& TwoLinkPlantSlave::observedState(Eigen::VectorXd& rest) const {
  if (initialized_) return state_;
  rest = model_->arm->equilibriumState({vars_.initialJointAngle1, vars_.initialJointAngle2});
  return rest;
}

double TwoLinkPlantSlave::getReal(std::size_t index) const {
  if ((index == kineticEnergyIndex_ || index == gravityEnergyIndex_) && model_ && model_->arm) {
    if (!energies_) {
      Eigen::VectorXd rest;
      const tl::Observation o = model_->arm->observe(observedState(rest));
      energies_ = {o.kineticEnergy, o.gravityEnergy};
    }
    return index == kineticEnergyIndex_ ? energies_->first : energies_->second;
  }
  return SlaveWithVariables::getReal(index);
}

tl::TwoLinkParameters TwoLinkPlantSlave::armParameters() const {
  tl::TwoLinkParameters p;
  p.link1 = {vars_.link1Length, vars_.link1Width, vars_.link1Thickness, vars_.link1YoungsModulus,
             vars_.link1Density, vars_.link1ShearModulus, vars_.link1Damping};
  p.link2 = {vars_.link2Length, vars_.link2Width, vars_.link2Thickness, vars_.link2YoungsModulus,
             vars_.link2Density, vars_.link2ShearModulus, vars_.link2Damping};
  p.hub1Inertia = vars_.hub1Inertia;
  p.actuatorMass = vars_.actuatorMass;
  p.actuatorInertia = vars_.actuatorInertia;
  p.hub2Inertia = vars_.hub2Inertia;
  p.payloadMass = vars_.payloadMass;
  p.payloadInertia = vars_.payloadInertia;
  p.gravity = vars_.gravity;
  p.modeCount = vars_.modeCount;
  p.formulation = vars_.formulation == 1 ? tl::Formulation::Decoupled : tl::Formulation::Coupled;
  p.shearCorrection = vars_.shearCorrection;
  p.tipLoad = vars_.tipLoad == 1 ? tl::TipLoad::PointMass : tl::TipLoad::RigidBody;
  return p;
}

model::CvodeOptions TwoLinkPlantSlave::cvodeOptions() const {
  model::CvodeOptions o;
  o.relativeTolerance = setupTolerance_.value_or(vars_.relativeTolerance);
  o.absoluteTolerance = vars_.absoluteTolerance;
  o.maxStepsPerCall = vars_.maxSolverSteps;
  return o;
}

void TwoLinkPlantSlave::setupExperiment(const ExperimentSetup& setup) { setupTolerance_ = setup.tolerance; }

TwoLinkPlantSlave::Model& TwoLinkPlantSlave::modelForCurrentParameters() {
  const tl::TwoLinkParameters p = armParameters();
  const model::CvodeOptions o = cvodeOptions();
  const bool same = model_ && model_->parameters == p && model_->solver == vars_.solver &&
                    model_->options.relativeTolerance == o.relativeTolerance &&
                    model_->options.absoluteTolerance == o.absoluteTolerance &&
                    model_->options.maxStepsPerCall == o.maxStepsPerCall;
  if (!same) {
    Model m;
    m.parameters = p;
    m.options = o;
    m.solver = vars_.solver;
    m.arm = std::make_unique<tl::TwoLinkArm>(p);  // validates, naming the parameter
    m.stepper = tl::makeTwoLinkStepper(vars_.solver == 2 ? tl::TwoLinkSolver::Cvode : tl::TwoLinkSolver::Exponential,
                                       *m.arm, o);
    model_ = std::move(m);
  }
  return *model_;
}

void TwoLinkPlantSlave::publishCalculatedParameters() {
  const tl::TwoLinkArm& arm = *model_->arm;
  double* link1[3] = {&vars_.link1Frequency1, &vars_.link1Frequency2, &vars_.link1Frequency3};
  double* link2[3] = {&vars_.link2Frequency1, &vars_.link2Frequency2, &vars_.link2Frequency3};
  for (int i = 0; i < 3; ++i) {
    const bool present = i < arm.modeCount();
    *link1[i] = present ? arm.modes(1).frequency(i) / (2.0 * std::numbers::pi) : 0.0;
    *link2[i] = present ? arm.modes(2).frequency(i) / (2.0 * std::numbers::pi) : 0.0;
  }
  const tl::TwoLinkParameters& p = model_->parameters;
  vars_.link1StaticTipDeflection = tl::staticDeflection(tl::link1Load(p), p.link1.length);  // eq 35
  vars_.link2StaticTipDeflection = tl::staticDeflection(tl::link2Load(p), p.link2.length);  // eq 34
  const Eigen::Vector2d holding = arm.holdingTorque({vars_.initialJointAngle1, vars_.initialJointAngle2});
  vars_.holdingTorque1 = holding(0);
  vars_.holdingTorque2 = holding(1);
}

void TwoLinkPlantSlave::publishOutputs() {
  const tl::TwoLinkArm& arm = *model_->arm;
  Eigen::VectorXd rest;
  const Eigen::VectorXd& x = observedState(rest);
  const tl::Observation o = arm.observe(x, false);  // the energies when read (getReal)
  energies_.reset();
  const Eigen::Index size = arm.coordinateCount();
  vars_.jointAngle1 = x(0);
  vars_.jointAngle2 = x(1);
  vars_.jointVelocity1 = x(size);
  vars_.jointVelocity2 = x(size + 1);
  vars_.tipDeflection1 = o.tipDeflection(0);
  vars_.tipDeflection2 = o.tipDeflection(1);
  vars_.tipSlope1 = o.tipSlope(0);
  vars_.tipSlope2 = o.tipSlope(1);
  vars_.endEffectorX = o.endEffector(0);
  vars_.endEffectorY = o.endEffector(1);
  vars_.elasticEnergy = o.elasticEnergy;
}

void TwoLinkPlantSlave::updateOutputs() {
  if (!initialized_) {
    modelForCurrentParameters();
    publishCalculatedParameters();
  }
  publishOutputs();
}

void TwoLinkPlantSlave::exitInitialization() {
  Model& m = modelForCurrentParameters();
  state_ = m.arm->equilibriumState({vars_.initialJointAngle1, vars_.initialJointAngle2});
  initialized_ = true;
  publishCalculatedParameters();
  publishOutputs();
  if (context_.logModel) {
    std::ostringstream s;
    s << "two-link arm, " << tl::toString(m.parameters.formulation) << " formulation, " << vars_.modeCount
      << " modes per link, first frequencies " << vars_.link1Frequency1 << " and " << vars_.link2Frequency1
      << " Hz, holding torques " << vars_.holdingTorque1 << " and " << vars_.holdingTorque2 << " N m";
    context_.logModel(s.str());
  }
}

void TwoLinkPlantSlave::doStep(double, double stepSize) {
  energies_.reset();
  // Either stepper leaves the state unchanged when it throws: it is advanced in place.
  try {
    model_->stepper->advance(state_, {vars_.torque1, vars_.torque2}, stepSize);
  } catch (const Error& e) {
    if (e.code() == ErrorCode::SolverFailure || e.code() == ErrorCode::NotConverged) throw StepDiscarded(e.what());
    throw;
  }
}

void TwoLinkPlantSlave::reset() {
  vars_ = TwoLinkPlantVariables{};
  model_.reset();
  state_.resize(0);
  initialized_ = false;
  setupTolerance_.reset();
  energies_.reset();
}

void TwoLinkPlantSlave::saveState(StateWriter& writer) const {
  writer.boolean(initialized_);
  writer.boolean(setupTolerance_.has_value());
  writer.f64(setupTolerance_.value_or(0.0));
  // Either stepper's step depends only on (state, torques, step size): the state vector is all.
  if (initialized_) writer.doubles(state_.data(), static_cast<std::size_t>(state_.size()));
}

void TwoLinkPlantSlave::restoreState(StateReader& reader) {
  energies_.reset();
  const bool initialized = reader.boolean();
  const bool hasTolerance = reader.boolean();
  const double tolerance = reader.f64();
  const std::optional<double> restoredTolerance = hasTolerance ? std::optional<double>(tolerance) : std::nullopt;
  if (!initialized) {
    setupTolerance_ = restoredTolerance;
    initialized_ = false;
    state_.resize(0);
    return;
  }
  const std::optional<double> previousTolerance = setupTolerance_;
  setupTolerance_ = restoredTolerance;
  try {
    Model& m = modelForCurrentParameters();
    const std::vector<double> x = reader.doubles(static_cast<std::size_t>(m.arm->stateSize()));
    Eigen::VectorXd restored = Eigen::Map<const Eigen::VectorXd>(x.data(), static_cast<Eigen::Index>(x.size()));
    if (!restored.allFinite()) throw Error(ErrorCode::Parse, "FMU state: the two-link arm's state is not finite");
    state_ = std::move(restored);
  } catch (...) {
    setupTolerance_ = previousTolerance;
    throw;
  }
  initialized_ = true;
  publishCalculatedParameters();
  publishOutputs();
}

}  // namespace flexarm::fmu
