#include "fmu/rig_adapter/rig_adapter_slave.hpp"

#include <cmath>
#include <sstream>

namespace flexarm::fmu {
namespace {

using V = RigAdapterVariables;

namespace vr {
constexpr std::uint32_t kSamplePeriod = 1, kComputationTime = 2, kDacRange = 3, kAmplifierGain = 4, kCurrentLimit = 5,
                        kTorqueConstant = 6, kTachSensitivity = 7, kTachNoise = 8, kAccelSensitivity = 9,
                        kAccelNoise = 10, kAdcRange = 11;
constexpr std::uint32_t kTorqueCommand = 20, kHubAngle = 21, kHubVelocity = 22, kTipAcceleration = 23;
constexpr std::uint32_t kTorque = 30, kMotorCurrent = 31, kMeasuredHubAngle = 32, kMeasuredHubVelocity = 33,
                        kMeasuredTipAcceleration = 34;
constexpr std::uint32_t kEncoderResolution = 40, kTorqueResolution = 41, kMaximumTorque = 42;
// Integer space.
constexpr std::uint32_t kDacBits = 1, kEncoderPulses = 2, kEncoderQuadrature = 3, kAdcBits = 4, kNoiseSeed = 5,
                        kEncoderCount = 10;
// Boolean space.
constexpr std::uint32_t kOneSampleDelay = 1, kSaturated = 2;
}  // namespace vr

const std::vector<std::string> kActuation = {"dacBits", "dacRange", "amplifierGain", "currentLimit", "torqueConstant"};

const VariableTable<V>& rigTable() {
  static const VariableTable<V> table({
      variable("samplePeriod", vr::kSamplePeriod, &V::samplePeriod).parameter().unit("s", "ms").range(1e-6, 1)
          .describe("Sampling period of the converters (1 kHz: the seed gives no figure; ten times its third mode)"),
      variable("computationTime", vr::kComputationTime, &V::computationTime).parameter().unit("s", "ms")
          .range(0, 1).describe("From a sampling instant to the D/A update (A/D conversion and computing)"),
      variable("oneSampleDelay", vr::kOneSampleDelay, &V::oneSampleDelay).parameter()
          .describe("The D/A update waits for the next sampling instant (one-sample computation delay)"),
      variable("dacBits", vr::kDacBits, &V::dacBits).parameter().range(2, 24).describe("D/A resolution (RTI-815: 12 bits)"),
      variable("dacRange", vr::kDacRange, &V::dacRange).parameter().unit("V").range(1e-3, 1e3)
          .describe("D/A bipolar range +-dacRange (RTI-815: 10 V)"),
      variable("amplifierGain", vr::kAmplifierGain, &V::amplifierGain).parameter().unit("A/V").range(1e-6, 1e3)
          .describe("LA5600 linear amplifier: motor current per input volt"),
      variable("currentLimit", vr::kCurrentLimit, &V::currentLimit).parameter().unit("A").range(1e-6, 1e4)
          .describe("Amplifier current limit"),
      variable("torqueConstant", vr::kTorqueConstant, &V::torqueConstant).parameter().unit("N.m/A").range(1e-6, 1e2)
          .describe("U9M4AT motor torque constant K_t"),
      variable("encoderPulses", vr::kEncoderPulses, &V::encoderPulses).parameter().range(1, 1000000)
          .describe("Shaft encoder pulses per revolution (seed: 2048)"),
      variable("encoderQuadrature", vr::kEncoderQuadrature, &V::encoderQuadrature).parameter().range(1, 4)
          .describe("Edges counted per pulse: 1, 2 or 4"),
      variable("tachometerSensitivity", vr::kTachSensitivity, &V::tachometerSensitivity).parameter().unit("V.s/rad")
          .range(1e-9, 1e6).describe("Tachometer with conditioning: volts per rad/s"),
      variable("tachometerNoise", vr::kTachNoise, &V::tachometerNoise).parameter().unit("V").range(0, 1e3)
          .describe("Tachometer noise, V rms"),
      variable("accelerometerSensitivity", vr::kAccelSensitivity, &V::accelerometerSensitivity).parameter()
          .unit("V.s2/m").range(1e-9, 1e6).describe("303A03 accelerometer with conditioner: volts per m/s2 (1 V/g)"),
      variable("accelerometerNoise", vr::kAccelNoise, &V::accelerometerNoise).parameter().unit("V").range(0, 1e3)
          .describe("Accelerometer noise, V rms"),
      variable("adcBits", vr::kAdcBits, &V::adcBits).parameter().range(2, 24).describe("A/D resolution (RTI-815: 12 bits)"),
      variable("adcRange", vr::kAdcRange, &V::adcRange).parameter().unit("V").range(1e-3, 1e3)
          .describe("A/D bipolar range +-adcRange"),
      variable("noiseSeed", vr::kNoiseSeed, &V::noiseSeed).parameter().range(0, 2147483647)
          .describe("Seed of the sensor noise (the same seed gives the same noise)"),
      variable("torqueCommand", vr::kTorqueCommand, &V::torqueCommand).input().unit("N.m").range(-1e6, 1e6)
          .describe("Torque the control computer asks for, written to the D/A at the sampling instants"),
      variable("hubAngle", vr::kHubAngle, &V::hubAngle).input().unit("rad", "deg").range(-1e6, 1e6)
          .describe("Hub angle of the arm (encoder shaft)"),
      variable("hubVelocity", vr::kHubVelocity, &V::hubVelocity).input().unit("rad/s", "deg/s").range(-1e6, 1e6)
          .describe("Hub velocity of the arm (tachometer shaft)"),
      variable("tipAcceleration", vr::kTipAcceleration, &V::tipAcceleration).input().unit("m/s2").range(-1e9, 1e9)
          .describe("End-point acceleration of the arm (accelerometer)"),
      variable("torque", vr::kTorque, &V::torque).output().discrete().unit("N.m")
          .describe("Motor torque on the hub: D/A code -> amplifier (limited) -> K_t; changes computationTime after a sample"),
      variable("motorCurrent", vr::kMotorCurrent, &V::motorCurrent).output().discrete().unit("A")
          .describe("Amplifier output current"),
      variable("measuredHubAngle", vr::kMeasuredHubAngle, &V::measuredHubAngle).output().discrete().unit("rad", "deg")
          .dependsOn({"hubAngle"}).describe("Encoder count times its resolution, held between samples"),
      variable("measuredHubVelocity", vr::kMeasuredHubVelocity, &V::measuredHubVelocity).output().discrete()
          .unit("rad/s", "deg/s").dependsOn({"hubVelocity"}).describe("Tachometer through the A/D, in rad/s"),
      variable("measuredTipAcceleration", vr::kMeasuredTipAcceleration, &V::measuredTipAcceleration).output()
          .discrete().unit("m/s2").dependsOn({"tipAcceleration"}).describe("Accelerometer through the A/D, in m/s2"),
      variable("encoderCount", vr::kEncoderCount, &V::encoderCount).output().dependsOn({"hubAngle"})
          .describe("Encoder counter (16 bits, saturating)"),
      variable("saturated", vr::kSaturated, &V::saturated).output()
          .describe("The last command exceeded the D/A range or the current limit"),
      variable("encoderResolution", vr::kEncoderResolution, &V::encoderResolution).calculatedParameter()
          .unit("rad", "deg").dependsOn({"encoderPulses", "encoderQuadrature"})
          .describe("2 pi / (encoderPulses * encoderQuadrature)"),
      variable("torqueResolution", vr::kTorqueResolution, &V::torqueResolution).calculatedParameter().unit("N.m")
          .dependsOn(kActuation).describe("Torque of one D/A code"),
      variable("maximumTorque", vr::kMaximumTorque, &V::maximumTorque).calculatedParameter().unit("N.m")
          .dependsOn(kActuation).describe("Largest torque the D/A range and the current limit allow"),
  });
  return table;
}

const char* kDocumentation = R"(<h2>Model</h2>
<p>The experimental rig of Mohamed &amp; Tokhi (2001), seed 000 section 5.1 and Figure 12, as a sampled-data element
between a controller and the arm. At each sampling instant <code>t_j = t0 + j samplePeriod</code>:</p>
<ul><li>hub angle: shaft encoder of <code>encoderPulses</code> pulses per revolution, counted
<code>encoderQuadrature</code> times per pulse, <code>counts = floor(angle / resolution)</code>;</li>
<li>hub velocity: tachometer (<code>tachometerSensitivity</code> V per rad/s) plus Gaussian noise, then the A/D;</li>
<li>end-point acceleration: accelerometer (<code>accelerometerSensitivity</code> V per m/s2) plus noise, then the A/D;</li>
<li>actuation: the torque command becomes a D/A code <code>round(torque / (K_t gain) / LSB)</code>, the amplifier
gives <code>current = gain * volts</code> limited to <code>currentLimit</code>, the motor <code>K_t * current</code>.
The new torque acts <code>computationTime</code> after the sample (or one sample later).</li></ul>
<p>Converters quantise to the nearest code and saturate at their range. Between instants everything is held.
The measured outputs follow the sensor inputs at a sampling instant (the A/D is instantaneous); the torque never
depends on the command at the same instant, which keeps controller loops free of algebraic loops. The noise is a
pure function of (noiseSeed, sample index): a restored FMU state replays the same noise.</p>
<p>Defaults, where the seed names a device without figures: 12-bit +-10 V converters (RTI-815), 1 A/V amplifier
limited to 10 A, K_t = 0.0341 N m/A (U9M4 family), so +-0.341 N m full scale; tachometer 1 V per rad/s; accelerometer
1 V/g after a x100 conditioner (303A03: 10 mV/g).</p>)";

}  // namespace

const FmuDefinition& rigAdapterFmu() {
  static const FmuDefinition definition(
      [] {
        md::ModelInfo info = projectModelInfo(
            "RigAdapter", "flexarm.RigAdapter",
            "The flexible-manipulator rig between controller and arm: D/A, amplifier, motor, shaft encoder, "
            "tachometer and accelerometer with quantisation, saturation, sampling and noise",
            rigTable().declarations());
        info.defaultExperiment.startTime = 0.0;
        info.defaultExperiment.stopTime = 1.0;
        info.defaultExperiment.stepSize = 1e-4;
        return info;
      }(),
      rigTable().declarations(),
      [](const SlaveContext& context) { return std::make_unique<RigAdapterSlave>(context); }, kDocumentation,
      // FMI 3.0: the converters' sampling instants as a time-based periodic clock (fmi3_export.hpp).
      md::Fmi3ExportOptions{{{"sampleClock", "samplePeriod",
                              "The converters' sampling instants t_start + k samplePeriod: the sensors are sampled "
                              "and the torque command is taken (the D/A follows computationTime later)"}}});
  return definition;
}

RigAdapterSlave::RigAdapterSlave(const SlaveContext& context) : SlaveWithVariables(rigTable()), context_(context) {}

model::RigConfiguration RigAdapterSlave::configuration() const {
  model::RigConfiguration c;
  c.samplePeriod = vars_.samplePeriod;
  c.computationTime = vars_.computationTime;
  c.oneSampleDelay = vars_.oneSampleDelay;
  c.actuator.dac.bits = vars_.dacBits;
  c.actuator.dac.range = vars_.dacRange;
  c.actuator.amplifierGain = vars_.amplifierGain;
  c.actuator.currentLimit = vars_.currentLimit;
  c.actuator.torqueConstant = vars_.torqueConstant;
  c.encoder.pulsesPerRevolution = vars_.encoderPulses;
  c.encoder.quadrature = vars_.encoderQuadrature;
  c.tachometer.sensitivity = vars_.tachometerSensitivity;
  c.tachometer.noise = vars_.tachometerNoise;
  c.tachometer.adc.bits = vars_.adcBits;
  c.tachometer.adc.range = vars_.adcRange;
  c.accelerometer.sensitivity = vars_.accelerometerSensitivity;
  c.accelerometer.noise = vars_.accelerometerNoise;
  c.accelerometer.adc.bits = vars_.adcBits;
  c.accelerometer.adc.range = vars_.adcRange;
  c.noiseSeed = static_cast<std::uint64_t>(vars_.noiseSeed);
  return c;
}

model::RigInputs RigAdapterSlave::inputs() const {
  return {vars_.torqueCommand, vars_.hubAngle, vars_.hubVelocity, vars_.tipAcceleration};
}

model::RigAdapter& RigAdapterSlave::adapter() {
  if (!time_.initialized) {
    const model::RigConfiguration c = configuration();
    const bool same = adapter_ && c == builtFrom_;
    if (!same) {
      adapter_.emplace(c, time_.start);  // validates, naming the parameter
      builtFrom_ = c;
    }
  }
  return *adapter_;
}

void RigAdapterSlave::publish() {
  const model::RigAdapter& a = *adapter_;
  const auto& m = a.measurements();
  vars_.torque = a.torque();
  vars_.motorCurrent = a.motorCurrent();
  vars_.measuredHubAngle = m.hubAngle;
  vars_.measuredHubVelocity = m.hubVelocity;
  vars_.measuredTipAcceleration = m.tipAcceleration;
  vars_.encoderCount = static_cast<std::int32_t>(m.encoderCount);
  vars_.saturated = a.saturated();
  const model::RigConfiguration& c = builtFrom_;
  vars_.encoderResolution = c.encoder.resolution();
  vars_.torqueResolution = c.actuator.torqueConstant * c.actuator.amplifierGain * c.actuator.dac.lsb();
  vars_.maximumTorque = c.actuator.torqueConstant *
                        std::min(c.actuator.currentLimit, c.actuator.amplifierGain * c.actuator.dac.range);
}

void RigAdapterSlave::updateOutputs() {
  adapter().observe(time_.now, inputs());
  publish();
}

void RigAdapterSlave::exitInitialization() {
  adapter().observe(time_.now, inputs());
  time_.initialized = true;
  publish();
  if (context_.logModel) {
    std::ostringstream s;
    s << "rig: sample period " << vars_.samplePeriod << " s, encoder resolution " << vars_.encoderResolution
      << " rad, torque resolution " << vars_.torqueResolution << " N m, full scale " << vars_.maximumTorque << " N m";
    context_.logModel(s.str());
  }
}

void RigAdapterSlave::doStep(double currentTime, double stepSize) {
  adapter_->advance(currentTime, stepSize, inputs());
  time_.now = currentTime + stepSize;
}

void RigAdapterSlave::reset() {
  vars_ = RigAdapterVariables{};
  adapter_.reset();
  time_ = SlaveTime{};
}

void RigAdapterSlave::saveState(StateWriter& w) const {
  time_.save(w);
  if (!time_.initialized) return;
  const auto s = adapter_->state();
  w.u64(static_cast<std::uint64_t>(s.nextSample));
  w.u64(static_cast<std::uint64_t>(s.measured.encoderCount));
  w.f64(s.measured.hubAngle);
  w.f64(s.measured.hubVelocity);
  w.f64(s.measured.tipAcceleration);
  w.u64(static_cast<std::uint64_t>(s.dacCode));
  w.boolean(s.pending);
  w.u64(static_cast<std::uint64_t>(s.pendingCode));
  w.f64(s.pendingTime);
  w.boolean(s.saturated);
}

void RigAdapterSlave::restoreState(StateReader& r) {
  const SlaveTime restored = SlaveTime::read(r);
  if (!restored.initialized) {
    time_ = restored;
    adapter_.reset();
    return;
  }
  model::RigAdapter::State s;
  s.nextSample = static_cast<std::int64_t>(r.u64());
  s.measured.encoderCount = static_cast<std::int64_t>(r.u64());
  s.measured.hubAngle = r.f64();
  s.measured.hubVelocity = r.f64();
  s.measured.tipAcceleration = r.f64();
  s.dacCode = static_cast<std::int64_t>(r.u64());
  s.pending = r.boolean();
  s.pendingCode = static_cast<std::int64_t>(r.u64());
  s.pendingTime = r.f64();
  s.saturated = r.boolean();
  model::RigAdapter rebuilt(configuration(), restored.start);  // from the restored parameters
  rebuilt.restore(s);
  adapter_.emplace(rebuilt);
  builtFrom_ = configuration();
  time_ = restored;
  publish();
}

}  // namespace flexarm::fmu
