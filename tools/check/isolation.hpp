#pragma once
// Runs one piece of the runtime check in a child process (fork), so that an FMU that crashes,
// aborts, calls exit() or hangs becomes a finding instead of ending `flexarm check`: the checker
// runs FMUs it did not build. The child loads the binary itself (the parent never does), reports
// findings, recorded rows and progress through a pipe, and ends with _exit so that nothing of the
// parent's state (atexit handlers, stdio buffers) runs twice. Its stdout goes to stderr, keeping
// the checker's report on stdout clean.
#include <chrono>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "tools/check/finding.hpp"

namespace flexarm::check {

struct ChildOutcome;

// The child's side of the pipe. Writing never throws (a broken pipe only loses the message).
class ChildChannel {
 public:
  explicit ChildChannel(int fd) : fd_(fd) {}
  // Without a child (Windows): each message goes straight into `outcome`.
  explicit ChildChannel(ChildOutcome& outcome) : direct_(&outcome) {}
  void finding(const Finding& finding);
  void row(std::span<const double> values);  // one recorded row, time first
  // Where the child is, so that a crash can be placed ("fmi2DoStep at t = 0.25").
  void progress(const std::string& where);
  void finish();

 private:
  void writeLine(const std::string& line);
  int fd_ = -1;
  ChildOutcome* direct_ = nullptr;
};

struct ChildOutcome {
  std::vector<Finding> findings;
  std::vector<std::vector<double>> rows;
  std::string lastProgress;
  bool finished = false;               // the body returned normally
  std::optional<std::string> failure;  // how the child ended otherwise
};

// Forks; the child runs body(channel) and exits. A body that throws is reported as an error
// finding "checker-internal". Throws flexarm::Error(Io) when the child cannot be started.
// Windows has no fork: there the body runs in this process and thread, so an FMU that crashes or
// hangs ends or stops the checker, and `timeout` is not enforced (docs/platforms.md).
ChildOutcome runInChild(const std::function<void(ChildChannel&)>& body, std::chrono::milliseconds timeout);

}  // namespace flexarm::check
