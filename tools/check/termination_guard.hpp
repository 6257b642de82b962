#pragma once
// SIGINT, SIGTERM and SIGHUP while `flexarm check` runs. The checker owns a temporary folder (the
// extracted FMU) and child processes (isolation.hpp); a signal that killed it on the spot would
// leave both behind. So for the length of a check these signals only set a flag: the wait for a
// child (isolation.cpp) notices it at once (poll returns EINTR, and at the latest after 200 ms),
// the stages notice it between them, and CheckInterrupted is thrown. Unwinding kills the child's
// process group and removes the temporary folder; the program then ends with the signal
// (tools/flexarm.cpp), as it would have without the guard. SIGKILL cannot be caught: then the
// children die with their parent (PR_SET_PDEATHSIG) and only the folder stays.
//
// The flag is the checker's one global mutable state, unavoidably: a signal handler can reach no
// other object. It is a lock-free atomic, which a handler may write.
#include <csignal>
#include <stdexcept>

namespace flexarm::check {

class CheckInterrupted : public std::runtime_error {
 public:
  explicit CheckInterrupted(int signalNumber);
  int signalNumber() const noexcept { return signal_; }

 private:
  int signal_;
};

// Installs the handlers for its lifetime and restores the previous ones afterwards. Guards nest
// (the outermost installs); a signal that arrives while one is alive is reported by
// pendingSignal() until the outermost guard ends.
class TerminationGuard {
 public:
  TerminationGuard();
  ~TerminationGuard();
  TerminationGuard(const TerminationGuard&) = delete;
  TerminationGuard& operator=(const TerminationGuard&) = delete;
};

// The signal that arrived while a guard was alive, or 0.
int pendingSignal() noexcept;

// Throws CheckInterrupted when a signal is pending.
void throwIfInterrupted();

// Restores the signals' default handling in a child process (isolation.cpp), so that nothing of
// the parent's guard runs there.
void resetTerminationSignalsInChild() noexcept;

}  // namespace flexarm::check
