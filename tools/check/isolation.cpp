#include "tools/check/isolation.hpp"

#if !defined(_WIN32)
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>
#endif

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>

#include "common/error.hpp"

namespace flexarm::check {
namespace {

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

void parseLine(const std::string& line, ChildOutcome& outcome) {
  if (line.empty()) return;
  const std::vector<std::string> f = splitTabs(line);
  if (f[0] == "F" && f.size() == 6) {
    outcome.findings.push_back(
        Finding{unescape(f[2]), unescape(f[3]), severityFrom(f[1]), unescape(f[4]), unescape(f[5])});
  } else if (f[0] == "R") {
    std::vector<double> row;
    for (std::size_t i = 1; i < f.size(); ++i) row.push_back(std::strtod(f[i].c_str(), nullptr));
    outcome.rows.push_back(std::move(row));
  } else if (f[0] == "P" && f.size() == 2) {
    outcome.lastProgress = unescape(f[1]);
  } else if (f[0] == "E") {
    outcome.finished = true;
  }
}

#if !defined(_WIN32)
std::string describeSignal(int number) {
  const char* name = strsignal(number);
  return "signal " + std::to_string(number) + (name != nullptr ? std::string(" (") + name + ")" : std::string());
}
#endif

}  // namespace

void ChildChannel::writeLine(const std::string& line) {
  if (direct_ != nullptr) {
    parseLine(line, *direct_);
    return;
  }
#if !defined(_WIN32)
  const std::string text = line + "\n";
  std::size_t written = 0;
  while (written < text.size()) {
    const ssize_t n = ::write(fd_, text.data() + written, text.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;
    written += static_cast<std::size_t>(n);
  }
#endif
}

void ChildChannel::finding(const Finding& f) {
  writeLine("F\t" + std::string(md::toString(f.severity)) + "\t" + escape(f.rule) + "\t" + escape(f.section) + "\t" +
            escape(f.location) + "\t" + escape(f.message));
}

void ChildChannel::row(std::span<const double> values) {
  std::string line = "R";
  char buffer[40];
  for (double v : values) {
    std::snprintf(buffer, sizeof buffer, "\t%a", v);  // hexadecimal: reads back exactly
    line += buffer;
  }
  writeLine(line);
}

void ChildChannel::progress(const std::string& where) { writeLine("P\t" + escape(where)); }

void ChildChannel::finish() { writeLine("E"); }

namespace {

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

#if defined(_WIN32)
ChildOutcome runInChild(const std::function<void(ChildChannel&)>& body, std::chrono::milliseconds) {
  ChildOutcome outcome;
  ChildChannel channel(outcome);
  runBody(body, channel);
  return outcome;
}
#else
ChildOutcome runInChild(const std::function<void(ChildChannel&)>& body, std::chrono::milliseconds timeout) {
  std::fflush(nullptr);  // nothing buffered may be written twice
  int fds[2];
  if (::pipe(fds) != 0) throw Error(ErrorCode::Io, std::string("cannot create a pipe: ") + std::strerror(errno));
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    throw Error(ErrorCode::Io, std::string("cannot fork the checking process: ") + std::strerror(errno));
  }
  if (pid == 0) {
    ::close(fds[0]);
    ::signal(SIGPIPE, SIG_IGN);
    ::dup2(STDERR_FILENO, STDOUT_FILENO);
    ChildChannel channel(fds[1]);
    runBody(body, channel);
    std::fflush(nullptr);
    ::_exit(0);
  }

  ::close(fds[1]);
  ChildOutcome outcome;
  std::string pending;
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  bool timedOut = false;
  char buffer[65536];
  while (true) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      timedOut = true;
      break;
    }
    pollfd p{fds[0], POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(std::min<long long>(left.count(), 1000)));
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) continue;
    const ssize_t n = ::read(fds[0], buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;  // end of file: the child closed its end (it ended)
    pending.append(buffer, static_cast<std::size_t>(n));
    std::size_t begin = 0;
    for (std::size_t nl = pending.find('\n'); nl != std::string::npos; nl = pending.find('\n', begin)) {
      parseLine(pending.substr(begin, nl - begin), outcome);
      begin = nl + 1;
    }
    pending.erase(0, begin);
  }
  ::close(fds[0]);
  if (timedOut) ::kill(pid, SIGKILL);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (timedOut) {
    outcome.finished = false;
    outcome.failure = "did not finish within " + std::to_string(timeout.count() / 1000) + " s";
  } else if (WIFSIGNALED(status)) {
    outcome.failure = "crashed with " + describeSignal(WTERMSIG(status));
  } else if (!outcome.finished) {
    outcome.failure = "ended the process (exit status " + std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) +
                      ") before the check was complete";
  }
  return outcome;
}
#endif

}  // namespace flexarm::check
