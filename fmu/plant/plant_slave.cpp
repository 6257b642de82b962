#include "fmu/plant/plant_slave.hpp"

#include <sstream>

#include "common/error.hpp"
#include "model/arm_output_rates.hpp"

namespace flexarm::fmu {
namespace {

using V = PlantVariables;

// Value references are explicit constants, never registration order: a new variable must not renumber the others.
namespace vr {
constexpr std::uint32_t kPayloadMass = 1, kHubInertia = 2, kPayloadRotaryInertia = 3, kLength = 4, kWidth = 5,
                        kThickness = 6, kYoungsModulus = 7, kDensity = 8, kRayleighMass = 9, kRayleighStiffness = 10,
                        kModalDampingRatio = 11, kHubViscousFriction = 12, kHubCoulombFriction = 13,
                        kCoulombVelocityScale = 14, kRelativeTolerance = 15, kAbsoluteTolerance = 16,
                        kInitialHubAngle = 17, kHubRadius = 18;
constexpr std::uint32_t kTorque = 20;
constexpr std::uint32_t kHubAngle = 30, kHubVelocity = 31, kTipDisplacement = 32, kTipDeflection = 33,
                        kTipVelocity = 34, kTipAcceleration = 35, kKineticEnergy = 36, kPotentialEnergy = 37;
constexpr std::uint32_t kTotalHubAxisInertia = 40, kFrequency1 = 41, kFrequency2 = 42, kFrequency3 = 43;
// Integer / Enumeration space.
constexpr std::uint32_t kElementCount = 1, kDampingModel = 2, kStepper = 3, kMaxSolverSteps = 4;
}  // namespace vr

const std::vector<std::string> kMassAndGeometry = {"payloadMass", "hubInertia", "payloadRotaryInertia", "hubRadius",
                                                   "length", "width", "thickness", "youngsModulus", "density",
                                                   "elementCount"};

std::vector<std::string> with(std::vector<std::string> names, std::vector<std::string> more) {
  names.insert(names.end(), more.begin(), more.end());
  return names;
}

const VariableTable<V>& plantTable() {
  static const VariableTable<V> table({
      variable("payloadMass", vr::kPayloadMass, &V::payloadMass).parameter().unit("kg", "g").range(0, 1e3)
          .describe("Tip payload M_p (seed 000 eq 7)"),
      variable("hubInertia", vr::kHubInertia, &V::hubInertia).parameter().unit("kg.m2").range(0, 1e3)
          .describe("Hub inertia I_H about the motor axis (seed 000 eq 7)"),
      variable("payloadRotaryInertia", vr::kPayloadRotaryInertia, &V::payloadRotaryInertia).parameter()
          .unit("kg.m2").range(0, 1e3).describe("Payload rotary inertia J_p about the tip (ignored by the seed)"),
      variable("hubRadius", vr::kHubRadius, &V::hubRadius).parameter().unit("m", "mm").range(0, 100)
          .describe("Radius r at which the hub clamps the beam root, y = (x + r) theta + w; 0 = the seed's "
                    "model; the rig-gap fit to the rig's 11.72 Hz mode 1 is 0.0715 m (docs/rig_gap.md)"),
      variable("length", vr::kLength, &V::length).parameter().unit("m", "mm").range(1e-6, 100)
          .describe("Arm length L"),
      variable("width", vr::kWidth, &V::width).parameter().unit("m", "mm").range(1e-9, 1)
          .describe("Cross-section extent out of the bending plane"),
      variable("thickness", vr::kThickness, &V::thickness).parameter().unit("m", "mm").range(1e-9, 1)
          .describe("Cross-section extent in the bending plane; I = width thickness^3 / 12"),
      variable("youngsModulus", vr::kYoungsModulus, &V::youngsModulus).parameter().unit("N/m2").range(1, 1e13)
          .describe("Young's modulus E"),
      variable("density", vr::kDensity, &V::density).parameter().unit("kg/m3").range(1e-3, 1e5)
          .describe("Mass density rho"),
      variable("elementCount", vr::kElementCount, &V::elementCount).parameter().range(1, 200)
          .describe("Number of Hermite-cubic finite elements n (2n+1 degrees of freedom)"),
      variable("dampingModel", vr::kDampingModel, &V::dampingModel).parameter()
          .enumeration("flexarm.DampingModel").range(1, 3)
          .describe("Structural damping of the flexible modes (none in the seed)"),
      variable("rayleighMassCoefficient", vr::kRayleighMass, &V::rayleighMassCoefficient).parameter()
          .unit("1/s").range(0, 1e6).describe("Rayleigh alpha, applied to the flexible modes only"),
      variable("rayleighStiffnessCoefficient", vr::kRayleighStiffness, &V::rayleighStiffnessCoefficient)
          .parameter().unit("s").range(0, 1).describe("Rayleigh beta"),
      variable("modalDampingRatio", vr::kModalDampingRatio, &V::modalDampingRatio).parameter().range(0, 1)
          .describe("Damping ratio zeta of every flexible mode (dampingModel = modal)"),
      variable("hubViscousFriction", vr::kHubViscousFriction, &V::hubViscousFriction).parameter()
          .unit("N.m.s/rad").range(0, 1e3).describe("Viscous hub friction b"),
      variable("hubCoulombFriction", vr::kHubCoulombFriction, &V::hubCoulombFriction).parameter().unit("N.m")
          .range(0, 1e3).describe("Coulomb hub friction tau_c (needs stepper = cvode)"),
      variable("coulombVelocityScale", vr::kCoulombVelocityScale, &V::coulombVelocityScale).parameter()
          .unit("rad/s", "deg/s").range(1e-12, 1e3).describe("Smoothing v_s of tau_c tanh(thetaDot / v_s)"),
      variable("stepper", vr::kStepper, &V::stepper).parameter().enumeration("flexarm.Stepper").range(1, 2)
          .describe("exact: zero-order-hold matrix exponential; cvode: SUNDIALS BDF"),
      variable("relativeTolerance", vr::kRelativeTolerance, &V::relativeTolerance).parameter().range(1e-14, 0.1)
          .describe("CVODE relative tolerance (the experiment's tolerance overrides it)"),
      variable("absoluteTolerance", vr::kAbsoluteTolerance, &V::absoluteTolerance).parameter().range(1e-20, 1)
          .describe("CVODE absolute tolerance"),
      variable("maxSolverSteps", vr::kMaxSolverSteps, &V::maxSolverSteps).parameter().range(1, 100000000)
          .describe("CVODE internal steps allowed per communication step; beyond it the step is discarded"),
      variable("initialHubAngle", vr::kInitialHubAngle, &V::initialHubAngle).parameter().unit("rad", "deg")
          .range(-1e3, 1e3).describe("Hub angle at the start time (arm at rest, undeformed)"),
      variable("torque", vr::kTorque, &V::torque).input().unit("N.m").range(-1e6, 1e6)
          .describe("Torque at the hub tau, held over each step"),
      variable("hubAngle", vr::kHubAngle, &V::hubAngle).output().unit("rad", "deg")
          .dependsOn({"initialHubAngle"}).describe("Hub angle theta"),
      variable("hubVelocity", vr::kHubVelocity, &V::hubVelocity).output().unit("rad/s", "deg/s")
          .describe("Hub angular velocity"),
      variable("tipDisplacement", vr::kTipDisplacement, &V::tipDisplacement).output().unit("m", "mm")
          .dependsOn({"initialHubAngle", "length", "hubRadius"})
          .describe("End-point displacement y(L) = (L + r) theta + w_n (seed eq 1, r = hubRadius)"),
      variable("tipDeflection", vr::kTipDeflection, &V::tipDeflection).output().unit("m", "mm")
          .describe("End-point elastic deflection w_n"),
      variable("tipVelocity", vr::kTipVelocity, &V::tipVelocity).output().unit("m/s")
          .describe("End-point velocity"),
      variable("tipAcceleration", vr::kTipAcceleration, &V::tipAcceleration).output().unit("m/s2")
          .dependsOn(with({"torque"}, kMassAndGeometry))
          .describe("End-point acceleration (what the tip accelerometer measures): depends directly on the torque"),
      variable("kineticEnergy", vr::kKineticEnergy, &V::kineticEnergy).output().unit("J")
          .describe("Kinetic energy 1/2 qDot' M qDot"),
      variable("potentialEnergy", vr::kPotentialEnergy, &V::potentialEnergy).output().unit("J")
          .describe("Strain energy 1/2 q' K q"),
      variable("totalHubAxisInertia", vr::kTotalHubAxisInertia, &V::totalHubAxisInertia).calculatedParameter()
          .unit("kg.m2").dependsOn({"payloadMass", "hubInertia", "payloadRotaryInertia", "hubRadius", "length",
                                    "width", "thickness", "density"})
          .describe("J = I_H + rho A ((L+r)^3 - r^3) / 3 + M_p (L+r)^2 + J_p"),
      variable("flexibleFrequency[1]", vr::kFrequency1, &V::flexibleFrequency1).calculatedParameter().unit("Hz")
          .dependsOn(kMassAndGeometry).describe("First flexible natural frequency (undamped)"),
      variable("flexibleFrequency[2]", vr::kFrequency2, &V::flexibleFrequency2).calculatedParameter().unit("Hz")
          .dependsOn(kMassAndGeometry).describe("Second flexible natural frequency"),
      variable("flexibleFrequency[3]", vr::kFrequency3, &V::flexibleFrequency3).calculatedParameter().unit("Hz")
          .dependsOn(kMassAndGeometry).describe("Third flexible natural frequency (0 when n = 1 has only two)"),
  });
  return table;
}

const char* kDocumentation = R"(<h2>Model</h2>
<p>A single-link flexible manipulator (Mohamed &amp; Tokhi 2001, seed 000): a Bernoulli-Euler beam pinned to a
rotating hub, discretised with <code>n = elementCount</code> Hermite-cubic elements (eqs 2-5), hub inertia and tip
payload in the mass matrix (eq 7), torque at the hub. Generalised coordinates
<code>q = [theta, w_1, theta_1, ..., w_n, theta_n]</code> after the pinned-hub conditions <code>w_0 = theta_0 = 0</code>;</p>
<pre>M qDDot + C qDot + K q = e_theta (torque - tau_c tanh(thetaDot / v_s))      (seed eq 6)</pre>
<p>The element mass matrix of element k is <code>rho A l / 420</code> times the matrix of eq 4 with the theta row
<code>[140 l^2 (3k^2-3k+1), 21 l (10k-7), 7 l^2 (5k-3), 21 l (10k-3), -7 l^2 (5k-2)]</code> (the general matrix printed
after eq 5 drops a factor l there). Payload: <code>1/2 M_p (L thetaDot + wDot_n)^2 + 1/2 J_p (thetaDot + thetaDot_n)^2</code>.
Damping (none by default) acts on the flexible modes only.</p>
<p>Each step holds the torque (zero-order hold). <code>stepper = exact</code> advances by the exact discretisation
<code>x(t+h) = Phi(h) x(t) + Gamma(h) torque</code> (matrix exponential, cached per step size); <code>cvode</code> uses
SUNDIALS CVODE (BDF, dense, analytic Jacobian) and is needed for Coulomb friction.</p>
<p>Outputs: <code>tipDisplacement = (L + r) theta + w_n</code> (eq 1; <code>r = hubRadius</code>, 0 in the seed), <code>tipAcceleration</code> depends directly on
the torque (declared in ModelStructure; its directional derivative is provided).</p>)";

md::ModelInfo plantInfo(const std::vector<md::VariableDeclaration>& declarations) {
  md::ModelInfo info = projectModelInfo(
      "FlexibleArm", "flexarm.FlexibleArm",
      "Single-link flexible manipulator: Bernoulli-Euler beam on a rotating hub, n Hermite-cubic finite "
      "elements, hub inertia and tip payload (Mohamed & Tokhi 2001)",
      declarations);
  info.capabilities.providesDirectionalDerivative = true;
  info.defaultExperiment.startTime = 0.0;
  info.defaultExperiment.stopTime = 3.0;
  info.defaultExperiment.stepSize = 1e-3;
  info.defaultExperiment.tolerance = 1e-8;
  md::SimpleType damping;
  damping.name = "flexarm.DampingModel";
  damping.type = md::VariableType::Enumeration;
  damping.items = {{"none", 1, "no structural damping (the seed)"},
                   {"rayleigh", 2, "alpha + beta omega^2 per flexible mode"},
                   {"modal", 3, "2 zeta omega per flexible mode"}};
  md::SimpleType stepper;
  stepper.name = "flexarm.Stepper";
  stepper.type = md::VariableType::Enumeration;
  stepper.items = {{"exact", 1, "zero-order-hold matrix exponential"}, {"cvode", 2, "SUNDIALS CVODE BDF"}};
  info.typeDefinitions = {damping, stepper};
  return info;
}

}  // namespace

const FmuDefinition& flexibleArmFmu() {
  static const FmuDefinition definition(
      plantInfo(plantTable().declarations()), plantTable().declarations(),
      [](const SlaveContext& context) { return std::make_unique<PlantSlave>(context); }, kDocumentation,
      // FMI 3.0: the first time derivative of every continuous output (PlantSlave::outputDerivative).
      md::Fmi3ExportOptions{{}, 1});
  return definition;
}

PlantSlave::PlantSlave(const SlaveContext& context) : SlaveWithVariables(plantTable()), context_(context) {
  const auto& decls = plantTable().declarations();
  for (std::size_t i = 0; i < decls.size(); ++i) {
    if (decls[i].name == "kineticEnergy") kineticEnergyIndex_ = i;
    if (decls[i].name == "potentialEnergy") potentialEnergyIndex_ = i;
  }
}

model::ArmParameters PlantSlave::armParameters() const {
  model::ArmParameters p;
  p.length = vars_.length;
  p.width = vars_.width;
  p.thickness = vars_.thickness;
  p.youngsModulus = vars_.youngsModulus;
  p.density = vars_.density;
  p.hubInertia = vars_.hubInertia;
  p.payloadMass = vars_.payloadMass;
  p.payloadRotaryInertia = vars_.payloadRotaryInertia;
  p.hubRadius = vars_.hubRadius;
  p.elementCount = vars_.elementCount;
  p.damping = vars_.dampingModel == 2   ? model::DampingModel::Rayleigh
              : vars_.dampingModel == 3 ? model::DampingModel::Modal
                                        : model::DampingModel::None;
  p.rayleighMassCoefficient = vars_.rayleighMassCoefficient;
  p.rayleighStiffnessCoefficient = vars_.rayleighStiffnessCoefficient;
  p.modalDampingRatio = vars_.modalDampingRatio;
  p.hubViscousFriction = vars_.hubViscousFriction;
  p.hubCoulombFriction = vars_.hubCoulombFriction;
  p.coulombVelocityScale = vars_.coulombVelocityScale;
  return p;
}

model::CvodeOptions PlantSlave::cvodeOptions() const {
  model::CvodeOptions o;
  o.relativeTolerance = setupTolerance_.value_or(vars_.relativeTolerance);
  o.absoluteTolerance = vars_.absoluteTolerance;
  o.maxStepsPerCall = vars_.maxSolverSteps;
  return o;
}

void PlantSlave::setupExperiment(const ExperimentSetup& setup) { setupTolerance_ = setup.tolerance; }

PlantSlave::Model& PlantSlave::modelForCurrentParameters(bool withIntegrator) {
  const model::ArmParameters p = armParameters();
  const auto kind = vars_.stepper == 2 ? model::StepperKind::Cvode : model::StepperKind::ExactZeroOrderHold;
  const bool sameArm = model_ && model_->parameters == p;
  if (!sameArm) {
    Model m;
    m.parameters = p;
    m.arm = std::make_unique<model::FlexibleArm>(p);  // validates, naming the parameter
    model_ = std::move(m);
  }
  if (withIntegrator && (!model_->integrator || model_->integrator->kind() != kind))
    model_->integrator = std::make_unique<model::ArmIntegrator>(*model_->arm, kind, cvodeOptions());
  return *model_;
}

Eigen::VectorXd PlantSlave::initialState(const model::FlexibleArm& arm) const {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(arm.stateSize());
  x(model::kHubAngleDof) = vars_.initialHubAngle;
  return x;
}

void PlantSlave::publishOutputs() {
  // Before initialisation ends the outputs are those of the initial state; then the integrator's,
  // in its own coordinates (O(n) for the exact stepper). The energies follow when read.
  const model::ArmOutputs y = initialized_ ? model_->integrator->motionOutputs(vars_.torque)
                                           : model_->arm->motionOutputs(initialState(*model_->arm), vars_.torque);
  vars_.hubAngle = y.hubAngle;
  vars_.hubVelocity = y.hubVelocity;
  vars_.tipDisplacement = y.tipDisplacement;
  vars_.tipDeflection = y.tipDeflection;
  vars_.tipVelocity = y.tipVelocity;
  vars_.tipAcceleration = y.tipAcceleration;
  energies_.reset();
}

double PlantSlave::getReal(std::size_t index) const {
  if (index == kineticEnergyIndex_ || index == potentialEnergyIndex_) {
    if (!energies_ && model_ && model_->arm) {
      if (initialized_) {
        energies_ = {model_->integrator->kineticEnergy(), model_->integrator->potentialEnergy()};
      } else {
        const Eigen::VectorXd x = initialState(*model_->arm);
        energies_ = {model_->arm->kineticEnergy(x), model_->arm->potentialEnergy(x)};
      }
    }
    if (energies_) return index == kineticEnergyIndex_ ? energies_->first : energies_->second;
  }
  return SlaveWithVariables::getReal(index);
}

void PlantSlave::publishCalculatedParameters() {
  const model::FlexibleArm& arm = *model_->arm;
  vars_.totalHubAxisInertia = model_->parameters.totalHubAxisInertia();
  const Eigen::VectorXd f = arm.flexibleFrequenciesHz();
  vars_.flexibleFrequency1 = f.size() > 0 ? f(0) : 0.0;
  vars_.flexibleFrequency2 = f.size() > 1 ? f(1) : 0.0;
  vars_.flexibleFrequency3 = f.size() > 2 ? f(2) : 0.0;
}

void PlantSlave::updateOutputs() {
  // Initialisation mode: the outputs follow the parameters and the initial state.
  if (!initialized_) {
    modelForCurrentParameters(false);
    publishCalculatedParameters();
  }
  publishOutputs();
}

void PlantSlave::exitInitialization() {
  Model& m = modelForCurrentParameters(true);
  m.integrator->startAtRest(vars_.initialHubAngle);
  initialized_ = true;
  publishCalculatedParameters();
  publishOutputs();
  if (context_.logModel) {
    std::ostringstream s;
    s << "arm with " << vars_.elementCount << " elements, J = " << vars_.totalHubAxisInertia
      << " kg m2, flexible frequencies " << vars_.flexibleFrequency1 << ", " << vars_.flexibleFrequency2 << ", "
      << vars_.flexibleFrequency3 << " Hz, stepper " << m.integrator->method();
    context_.logModel(s.str());
  }
}

void PlantSlave::doStep(double, double stepSize) {
  // Initialised here: the instance steps only after exitInitialization or after restoring a state
  // whose plant part is initialised (Instance::restoreState refuses any other pairing). The
  // integrator keeps the state at the step's start when the step fails.
  try {
    model_->integrator->advance(vars_.torque, stepSize);
  } catch (const Error& e) {
    if (e.code() == ErrorCode::SolverFailure || e.code() == ErrorCode::NotConverged) throw StepDiscarded(e.what());
    throw;
  }
  energies_.reset();
}

void PlantSlave::reset() {
  vars_ = PlantVariables{};
  model_.reset();
  energies_.reset();
  initialized_ = false;
  setupTolerance_.reset();
}

void PlantSlave::saveState(StateWriter& writer) const {
  writer.boolean(initialized_);
  writer.boolean(setupTolerance_.has_value());
  writer.f64(setupTolerance_.value_or(0.0));
  if (initialized_) {
    // In the integrator's own coordinates (modal or physical, fixed by the stepper parameter that
    // is saved with the variables): restored as they are, it continues bit for bit.
    const Eigen::VectorXd& x = model_->integrator->state();
    writer.doubles(x.data(), static_cast<std::size_t>(x.size()));
    const std::vector<double> history = model_->integrator->solverHistory();  // CVODE's, replayed on restore
    writer.doubles(history.data(), history.size());
  }
}

void PlantSlave::restoreState(StateReader& reader) {
  const bool initialized = reader.boolean();
  const bool hasTolerance = reader.boolean();
  const double tolerance = reader.f64();
  const std::optional<double> restoredTolerance = hasTolerance ? std::optional<double>(tolerance) : std::nullopt;
  energies_.reset();
  if (!initialized) {
    // A state from before initialisation: the variables (restored by the caller) are all there is.
    setupTolerance_ = restoredTolerance;
    initialized_ = false;
    return;
  }
  // The model of the restored parameters (reused when they did not change, which is the common
  // case of a rollback); a new one is only swapped in once it is complete.
  const std::optional<double> previousTolerance = setupTolerance_;
  setupTolerance_ = restoredTolerance;
  try {
    Model& m = modelForCurrentParameters(true);
    const std::vector<double> x = reader.doubles(static_cast<std::size_t>(m.arm->stateSize()));
    StateReader peek = reader;
    const std::uint64_t historyLength = peek.u64();
    const std::uint64_t longest = 2 + static_cast<std::uint64_t>(m.arm->stateSize()) +
                                  2 * model::CvodeStepper::kMaxStepsSinceRestart;
    if (historyLength > longest)
      throw Error(ErrorCode::Parse, "FMU state: the plant's solver history of " + std::to_string(historyLength) +
                                        " numbers is longer than any it saves (" + std::to_string(longest) + ")");
    const std::vector<double> history = reader.doubles(static_cast<std::size_t>(historyLength));
    m.integrator->restore(x, history);
  } catch (...) {
    setupTolerance_ = previousTolerance;
    throw;
  }
  initialized_ = true;
  publishCalculatedParameters();
  publishOutputs();
}

double PlantSlave::partialDerivative(std::size_t unknownIndex, std::size_t knownIndex) const {
  const auto& decls = plantTable().declarations();
  if (decls[knownIndex].valueReference != vr::kTorque || decls[knownIndex].type != md::VariableType::Real)
    throw Error(ErrorCode::Unsupported, "directional derivatives are provided with respect to 'torque' only");
  // Only the acceleration feeds through; every other output is a function of the state alone.
  if (decls[unknownIndex].valueReference == vr::kTipAcceleration && model_)
    return model_->arm->feedthrough(model::ArmOutput::TipAcceleration);
  return 0.0;
}

double PlantSlave::outputDerivative(std::size_t outputIndex, int order) const {
  if (order != 1) throw Error(ErrorCode::Unsupported, "only the first derivative is provided (maxOutputDerivativeOrder = 1)");
  if (!model_) throw Error(ErrorCode::InvalidState, "output derivatives need the model built at initialisation");
  // With the torque held over the step (model/arm_output_rates.hpp), at the state of the current
  // point in physical coordinates.
  const Eigen::VectorXd x = initialized_ ? model_->integrator->physicalState() : initialState(*model_->arm);
  const model::ArmOutputs rate = model::outputRates(*model_->arm, x, vars_.torque);
  switch (plantTable().declarations()[outputIndex].valueReference) {
    case vr::kHubAngle: return rate.hubAngle;
    case vr::kHubVelocity: return rate.hubVelocity;
    case vr::kTipDisplacement: return rate.tipDisplacement;
    case vr::kTipDeflection: return rate.tipDeflection;
    case vr::kTipVelocity: return rate.tipVelocity;
    case vr::kTipAcceleration: return rate.tipAcceleration;
    case vr::kKineticEnergy: return rate.kineticEnergy;
    case vr::kPotentialEnergy: return rate.potentialEnergy;
    default: break;
  }
  throw Error(ErrorCode::Unsupported, "'" + plantTable().declarations()[outputIndex].name + "' is not a continuous output");
}

}  // namespace flexarm::fmu
