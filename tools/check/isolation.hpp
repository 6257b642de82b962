#pragma once
// Runs one piece of the runtime check in a child process (fork), so that an FMU that crashes,
// aborts, calls exit() or hangs becomes a finding instead of ending `flexarm check`: the checker
// runs FMUs it did not build. The child loads the binary itself (the parent never does), reports
// findings and recorded rows through a pipe and where it is through memory shared with the parent,
// and ends with _exit so that nothing of the parent's state (atexit handlers, stdio buffers) runs
// twice. Its stdout goes to stderr, keeping the checker's report on stdout clean.
//
// What the parent bounds, whatever the FMU does and however long its experiment is:
//   memory     rows are handed to a sink one at a time as they arrive and never kept here; a
//              child whose rows nobody reads only counts them; runChildPair compares two
//              children's rows in step, holding at most kPairQueueBytes of either's rows;
//   time       a call into the FMU that makes no progress for `callTimeout` hangs (the child
//              reports progress before every call); at `deadline`, the end of the check's time
//              budget, the child is stopped whatever it is doing, and the outcome says which;
//   processes  the child leads a process group of its own and, on Linux, dies with its parent
//              (PR_SET_PDEATHSIG); a stopped child is killed with its whole group, so nothing the
//              FMU started lives on. A signal to the checker (termination_guard.hpp) ends the wait:
//              the group is killed and CheckInterrupted thrown.
#include <chrono>
#include <cstddef>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "tools/check/finding.hpp"

namespace flexarm::check {

struct ChildOutcome;
using RowSink = std::function<void(std::span<const double> row)>;

// The child's side. Writing never throws (a broken pipe only loses the message).
class ChildChannel {
 public:
  struct Shared;  // the progress slot in memory shared with the parent
  // In a child: the pipe's write end and the shared slot; rows are sent only when `sendRows`.
  ChildChannel(int fd, Shared* shared, bool sendRows);
  // Without a child (Windows): each message goes straight into `outcome` and `sink`.
  ChildChannel(ChildOutcome& outcome, const RowSink& sink);
  ChildChannel(const ChildChannel&) = delete;
  ChildChannel& operator=(const ChildChannel&) = delete;

  void finding(const Finding& finding);
  void row(std::span<const double> values);  // one recorded row, time first
  // Where the child is, so that a crash or a hang can be placed: "fmi2Instantiate", or a call at
  // a time, "fmi2DoStep at t = 0.25" (formatted by the parent, so a step costs no formatting).
  void progress(std::string_view where);
  void progress(std::string_view call, double time);
  // How many messages the FMU logged in this child (the logging rules need to know it logged).
  void fmuMessages(std::size_t count);
  // A line for the stage's summary ("3 state events").
  void note(const std::string& text);
  void finish();

 private:
  void frame(char type, const void* data, std::size_t size);
  void flush();
  int fd_ = -1;
  Shared* shared_ = nullptr;
  bool sendRows_ = true;
  std::vector<char> buffer_;
  ChildOutcome* direct_ = nullptr;
  const RowSink* directSink_ = nullptr;
};

struct ChildLimits {
  // A call into the FMU that does not return (no progress, no message) for this long hangs.
  std::chrono::milliseconds callTimeout{std::chrono::seconds(60)};
  // The end of the check's time budget, and the budget's length (for the messages).
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
  std::chrono::milliseconds budget{0};
};

enum class ChildEnd {
  Finished,     // the body returned
  Stopped,      // the parent stopped it on purpose (runChildPair, after a difference)
  Crashed,      // a signal ended it
  Exited,       // it ended the process before the body returned (exit() inside the FMU)
  Hung,         // a call made no progress for callTimeout
  OutOfBudget,  // the check's time budget ran out while it ran
};

struct ChildOutcome {
  std::vector<Finding> findings;
  std::size_t rows = 0;         // rows the child recorded (each went to the sink, if there was one)
  std::size_t fmuMessages = 0;  // messages the FMU logged, as the child reported them
  std::vector<std::string> notes;
  std::string lastProgress;
  ChildEnd end = ChildEnd::Finished;
  bool finished = false;               // end == Finished
  std::optional<std::string> failure;  // Crashed, Exited, Hung, OutOfBudget: what was seen

  bool outOfBudget() const { return end == ChildEnd::OutOfBudget; }
};

// Forks; the child runs body(channel) and exits. A body that throws is reported as an error
// finding "checker-internal". Throws flexarm::Error(Io) when the child cannot be started and
// CheckInterrupted when a termination signal arrives. Without `sink` the child counts its rows
// and sends none. Windows has no fork: there the body runs in this process and thread, so an FMU
// that crashes or hangs ends or stops the checker, and the limits are not enforced
// (docs/platforms.md).
ChildOutcome runInChild(const std::function<void(ChildChannel&)>& body, const ChildLimits& limits,
                        const RowSink& sink = {});

inline constexpr std::size_t kPairQueueBytes = std::size_t{8} << 20;

struct PairOutcome {
  ChildOutcome first, second;
  std::size_t comparedRows = 0;  // pairs handed to the comparison
  bool stoppedEarly = false;     // the comparison asked to stop (both children were Stopped)
};

// Runs two children at the same time and hands their rows to `compare` in pairs, in order (the
// first row of each, then the second of each, ...); `compare` returns false to stop both. Rows
// beyond the shorter run are counted, not compared. The faster child waits on its pipe while its
// queue is full, so memory stays bounded; waiting so does not count as a hang. On Windows the two
// run one after the other and only the first kWindowsPairRows rows are compared.
inline constexpr std::size_t kWindowsPairRows = 1U << 16;
PairOutcome runChildPair(const std::function<void(ChildChannel&)>& first,
                         const std::function<void(ChildChannel&)>& second, const ChildLimits& limits,
                         const std::function<bool(std::span<const double>, std::span<const double>)>& compare);

}  // namespace flexarm::check
