#pragma once
// Ctrl-C during a run: SIGINT sets a flag that the run checks before every base step, so the run
// stops at a step boundary, terminates and frees every instance, and keeps the CSV rows so far.
//
// The flag is the master's only global mutable state, and unavoidably so: a signal handler can
// reach no other object. It is a lock-free std::atomic<bool>, which a handler may write
// (async-signal-safe, [support.signal]).
#include <atomic>
#include <csignal>

namespace flexarm::master {

// Installs the SIGINT handler for its lifetime and restores the previous one afterwards.
class InterruptGuard {
 public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

  // The flag the handler sets; pass it to RunHooks::interrupt.
  static const std::atomic<bool>& flag() noexcept;

 private:
#if defined(_WIN32)
  void (*previous_)(int) = nullptr;  // Windows has no sigaction; signal() maps Ctrl-C to SIGINT
#else
  struct sigaction previous_{};
#endif
};

}  // namespace flexarm::master
