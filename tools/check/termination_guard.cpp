#include "tools/check/termination_guard.hpp"

#include <atomic>
#include <cstring>
#include <string>

namespace flexarm::check {
namespace {

// The one global: see termination_guard.hpp.
std::atomic<int> receivedSignal{0};
static_assert(std::atomic<int>::is_always_lock_free, "a signal handler may only touch lock-free atomics");

constexpr int kSignals[] = {SIGINT, SIGTERM,
#if !defined(_WIN32)
                            SIGHUP
#endif
};
constexpr std::size_t kSignalCount = sizeof kSignals / sizeof kSignals[0];

int guardDepth = 0;  // only the checker's own thread creates guards

void onTerminationSignal(int number) {
  int none = 0;
  receivedSignal.compare_exchange_strong(none, number);  // the first signal is the one reported
#if defined(_WIN32)
  std::signal(number, &onTerminationSignal);  // the C runtime resets the handler before calling it
#endif
}

#if defined(_WIN32)
void (*previousHandlers[kSignalCount])(int) = {};
#else
struct sigaction previousActions[kSignalCount];
#endif

std::string signalName(int number) {
#if defined(_WIN32)
  return number == SIGINT ? "SIGINT" : number == SIGTERM ? "SIGTERM" : "signal " + std::to_string(number);
#else
  const char* name = strsignal(number);
  return "signal " + std::to_string(number) + (name != nullptr ? std::string(" (") + name + ")" : std::string());
#endif
}

}  // namespace

CheckInterrupted::CheckInterrupted(int signalNumber)
    : std::runtime_error("the check was stopped by " + signalName(signalNumber) +
                         "; its child processes were ended and its temporary files removed"),
      signal_(signalNumber) {}

TerminationGuard::TerminationGuard() {
  if (guardDepth++ > 0) return;
  receivedSignal.store(0);
  for (std::size_t i = 0; i < kSignalCount; ++i) {
#if defined(_WIN32)
    previousHandlers[i] = std::signal(kSignals[i], &onTerminationSignal);
#else
    struct sigaction action{};
    action.sa_handler = &onTerminationSignal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = 0;  // no SA_RESTART: a blocking poll returns EINTR and the wait sees the flag
    sigaction(kSignals[i], &action, &previousActions[i]);
#endif
  }
}

TerminationGuard::~TerminationGuard() {
  if (--guardDepth > 0) return;
  for (std::size_t i = 0; i < kSignalCount; ++i) {
#if defined(_WIN32)
    std::signal(kSignals[i], previousHandlers[i] == SIG_ERR ? SIG_DFL : previousHandlers[i]);
#else
    sigaction(kSignals[i], &previousActions[i], nullptr);
#endif
  }
}

int pendingSignal() noexcept { return guardDepth > 0 ? receivedSignal.load() : 0; }

void throwIfInterrupted() {
  if (const int number = pendingSignal(); number != 0) throw CheckInterrupted(number);
}

void resetTerminationSignalsInChild() noexcept {
  for (int number : kSignals) std::signal(number, SIG_DFL);
}

}  // namespace flexarm::check
