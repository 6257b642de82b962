#include "tools/check/isolation.hpp"

#if !defined(_WIN32)
#include <poll.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>
#if defined(__linux__)
#include <sys/prctl.h>
#endif
#endif

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <exception>

#include "common/error.hpp"
#include "common/number_text.hpp"
#include "tools/check/termination_guard.hpp"

namespace flexarm::check {

// Written by the child before every call into the FMU, read by the parent: the sequence number
// tells it the child is moving, the text where it is when it crashes or hangs. The parent reads
// the text only once the child has stopped, so it never sees half a write.
struct ChildChannel::Shared {
  std::atomic<std::uint64_t> sequence{0};
  std::atomic<std::uint64_t> rows{0};  // recorded so far, sent or not: known however the child ends
  double time = 0.0;
  int hasTime = 0;
  char text[240] = {};
};

namespace {

using Clock = std::chrono::steady_clock;

// Frames on the pipe: a type byte, the payload's length (4 bytes, this machine's order: both ends
// are the same program) and the payload.
constexpr char kFindingFrame = 'F';   // severity, rule, section, location, message: escaped, tab-separated
constexpr char kRowFrame = 'R';       // the row's doubles, as they are in memory (exact)
constexpr char kMessagesFrame = 'M';  // std::uint64_t: messages the FMU logged
constexpr char kNoteFrame = 'N';      // a line of text for the stage's summary
constexpr char kEndFrame = 'E';       // the body returned
constexpr std::size_t kHeaderBytes = 5;
constexpr std::size_t kFlushBytes = 64U << 10;
constexpr std::uint32_t kMaxFrameBytes = 1U << 30;
constexpr auto kPollSlice = std::chrono::milliseconds(200);

std::string escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '\\': out += "\\\\"; break;
      case '\t': out += "\\t"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      default: out += c;
    }
  }
  return out;
}

std::string findingText(const Finding& f) {
  return std::string(md::toString(f.severity)) + "\t" + escape(f.rule) + "\t" + escape(f.section) + "\t" +
         escape(f.location) + "\t" + escape(f.message) + "\t" + escape(f.standard);
}

std::string whereOf(std::string_view call, double time) {
  return std::string(call) + " at t = " + shortestNumber(time);
}

// The body, with whatever it throws reported as a finding, and the end mark.
void runBody(const std::function<void(ChildChannel&)>& body, ChildChannel& channel) {
  try {
    body(channel);
  } catch (const std::exception& e) {
    channel.finding(errorFinding("checker-internal", "2.1", "", std::string("the checker failed: ") + e.what()));
  } catch (...) {
    channel.finding(errorFinding("checker-internal", "2.1", "", "the checker failed"));
  }
  channel.finish();
}

}  // namespace

// ---- The child's side ------------------------------------------------------------------------

ChildChannel::ChildChannel(int fd, Shared* shared, bool sendRows) : fd_(fd), shared_(shared), sendRows_(sendRows) {
  buffer_.reserve(kFlushBytes + 1024);
}

ChildChannel::ChildChannel(ChildOutcome& outcome, const RowSink& sink) : direct_(&outcome), directSink_(&sink) {}

void ChildChannel::frame(char type, const void* data, std::size_t size) {
  const auto length = static_cast<std::uint32_t>(size);
  buffer_.push_back(type);
  const char* lengthBytes = reinterpret_cast<const char*>(&length);
  buffer_.insert(buffer_.end(), lengthBytes, lengthBytes + sizeof length);
  const char* bytes = static_cast<const char*>(data);
  buffer_.insert(buffer_.end(), bytes, bytes + size);
  if (buffer_.size() >= kFlushBytes) flush();
}

void ChildChannel::flush() {
#if !defined(_WIN32)
  std::size_t written = 0;
  while (written < buffer_.size()) {
    const ssize_t n = ::write(fd_, buffer_.data() + written, buffer_.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    written += static_cast<std::size_t>(n);
  }
#endif
  buffer_.clear();
}

void ChildChannel::finding(const Finding& f) {
  if (direct_ != nullptr) {
    direct_->findings.push_back(f);
    return;
  }
  const std::string text = findingText(f);
  frame(kFindingFrame, text.data(), text.size());
  flush();  // a finding must survive a crash that follows it
}

void ChildChannel::row(std::span<const double> values) {
  if (direct_ != nullptr) {
    ++direct_->rows;
    if (*directSink_) (*directSink_)(values);
    return;
  }
  shared_->rows.fetch_add(1, std::memory_order_relaxed);
  if (sendRows_) frame(kRowFrame, values.data(), values.size_bytes());
}

void ChildChannel::progress(std::string_view where) {
  if (direct_ != nullptr) {
    direct_->lastProgress = std::string(where);
    return;
  }
  const std::size_t n = std::min(where.size(), sizeof shared_->text - 1);
  std::memcpy(shared_->text, where.data(), n);
  shared_->text[n] = '\0';
  shared_->hasTime = 0;
  shared_->sequence.fetch_add(1, std::memory_order_release);
}

void ChildChannel::progress(std::string_view call, double time) {
  if (direct_ != nullptr) {
    direct_->lastProgress = whereOf(call, time);
    return;
  }
  const std::size_t n = std::min(call.size(), sizeof shared_->text - 1);
  std::memcpy(shared_->text, call.data(), n);
  shared_->text[n] = '\0';
  shared_->time = time;
  shared_->hasTime = 1;
  shared_->sequence.fetch_add(1, std::memory_order_release);
}

void ChildChannel::fmuMessages(std::size_t count) {
  if (direct_ != nullptr) {
    direct_->fmuMessages += count;
    return;
  }
  const std::uint64_t value = count;
  frame(kMessagesFrame, &value, sizeof value);
  flush();
}

void ChildChannel::note(const std::string& text) {
  if (direct_ != nullptr) {
    direct_->notes.push_back(text);
    return;
  }
  frame(kNoteFrame, text.data(), text.size());
  flush();
}

void ChildChannel::finish() {
  if (direct_ != nullptr) {
    direct_->finished = true;
    direct_->end = ChildEnd::Finished;
    return;
  }
  frame(kEndFrame, nullptr, 0);
  flush();
}

#if defined(_WIN32)

ChildOutcome runInChild(const std::function<void(ChildChannel&)>& body, const ChildLimits&, const RowSink& sink) {
  throwIfInterrupted();
  ChildOutcome outcome;
  ChildChannel channel(outcome, sink);
  runBody(body, channel);
  return outcome;
}

PairOutcome runChildPair(const std::function<void(ChildChannel&)>& first,
                         const std::function<void(ChildChannel&)>& second, const ChildLimits& limits,
                         const std::function<bool(std::span<const double>, std::span<const double>)>& compare) {
  PairOutcome pair;
  std::vector<std::vector<double>> kept;
  pair.first = runInChild(first, limits, [&](std::span<const double> row) {
    if (kept.size() < kWindowsPairRows) kept.emplace_back(row.begin(), row.end());
  });
  std::size_t next = 0;
  bool comparing = true;
  pair.second = runInChild(second, limits, [&](std::span<const double> row) {
    if (!comparing || next >= kept.size()) return;
    ++pair.comparedRows;
    comparing = compare(kept[next++], row);
    pair.stoppedEarly = !comparing;
  });
  return pair;
}

#else

namespace {

// ---- The parent's side of the pipe ----

std::string unescape(const std::string& text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '\\' || i + 1 == text.size()) {
      out += text[i];
      continue;
    }
    const char next = text[++i];
    out += next == 't' ? '\t' : next == 'n' ? '\n' : next == 'r' ? '\r' : next;
  }
  return out;
}

std::vector<std::string> splitTabs(const std::string& line) {
  std::vector<std::string> fields;
  std::size_t begin = 0;
  while (true) {
    const std::size_t tab = line.find('\t', begin);
    fields.push_back(line.substr(begin, tab == std::string::npos ? std::string::npos : tab - begin));
    if (tab == std::string::npos) break;
    begin = tab + 1;
  }
  return fields;
}

Severity severityFrom(const std::string& text) {
  return text == "error" ? Severity::Error : text == "warning" ? Severity::Warning : Severity::Info;
}

void addFinding(const std::string& text, ChildOutcome& outcome) {
  const std::vector<std::string> f = splitTabs(text);
  if (f.size() == 6)
    outcome.findings.push_back(
        Finding{unescape(f[1]), unescape(f[2]), severityFrom(f[0]), unescape(f[3]), unescape(f[4]), unescape(f[5])});
}

std::uint64_t readCount(const char* data, std::size_t size) {
  std::uint64_t value = 0;
  if (size == sizeof value) std::memcpy(&value, data, sizeof value);
  return value;
}

std::string seconds(std::chrono::milliseconds duration) {
  return shortestNumber(static_cast<double>(duration.count()) / 1000.0) + " s";
}

std::string describeSignal(int number) {
  const char* name = strsignal(number);
  return "signal " + std::to_string(number) + (name != nullptr ? std::string(" (") + name + ")" : std::string());
}

// One child process, from fork to reaping. Its destructor kills the child's whole process group
// and reaps it, so that an exception (CheckInterrupted included) never leaves a child behind.
class RunningChild {
 public:
  RunningChild(const std::function<void(ChildChannel&)>& body, bool sendRows) {
    void* memory = ::mmap(nullptr, sizeof(ChildChannel::Shared), PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS,
                          -1, 0);
    if (memory == MAP_FAILED)
      throw Error(ErrorCode::Io, std::string("cannot map memory for a checking process: ") + std::strerror(errno));
    shared_ = new (memory) ChildChannel::Shared();
    int fds[2];
    if (::pipe(fds) != 0) {
      release();
      throw Error(ErrorCode::Io, std::string("cannot create a pipe: ") + std::strerror(errno));
    }
    std::fflush(nullptr);  // nothing buffered may be written twice
    const pid_t parent = ::getpid();
    pid_ = ::fork();
    if (pid_ < 0) {
      ::close(fds[0]);
      ::close(fds[1]);
      release();
      throw Error(ErrorCode::Io, std::string("cannot fork the checking process: ") + std::strerror(errno));
    }
    if (pid_ == 0) {
      ::close(fds[0]);
      ::setpgid(0, 0);  // a group of its own: stopping it stops whatever the FMU started too
#if defined(__linux__)
      ::prctl(PR_SET_PDEATHSIG, SIGKILL);  // and it dies with the checker, even of SIGKILL
      if (::getppid() != parent) ::_exit(1);  // the checker ended before the line above
#else
      (void)parent;
#endif
      resetTerminationSignalsInChild();
      ::signal(SIGPIPE, SIG_IGN);
      ::dup2(STDERR_FILENO, STDOUT_FILENO);
      ChildChannel channel(fds[1], shared_, sendRows);
      runBody(body, channel);
      std::fflush(nullptr);
      ::_exit(0);
    }
    ::setpgid(pid_, pid_);  // also here, so that the group exists before the parent may kill it
    ::close(fds[1]);
    fd_ = fds[0];
  }

  ~RunningChild() {
    stop(ChildEnd::Stopped);
    reap();
    if (fd_ >= 0) ::close(fd_);
    release();
  }
  RunningChild(const RunningChild&) = delete;
  RunningChild& operator=(const RunningChild&) = delete;

  int fd() const { return fd_; }
  bool open() const { return fd_ >= 0 && !endOfFile_; }
  std::uint64_t progress() const { return shared_->sequence.load(std::memory_order_acquire); }

  // Reads what the pipe holds (poll said it is readable) and hands every complete frame over.
  void read(ChildOutcome& outcome, const RowSink& sink) {
    char buffer[65536];
    const ssize_t n = ::read(fd_, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) return;
    if (n <= 0) {
      endOfFile_ = true;
      return;
    }
    pending_.append(buffer, static_cast<std::size_t>(n));
    std::size_t at = 0;
    while (pending_.size() - at >= kHeaderBytes) {
      std::uint32_t length = 0;
      std::memcpy(&length, pending_.data() + at + 1, sizeof length);
      if (length > kMaxFrameBytes) {  // not what our child writes: stop listening to it
        outcome.findings.push_back(
            errorFinding("checker-internal", "2.1", "", "the checking process sent an unreadable message"));
        stop(ChildEnd::Stopped);
        break;
      }
      if (pending_.size() - at < kHeaderBytes + length) break;
      handle(pending_[at], pending_.data() + at + kHeaderBytes, length, outcome, sink);
      at += kHeaderBytes + length;
      if (endOfFile_) break;  // the sink stopped it
    }
    pending_.erase(0, at);
  }

  // Kills the group, once; `why` says how the outcome reads.
  void stop(ChildEnd why) {
    if (pid_ <= 0 || reaped_ || stoppedAs_) return;
    stoppedAs_ = why;
    endOfFile_ = true;  // nothing more is read from a stopped child
    ::kill(-pid_, SIGKILL);
    ::kill(pid_, SIGKILL);  // in case the group was never made
  }

  // After a quiet poll: a child that ended while something it started still holds the pipe open
  // (an FMU that forks) gives no end of file, so look at the process itself, and read what it
  // wrote before it ended.
  void noticeExit(ChildOutcome& outcome, const RowSink& sink) {
    if (pid_ <= 0 || reaped_ || endOfFile_) return;
    if (::waitpid(pid_, &status_, WNOHANG) != pid_) return;
    reaped_ = true;
    pollfd p{fd_, POLLIN, 0};
    while (!endOfFile_ && ::poll(&p, 1, 0) > 0) read(outcome, sink);
    endOfFile_ = true;
  }

  // Waits for the child and says how it ended. Whatever is left of its process group (what the
  // FMU started) is killed first.
  void conclude(ChildOutcome& outcome, const ChildLimits& limits) {
    if (pid_ > 0) ::kill(-pid_, SIGKILL);
    const int status = reap();
    outcome.lastProgress = lastProgress();
    // Rows the pipe did not bring (none were sent, or a crash lost the last ones) are counted too.
    outcome.rows = std::max<std::size_t>(outcome.rows, shared_->rows.load(std::memory_order_relaxed));
    outcome.finished = false;
    if (stoppedAs_) {
      outcome.end = *stoppedAs_;
      if (outcome.end == ChildEnd::Hung)
        outcome.failure = "did not return within " + seconds(limits.callTimeout);
      else if (outcome.end == ChildEnd::OutOfBudget)
        outcome.failure = "was stopped when the check's time budget of " + seconds(limits.budget) + " ran out";
      return;
    }
    if (WIFSIGNALED(status)) {
      outcome.end = ChildEnd::Crashed;
      outcome.failure = "crashed with " + describeSignal(WTERMSIG(status));
    } else if (!ended_) {
      outcome.end = ChildEnd::Exited;
      outcome.failure = "ended the process (exit status " +
                        std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) +
                        ") before the check was complete";
    } else {
      outcome.end = ChildEnd::Finished;
      outcome.finished = true;
    }
  }

 private:
  void handle(char type, const char* data, std::uint32_t length, ChildOutcome& outcome, const RowSink& sink) {
    switch (type) {
      case kFindingFrame: addFinding(std::string(data, length), outcome); break;
      case kRowFrame: {
        row_.resize(length / sizeof(double));
        std::memcpy(row_.data(), data, row_.size() * sizeof(double));
        ++outcome.rows;
        if (sink) sink(row_);
        break;
      }
      case kMessagesFrame: outcome.fmuMessages += static_cast<std::size_t>(readCount(data, length)); break;
      case kNoteFrame: outcome.notes.emplace_back(data, length); break;
      case kEndFrame: ended_ = true; break;
      default: break;
    }
  }

  std::string lastProgress() const {
    std::string text(shared_->text, strnlen(shared_->text, sizeof shared_->text));
    return shared_->hasTime != 0 ? whereOf(text, shared_->time) : text;
  }

  int reap() {
    if (pid_ <= 0 || reaped_) return status_;
    while (::waitpid(pid_, &status_, 0) < 0 && errno == EINTR) {
    }
    reaped_ = true;
    return status_;
  }

  void release() {
    if (shared_ != nullptr) {
      shared_->~Shared();
      ::munmap(shared_, sizeof(ChildChannel::Shared));
      shared_ = nullptr;
    }
  }

  ChildChannel::Shared* shared_ = nullptr;
  pid_t pid_ = -1;
  int fd_ = -1;
  int status_ = 0;
  bool reaped_ = false;
  bool endOfFile_ = false;
  bool ended_ = false;
  std::optional<ChildEnd> stoppedAs_;
  std::string pending_;
  std::vector<double> row_;
};

// The watch over one running child: when its last call began to make no progress, and whether
// it has hung or run out of the budget.
class Watch {
 public:
  Watch(const RunningChild& child, const ChildLimits& limits)
      : child_(child), limits_(limits), lastMove_(Clock::now()), sequence_(child.progress()) {}

  // Called on every turn of the wait: activity (a message read, or the parent holding the child
  // back on purpose) counts as progress.
  std::optional<ChildEnd> verdict(Clock::time_point now, bool active) {
    if (const std::uint64_t s = child_.progress(); s != sequence_ || active) {
      sequence_ = s;
      lastMove_ = now;
    }
    if (now >= limits_.deadline) return ChildEnd::OutOfBudget;
    if (now - lastMove_ >= limits_.callTimeout) return ChildEnd::Hung;
    return std::nullopt;
  }

  // How long the next poll may wait before the watch must look again.
  int pollMilliseconds(Clock::time_point now) const {
    auto wait = std::min<Clock::duration>(kPollSlice, limits_.callTimeout - (now - lastMove_));
    if (limits_.deadline != Clock::time_point::max()) wait = std::min(wait, limits_.deadline - now);
    return static_cast<int>(std::max<long long>(
        1, std::chrono::duration_cast<std::chrono::milliseconds>(wait).count() + 1));
  }

 private:
  const RunningChild& child_;
  const ChildLimits& limits_;
  Clock::time_point lastMove_;
  std::uint64_t sequence_;
};

}  // namespace

ChildOutcome runInChild(const std::function<void(ChildChannel&)>& body, const ChildLimits& limits, const RowSink& sink) {
  throwIfInterrupted();
  ChildOutcome outcome;
  RunningChild child(body, static_cast<bool>(sink));
  Watch watch(child, limits);
  bool active = false;
  while (child.open()) {
    throwIfInterrupted();  // the destructor kills the child's group
    const Clock::time_point now = Clock::now();
    if (const std::optional<ChildEnd> end = watch.verdict(now, active)) {
      child.stop(*end);
      break;
    }
    active = false;
    pollfd p{child.fd(), POLLIN, 0};
    const int ready = ::poll(&p, 1, watch.pollMilliseconds(now));
    if (ready == 0) child.noticeExit(outcome, sink);
    if (ready <= 0) continue;  // a timeout, or EINTR (a signal: the loop's first line looks)
    child.read(outcome, sink);
    active = true;
  }
  child.conclude(outcome, limits);
  throwIfInterrupted();
  return outcome;
}

PairOutcome runChildPair(const std::function<void(ChildChannel&)>& first,
                         const std::function<void(ChildChannel&)>& second, const ChildLimits& limits,
                         const std::function<bool(std::span<const double>, std::span<const double>)>& compare) {
  throwIfInterrupted();
  PairOutcome pair;
  std::deque<std::vector<double>> queues[2];
  std::size_t queued[2] = {0, 0};  // bytes of the rows in each queue
  RunningChild a(first, true), b(second, true);
  RunningChild* children[2] = {&a, &b};
  ChildOutcome* outcomes[2] = {&pair.first, &pair.second};
  bool comparing = true;
  // A row waits in its child's queue while the other child may still send its partner; every
  // complete pair goes to the comparison at once, so at most one queue is ever non-empty.
  const auto sinkFor = [&](int i) {
    return [&, i](std::span<const double> row) {
      const int other = 1 - i;
      if (!comparing || (!children[other]->open() && queues[other].empty())) return;
      queues[i].emplace_back(row.begin(), row.end());
      queued[i] += row.size_bytes();
      while (comparing && !queues[0].empty() && !queues[1].empty()) {
        ++pair.comparedRows;
        comparing = compare(queues[0].front(), queues[1].front());
        for (int q = 0; q < 2; ++q) {
          queued[q] -= queues[q].front().size() * sizeof(double);
          queues[q].pop_front();
        }
      }
      if (!comparing) {
        pair.stoppedEarly = true;
        a.stop(ChildEnd::Stopped);
        b.stop(ChildEnd::Stopped);
      }
    };
  };
  const RowSink sinks[2] = {sinkFor(0), sinkFor(1)};
  Watch watches[2] = {Watch(a, limits), Watch(b, limits)};
  bool active[2] = {false, false};
  while (a.open() || b.open()) {
    throwIfInterrupted();
    const Clock::time_point now = Clock::now();
    pollfd fds[2];
    int polled[2];
    nfds_t count = 0;
    int wait = static_cast<int>(kPollSlice.count());
    for (int i = 0; i < 2; ++i) {
      RunningChild& child = *children[i];
      if (!child.open()) continue;
      if (!children[1 - i]->open()) {  // rows beyond the other run: counted, not compared
        queues[i].clear();
        queued[i] = 0;
      }
      // Held back while its queue is full (the other is behind): that is no hang of its own.
      const bool held = queued[i] >= kPairQueueBytes;
      if (const std::optional<ChildEnd> end = watches[i].verdict(now, active[i] || held)) {
        // Without its partner the comparison cannot go on: the other child stops too.
        child.stop(*end);
        children[1 - i]->stop(*end == ChildEnd::OutOfBudget ? ChildEnd::OutOfBudget : ChildEnd::Stopped);
        continue;
      }
      active[i] = false;
      wait = std::min(wait, watches[i].pollMilliseconds(now));
      if (held) continue;
      fds[count] = pollfd{child.fd(), POLLIN, 0};
      polled[count++] = i;
    }
    if (count == 0) break;  // both closed (a held child always has an open partner that is not held)
    const int ready = ::poll(fds, count, wait);
    if (ready == 0)
      for (nfds_t k = 0; k < count; ++k) children[polled[k]]->noticeExit(*outcomes[polled[k]], sinks[polled[k]]);
    if (ready <= 0) continue;
    for (nfds_t k = 0; k < count; ++k) {
      const int i = polled[k];
      if (fds[k].revents == 0 || !children[i]->open()) continue;
      children[i]->read(*outcomes[i], sinks[i]);
      active[i] = true;
    }
  }
  a.conclude(pair.first, limits);
  b.conclude(pair.second, limits);
  throwIfInterrupted();
  return pair;
}

#endif

}  // namespace flexarm::check
