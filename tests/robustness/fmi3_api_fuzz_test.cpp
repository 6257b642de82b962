// API fuzzing of every project FMU's FMI 3.0 version through its real C ABI (the packaged
// fmi3/<id>.fmu, dlopen'ed): long seeded random sequences over the FMI 3.0 functions, with random
// value references (invalid ones included), NaN, infinite and huge values, value counts that do
// not match, NULL arrays with non-zero counts, zero, negative and NaN step sizes, Event Mode and
// clock calls at random times, NULL and foreign instance and FMU-state pointers, garbage and
// corrupted serialized states, frees and resets at random points, several instances at once, with
// and without eventModeUsed.
//
// Asserted: every call returns a valid fmi3Status (0..4); calls on a NULL or foreign instance are
// refused with fmi3Error; every fmi3Error of a live instance comes with a log message (status
// logging is on), whose category is declared; and afterwards a fresh instance runs a reference
// case to the same bits as a clean run. The process not crashing is the rest (under ASan and
// UBSan in CI's sanitizer stage).
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "tests/fmu/fmi3_test_support.hpp"

namespace flexarm::robustness {
namespace {

using test::Fmi3DescriptionInfo;
using test::Fmi3Functions;
using test::Fmi3Package;

constexpr std::size_t kMaxInstances = 3;
constexpr std::size_t kCallsPerSeed = 4000;
constexpr std::uint64_t kSeeds[] = {7, 20260101};

// The project's FMUs but the two-link plant, as in the FMI 2.0 fuzzing (its initialisation is slow).
const std::vector<std::string>& fuzzedFmus() {
  static const std::vector<std::string> ids{"FlexibleArm", "BangBangTorque", "RigAdapter", "LqrController",
                                            "ComputedTorqueController", "TwoLinkComputedTorque", "TwoLinkLqr"};
  return ids;
}

// The logMessage record of one instance: what it saw, checked against the declared categories.
struct CheckedLog {
  static constexpr std::uint64_t kMagic = 0x46554a5a4c4f4733ull;
  std::uint64_t magic = kMagic;
  const std::set<std::string>* categories = nullptr;
  std::size_t messages = 0;
  std::size_t badMessages = 0;
  std::string firstProblem;
};

std::size_t& foreignMessages() {
  static std::size_t n = 0;
  return n;
}

void checkedLogger(fmi3InstanceEnvironment environment, fmi3Status status, fmi3String category, fmi3String message) {
  auto* log = static_cast<CheckedLog*>(environment);
  if (log == nullptr || log->magic != CheckedLog::kMagic) {
    ++foreignMessages();
    return;
  }
  ++log->messages;
  const bool ok = category != nullptr && log->categories->count(category) != 0 && message != nullptr &&
                  static_cast<int>(status) >= 0 && static_cast<int>(status) <= 4;
  if (!ok) {
    ++log->badMessages;
    if (log->firstProblem.empty()) log->firstProblem = std::string("bad message: ") + (message ? message : "NULL");
  }
}

std::vector<double> referenceRun(const Fmi3Package& package) {
  CheckedLog log;
  const std::set<std::string> categories = {"logStatusWarning", "logStatusDiscard", "logStatusError",
                                            "logStatusFatal", "logCalls", "logModel", "logAll"};
  log.categories = &categories;
  const auto& f = package.f();
  const auto& d = package.description();
  fmi3Instance i = f.InstantiateCoSimulation("reference", d.instantiationToken.c_str(), nullptr, false, false, false,
                                             false, nullptr, 0, &log, checkedLogger, nullptr);
  std::vector<double> values;
  if (i == nullptr) return values;
  f.EnterInitializationMode(i, false, 0.0, 0.0, false, 0.0);
  f.ExitInitializationMode(i);
  for (int k = 0; k < 50; ++k) {
    for (const auto& v : d.variables)
      if (v.element == "Float64" && v.causality == "input") {
        const std::vector<double> u(v.count(), 0.01 * k);
        f.SetFloat64(i, &v.valueReference, 1, u.data(), u.size());
      }
    bool e = false, t = false, r = false;
    double last = 0.0;
    f.DoStep(i, k * 1e-3, 1e-3, false, &e, &t, &r, &last);
    for (const auto& v : d.variables)
      if (v.element == "Float64" && v.causality == "output") {
        std::vector<double> y(v.count());
        f.GetFloat64(i, &v.valueReference, 1, y.data(), y.size());
        values.insert(values.end(), y.begin(), y.end());
      }
  }
  f.FreeInstance(i);
  return values;
}

struct Tally {
  std::size_t calls = 0, invalidStatuses = 0, foreignAccepted = 0, silentErrors = 0;
  std::size_t ok = 0, errors = 0, steps = 0, restored = 0, instantiations = 0, refused = 0;
  std::string firstProblem;
  void problem(const std::string& what) {
    if (firstProblem.empty()) firstProblem = what;
  }
};

class Fmi3ApiFuzzer {
 public:
  Fmi3ApiFuzzer(const Fmi3Package& package, std::uint64_t seed)
      : package_(package), f_(package.f()), d_(package.description()), rng_(seed) {
    categories_ = {"logStatusWarning", "logStatusDiscard", "logStatusError", "logStatusFatal",
                   "logCalls",         "logModel",         "logAll"};
    std::memset(garbage_, 0x5a, sizeof garbage_);
  }
  ~Fmi3ApiFuzzer() { freeAll(); }

  void run(std::size_t calls) {
    for (std::size_t n = 0; n < calls; ++n) step();
  }
  void freeAll() {
    for (auto& s : slots_) f_.FreeInstance(s->i);
    slots_.clear();
  }
  const Tally& tally() const { return tally_; }
  std::size_t badMessages() const {
    std::size_t n = badMessages_;
    for (const auto& s : slots_) n += s->log.badMessages;
    return n;
  }

 private:
  struct Slot {
    fmi3Instance i = nullptr;
    CheckedLog log;
    std::vector<fmi3FMUState> states;
    double time = 0.0;
  };

  std::size_t pick(std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng_); }
  bool chance(double p) { return std::uniform_real_distribution<double>(0, 1)(rng_) < p; }

  double value() {
    switch (pick(8)) {
      case 0: return std::numeric_limits<double>::quiet_NaN();
      case 1: return std::numeric_limits<double>::infinity();
      case 2: return -1e300;
      case 3: return 0.0;
      default: return std::uniform_real_distribution<double>(-2, 2)(rng_);
    }
  }
  // A variable's value reference, or one that is none.
  const test::Fmi3VariableInfo* variable() {
    if (chance(0.1)) return nullptr;
    return &d_.variables[pick(d_.variables.size())];
  }
  fmi3ValueReference reference(const test::Fmi3VariableInfo* v) {
    return v != nullptr ? v->valueReference : static_cast<fmi3ValueReference>(pick(6000));
  }
  std::size_t count(const test::Fmi3VariableInfo* v) {
    const std::size_t n = v != nullptr ? v->count() : 1;
    return chance(0.1) ? n + 1 : n;  // sometimes a count that does not match
  }

  void check(const char* name, fmi3Status s, Slot* slot, std::size_t before) {
    ++tally_.calls;
    if (static_cast<int>(s) < 0 || static_cast<int>(s) > 4) {
      ++tally_.invalidStatuses;
      tally_.problem(std::string(name) + " returned an invalid status");
    }
    if (s == fmi3OK) ++tally_.ok;
    if (s == fmi3Error) {
      ++tally_.errors;
      if (slot != nullptr && slot->log.messages == before) {
        ++tally_.silentErrors;
        tally_.problem(std::string(name) + " returned fmi3Error without a log message");
      }
    }
  }

  void instantiate() {
    auto slot = std::make_unique<Slot>();
    slot->log.categories = &categories_;
    const bool badToken = chance(0.1);
    const std::string token = badToken ? "{bad}" : d_.instantiationToken;
    slot->i = f_.InstantiateCoSimulation("fuzz", token.c_str(), nullptr, false, false, chance(0.5), chance(0.5), nullptr,
                                         0, &slot->log, checkedLogger, nullptr);
    ++tally_.instantiations;
    badMessages_ += slot->log.badMessages;
    if (slot->i == nullptr) {
      ++tally_.refused;
      if (!badToken) tally_.problem("a good token was refused: " + slot->log.firstProblem);
      return;
    }
    if (chance(0.7)) initialise(*slot);
    slots_.push_back(std::move(slot));
  }

  // Mostly done at once after instantiation and reset, so that the sequences spend their calls on
  // running instances: initialisation, and with Event Mode the clock of the start's tick (if any)
  // and Step Mode.
  void initialise(Slot& s) {
    check("EnterInitializationMode", f_.EnterInitializationMode(s.i, false, 0.0, 0.0, false, 0.0), &s, s.log.messages);
    check("ExitInitializationMode", f_.ExitInitializationMode(s.i), &s, s.log.messages);
    for (const auto& v : d_.variables)
      if (v.element == "Clock") {
        const fmi3Clock active = fmi3ClockActive;
        f_.SetClock(s.i, &v.valueReference, 1, &active);
      }
    f_.EnterStepMode(s.i);
    s.time = 0.0;
  }

  void step() {
    if (slots_.empty() || (slots_.size() < kMaxInstances && chance(0.02))) return instantiate();
    Slot& s = *slots_[pick(slots_.size())];
    const std::size_t before = s.log.messages;
    // Now and then the call goes to a NULL or foreign instance: always fmi3Error.
    if (chance(0.02)) {
      fmi3Instance foreign = chance(0.5) ? nullptr : static_cast<fmi3Instance>(garbage_);
      const fmi3Status st = f_.EnterInitializationMode(foreign, false, 0, 0, false, 0);
      if (st != fmi3Error) {
        ++tally_.foreignAccepted;
        tally_.problem("a call on a foreign instance was accepted");
      }
      check("foreign", st, nullptr, 0);
      return;
    }
    const test::Fmi3VariableInfo* v = variable();
    const fmi3ValueReference r = reference(v);
    const std::size_t n = count(v);
    std::vector<double> reals(n + 1, value());
    std::vector<fmi3Int64> longs(n + 1, static_cast<fmi3Int64>(pick(5)) - 1);
    std::vector<fmi3Int32> ints(n + 1, static_cast<fmi3Int32>(pick(300)) - 100);
    std::vector<char> bools(n + 1, static_cast<char>(pick(2)));
    const bool nullValues = chance(0.05);
    switch (pick(32)) {
      case 0: check("EnterInitializationMode", f_.EnterInitializationMode(s.i, chance(0.3), value(), 0.0, chance(0.5), 10.0), &s, before); s.time = 0; break;
      case 1: check("ExitInitializationMode", f_.ExitInitializationMode(s.i), &s, before); break;
      case 2: case 3: case 4: case 22: case 23: case 24: case 25: case 26: case 27: case 28: case 29: case 30: {
        bool e = false, t = false, early = false;
        double last = 0.0;
        const double h = chance(0.05) ? value() : (chance(0.5) ? 1e-3 : 2.5e-4);
        const fmi3Status st = f_.DoStep(s.i, chance(0.05) ? value() : s.time, h, false, &e, &t, &early, &last);
        if (st == fmi3OK) {
          s.time = last;
          ++tally_.steps;
        }
        check("DoStep", st, &s, before);
        break;
      }
      case 5: case 6: check("SetFloat64", f_.SetFloat64(s.i, &r, 1, nullValues ? nullptr : reals.data(), n), &s, before); break;
      case 7: check("GetFloat64", f_.GetFloat64(s.i, &r, 1, nullValues ? nullptr : reals.data(), n), &s, before); break;
      case 8: check("SetInt64", f_.SetInt64(s.i, &r, 1, longs.data(), n), &s, before); break;
      case 9: check("GetInt32", f_.GetInt32(s.i, &r, 1, ints.data(), n), &s, before); break;
      case 10: check("SetBoolean", f_.SetBoolean(s.i, &r, 1, reinterpret_cast<const bool*>(bools.data()), n), &s, before); break;
      case 11: check("EnterEventMode", f_.EnterEventMode(s.i), &s, before); break;
      case 12: {
        const fmi3Clock active = chance(0.8);
        check("SetClock", f_.SetClock(s.i, &r, 1, &active), &s, before);
        break;
      }
      case 13: {
        bool a = false, b = false, c = false, d = false, e = false;
        double t = 0;
        check("UpdateDiscreteStates", f_.UpdateDiscreteStates(s.i, &a, &b, &c, &d, &e, &t), &s, before);
        break;
      }
      case 14: check("EnterStepMode", f_.EnterStepMode(s.i), &s, before); break;
      case 15: {
        fmi3FMUState state = nullptr;
        const fmi3Status st = f_.GetFMUState(s.i, &state);
        if (st == fmi3OK) s.states.push_back(state);
        check("GetFMUState", st, &s, before);
        break;
      }
      case 16: {
        if (s.states.empty()) break;
        const fmi3Status st = f_.SetFMUState(s.i, s.states[pick(s.states.size())]);
        if (st == fmi3OK) {
          ++tally_.restored;
          double t = 0.0;
          const fmi3ValueReference time = 0;
          if (f_.GetFloat64(s.i, &time, 1, &t, 1) == fmi3OK) s.time = t;
        }
        check("SetFMUState", st, &s, before);
        break;
      }
      case 17: {
        if (s.states.empty()) break;
        fmi3FMUState state = s.states[pick(s.states.size())];
        std::size_t size = 0;
        if (f_.SerializedFMUStateSize(s.i, state, &size) != fmi3OK) break;
        std::vector<fmi3Byte> bytes(size);
        if (f_.SerializeFMUState(s.i, state, bytes.data(), size) != fmi3OK) break;
        if (chance(0.5) && !bytes.empty()) bytes[pick(bytes.size())] ^= static_cast<fmi3Byte>(1u << pick(8));
        if (chance(0.2)) bytes.resize(pick(bytes.size() + 1));
        fmi3FMUState copy = nullptr;
        const fmi3Status st = f_.DeserializeFMUState(s.i, bytes.data(), bytes.size(), &copy);
        if (st == fmi3OK) s.states.push_back(copy);
        check("DeserializeFMUState", st, &s, before);
        break;
      }
      case 18: {
        const fmi3FMUState foreign = static_cast<fmi3FMUState>(garbage_);
        check("SetFMUState(foreign)", f_.SetFMUState(s.i, foreign), &s, before);
        break;
      }
      case 19: {
        const fmi3Int32 order = static_cast<fmi3Int32>(pick(3));
        check("GetOutputDerivatives", f_.GetOutputDerivatives(s.i, &r, 1, &order, reals.data(), n), &s, before);
        break;
      }
      case 20: {
        const double seed = value();
        double out[8] = {};
        const fmi3ValueReference torque = 20;
        check("GetDirectionalDerivative", f_.GetDirectionalDerivative(s.i, &r, 1, &torque, 1, &seed, 1, out, std::min<std::size_t>(n, 8)), &s, before);
        break;
      }
      default:
        if (chance(0.5)) {
          check("Reset", f_.Reset(s.i), &s, before);
          s.states.clear();  // the instance still owns them and frees them with itself
          s.time = 0;
          if (chance(0.7)) initialise(s);
        } else if (chance(0.5)) {
          check("Terminate", f_.Terminate(s.i), &s, before);
        } else if (chance(0.3)) {
          // Free it, and its states with it.
          badMessages_ += s.log.badMessages;
          f_.FreeInstance(s.i);
          for (auto it = slots_.begin(); it != slots_.end(); ++it)
            if (it->get() == &s) {
              slots_.erase(it);
              break;
            }
        }
    }
  }

  const Fmi3Package& package_;
  const Fmi3Functions& f_;
  const Fmi3DescriptionInfo& d_;
  std::mt19937_64 rng_;
  std::set<std::string> categories_;
  std::vector<std::unique_ptr<Slot>> slots_;
  Tally tally_;
  std::size_t badMessages_ = 0;
  alignas(16) unsigned char garbage_[256];
};

class Fmi3ApiFuzzTest : public ::testing::TestWithParam<std::string> {};

TEST_P(Fmi3ApiFuzzTest, RandomCallSequencesAlwaysReturnAStatusAndLeaveAFreshInstanceExact) {
  const Fmi3Package package(test::projectFmi3Fmu(GetParam()));
  const std::vector<double> clean = referenceRun(package);
  ASSERT_FALSE(clean.empty());
  for (const std::uint64_t seed : kSeeds) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    Fmi3ApiFuzzer fuzzer(package, seed);
    fuzzer.run(kCallsPerSeed);
    const Tally& t = fuzzer.tally();
    EXPECT_EQ(t.invalidStatuses, 0u) << t.firstProblem;
    EXPECT_EQ(t.foreignAccepted, 0u) << t.firstProblem;
    EXPECT_EQ(t.silentErrors, 0u) << t.firstProblem;
    EXPECT_EQ(fuzzer.badMessages(), 0u);
    EXPECT_TRUE(t.firstProblem.empty()) << t.firstProblem;
    // The sequences went somewhere: steps taken, states restored, refusals and successes.
    EXPECT_GT(t.steps, 0u);
    EXPECT_GT(t.ok, t.calls / 10);
    EXPECT_GT(t.errors, t.calls / 10);
    const std::vector<double> beside = referenceRun(package);
    fuzzer.freeAll();
    const std::vector<double> after = referenceRun(package);
    auto bits = [](const std::vector<double>& v) {
      std::vector<std::uint64_t> b;
      for (double x : v) b.push_back(std::bit_cast<std::uint64_t>(x));
      return b;
    };
    EXPECT_EQ(bits(beside), bits(clean));
    EXPECT_EQ(bits(after), bits(clean));
    std::printf("%s seed %llu: %zu calls (%zu OK, %zu Error), %zu instantiations (%zu refused), %zu steps, "
                "%zu states restored\n",
                GetParam().c_str(), static_cast<unsigned long long>(seed), t.calls, t.ok, t.errors, t.instantiations,
                t.refused, t.steps, t.restored);
  }
  EXPECT_EQ(foreignMessages(), 0u);
}

INSTANTIATE_TEST_SUITE_P(EveryProjectFmu, Fmi3ApiFuzzTest, ::testing::ValuesIn(fuzzedFmus()),
                         [](const ::testing::TestParamInfo<std::string>& p) { return p.param; });

}  // namespace
}  // namespace flexarm::robustness
