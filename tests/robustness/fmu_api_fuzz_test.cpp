// API fuzzing of every project FMU through the real C ABI (the packaged .fmu, dlopen'ed by the
// importer): long seeded random sequences over all 34 FMI 2.0 functions, with random value
// references (invalid ones included), NaN, infinite, denormal and huge values, zero, negative and
// NaN step sizes, NULL arrays with non-zero counts, NULL and foreign fmi2Component and fmi2FMUstate
// pointers, garbage and re-framed serialized states, counts beyond the variable count, frees and
// resets at random points and several instances at once.
//
// Asserted: every call returns a valid fmi2Status (0..5); calls on a NULL or foreign component are
// refused with fmi2Error; fmi2Instantiate returns NULL or a usable instance; the log category is
// never NULL and always declared, the instance name and componentEnvironment are passed back; every
// fmi2Error of a live instance comes with a log message (while status logging is on); the version
// functions never change; and afterwards a fresh instance runs the reference case to the same bits
// as a clean run. The process not crashing is the rest (under ASan/UBSan in CI).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "fmu/state_archive.hpp"
#include "robustness_support.hpp"

namespace flexarm::robustness {
namespace {

constexpr std::size_t kMaxInstances = 4;
// The solver-step budget per call (the Integer parameter maxSolverSteps of the CVODE-based plants)
// that the fuzzer keeps every instance within. A step of 1e6 s without a stop time is allowed, and
// a CVODE-based FMU spends its whole budget on it before it discards the step: TwoLinkArm's
// default of 500,000 internal steps takes 17 s (a cold start per step, 35 us each), 2000 take
// 70 ms, and the step ends in the same fmi2Discard.
constexpr fmi2Integer kSolverStepBudget = 2000;
// Calls per FMU, shared by the seeds: 3 x 6000 reach every state of the state machine many times
// (a few seconds per FMU in the normal build); FLEXARM_API_FUZZ_CALLS sets another number (the
// soak: 10^7, tools/setup.sh --soak).
constexpr std::uint64_t kSeeds[] = {1, 20240601, 0x9e3779b97f4a7c15ull};
std::size_t callsPerSeed() {
  const long perFmu = countFromEnvironment("FLEXARM_API_FUZZ_CALLS", 18000, 3000, 1000000000000L);
  return (static_cast<std::size_t>(perFmu) + std::size(kSeeds) - 1) / std::size(kSeeds);
}

struct Tally {
  std::size_t calls = 0;
  std::size_t invalidStatuses = 0;
  std::size_t foreignComponentAccepted = 0;  // a call on NULL or garbage that did not return fmi2Error
  std::size_t instantiations = 0;
  std::size_t refusedInstantiations = 0;
  std::size_t unusableInstances = 0;  // non-NULL but refusing fmi2SetDebugLogging(c, false, 0, NULL)
  std::size_t silentErrors = 0;       // fmi2Error from a live instance without a log message
  std::size_t versionChanges = 0;
  std::size_t okStatuses = 0, errorStatuses = 0, discards = 0, steps = 0, restoredStates = 0;
  std::string firstProblem;
  void problem(const std::string& what) {
    if (firstProblem.empty()) firstProblem = what;
  }
};

class ApiFuzzer {
 public:
  ApiFuzzer(const importer::FmuPackage& package, std::uint64_t seed)
      : package_(package), f_(package.binary()->functions()), d_(package.description()), rng_(seed) {
    categories_ = declaredCategories(d_);
    for (const auto& v : d_.modelVariables) {
      variablesByType_[space(v.type)].push_back(&v);
      if (v.name == "maxSolverSteps" && v.type == md::VariableType::Integer) solverSteps_ = &v;
    }
    std::memset(garbage_, 0x5a, sizeof garbage_);
  }
  ~ApiFuzzer() { freeAll(); }
  ApiFuzzer(const ApiFuzzer&) = delete;
  ApiFuzzer& operator=(const ApiFuzzer&) = delete;

  void run(std::size_t calls) {
    for (std::size_t i = 0; i < calls; ++i) oneCall();
  }

  void freeAll() {
    while (!slots_.empty()) {
      f_.freeInstance(slots_.back()->c);
      slots_.pop_back();
    }
  }

  const Tally& tally() const { return tally_; }
  std::size_t liveInstances() const { return slots_.size(); }

  // Every logged message of every instance, for the category checks.
  std::size_t nullCategories() const { return logTotals_.nullCategories + liveSum(&CheckingLog::nullCategories); }
  std::size_t undeclaredCategories() const {
    return logTotals_.undeclaredCategories + liveSum(&CheckingLog::undeclaredCategories);
  }
  std::size_t invalidLogStatuses() const { return logTotals_.invalidStatuses + liveSum(&CheckingLog::invalidStatuses); }
  std::size_t wrongInstanceNames() const {
    return logTotals_.wrongInstanceNames + liveSum(&CheckingLog::wrongInstanceNames);
  }
  std::size_t messages() const { return logTotals_.messages + liveSum(&CheckingLog::messages); }
  std::string firstLogProblem() const {
    if (!logTotals_.firstProblem.empty()) return logTotals_.firstProblem;
    for (const auto& s : slots_)
      if (!s->log->firstProblem.empty()) return s->log->firstProblem;
    return {};
  }

 private:
  struct Slot {
    fmi2Component c = nullptr;
    std::unique_ptr<CheckingLog> log;
    std::vector<fmi2FMUstate> states;
    double time = 0.0;
    bool statusLoggingOn = true;  // false once the fuzzer switched logging off or gave no logger
    bool hasLogger = true;
  };

  static int space(md::VariableType t) {
    switch (md::valueReferenceSpace(t)) {
      case md::VariableType::Real: return 0;
      case md::VariableType::Integer: return 1;
      case md::VariableType::Boolean: return 2;
      default: return 3;
    }
  }

  std::size_t liveSum(std::size_t CheckingLog::*field) const {
    std::size_t sum = 0;
    for (const auto& s : slots_) sum += (*s->log).*field;
    return sum;
  }

  // ---- random choices ------------------------------------------------------------------------
  std::uint64_t next() { return rng_(); }
  std::size_t below(std::size_t n) { return n == 0 ? 0 : static_cast<std::size_t>(next() % n); }
  bool chance(unsigned percent) { return below(100) < percent; }
  template <class T>
  const T& pick(const std::vector<T>& v) {
    return v[below(v.size())];
  }

  double specialDouble() {
    static const std::vector<double> values{std::numeric_limits<double>::quiet_NaN(),
                                            -std::numeric_limits<double>::quiet_NaN(),
                                            std::numeric_limits<double>::infinity(),
                                            -std::numeric_limits<double>::infinity(),
                                            std::numeric_limits<double>::denorm_min(),
                                            -std::numeric_limits<double>::denorm_min(),
                                            std::numeric_limits<double>::min() / 2,
                                            std::numeric_limits<double>::max(),
                                            -std::numeric_limits<double>::max(),
                                            1e300, -1e300, 1e-300, 0.0, -0.0, 1.0, -1.0, 1e6, -1e6, 1e15};
    return pick(values);
  }

  double realValue(const md::ScalarVariable* v) {
    const unsigned kind = static_cast<unsigned>(below(10));
    if (v != nullptr) {
      if (kind < 3 && v->start) return std::strtod(v->start->c_str(), nullptr);
      if (kind == 3 && v->min) return *v->min;
      if (kind == 4 && v->max) return *v->max;
      if (kind == 5 && v->min && v->max) {
        // Somewhere inside the range, log-uniform for wide positive ranges.
        const double lo = *v->min, hi = *v->max, u = static_cast<double>(next() >> 11) * 0x1.0p-53;
        if (lo > 0 && hi / lo > 1e3) return lo * std::pow(hi / lo, u);
        return lo + u * (hi - lo);
      }
      if (kind == 6 && v->max) return std::nextafter(*v->max, std::numeric_limits<double>::infinity()) * 1.5;
    }
    if (kind == 7) return static_cast<double>(static_cast<std::int64_t>(next() % 2001) - 1000) * 1e-3;
    return specialDouble();
  }

  // The budget of the solver's steps (kSolverStepBudget) for a fresh or reset instance.
  void limitSolverSteps(fmi2Component c) {
    if (solverSteps_ == nullptr) return;
    const fmi2ValueReference vr = solverSteps_->valueReference;
    if (f_.setInteger(c, &vr, 1, &kSolverStepBudget) != fmi2OK) tally_.problem("maxSolverSteps refused its budget");
  }

  fmi2Integer integerValue(const md::ScalarVariable* v) {
    const fmi2Integer value = anyIntegerValue(v);
    // A legal budget above kSolverStepBudget would make a long step take minutes.
    if (v != nullptr && v == solverSteps_ && value > kSolverStepBudget && v->integerMax && value <= *v->integerMax)
      return kSolverStepBudget;
    return value;
  }

  fmi2Integer anyIntegerValue(const md::ScalarVariable* v) {
    const unsigned kind = static_cast<unsigned>(below(10));
    if (v != nullptr) {
      if (kind < 4 && v->start) return static_cast<fmi2Integer>(std::strtol(v->start->c_str(), nullptr, 10));
      if (kind == 4 && v->integerMin) return *v->integerMin;
      if (kind == 5 && v->integerMin && v->integerMin > std::numeric_limits<fmi2Integer>::min())
        return *v->integerMin - 1;
      if (kind == 6 && v->integerMax) {
        // The top of a range is a legal but possibly expensive value (200 finite elements, 1e8
        // solver steps): mostly probe just above it, sometimes take a moderate value inside.
        if (*v->integerMax < std::numeric_limits<fmi2Integer>::max()) return *v->integerMax + 1;
      }
      if (kind == 7 && v->integerMin && v->integerMax)
        return *v->integerMin + static_cast<fmi2Integer>(below(static_cast<std::size_t>(
                                    std::min<std::int64_t>(16, std::int64_t{*v->integerMax} - *v->integerMin + 1))));
    }
    static const std::vector<fmi2Integer> values{0, -1, 1, 2, 3, std::numeric_limits<fmi2Integer>::min(),
                                                 std::numeric_limits<fmi2Integer>::max(), -1000000, 1000001};
    return pick(values);
  }

  fmi2Boolean booleanValue() {
    static const std::vector<fmi2Boolean> values{fmi2False, fmi2True, fmi2True, fmi2False, 2, -1, 255};
    return pick(values);
  }

  fmi2ValueReference valueReference(int type) {
    const auto& own = variablesByType_[type];
    const unsigned kind = static_cast<unsigned>(below(10));
    if (kind < 7 && !own.empty()) return pick(own)->valueReference;
    if (kind == 7) {
      const auto& other = variablesByType_[(type + 1 + static_cast<int>(below(3))) % 4];
      if (!other.empty()) return pick(other)->valueReference;
    }
    static const std::vector<fmi2ValueReference> invalid{0, 999, 0x7fffffffu, 0xffffffffu, 12345};
    return chance(50) ? pick(invalid) : static_cast<fmi2ValueReference>(next());
  }

  const md::ScalarVariable* variableFor(int type, fmi2ValueReference vr) const {
    for (const auto* v : variablesByType_[type])
      if (v->valueReference == vr) return v;
    return nullptr;
  }

  // A count: mostly a few, sometimes more than the FMU has variables.
  std::size_t count() {
    const unsigned kind = static_cast<unsigned>(below(20));
    if (kind == 0) return 0;
    if (kind == 1) return 64 + below(4000);
    return 1 + below(6);
  }

  // A count that only ever goes with a NULL array: the FMU must refuse before reading.
  std::size_t hugeCount() {
    static const std::vector<std::size_t> values{1, 7, 1u << 20, std::numeric_limits<std::size_t>::max(),
                                                 std::numeric_limits<std::size_t>::max() / 8 + 1};
    return pick(values);
  }

  // ---- components ----------------------------------------------------------------------------
  // The target of a call: a live instance (index into slots_), or NULL / a foreign pointer.
  struct Target {
    fmi2Component c = nullptr;
    Slot* slot = nullptr;
  };
  Target target() {
    if (!slots_.empty() && chance(92)) {
      Slot* s = slots_[below(slots_.size())].get();
      return {s->c, s};
    }
    return {chance(50) ? nullptr : static_cast<fmi2Component>(garbage_), nullptr};
  }

  // ---- the check after every call -------------------------------------------------------------
  void check(const char* function, fmi2Status status, const Target& t, std::size_t messagesBefore) {
    ++tally_.calls;
    if (!isValidStatus(status)) {
      ++tally_.invalidStatuses;
      tally_.problem(std::string(function) + " returned " + std::to_string(static_cast<int>(status)));
      return;
    }
    if (status == fmi2OK) ++tally_.okStatuses;
    if (status == fmi2Error) ++tally_.errorStatuses;
    if (t.slot == nullptr) {
      if (status != fmi2Error) {
        ++tally_.foreignComponentAccepted;
        tally_.problem(std::string(function) + " accepted a NULL or foreign component");
      }
      return;
    }
    if (status == fmi2Error && t.slot->statusLoggingOn && t.slot->log->messages == messagesBefore) {
      ++tally_.silentErrors;
      tally_.problem(std::string(function) + " returned fmi2Error without a log message");
    }
  }

  std::size_t messagesOf(const Target& t) const { return t.slot != nullptr ? t.slot->log->messages : 0; }

  void forget(Slot* slot) {
    logTotals_.messages += slot->log->messages;
    logTotals_.nullCategories += slot->log->nullCategories;
    logTotals_.undeclaredCategories += slot->log->undeclaredCategories;
    logTotals_.invalidStatuses += slot->log->invalidStatuses;
    logTotals_.wrongInstanceNames += slot->log->wrongInstanceNames;
    if (logTotals_.firstProblem.empty()) logTotals_.firstProblem = slot->log->firstProblem;
    for (auto it = slots_.begin(); it != slots_.end(); ++it) {
      if (it->get() == slot) {
        // Its states went with it; their stale handles stay useful as foreign pointers.
        for (fmi2FMUstate s : slot->states) staleStates_.push_back(s);
        slots_.erase(it);
        return;
      }
    }
  }

  // A state handle for a call: own (if any), another instance's, stale, a garbage pointer, NULL.
  fmi2FMUstate stateHandle(const Target& t) {
    const unsigned kind = static_cast<unsigned>(below(10));
    if (kind < 6 && t.slot != nullptr && !t.slot->states.empty()) return pick(t.slot->states);
    if (kind == 6) {
      for (const auto& s : slots_)
        if (s.get() != t.slot && !s->states.empty()) return pick(s->states);
    }
    if (kind == 7 && !staleStates_.empty()) return pick(staleStates_);
    if (kind == 8) return static_cast<fmi2FMUstate>(garbage_);
    return nullptr;
  }

  void refreshTime(Slot* slot) {
    double t = 0.0;
    if (f_.getRealStatus(slot->c, fmi2LastSuccessfulTime, &t) == fmi2OK && std::isfinite(t)) slot->time = t;
  }

  // ---- serialized states ---------------------------------------------------------------------
  std::vector<char> serializedBytes() {
    const unsigned kind = static_cast<unsigned>(below(10));
    if (serialized_.empty() || kind == 0) {
      std::vector<char> bytes(below(300));
      for (auto& b : bytes) b = static_cast<char>(next());
      return bytes;
    }
    std::vector<char> bytes = pick(serialized_);
    if (kind < 4) return bytes;
    if (kind == 4) {  // truncated
      bytes.resize(below(bytes.size()));
      return bytes;
    }
    if (kind == 5) {  // a flipped bit: the checksum must catch it
      bytes[below(bytes.size())] ^= static_cast<char>(1u << below(8));
      return bytes;
    }
    // Re-framed: the payload changed and the checksum recomputed, so the restore code sees it.
    try {
      std::vector<std::uint8_t> payload =
          fmu::unframeState(d_.guid, reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
      if (payload.empty()) return bytes;
      const std::size_t edits = 1 + below(4);
      for (std::size_t e = 0; e < edits; ++e) {
        const std::size_t at = below(payload.size());
        if (chance(50) && at + 8 <= payload.size()) {
          std::uint64_t word = 0;
          if (chance(50)) {
            const double v = specialDouble();
            std::memcpy(&word, &v, 8);
          } else {
            static const std::vector<std::uint64_t> words{0, 1, 0xffffffffffffffffull, 0x7fffffffffffffffull,
                                                          0x8000000000000000ull, 1ull << 40, 0xffffffffull};
            word = pick(words);
          }
          std::memcpy(payload.data() + at, &word, 8);
        } else {
          payload[at] = static_cast<std::uint8_t>(next());
        }
      }
      if (chance(20)) payload.resize(below(payload.size()));
      const std::vector<std::uint8_t> framed = fmu::frameState(d_.guid, payload);
      return std::vector<char>(framed.begin(), framed.end());
    } catch (const std::exception&) {
      return bytes;
    }
  }

  // ---- the calls -----------------------------------------------------------------------------
  void oneCall() {
    // The life-cycle calls are drawn more often than the rest so that sequences get deep into
    // initialisation, stepping and state handling.
    static const std::vector<int> weights{1, 1, 2, 4, 1, 5, 5, 5, 2, 2,  // 0..9
                                          3, 3, 2, 1, 5, 4, 2, 1,        // 10..17 get/set
                                          3, 3, 2, 2, 3, 4,              // 18..23 states
                                          2, 1, 1, 10, 1,                // 24..28
                                          1, 2, 1, 1, 1};                // 29..33 status
    static const int total = [] {
      int s = 0;
      for (int w : weights) s += w;
      return s;
    }();
    int r = static_cast<int>(below(static_cast<std::size_t>(total)));
    int call = 0;
    while (r >= weights[static_cast<std::size_t>(call)]) r -= weights[static_cast<std::size_t>(call++)];
    switch (call) {
      case 0: {
        const char* p = f_.getTypesPlatform();
        ++tally_.calls;
        if (p == nullptr || std::strcmp(p, "default") != 0) ++tally_.versionChanges;
        break;
      }
      case 1: {
        const char* v = f_.getVersion();
        ++tally_.calls;
        if (v == nullptr || std::strcmp(v, "2.0") != 0) ++tally_.versionChanges;
        break;
      }
      case 2: setDebugLogging(); break;
      case 3: instantiate(); break;
      case 4: freeInstance(); break;
      case 5: setupExperiment(); break;
      case 6: simple("fmi2EnterInitializationMode", f_.enterInitializationMode); break;
      case 7: simple("fmi2ExitInitializationMode", f_.exitInitializationMode); break;
      case 8: simple("fmi2Terminate", f_.terminate); break;
      case 9: {
        const Target t = target();
        const std::size_t before = messagesOf(t);
        const fmi2Status s = f_.reset(t.c);
        if (s == fmi2OK && t.slot != nullptr) {
          t.slot->time = 0.0;
          limitSolverSteps(t.c);
        }
        check("fmi2Reset", s, t, before);
        break;
      }
      case 10: getReal(); break;
      case 11: getInteger(); break;
      case 12: getBoolean(); break;
      case 13: getString(); break;
      case 14: setReal(); break;
      case 15: setInteger(); break;
      case 16: setBoolean(); break;
      case 17: setString(); break;
      case 18: getFmuState(); break;
      case 19: setFmuState(); break;
      case 20: freeFmuState(); break;
      case 21: serializedSize(); break;
      case 22: serialize(); break;
      case 23: deserialize(); break;
      case 24: directionalDerivative(); break;
      case 25: inputDerivatives(); break;
      case 26: outputDerivatives(); break;
      case 27: doStep(); break;
      case 28: simple("fmi2CancelStep", f_.cancelStep); break;
      default: status(call - 29); break;
    }
  }

  void simple(const char* name, fmi2Status (*function)(fmi2Component)) {
    const Target t = target();
    const std::size_t before = messagesOf(t);
    check(name, function(t.c), t, before);
  }

  void setDebugLogging() {
    const Target t = target();
    const bool on = chance(60);
    std::vector<std::string> names;
    std::vector<fmi2String> pointers;
    const unsigned kind = static_cast<unsigned>(below(10));
    std::size_t n = 0;
    const fmi2String* array = nullptr;
    if (kind < 6) {
      const std::vector<std::string> declared(categories_.begin(), categories_.end());
      n = below(4);
      for (std::size_t i = 0; i < n; ++i) names.push_back(pick(declared));
      if (kind == 5) names.push_back("noSuchCategory");
      for (const auto& s : names) pointers.push_back(s.c_str());
      if (kind == 4 && !pointers.empty()) pointers[below(pointers.size())] = nullptr;
      n = pointers.size();
      array = pointers.data();
    } else if (kind < 8) {
      n = hugeCount();  // with NULL categories
    }
    const std::size_t before = messagesOf(t);
    const fmi2Status s = f_.setDebugLogging(t.c, on ? fmi2True : fmi2False, n, array);
    if (s == fmi2OK && t.slot != nullptr) {
      if (!on) t.slot->statusLoggingOn = false;
      if (on && n == 0) t.slot->statusLoggingOn = t.slot->hasLogger;  // every category on again
    }
    check("fmi2SetDebugLogging", s, t, before);
  }

  void instantiate() {
    auto slot = std::make_unique<Slot>();
    slot->log = std::make_unique<CheckingLog>();
    slot->log->declaredCategories = categories_;
    slot->log->instanceName = "fuzz" + std::to_string(serial_++);
    fmi2CallbackFunctions callbacks{};
    callbacks.logger = checkingLogger;
    callbacks.componentEnvironment = slot->log.get();
    const unsigned kind = static_cast<unsigned>(below(20));
    const char* name = slot->log->instanceName.c_str();
    fmi2Type type = fmi2CoSimulation;
    std::string guid = d_.guid;
    std::string resources = package_.resourceUri();
    const fmi2CallbackFunctions* functions = &callbacks;
    const char* guidArgument = guid.c_str();
    const char* resourceArgument = resources.c_str();
    switch (kind) {
      case 0: name = nullptr; break;
      case 1: name = ""; break;
      case 2: type = fmi2ModelExchange; break;
      case 3: type = fmi2ModelExchange; break;
      case 4: guidArgument = nullptr; break;
      case 5: guid = "{00000000-0000-0000-0000-000000000000}"; guidArgument = guid.c_str(); break;
      case 6: functions = nullptr; break;
      case 7: resourceArgument = nullptr; break;
      case 8: callbacks.logger = nullptr; break;
      case 9: resources = "file:///no/such/folder/"; resourceArgument = resources.c_str(); break;
      default: break;
    }
    const fmi2Component c =
        f_.instantiate(name, type, guidArgument, resourceArgument, functions, chance(50) ? fmi2True : fmi2False,
                       chance(30) ? fmi2True : fmi2False);
    ++tally_.calls;
    ++tally_.instantiations;
    if (c == nullptr) {
      ++tally_.refusedInstantiations;
      logTotals_.nullCategories += slot->log->nullCategories;
      logTotals_.undeclaredCategories += slot->log->undeclaredCategories;
      logTotals_.invalidStatuses += slot->log->invalidStatuses;
      // The refusal's message names NULL or an empty instance name: not a wrong name.
      return;
    }
    slot->c = c;
    // Usable: a non-NULL instance accepts the simplest call of its state.
    if (f_.setDebugLogging(c, fmi2False, 0, nullptr) != fmi2OK ||
        f_.setDebugLogging(c, fmi2True, 0, nullptr) != fmi2OK) {
      ++tally_.unusableInstances;
      tally_.problem("fmi2Instantiate returned an instance that refuses fmi2SetDebugLogging");
    }
    // Logging is back on everywhere: status messages are expected again (if there is a logger).
    slot->hasLogger = callbacks.logger != nullptr;
    slot->statusLoggingOn = slot->hasLogger;
    limitSolverSteps(c);
    slots_.push_back(std::move(slot));
    if (slots_.size() > kMaxInstances) {
      Slot* oldest = slots_.front().get();
      f_.freeInstance(oldest->c);
      forget(oldest);
    }
  }

  void freeInstance() {
    if (slots_.empty() || chance(15)) {
      f_.freeInstance(chance(50) ? nullptr : static_cast<fmi2Component>(garbage_));  // must be a no-op
      ++tally_.calls;
      return;
    }
    Slot* s = slots_[below(slots_.size())].get();
    f_.freeInstance(s->c);
    ++tally_.calls;
    forget(s);
  }

  void setupExperiment() {
    const Target t = target();
    static const std::vector<double> tolerances{1e-6, 1e-8, 0.0, -1.0, 2.0, 1e-300};
    static const std::vector<double> stops{10.0, 10.0, 1.0, 0.5, 100.0};
    const bool toleranceDefined = chance(30);
    const double tolerance = chance(80) ? pick(tolerances) : specialDouble();
    const double start = chance(75) ? 0.0 : (chance(50) ? 0.25 : specialDouble());
    // A stop time is nearly always given: without one the FMU must accept any step size, and
    // the sampled-data FMUs then spend time in proportion to it.
    const bool stopDefined = chance(97);
    const double stop = chance(85) ? start + pick(stops) : specialDouble();
    const std::size_t before = messagesOf(t);
    const fmi2Status s = f_.setupExperiment(t.c, toleranceDefined ? fmi2True : fmi2False, tolerance, start,
                                            stopDefined ? fmi2True : fmi2False, stop);
    if (s == fmi2OK && t.slot != nullptr) t.slot->time = start;
    check("fmi2SetupExperiment", s, t, before);
  }

  // One call of a value-array function: one time in 8 with NULL arrays and a huge count (and
  // half of those NULL references too), otherwise `call` with real arrays; checked either way.
  template <class Function, class Call>
  void arrayCall(const char* name, Function function, Call call) {
    const Target t = target();
    const std::size_t before = messagesOf(t);
    const fmi2Status s =
        chance(8) ? function(t.c, chance(50) ? nullptr : fixedReferences_, hugeCount(), nullptr) : call(t);
    check(name, s, t, before);
  }

  template <class T, class Fill>
  void setValues(const char* name, int type, fmi2Status (*function)(fmi2Component, const fmi2ValueReference[],
                                                                    size_t, const T[]),
                 Fill fill) {
    arrayCall(name, function, [&](const Target& t) {
      const std::size_t n = count();
      std::vector<fmi2ValueReference> vr(n);
      std::vector<T> values(n);
      for (std::size_t i = 0; i < n; ++i) {
        vr[i] = valueReference(type);
        values[i] = fill(variableFor(type, vr[i]));
      }
      return function(t.c, n > 0 && chance(5) ? nullptr : vr.data(), n, values.data());
    });
  }

  void setReal() {
    setValues<fmi2Real>("fmi2SetReal", 0, f_.setReal, [&](const md::ScalarVariable* v) { return realValue(v); });
  }
  void setInteger() {
    setValues<fmi2Integer>("fmi2SetInteger", 1, f_.setInteger,
                           [&](const md::ScalarVariable* v) { return integerValue(v); });
  }
  void setBoolean() {
    setValues<fmi2Boolean>("fmi2SetBoolean", 2, f_.setBoolean, [&](const md::ScalarVariable*) { return booleanValue(); });
  }
  void setString() {
    static const std::string longText(5000, 'x');
    static const char invalidUtf8[] = {'\xc3', '\x28', '\xff', 0};
    setValues<fmi2String>("fmi2SetString", 3, f_.setString, [&](const md::ScalarVariable*) -> fmi2String {
      switch (below(5)) {
        case 0: return nullptr;
        case 1: return "";
        case 2: return longText.c_str();
        case 3: return invalidUtf8;
        default: return "text";
      }
    });
  }

  template <class T>
  void getValues(const char* name, int type,
                 fmi2Status (*function)(fmi2Component, const fmi2ValueReference[], size_t, T[])) {
    arrayCall(name, function, [&](const Target& t) {
      const std::size_t n = count();
      std::vector<fmi2ValueReference> vr(n);
      std::vector<T> values(n);
      for (std::size_t i = 0; i < n; ++i) vr[i] = valueReference(type);
      const fmi2Status s = function(t.c, vr.data(), n, n > 0 && chance(5) ? nullptr : values.data());
      if constexpr (std::is_same_v<T, fmi2String>) {
        if (s == fmi2OK) {
          for (std::size_t i = 0; i < n; ++i) {
            if (values[i] == nullptr) {
              tally_.problem("fmi2GetString returned fmi2OK with a NULL string");
              ++tally_.invalidStatuses;
            } else {
              (void)std::strlen(values[i]);  // readable (ASan checks)
            }
          }
        }
      }
      return s;
    });
  }

  void getReal() { getValues<fmi2Real>("fmi2GetReal", 0, f_.getReal); }
  void getInteger() { getValues<fmi2Integer>("fmi2GetInteger", 1, f_.getInteger); }
  void getBoolean() { getValues<fmi2Boolean>("fmi2GetBoolean", 2, f_.getBoolean); }
  void getString() { getValues<fmi2String>("fmi2GetString", 3, f_.getString); }

  void getFmuState() {
    const Target t = target();
    const std::size_t before = messagesOf(t);
    const unsigned kind = static_cast<unsigned>(below(10));
    fmi2FMUstate state = nullptr;
    fmi2Status s;
    if (kind == 0) {
      s = f_.getFMUstate(t.c, nullptr);
    } else if (kind < 3) {
      state = stateHandle(t);  // overwrite an existing one (or refuse a foreign one)
      const fmi2FMUstate given = state;
      s = f_.getFMUstate(t.c, &state);
      if (s == fmi2OK && given == nullptr && state != nullptr && t.slot != nullptr) t.slot->states.push_back(state);
    } else {
      s = f_.getFMUstate(t.c, &state);
      if (s == fmi2OK && state != nullptr && t.slot != nullptr) t.slot->states.push_back(state);
    }
    check("fmi2GetFMUstate", s, t, before);
  }

  void setFmuState() {
    const Target t = target();
    const std::size_t before = messagesOf(t);
    const fmi2Status s = f_.setFMUstate(t.c, stateHandle(t));
    if (s == fmi2OK && t.slot != nullptr) {
      ++tally_.restoredStates;
      refreshTime(t.slot);
    }
    check("fmi2SetFMUstate", s, t, before);
  }

  void freeFmuState() {
    const Target t = target();
    const std::size_t before = messagesOf(t);
    fmi2Status s;
    if (chance(10)) {
      s = f_.freeFMUstate(t.c, nullptr);
    } else {
      fmi2FMUstate state = stateHandle(t);
      const fmi2FMUstate given = state;
      s = f_.freeFMUstate(t.c, &state);
      if (s == fmi2OK && given != nullptr && t.slot != nullptr) {
        auto& own = t.slot->states;
        for (auto it = own.begin(); it != own.end(); ++it) {
          if (*it == given) {
            own.erase(it);
            break;
          }
        }
        if (state != nullptr) tally_.problem("fmi2FreeFMUstate did not set the handle to NULL");
      }
    }
    check("fmi2FreeFMUstate", s, t, before);
  }

  void serializedSize() {
    const Target t = target();
    const std::size_t before = messagesOf(t);
    std::size_t size = 0;
    const fmi2Status s = f_.serializedFMUstateSize(t.c, stateHandle(t), chance(10) ? nullptr : &size);
    if (s == fmi2OK && size == 0) tally_.problem("fmi2SerializedFMUstateSize gave 0 bytes");
    check("fmi2SerializedFMUstateSize", s, t, before);
  }

  void serialize() {
    const Target t = target();
    const fmi2FMUstate state = stateHandle(t);
    std::size_t size = 0;
    if (t.slot != nullptr) (void)f_.serializedFMUstateSize(t.c, state, &size);
    const unsigned kind = static_cast<unsigned>(below(10));
    std::size_t bufferSize = size;
    if (kind == 0 && size > 0) bufferSize = size - 1 - below(size);
    if (kind == 1) bufferSize = size + 100;
    std::vector<char> buffer(bufferSize + 1);
    const std::size_t before = messagesOf(t);
    const fmi2Status s = f_.serializeFMUstate(t.c, state, kind == 2 ? nullptr : buffer.data(),
                                              kind == 2 ? hugeCount() : bufferSize);
    if (s == fmi2OK && size > 0) {
      buffer.resize(size);
      if (serialized_.size() < 24) {
        serialized_.push_back(buffer);
      } else {
        serialized_[below(serialized_.size())] = buffer;
      }
    }
    check("fmi2SerializeFMUstate", s, t, before);
  }

  void deserialize() {
    const Target t = target();
    const std::vector<char> bytes = serializedBytes();
    const unsigned kind = static_cast<unsigned>(below(10));
    fmi2FMUstate state = nullptr;
    if (kind < 2) state = stateHandle(t);
    const fmi2FMUstate given = state;
    const std::size_t before = messagesOf(t);
    fmi2Status s;
    if (kind == 2) {
      s = f_.deSerializeFMUstate(t.c, nullptr, hugeCount(), &state);
    } else if (kind == 3) {
      s = f_.deSerializeFMUstate(t.c, bytes.data(), bytes.size(), nullptr);
    } else {
      s = f_.deSerializeFMUstate(t.c, bytes.data(), bytes.size(), &state);
    }
    if (s == fmi2OK && given == nullptr && state != nullptr && t.slot != nullptr) {
      t.slot->states.push_back(state);
      // Mostly restore what was just read, so that re-framed payloads reach the restore code.
      if (chance(70)) {
        const std::size_t beforeSet = messagesOf(t);
        const fmi2Status set = f_.setFMUstate(t.c, state);
        if (set == fmi2OK) {
          ++tally_.restoredStates;
          refreshTime(t.slot);
        }
        check("fmi2SetFMUstate", set, t, beforeSet);
      }
    }
    check("fmi2DeSerializeFMUstate", s, t, before);
  }

  void directionalDerivative() {
    const Target t = target();
    const std::size_t before = messagesOf(t);
    const std::size_t nu = count() % 8, nk = count() % 8;
    std::vector<fmi2ValueReference> unknown(nu), known(nk);
    std::vector<fmi2Real> dvKnown(nk), dvUnknown(nu);
    for (auto& v : unknown) v = valueReference(0);
    for (auto& v : known) v = valueReference(0);
    for (auto& v : dvKnown) v = chance(80) ? 1.0 : specialDouble();
    fmi2Status s;
    if (chance(10)) {
      s = f_.getDirectionalDerivative(t.c, nullptr, hugeCount(), nullptr, hugeCount(), nullptr, nullptr);
    } else {
      s = f_.getDirectionalDerivative(t.c, unknown.data(), nu, known.data(), nk, dvKnown.data(),
                                      chance(5) ? nullptr : dvUnknown.data());
    }
    check("fmi2GetDirectionalDerivative", s, t, before);
  }

  void inputDerivatives() {
    const Target t = target();
    const std::size_t before = messagesOf(t);
    const std::size_t n = count() % 8;
    std::vector<fmi2ValueReference> vr(n);
    std::vector<fmi2Integer> order(n, 1);
    std::vector<fmi2Real> value(n, 1.0);
    for (auto& v : vr) v = valueReference(0);
    const fmi2Status s = chance(20) ? f_.setRealInputDerivatives(t.c, nullptr, hugeCount(), nullptr, nullptr)
                                    : f_.setRealInputDerivatives(t.c, vr.data(), n, order.data(), value.data());
    check("fmi2SetRealInputDerivatives", s, t, before);
  }

  void outputDerivatives() {
    const Target t = target();
    const std::size_t before = messagesOf(t);
    const std::size_t n = count() % 8;
    std::vector<fmi2ValueReference> vr(n);
    std::vector<fmi2Integer> order(n, 1);
    std::vector<fmi2Real> value(n);
    for (auto& v : vr) v = valueReference(0);
    const fmi2Status s = chance(20) ? f_.getRealOutputDerivatives(t.c, nullptr, hugeCount(), nullptr, nullptr)
                                    : f_.getRealOutputDerivatives(t.c, vr.data(), n, order.data(), value.data());
    check("fmi2GetRealOutputDerivatives", s, t, before);
  }

  void doStep() {
    const Target t = target();
    static const std::vector<double> goodSteps{1e-3, 1e-3, 1e-4, 1e-2, 2.5e-3};
    static const std::vector<double> badSteps{0.0, -0.0, -1e-3, std::numeric_limits<double>::quiet_NaN(),
                                              std::numeric_limits<double>::infinity(),
                                              -std::numeric_limits<double>::infinity(),
                                              std::numeric_limits<double>::denorm_min(), 1e300, 1e6};
    const double time = t.slot != nullptr ? t.slot->time : 0.0;
    const double point = chance(90) ? time : (chance(50) ? time + 0.5 : specialDouble());
    const double h = chance(85) ? pick(goodSteps) : pick(badSteps);
    const std::size_t before = messagesOf(t);
    if (std::getenv("FUZZ_TRACE")) std::fprintf(stderr, "doStep(%.17g, %.17g)\n", point, h);
    const fmi2Status s = f_.doStep(t.c, point, h, chance(50) ? fmi2True : fmi2False);
    ++tally_.steps;
    if (s == fmi2Discard) ++tally_.discards;
    if (s == fmi2OK && t.slot != nullptr) t.slot->time = point + h;
    check("fmi2DoStep", s, t, before);
  }

  void status(int which) {
    const Target t = target();
    const std::size_t before = messagesOf(t);
    // Every kind, mostly the wrong one for the function (values outside the enumeration would be
    // undefined behaviour in the caller, not a test of the FMU).
    static const std::vector<fmi2StatusKind> kinds{fmi2DoStepStatus, fmi2PendingStatus, fmi2LastSuccessfulTime,
                                                   fmi2Terminated};
    const fmi2StatusKind kind = pick(kinds);
    const bool nullValue = chance(10);
    fmi2Status s = fmi2OK;
    const char* name = "";
    switch (which) {
      case 0: {
        fmi2Status v = fmi2OK;
        s = f_.getStatus(t.c, kind, nullValue ? nullptr : &v);
        if (s == fmi2OK && !isValidStatus(v)) {
          ++tally_.invalidStatuses;
          tally_.problem("fmi2GetStatus gave an invalid status value");
        }
        name = "fmi2GetStatus";
        break;
      }
      case 1: {
        fmi2Real v = 0;
        s = f_.getRealStatus(t.c, kind, nullValue ? nullptr : &v);
        name = "fmi2GetRealStatus";
        break;
      }
      case 2: {
        fmi2Integer v = 0;
        s = f_.getIntegerStatus(t.c, kind, nullValue ? nullptr : &v);
        name = "fmi2GetIntegerStatus";
        break;
      }
      case 3: {
        fmi2Boolean v = 0;
        s = f_.getBooleanStatus(t.c, kind, nullValue ? nullptr : &v);
        name = "fmi2GetBooleanStatus";
        break;
      }
      default: {
        fmi2String v = nullptr;
        s = f_.getStringStatus(t.c, kind, nullValue ? nullptr : &v);
        if (s == fmi2OK && v == nullptr) tally_.problem("fmi2GetStringStatus gave fmi2OK and NULL");
        name = "fmi2GetStringStatus";
        break;
      }
    }
    check(name, s, t, before);
  }

  const importer::FmuPackage& package_;
  const importer::Fmi2Functions& f_;
  const md::ModelDescription& d_;
  std::mt19937_64 rng_;
  std::set<std::string> categories_;
  std::vector<const md::ScalarVariable*> variablesByType_[4];
  std::vector<std::unique_ptr<Slot>> slots_;
  const md::ScalarVariable* solverSteps_ = nullptr;  // maxSolverSteps, where the FMU has one
  std::vector<fmi2FMUstate> staleStates_;
  std::vector<std::vector<char>> serialized_;
  CheckingLog logTotals_;
  Tally tally_;
  std::size_t serial_ = 0;
  // A foreign pointer: readable memory that is not an instance or a state of the FMU.
  alignas(16) unsigned char garbage_[256];
  fmi2ValueReference fixedReferences_[1] = {1};
};

class FmuApiFuzzTest : public ::testing::TestWithParam<std::string> {};

TEST_P(FmuApiFuzzTest, RandomCallSequencesAlwaysReturnAStatusAndLeaveAFreshInstanceExact) {
  const importer::FmuPackage package(projectFmuFile(GetParam()));
  const std::vector<double> clean = runReferenceCase(package, "clean");
  ASSERT_FALSE(clean.empty());
  Tally sum;
  const std::size_t calls = callsPerSeed();
  for (std::uint64_t seed : kSeeds) {
    ApiFuzzer fuzzer(package, seed);
    fuzzer.run(calls);
    const Tally& t = fuzzer.tally();
    SCOPED_TRACE("seed " + std::to_string(seed));
    EXPECT_EQ(t.invalidStatuses, 0u) << t.firstProblem;
    EXPECT_EQ(t.foreignComponentAccepted, 0u) << t.firstProblem;
    EXPECT_EQ(t.unusableInstances, 0u) << t.firstProblem;
    EXPECT_EQ(t.silentErrors, 0u) << t.firstProblem;
    EXPECT_EQ(t.versionChanges, 0u);
    EXPECT_EQ(fuzzer.nullCategories(), 0u) << fuzzer.firstLogProblem();
    EXPECT_EQ(fuzzer.undeclaredCategories(), 0u) << fuzzer.firstLogProblem();
    EXPECT_EQ(fuzzer.invalidLogStatuses(), 0u) << fuzzer.firstLogProblem();
    EXPECT_EQ(fuzzer.wrongInstanceNames(), 0u) << fuzzer.firstLogProblem();
    EXPECT_TRUE(t.firstProblem.empty()) << t.firstProblem;
    // The sequences went somewhere: instances were made and refused, steps taken, states restored.
    EXPECT_GT(t.instantiations, t.refusedInstantiations);
    EXPECT_GT(t.refusedInstantiations, 0u);
    EXPECT_GT(t.okStatuses, t.calls / 10);
    EXPECT_GT(t.errorStatuses, t.calls / 10);
    EXPECT_GT(t.restoredStates, 0u);
    // With the fuzzed instances still alive, and again after they are freed, a fresh instance runs
    // the reference case to the same bits as before any of it.
    EXPECT_TRUE(bitwiseEqual(runReferenceCase(package, "beside"), clean));
    const std::size_t messages = fuzzer.messages();
    fuzzer.freeAll();
    EXPECT_TRUE(bitwiseEqual(runReferenceCase(package, "after"), clean));
    std::printf("%s seed %llu: %zu calls (%zu OK, %zu Error, %zu Discard), %zu instantiations (%zu refused), "
                "%zu steps, %zu states restored, %zu log messages\n",
                GetParam().c_str(), static_cast<unsigned long long>(seed), t.calls, t.okStatuses, t.errorStatuses,
                t.discards, t.instantiations, t.refusedInstantiations, t.steps, t.restoredStates, messages);
    sum.calls += t.calls;
  }
  EXPECT_EQ(foreignEnvironmentMessages(), 0u);
  EXPECT_GE(sum.calls, calls * std::size(kSeeds));
  std::printf("%s: %zu calls in all\n", GetParam().c_str(), sum.calls);
}

INSTANTIATE_TEST_SUITE_P(EveryProjectFmu, FmuApiFuzzTest, ::testing::ValuesIn(projectFmuIds()),
                         fmuTestName);

}  // namespace
}  // namespace flexarm::robustness
