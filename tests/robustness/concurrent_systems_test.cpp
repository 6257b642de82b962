// Threads: 8 closed-loop systems (plant + rig + LQR controller, the shipped lqr_30deg.ssd, each
// with its own reference angle and payload so that no two agree by accident) run at the same time
// in 8 threads for 10 s simulated, through the master library, and must give results identical,
// bit for bit, to the same 8 systems run one after another. Any state shared between instances
// or threads (a static in a model, a global in an FMU, the logger, the noise generator, a cache)
// would make a concurrent result differ.
//
// Two ways of sharing the FMUs: every system loads its own packages (runSystem: one unzip and one
// dlopen per system, so separate copies of each binary), and all systems run on one LoadedSystem,
// so that the 8 instances of each FMU share one loaded binary (the case that catches globals).
// The two-link arm's closed loop (two_link_lqr.ssd: TwoLinkArm, TwoLinkComputedTorque and
// TwoLinkLqr, each system its own payload) runs the second way for 0.2 s, 0.15 s of CPU per system
// and mode, 2.5 s in all (its plant's steps are the dearest of the project's).
// FLEXARM_THREAD_SYSTEMS and FLEXARM_THREAD_SECONDS set the number of systems and the simulated
// seconds of the LQR loop (tools/setup.sh --soak runs them short to test itself).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <exception>
#include <numbers>
#include <sstream>
#include <thread>

#include "robustness_support.hpp"
#include "tools/importer/temporary_folder.hpp"
#include "tools/master/assignment.hpp"
#include "tools/master/master.hpp"
#include "tools/master/recorder.hpp"
#include "tools/master/run.hpp"
#include "common/number_text.hpp"

namespace flexarm::robustness {
namespace {

int systemCount() { return static_cast<int>(countFromEnvironment("FLEXARM_THREAD_SYSTEMS", 8, 2, 256)); }
double lqrStopTime() { return static_cast<double>(countFromEnvironment("FLEXARM_THREAD_SECONDS", 10, 1, 100000)); }
constexpr double kTwoLinkStopTime = 0.2;

std::filesystem::path lqrScenario() { return std::filesystem::path(FLEXARM_SCENARIO_DIR) / "lqr_30deg.ssd"; }
std::filesystem::path twoLinkScenario() { return std::filesystem::path(FLEXARM_SCENARIO_DIR) / "two_link_lqr.ssd"; }

// System i: a move of 10 + 5 i degrees with a payload of 10 + 5 i grams.
std::vector<std::string> assignmentsOf(int i) {
  const double angle = (10.0 + 5.0 * i) * std::numbers::pi / 180.0;
  return {"controller.referenceAngle=" + shortestNumber(angle), "plant.payloadMass=" + shortestNumber(0.010 + 0.005 * i)};
}

// Two-link system i: a payload of 50 + 10 i grams (the scenario's plant carries 100 g).
std::vector<std::string> twoLinkAssignmentsOf(int i) { return {"plant.payloadMass=" + shortestNumber(0.05 + 0.01 * i)}; }

// Runs fn(i) for every system, in 8 threads or one after another; rethrows the first failure.
template <class Fn>
void forEachSystem(bool concurrently, Fn fn) {
  std::vector<std::exception_ptr> errors(systemCount());
  auto guarded = [&](int i) {
    try {
      fn(i);
    } catch (...) {
      errors[static_cast<std::size_t>(i)] = std::current_exception();
    }
  };
  if (concurrently) {
    std::vector<std::thread> threads;
    for (int i = 0; i < systemCount(); ++i) threads.emplace_back(guarded, i);
    for (auto& t : threads) t.join();
  } else {
    for (int i = 0; i < systemCount(); ++i) guarded(i);
  }
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
}

std::string readFile(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(ConcurrentSystems, EightSystemsWithTheirOwnPackagesInThreadsWriteTheSameBytesAsOneAfterAnother) {
  const importer::TemporaryFolder folder("flexarm-threads-test-");
  auto runAll = [&](bool concurrently, const std::string& tag) {
    std::vector<std::string> csv(systemCount());
    forEachSystem(concurrently, [&](int i) {
      master::RunOptions options;
      options.systemFile = lqrScenario();
      options.stopTime = lqrStopTime();
      options.assignments = assignmentsOf(i);
      options.outputFile = folder.path() / (tag + std::to_string(i) + ".csv");
      options.outputInterval = 1e-3;  // every controller sample
      const master::RunReport report = master::runSystem(options);
      if (report.steps != report.stepCount) throw std::runtime_error("system " + std::to_string(i) + " stopped early");
      csv[static_cast<std::size_t>(i)] = readFile(*options.outputFile);
    });
    return csv;
  };
  const std::vector<std::string> sequential = runAll(false, "sequential");
  const std::vector<std::string> concurrent = runAll(true, "concurrent");
  for (int i = 0; i < systemCount(); ++i) {
    const auto& s = sequential[static_cast<std::size_t>(i)];
    // A header and a row per 1 ms, t = 0 included, of %.17g values: the whole response, exactly.
    EXPECT_EQ(std::count(s.begin(), s.end(), '\n'), std::llround(lqrStopTime() / 1e-3) + 2) << i;
    EXPECT_EQ(concurrent[static_cast<std::size_t>(i)], s) << "system " << i << " differs when run in a thread";
  }
  // The systems do differ from each other, so equality above is not a coincidence.
  for (int i = 1; i < systemCount(); ++i) EXPECT_NE(sequential[static_cast<std::size_t>(i)], sequential[0]);
}

// Every recorded variable at every base step, as bits.
std::vector<std::uint64_t> runOnSharedSystem(const master::LoadedSystem& system, const std::vector<std::string>& assignments,
                                             double stopTime) {
  master::MasterSettings settings;
  settings.startTime = 0.0;
  settings.stopTime = stopTime;
  settings.stepSize = system.annotations.stepSize.value_or(1e-4);
  settings.algorithm = system.annotations.algorithm.value_or(master::Algorithm::Jacobi);
  for (const auto& text : assignments) settings.assignments.push_back(master::parseAssignment(system, text));
  settings.fmuLog = [](const importer::LogMessage&) {};
  master::Master m(system, std::move(settings));
  const master::Recorder recorder(system, master::defaultRecordedVariables(system));
  std::vector<std::uint64_t> bits;
  auto record = [&] {
    for (const master::Value& v : recorder.read(m)) {
      std::uint64_t b = 0;
      if (const double* d = std::get_if<double>(&v)) std::memcpy(&b, d, sizeof b);
      else if (const int* n = std::get_if<int>(&v)) b = static_cast<std::uint64_t>(*n);
      else if (const bool* x = std::get_if<bool>(&v)) b = *x ? 1 : 0;
      bits.push_back(b);
    }
  };
  m.initialize();
  record();
  while (!m.finished()) {
    m.advance();
    record();
  }
  m.terminate();
  return bits;
}

// Runs system i of `assignmentsOf` on one LoadedSystem one after another and in threads; expects
// bit-identical results of the right length that differ between systems.
void expectSharedSystemsEqualInThreads(const std::filesystem::path& scenario,
                                       std::vector<std::string> (*assignmentsOf)(int), double stopTime) {
  const master::LoadedSystem system = master::loadSystem(scenario);
  std::vector<std::vector<std::uint64_t>> sequential(systemCount()), concurrent(systemCount());
  auto run = [&](int i) { return runOnSharedSystem(system, assignmentsOf(i), stopTime); };
  forEachSystem(false, [&](int i) { sequential[static_cast<std::size_t>(i)] = run(i); });
  forEachSystem(true, [&](int i) { concurrent[static_cast<std::size_t>(i)] = run(i); });
  const std::size_t columns = master::defaultRecordedVariables(system).size();
  const std::size_t points = static_cast<std::size_t>(std::llround(stopTime / system.annotations.stepSize.value_or(1e-4))) + 1;
  for (int i = 0; i < systemCount(); ++i) {
    const auto& s = sequential[static_cast<std::size_t>(i)];
    EXPECT_EQ(s.size(), columns * points) << i;
    EXPECT_TRUE(concurrent[static_cast<std::size_t>(i)] == s) << "system " << i << " differs when run in a thread";
  }
  for (int i = 1; i < systemCount(); ++i) EXPECT_NE(sequential[static_cast<std::size_t>(i)], sequential[0]);
  std::printf("%s: %d systems x %zu communication points x %zu variables, identical in threads\n",
              scenario.filename().string().c_str(), systemCount(), points, columns);
}

TEST(ConcurrentSystems, EightSystemsSharingOneLoadedBinaryPerFmuInThreadsEqualOneAfterAnotherAtEveryStep) {
  expectSharedSystemsEqualInThreads(lqrScenario(), assignmentsOf, lqrStopTime());
}

TEST(ConcurrentSystems, EightTwoLinkArmSystemsSharingOneLoadedBinaryPerFmuInThreadsEqualOneAfterAnother) {
  expectSharedSystemsEqualInThreads(twoLinkScenario(), twoLinkAssignmentsOf, kTwoLinkStopTime);
}

}  // namespace
}  // namespace flexarm::robustness
