// Memory over many instance life cycles: instantiate, set up, initialise, step, save and restore a
// state, terminate and free, for every project FMU through the raw C ABI, 10,000 cycles per FMU
// (FLEXARM_MEMORY_CYCLES sets another number; the soak runs 100,000: tools/setup.sh --soak). A
// leak anywhere in the FMU (its model, its solver handles, its saved states, its logger) shows in
// two measures, each read after a warm-up (so that the allocator's arenas, the FMU's caches and
// the lazily initialised statics have reached their size) and again after the cycles:
//   - the heap in use (glibc's mallinfo2: bytes in allocated chunks, mmapped ones included), which
//     the FMU's operator new reaches too (its libstdc++ is static, its malloc is the process's):
//     it must grow by less than 4 bytes per cycle, so that one chunk (32 bytes at the least) left
//     behind in every eighth cycle fails (measured: -48 bytes for every FMU, at any number of
//     cycles, the first worker thread's own bookkeeping). The cycles run in
//     a thread of their own, read after it ended: a thread's cache of freed chunks (glibc's
//     tcache, counted as in use) goes back to the heap when the thread ends, and would otherwise
//     put kilobytes of noise into the measure;
//   - resident memory (VmRSS), what the system sees: under 2 MiB of growth in all.
// TwoLinkArm's cycle costs 2.1 ms of CPU, twice the LQR controller's (which designs its gains at
// every initialisation) and 50 times the single-link plant's; callgrind puts 87 % of its 42
// million instructions in its three 1 ms steps, each a cold CVODE start of about 40 internal
// steps and 70 evaluations of the coupled mass matrix (model/two_link/cvode_stepper.cpp), and 8 %
// in its initialisation (docs/robustness.md). So it runs a tenth of the cycles (2 s instead of
// 22 s), which the exact heap measure still holds to the same bound per cycle.
#include <gtest/gtest.h>

#include <malloc.h>

#include <cstdio>
#include <thread>

#include "robustness_support.hpp"

namespace flexarm::robustness {
namespace {

constexpr long kHeapBoundBytesPerCycle = 4;
constexpr long kResidentBoundKilobytes = 2048;
// The share of the cycles an FMU runs, in tenths: every FMU all of them, TwoLinkArm a tenth.
long cycleTenths(const std::string& id) { return id == "TwoLinkArm" ? 1 : 10; }

long cyclesPerFmu() { return countFromEnvironment("FLEXARM_MEMORY_CYCLES", 10000, 100, 100000000); }

// Bytes in the heap's allocated chunks, the small ones and the mmapped ones (glibc).
long heapInUseBytes() {
  const struct mallinfo2 info = mallinfo2();
  return static_cast<long>(info.uordblks + info.hblkhd);
}

class InstanceCycleMemoryTest : public ::testing::TestWithParam<std::string> {};

// One life cycle; returns false when any call failed.
bool cycle(const importer::FmuPackage& package, CheckingLog& log, long k) {
  const importer::Fmi2Functions& f = package.binary()->functions();
  fmi2CallbackFunctions callbacks{};
  callbacks.logger = checkingLogger;
  callbacks.componentEnvironment = &log;
  fmi2Component c = f.instantiate(log.instanceName.c_str(), fmi2CoSimulation, package.description().guid.c_str(),
                                  package.resourceUri().c_str(), &callbacks, fmi2False, k % 100 == 0 ? fmi2True : fmi2False);
  if (c == nullptr) return false;
  bool ok = f.setupExperiment(c, fmi2False, 0.0, 0.0, fmi2True, 1.0) == fmi2OK &&
            f.enterInitializationMode(c) == fmi2OK && f.exitInitializationMode(c) == fmi2OK &&
            f.doStep(c, 0.0, 1e-3, fmi2True) == fmi2OK;
  fmi2FMUstate state = nullptr;
  ok = ok && f.getFMUstate(c, &state) == fmi2OK && f.doStep(c, 1e-3, 1e-3, fmi2True) == fmi2OK &&
       f.setFMUstate(c, state) == fmi2OK;
  // Every fifth cycle keeps its state for fmi2FreeInstance to free.
  if (ok && k % 5 != 0) ok = f.freeFMUstate(c, &state) == fmi2OK;
  ok = ok && f.doStep(c, 1e-3, 1e-3, fmi2True) == fmi2OK && f.terminate(c) == fmi2OK;
  f.freeInstance(c);
  return ok;
}

TEST_P(InstanceCycleMemoryTest, ManyLifeCyclesLeaveTheHeapAndResidentMemoryFlat) {
  const importer::FmuPackage package(projectFmuFile(GetParam()));
  CheckingLog log;
  log.declaredCategories = declaredCategories(package.description());
  log.instanceName = "cycle";
  // The last message is kept in a string whose capacity must not count as growth.
  log.lastMessage.reserve(4096);
  const long cycles = cyclesPerFmu() * cycleTenths(GetParam()) / 10;
  const long warmUp = std::max(50L, cycles / 20);
  int failures = 0;
  auto run = [&](long count) {
    std::thread([&] {
      for (long k = 0; k < count; ++k) failures += cycle(package, log, k) ? 0 : 1;
    }).join();
  };
  run(warmUp);
  const long heapBefore = heapInUseBytes(), residentBefore = residentKilobytes();
  run(cycles);
  const long heapAfter = heapInUseBytes(), residentAfter = residentKilobytes();
  const long heapBound = kHeapBoundBytesPerCycle * cycles;
  std::printf("%s: %ld cycles after %ld of warm-up: heap in use %+ld bytes (bound %ld), VmRSS %ld -> %ld kB (%+ld kB, "
              "bound %ld kB)\n",
              GetParam().c_str(), cycles, warmUp, heapAfter - heapBefore, heapBound, residentBefore, residentAfter,
              residentAfter - residentBefore, kResidentBoundKilobytes);
  EXPECT_EQ(failures, 0) << log.lastMessage;
  EXPECT_LT(heapAfter - heapBefore, heapBound);
  EXPECT_LT(residentAfter - residentBefore, kResidentBoundKilobytes);
  EXPECT_EQ(log.nullCategories + log.undeclaredCategories + log.wrongInstanceNames, 0u) << log.firstProblem;
}

INSTANTIATE_TEST_SUITE_P(EveryProjectFmu, InstanceCycleMemoryTest, ::testing::ValuesIn(projectFmuIds()),
                         fmuTestName);

}  // namespace
}  // namespace flexarm::robustness
