// The performance figures of docs/performance.md, each measured in one run as a ratio or a rate
// (timings are never pass/fail):
//   - the plant library stepped in a bare loop against `flexarm run` of a plant-only system over
//     the same steps, without output and with its 8 outputs written to CSV every step;
//   - the closed loop plant + rig + LQR at a 1 kHz base step, without output and recording every
//     connected variable; the shipped lqr_30deg.ssd at its own rates;
//   - the exact plant step against the element count; the CVODE step and its accuracy;
//   - each FMU's binary size and the resident memory one instance adds.
// build/tests/bench/performance_bench [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "model/arm_integrator.hpp"
#include "model/bang_bang_torque.hpp"
#include "tools/importer/fmu_package.hpp"
#include "tools/master/run.hpp"
#include "tools/sweep/study.hpp"
#include "tools/sweep/sweep_command.hpp"

namespace fs = std::filesystem;
using namespace flexarm;

namespace {

fs::path fmuFile(const std::string& id) { return fs::path(FLEXARM_FMU_OUTPUT_DIR) / (id + ".fmu"); }
fs::path scenario(const std::string& name) { return fs::path(FLEXARM_SCENARIO_DIR) / name; }

double seconds(std::chrono::steady_clock::duration d) { return std::chrono::duration<double>(d).count(); }

template <class Body>
double timed(Body&& body) {
  const auto start = std::chrono::steady_clock::now();
  body();
  return seconds(std::chrono::steady_clock::now() - start);
}

model::ArmParameters rigArm(int elements) {
  model::ArmParameters p;
  p.payloadMass = 0.02;
  p.elementCount = elements;
  return p;
}

// The plant alone, its torque a constant unconnected input set on the command line.
fs::path plantOnlySystem() {
  const fs::path file = fs::temp_directory_path() / ("flexarm_bench_plant_" + std::to_string(getpid()) + ".ssd");
  std::ofstream(file) << R"(<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" version="1.0" name="plantOnly">
  <ssd:System name="plantOnly">
    <ssd:Elements>
      <ssd:Component name="plant" type="application/x-fmu-sharedlibrary" source=")"
                      << fmuFile("FlexibleArm").string() << R"(">
        <ssd:Connectors><ssd:Connector name="torque" kind="input"><ssc:Real/></ssd:Connector></ssd:Connectors>
      </ssd:Component>
    </ssd:Elements>
  </ssd:System>
</ssd:SystemStructureDescription>
)";
  return file;
}

const char* kPlantOutputs =
    "plant.hubAngle,plant.hubVelocity,plant.tipDisplacement,plant.tipDeflection,plant.tipVelocity,"
    "plant.tipAcceleration,plant.kineticEnergy,plant.potentialEnergy";

master::RunReport run(master::RunOptions options) {
  master::RunHooks hooks;
  hooks.fmuLog = [](const importer::LogMessage&) {};
  return master::runSystem(options, hooks);
}

// The library loop and the master over the same 10^6 steps of 1 ms (n = 8): the start-up of each
// (building the model; unzipping, loading and initialising the FMU) is included in its time.
void plantLoopAgainstTheMaster(benchmark::State& state) {
  constexpr long kSteps = 1000000;
  const fs::path system = plantOnlySystem();
  const fs::path csv = fs::temp_directory_path() / ("flexarm_bench_plant_" + std::to_string(getpid()) + ".csv");
  for (auto _ : state) {
    double sink = 0.0;
    const double bare = timed([&] {
      const model::FlexibleArm arm(rigArm(8));
      model::ArmIntegrator integrator(arm, model::StepperKind::ExactZeroOrderHold);
      integrator.startAtRest(0.0);
      for (long k = 0; k < kSteps; ++k) {
        integrator.advance(0.05, 1e-3);
        const model::ArmOutputs y = integrator.motionOutputs(0.05);  // the 8 outputs, as the FMU gives them
        sink += y.hubAngle + y.hubVelocity + y.tipDisplacement + y.tipDeflection + y.tipVelocity +
                y.tipAcceleration + integrator.kineticEnergy() + integrator.potentialEnergy();
      }
    });
    benchmark::DoNotOptimize(sink);
    master::RunOptions o;
    o.systemFile = system;
    o.stopTime = static_cast<double>(kSteps) * 1e-3;
    o.stepSize = 1e-3;
    o.assignments = {"plant.torque=0.05"};
    o.writeOutput = false;
    const double noOutput = timed([&] { run(o); });
    o.writeOutput = true;
    o.outputFile = csv;
    o.record = kPlantOutputs;
    const double withCsv = timed([&] { run(o); });
    state.counters["bare ns/step"] = bare / kSteps * 1e9;
    state.counters["master/bare, no output"] = noOutput / bare;
    state.counters["master/bare, 8 outputs to CSV"] = withCsv / bare;
  }
  fs::remove(system);
  fs::remove(csv);
}
BENCHMARK(plantLoopAgainstTheMaster)->Unit(benchmark::kMillisecond)->Iterations(3);

// Plant, rig and LQR at a 1 ms base step, the controller every step (both sides with a one-sample
// computation delay), 20 s simulated.
void closedLoopAtOneKilohertz(benchmark::State& state) {
  const bool record = state.range(0) != 0;
  const fs::path csv = fs::temp_directory_path() / ("flexarm_bench_1khz_" + std::to_string(getpid()) + ".csv");
  master::RunOptions o;
  o.systemFile = scenario("lqr_30deg.ssd");
  o.stopTime = 20.0;
  o.stepSize = 1e-3;
  o.stepMultiples = {{"controller", 1}};
  o.assignments = {"rig.oneSampleDelay=true", "controller.oneSampleDelay=true"};
  o.writeOutput = record;  // recording: the default columns, every connected variable and output
  if (record) o.outputFile = csv;
  for (auto _ : state) {
    const master::RunReport r = run(o);
    state.counters["real-time factor"] = (r.stopTime - r.startTime) / r.wallSeconds;
  }
  fs::remove(csv);
}
BENCHMARK(closedLoopAtOneKilohertz)->ArgName("recorded")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(3);

// The shipped scenario as a user runs it (plant and rig at 10 kHz, the controller at 1 kHz), with
// its default output.
void shippedLqrScenario(benchmark::State& state) {
  const fs::path csv = fs::temp_directory_path() / ("flexarm_bench_lqr_" + std::to_string(getpid()) + ".csv");
  master::RunOptions o;
  o.systemFile = scenario("lqr_30deg.ssd");
  o.outputFile = csv;
  for (auto _ : state) {
    const master::RunReport r = run(o);
    state.counters["real-time factor"] = (r.stopTime - r.startTime) / r.wallSeconds;
  }
  fs::remove(csv);
}
BENCHMARK(shippedLqrScenario)->Unit(benchmark::kMillisecond)->Iterations(3);

// The exact plant step (the FMU's integrator) against the element count.
void exactPlantStep(benchmark::State& state) {
  const model::FlexibleArm arm(rigArm(static_cast<int>(state.range(0))));
  model::ArmIntegrator integrator(arm, model::StepperKind::ExactZeroOrderHold);
  integrator.startAtRest(0.0);
  integrator.advance(0.0, 1e-3);  // the discretisation is computed once per step size
  const model::BangBangTorque torque{0.3, 0.2, 0.5, 0.8};
  long k = 0;
  for (auto _ : state) {
    integrator.advance(torque.torqueAt(static_cast<double>(k % 3000) * 1e-3), 1e-3);
    benchmark::DoNotOptimize(integrator.state().data());
    ++k;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(exactPlantStep)->ArgName("n")->Arg(1)->Arg(8)->Arg(32)->Arg(100)->Arg(200);

// CVODE at n = 8 and its default tolerance over the 3 s bang-bang run at 1 ms, and its largest
// error against the exact stepper for every output, relative to the output's range.
void cvodePlantStep(benchmark::State& state) {
  const model::FlexibleArm arm(rigArm(8));
  const model::BangBangTorque torque{0.3, 0.2, 0.5, 0.8};
  for (auto _ : state) {
    model::ArmIntegrator exact(arm, model::StepperKind::ExactZeroOrderHold), cvode(arm, model::StepperKind::Cvode);
    exact.startAtRest(0.0);
    cvode.startAtRest(0.0);
    std::vector<std::array<double, 8>> a, b;
    const auto sample = [](model::ArmIntegrator& i, double u) {
      const model::ArmOutputs y = i.motionOutputs(u);
      return std::array<double, 8>{y.hubAngle,     y.hubVelocity,      y.tipDisplacement,  y.tipDeflection,
                                   y.tipVelocity,  y.tipAcceleration,  i.kineticEnergy(), i.potentialEnergy()};
    };
    double cvodeSeconds = 0.0;
    for (int k = 0; k < 3000; ++k) {
      const double u = torque.torqueAt(k * 1e-3);
      exact.advance(u, 1e-3);
      cvodeSeconds += timed([&] { cvode.advance(u, 1e-3); });
      a.push_back(sample(exact, u));
      b.push_back(sample(cvode, u));
    }
    state.counters["real-time factor"] = 3.0 / cvodeSeconds;
    const char* names[8] = {"hubAngle", "hubVelocity", "tipDisplacement", "tipDeflection",
                            "tipVelocity", "tipAcceleration", "kineticEnergy", "potentialEnergy"};
    for (int o = 0; o < 8; ++o) {
      double lo = a[0][o], hi = a[0][o], worst = 0.0;
      for (std::size_t k = 0; k < a.size(); ++k) {
        lo = std::min(lo, a[k][o]);
        hi = std::max(hi, a[k][o]);
        worst = std::max(worst, std::abs(a[k][o] - b[k][o]));
      }
      state.counters[std::string("error/range ") + names[o]] = worst / (hi - lo);
    }
  }
}
BENCHMARK(cvodePlantStep)->Unit(benchmark::kMillisecond)->Iterations(1);

// Studies: cases per second of a 20-case payload sweep of the shipped LQR scenario with one and two
// worker threads, and the per-case overhead (reset, parameters, initialisation: a case without
// simulation) against a whole 2.5 s case.
void sweepThroughput(benchmark::State& state) {
  const int jobs = static_cast<int>(state.range(0));
  const master::LoadedSystem system = master::loadSystem(scenario("lqr_30deg.ssd"));
  master::SweepCommand command;
  command.run.systemFile = scenario("lqr_30deg.ssd");
  command.vary = {"plant.payloadMass=0:0.005:0.095"};
  const fs::path out = fs::temp_directory_path() / ("flexarm_bench_sweep_" + std::to_string(getpid()) + ".csv");
  command.output = out;
  sweep::StudySpec spec = sweep::studySpecOf(command, system);
  spec.jobs = jobs;
  sweep::StudySpec setupOnly = spec;
  setupOnly.cases.simulate = false;
  setupOnly.cases.metrics = {sweep::parseMetric("f1=value(plant.flexibleFrequency[1])")};
  for (auto _ : state) {
    const sweep::StudyReport whole = sweep::runStudy(system, spec);
    const sweep::StudyReport setup = sweep::runStudy(system, setupOnly);
    state.counters["cases/s"] = static_cast<double>(whole.ran) / whole.seconds;
    state.counters["per-case overhead"] = setup.seconds / whole.seconds;
  }
  fs::remove(out);
}
BENCHMARK(sweepThroughput)->ArgName("jobs")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(3);

long residentKiB() {
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  statm >> pages >> resident;
  return resident * sysconf(_SC_PAGESIZE) / 1024;
}

// Binary size, and the resident memory that loading the FMU and one initialised instance add.
void fmuFootprint(benchmark::State& state) {
  static const char* kIds[] = {"FlexibleArm", "RigAdapter", "LqrController", "ComputedTorqueController",
                               "BangBangTorque", "TwoLinkArm", "TwoLinkComputedTorque", "TwoLinkLqr"};
  const std::string id = kIds[state.range(0)];
  for (auto _ : state) {
    const long before = residentKiB();
    const importer::FmuPackage package(fmuFile(id));
    auto instance = package.instantiate("bench", false, [](const importer::LogMessage&) {});
    instance.setupExperiment(std::nullopt, 0.0, std::nullopt);
    instance.enterInitializationMode();
    instance.exitInitializationMode();
    state.counters["resident KiB added"] = static_cast<double>(residentKiB() - before);
    state.counters["binary KiB"] =
        static_cast<double>(fs::file_size(package.unpackedFolder() / "binaries/linux64" / (id + ".so"))) / 1024.0;
    state.counters[".fmu KiB"] = static_cast<double>(fs::file_size(fmuFile(id))) / 1024.0;
    state.SetLabel(id);
  }
}
BENCHMARK(fmuFootprint)->DenseRange(0, 7)->Iterations(1);

}  // namespace
