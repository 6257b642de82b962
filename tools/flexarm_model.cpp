// flexarm-model: the arm model on its own. Prints the flexible natural frequencies of the arm for
// a payload and hub inertia, runs the bang-bang test of seed 000 (eq 17, sections 4-5) and writes
// the response as CSV.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <numbers>
#include <stdexcept>
#include <string>

#include "model/bang_bang_torque.hpp"
#include "common/error.hpp"
#include "model/flexible_arm.hpp"
#include "model/rig_gap_study.hpp"
#include "controllers/two_link_seed_figures.hpp"
#include "controllers/two_link_seed_comparison.hpp"
#include "model/two_link/arm.hpp"
#include "model/two_link/seed_pole_fit.hpp"
#include "model/simulation.hpp"

namespace {

using namespace flexarm::model;

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

struct Options {
  ArmParameters arm;
  BangBangTorque torque;
  StepperKind stepper = StepperKind::ExactZeroOrderHold;
  SimulationOptions simulation;
  std::string csvPath = "bang_bang_response.csv";
  int modes = 3;
  bool rigGap = false;
  bool twoLinkSeed = false;
  bool elementsGiven = false;
};

const char* kUsage =
    "usage: flexarm-model [options]\n"
    "  The single-link flexible arm of Mohamed & Tokhi (2001): natural frequencies and the\n"
    "  bang-bang response (seed eq 17). SI units throughout.\n"
    "options:\n"
    "  --payload-mass KG      tip payload M_p (default 0.02)\n"
    "  --hub-inertia KGM2     hub inertia I_H (default 5.8598e-4)\n"
    "  --elements N           finite elements, 1..200 (default 8)\n"
    "  --modes K              flexible modes to print (default 3)\n"
    "  --stepper exact|cvode  time stepper (default exact)\n"
    "  --step S               communication step (default 1e-3)\n"
    "  --stop S               stop time (default 3)\n"
    "  --torque R             bang-bang amplitude r in N m (default 0.3)\n"
    "  --csv FILE             response file (default bang_bang_response.csv)\n"
    "  --rig-gap              print the rig-gap study (issue 14, docs/rig_gap.md) as CSV and exit;\n"
    "                         32 elements unless --elements is given\n"
    "  --two-link-seed        print the two-link arm's fit to seed 002's poles, its root loci,\n"
    "                         Nyquist data, eq 62's spectra, the joint servo's response and the\n"
    "                         seed's numbers beside the model's, as CSV, and\n"
    "                         exit (docs/two_link.md; runs the three scenario loops, under a second)\n"
    "  --help                 this text\n";

double parseNumber(const char* flag, const char* text) {
  char* end = nullptr;
  const double value = std::strtod(text, &end);
  if (end == text || *end != '\0' || !std::isfinite(value))
    throw flexarm::Error(flexarm::ErrorCode::InvalidArgument,
                         std::string(flag) + ": '" + text + "' is not a finite number");
  return value;
}

Options parseArguments(int argc, char** argv) {
  Options o;
  o.arm.payloadMass = 0.02;
  o.arm.elementCount = 8;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    if (flag == "--help" || flag == "-h") {
      std::cout << kUsage;
      std::exit(0);
    }
    if (flag == "--rig-gap") {
      o.rigGap = true;
      continue;
    }
    if (flag == "--two-link-seed") {
      o.twoLinkSeed = true;
      continue;
    }
    if (i + 1 >= argc) throw flexarm::Error(flexarm::ErrorCode::InvalidArgument, flag + ": missing value (see --help)");
    const char* value = argv[++i];
    if (flag == "--payload-mass") o.arm.payloadMass = parseNumber(argv[i - 1], value);
    else if (flag == "--hub-inertia") o.arm.hubInertia = parseNumber(argv[i - 1], value);
    else if (flag == "--elements") {
      o.arm.elementCount = static_cast<int>(parseNumber(argv[i - 1], value));
      o.elementsGiven = true;
    }
    else if (flag == "--modes") o.modes = static_cast<int>(parseNumber(argv[i - 1], value));
    else if (flag == "--stepper") o.stepper = stepperKindFromString(value);
    else if (flag == "--step") o.simulation.stepSize = parseNumber(argv[i - 1], value);
    else if (flag == "--stop") o.simulation.stopTime = parseNumber(argv[i - 1], value);
    else if (flag == "--torque") o.torque.amplitude = parseNumber(argv[i - 1], value);
    else if (flag == "--csv") o.csvPath = value;
    else throw flexarm::Error(flexarm::ErrorCode::InvalidArgument, "unknown option '" + flag + "' (see --help)");
  }
  o.arm.validate();
  o.torque.validate();
  o.simulation.validate();
  return o;
}

void writeCsv(const std::string& path, const std::vector<TrajectorySample>& samples) {
  std::ofstream out(path);
  if (!out) throw flexarm::Error(flexarm::ErrorCode::Io, "cannot write '" + path + "'");
  out << "time,torque,hubAngle,hubVelocity,tipDisplacement,tipDeflection,tipVelocity,tipAcceleration,"
         "kineticEnergy,potentialEnergy\n";
  char line[512];
  for (const auto& s : samples) {
    const auto& y = s.outputs;
    std::snprintf(line, sizeof line, "%.6f,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", s.time, s.torque,
                  y.hubAngle, y.hubVelocity, y.tipDisplacement, y.tipDeflection, y.tipVelocity, y.tipAcceleration,
                  y.kineticEnergy, y.potentialEnergy);
    out << line;
  }
  if (!out) throw flexarm::Error(flexarm::ErrorCode::Io, "error while writing '" + path + "'");
}

void printSummary(const Options& o, const FlexibleArm& arm, const std::vector<TrajectorySample>& samples) {
  const Eigen::VectorXd f = arm.flexibleFrequenciesHz();
  std::printf("flexible arm: %d elements, payload %.4g kg, hub inertia %.5g kg m2, hub-axis inertia J = %.5g kg m2\n",
              arm.elementCount(), o.arm.payloadMass, o.arm.hubInertia, o.arm.totalHubAxisInertia());
  std::printf("flexible natural frequencies:");
  for (int i = 0; i < std::min<int>(o.modes, static_cast<int>(f.size())); ++i) std::printf(" %.3f Hz", f(i));
  std::printf("\n");
  const auto& t = o.torque;
  std::printf("bang-bang torque (seed eq 17): r = %g N m, a = %g s, b = %g s, c = %g s, %s stepper, h = %g s\n",
              t.amplitude, t.accelerationStart, t.switchTime, t.stopTime, toString(o.stepper), o.simulation.stepSize);
  double sumAngle = 0, sumTip = 0, tipMin = 1e300, tipMax = -1e300, undershoot = 0;
  int count = 0;
  for (const auto& s : samples) {
    if (s.time > t.accelerationStart && s.time < t.switchTime) undershoot = std::min(undershoot, s.outputs.tipDisplacement);
    if (s.time <= t.stopTime) continue;
    sumAngle += s.outputs.hubAngle;
    sumTip += s.outputs.tipDisplacement;
    tipMin = std::min(tipMin, s.outputs.tipDisplacement);
    tipMax = std::max(tipMax, s.outputs.tipDisplacement);
    ++count;
  }
  if (count == 0) {
    std::printf("  (stop time before c: no free motion to summarise)\n");
    return;
  }
  const double rigid = t.rigidBodyAngle(o.arm.totalHubAxisInertia());
  std::printf("  mean hub angle after c: %.3f deg (rigid body r(b-a)^2/J: %.3f deg)\n", sumAngle / count * kRadToDeg,
              rigid * kRadToDeg);
  std::printf("  mean end-point displacement after c: %.4f m (rigid body: %.4f m)\n", sumTip / count,
              rigid * o.arm.length);
  std::printf("  end-point residual vibration after c: %.2f mm peak to peak\n", (tipMax - tipMin) * 1e3);
  std::printf("  end-point undershoot after a: %.3f mm (non-minimum phase)\n", undershoot * 1e3);
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Options o = parseArguments(argc, argv);
    if (o.twoLinkSeed) {
      namespace tl = flexarm::model::two_link;
      namespace control = flexarm::control;
      const tl::TwoLinkParameters arm;  // the fitted arm
      std::cout << "# the fit (model/two_link/seed_pole_fit.hpp), from the aluminium-strip arm\n";
      tl::writeSeedPoleFitTable(std::cout, tl::fitSeedPoles(tl::aluminiumStripArm()));
      std::cout << "# root loci under the LQR weight (seed figure 4)\n";
      control::writeRootLoci(std::cout, tl::TwoLinkArm(arm), control::seedLqrWeights());
      std::cout << "# Nyquist (seed figure 5)\n";
      control::writeNyquist(std::cout, tl::TwoLinkArm(arm));
      const control::TwoLinkSeedLoopOptions loop = control::seedLoopOptions();
      std::cout << "# eq 62 read literally on the uncontrolled move\n";
      control::writeEq62Spectra(std::cout, tl::TwoLinkArm(arm), loop.move);
      std::cout << "# the joints under the scenarios' PD: base acceleration per unit torque against 1 / I_j\n";
      control::writeJointServo(std::cout, tl::TwoLinkArm(arm), loop.proportionalGain, loop.derivativeGain);
      std::cout << "# the links' first modes\n";
      control::writeFirstModes(std::cout, tl::TwoLinkArm(arm));
      const control::TwoLinkSeedRuns runs = control::runTwoLinkSeedScenarios(arm);
      std::cout << "# the seed's numbers beside the model's\n";
      control::writeSeedComparison(std::cout, control::seedComparison(arm, runs));
      std::cout << "# the seed's claims\n";
      control::writeSeedClaims(std::cout, control::seedClaims(arm, runs));
      return 0;
    }
    if (o.rigGap) {
      RigGapSettings settings;
      if (o.elementsGiven) settings.arm.elementCount = o.arm.elementCount;
      writeRigGapTable(std::cout, rigGapStudy(settings));
      return 0;
    }
    const FlexibleArm arm(o.arm);
    auto stepper = makeStepper(o.stepper, arm);
    const BangBangTorque torque = o.torque;
    const auto samples = simulate(arm, *stepper, [&](double time) { return torque.torqueAt(time); }, o.simulation);
    printSummary(o, arm, samples);
    writeCsv(o.csvPath, samples);
    std::printf("  wrote %zu rows to %s\n", samples.size(), o.csvPath.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "flexarm-model: %s\n", e.what());
    return 1;
  }
}
