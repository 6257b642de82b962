#include "tools/master/interrupt.hpp"

namespace flexarm::master {
namespace {

// The one global: see interrupt.hpp.
std::atomic<bool> interruptRequested{false};
static_assert(std::atomic<bool>::is_always_lock_free,
              "a signal handler may only touch lock-free atomics");

#if defined(_WIN32)
// The C runtime resets the handler to SIG_DFL before calling it (on a thread of its own, for
// Ctrl-C), so it installs itself again for a second Ctrl-C.
void onInterrupt(int) {
  interruptRequested.store(true);
  std::signal(SIGINT, &onInterrupt);
}
#else
void onInterrupt(int) { interruptRequested.store(true); }
#endif

}  // namespace

#if defined(_WIN32)
InterruptGuard::InterruptGuard() {
  interruptRequested.store(false);
  previous_ = std::signal(SIGINT, &onInterrupt);
}

InterruptGuard::~InterruptGuard() { std::signal(SIGINT, previous_ == SIG_ERR ? SIG_DFL : previous_); }
#else
InterruptGuard::InterruptGuard() {
  interruptRequested.store(false);
  struct sigaction action{};
  action.sa_handler = &onInterrupt;
  sigemptyset(&action.sa_mask);
  action.sa_flags = 0;  // no SA_RESTART: a blocking write returns, the run loop sees the flag
  sigaction(SIGINT, &action, &previous_);
}

InterruptGuard::~InterruptGuard() { sigaction(SIGINT, &previous_, nullptr); }
#endif

const std::atomic<bool>& InterruptGuard::flag() noexcept { return interruptRequested; }

}  // namespace flexarm::master
