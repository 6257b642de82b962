// Child processes for the runtime checks (tools/check/isolation.hpp): what a child reports comes
// through; a crash, an exit, a hang or the end of the time budget becomes an outcome instead of
// ending the test; rows stream through a sink and are never kept; and nothing the child started
// outlives it.
#include "tools/check/isolation.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <fstream>
#include <thread>

#include "tools/check/termination_guard.hpp"

namespace flexarm::check {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

ChildLimits limits(std::chrono::milliseconds callTimeout, std::chrono::milliseconds budget = 3600s) {
  return ChildLimits{callTimeout, Clock::now() + budget, budget};
}

// True when the process is gone or a zombie (dead, waiting for whoever reaps it).
bool dead(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  if (!stat) return true;
  std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
  const std::size_t close = text.rfind(')');
  return close == std::string::npos || text.size() < close + 3 || text[close + 2] == 'Z' || text[close + 2] == 'X';
}

bool diesWithin(pid_t pid, std::chrono::milliseconds wait) {
  const auto end = Clock::now() + wait;
  while (Clock::now() < end) {
    if (dead(pid)) return true;
    std::this_thread::sleep_for(20ms);
  }
  return dead(pid);
}

TEST(Isolation, FindingsRowsAndProgressComeBackExactly) {
  std::vector<std::vector<double>> rows;
  const ChildOutcome outcome = runInChild(
      [](ChildChannel& c) {
        c.finding(errorFinding("rule", "2.1.5", "a\tlocation", "line one\nline two \\ end"));
        c.row(std::vector<double>{0.1, 1.0 / 3.0, -0.0});
        c.row(std::vector<double>{NAN, 1e-300});
        c.progress("fmi2DoStep", 0.25);
        c.fmuMessages(3);
        c.note("2 state events");
      },
      limits(10s), [&](std::span<const double> row) { rows.emplace_back(row.begin(), row.end()); });
  EXPECT_TRUE(outcome.finished);
  EXPECT_EQ(outcome.end, ChildEnd::Finished);
  EXPECT_FALSE(outcome.failure);
  ASSERT_EQ(outcome.findings.size(), 1u);
  EXPECT_EQ(outcome.findings[0], errorFinding("rule", "2.1.5", "a\tlocation", "line one\nline two \\ end"));
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(outcome.rows, 2u);
  EXPECT_EQ(rows[0], (std::vector<double>{0.1, 1.0 / 3.0, -0.0}));
  EXPECT_TRUE(std::signbit(rows[0][2]));
  EXPECT_TRUE(std::isnan(rows[1][0]));
  EXPECT_EQ(rows[1][1], 1e-300);
  EXPECT_EQ(outcome.lastProgress, "fmi2DoStep at t = 0.25");
  EXPECT_EQ(outcome.fmuMessages, 3u);
  EXPECT_EQ(outcome.notes, std::vector<std::string>{"2 state events"});
}

TEST(Isolation, WithoutASinkTheChildOnlyCountsItsRows) {
  const ChildOutcome outcome = runInChild(
      [](ChildChannel& c) {
        const std::vector<double> row{1.0, 2.0};
        for (int i = 0; i < 1000; ++i) c.row(row);
      },
      limits(10s));
  EXPECT_TRUE(outcome.finished);
  EXPECT_EQ(outcome.rows, 1000u);
}

TEST(Isolation, ACrashIsReportedWithItsSignalAndWhereItHappenedAndTheRowsBeforeItCount) {
  const ChildOutcome outcome = runInChild(
      [](ChildChannel& c) {
        const std::vector<double> row{1.0, 2.0};
        for (int i = 0; i < 10; ++i) c.row(row);
        c.progress("fmi2DoStep", 0.5);
        std::raise(SIGSEGV);
      },
      limits(10s));
  EXPECT_EQ(outcome.rows, 10u);
  EXPECT_FALSE(outcome.finished);
  EXPECT_EQ(outcome.end, ChildEnd::Crashed);
  ASSERT_TRUE(outcome.failure);
  EXPECT_EQ(outcome.failure->rfind("crashed with signal 11", 0), 0u) << *outcome.failure;
  EXPECT_EQ(outcome.lastProgress, "fmi2DoStep at t = 0.5");
}

TEST(Isolation, AnFmuThatEndsTheProcessIsReported) {
  const ChildOutcome outcome = runInChild([](ChildChannel&) { std::_Exit(3); }, limits(10s));
  EXPECT_EQ(outcome.end, ChildEnd::Exited);
  EXPECT_EQ(outcome.failure, "ended the process (exit status 3) before the check was complete");
}

TEST(Isolation, ACallThatMakesNoProgressIsAHang) {
  const auto begin = Clock::now();
  const ChildOutcome outcome = runInChild(
      [](ChildChannel& c) {
        c.progress("fmi2ExitInitializationMode");
        for (;;) pause();
      },
      limits(1s));
  EXPECT_EQ(outcome.end, ChildEnd::Hung);
  EXPECT_EQ(outcome.failure, "did not return within 1 s");
  EXPECT_EQ(outcome.lastProgress, "fmi2ExitInitializationMode");
  EXPECT_LT(Clock::now() - begin, 10s);
}

TEST(Isolation, AChildThatKeepsMovingIsNoHangThoughItRunsLongerThanTheCallTimeout) {
  // 30 calls of 20 ms: 0.6 s in all, each far within the 0.3 s a call may take.
  const ChildOutcome outcome = runInChild(
      [](ChildChannel& c) {
        for (int i = 0; i < 30; ++i) {
          c.progress("fmi2DoStep", 0.01 * i);
          std::this_thread::sleep_for(20ms);
        }
      },
      limits(300ms));
  EXPECT_TRUE(outcome.finished) << outcome.failure.value_or("");
}

TEST(Isolation, TheEndOfTheBudgetStopsAChildThatIsStillMoving) {
  const ChildOutcome outcome = runInChild(
      [](ChildChannel& c) {
        for (int i = 0;; ++i) {
          c.progress("fmi2DoStep", 0.01 * i);
          std::this_thread::sleep_for(10ms);
        }
      },
      limits(10s, 500ms));
  EXPECT_EQ(outcome.end, ChildEnd::OutOfBudget);
  EXPECT_TRUE(outcome.outOfBudget());
  EXPECT_EQ(outcome.failure, "was stopped when the check's time budget of 0.5 s ran out");
}

TEST(Isolation, WhatTheChildStartedIsKilledWithIt) {
  // The child starts a process of its own (as an FMU that launches a tool might), reports its
  // pid, and hangs; when the hang is stopped, the whole group goes.
  pid_t grandchild = 0;
  const ChildOutcome outcome = runInChild(
      [](ChildChannel& c) {
        const pid_t pid = fork();
        if (pid == 0) {
          for (;;) pause();
        }
        c.row(std::vector<double>{static_cast<double>(pid)});
        c.finish();  // flushes the row
        c.progress("a call that hangs");
        for (;;) pause();
      },
      limits(300ms), [&](std::span<const double> row) { grandchild = static_cast<pid_t>(row[0]); });
  EXPECT_EQ(outcome.end, ChildEnd::Hung);
  ASSERT_GT(grandchild, 0);
  EXPECT_TRUE(diesWithin(grandchild, 5s)) << "process " << grandchild << " outlived the check";
}

TEST(Isolation, AnExceptionInTheChildIsAnInternalError) {
  const ChildOutcome outcome = runInChild([](ChildChannel&) { throw std::runtime_error("boom"); }, limits(10s));
  EXPECT_TRUE(outcome.finished);
  ASSERT_EQ(outcome.findings.size(), 1u);
  EXPECT_EQ(outcome.findings[0].rule, "checker-internal");
  EXPECT_EQ(outcome.findings[0].message, "the checker failed: boom");
}

TEST(Isolation, ATerminationSignalEndsTheWaitAndTheChild) {
  const TerminationGuard guard;
  pid_t child = 0;
  std::thread signaller([] {
    std::this_thread::sleep_for(300ms);
    ::kill(::getpid(), SIGTERM);
  });
  bool interrupted = false;
  try {
    (void)runInChild(
        [](ChildChannel& c) {
          c.row(std::vector<double>{static_cast<double>(::getpid())});
          c.finish();
          for (;;) pause();
        },
        limits(60s), [&](std::span<const double> row) { child = static_cast<pid_t>(row[0]); });
  } catch (const CheckInterrupted& e) {
    interrupted = true;
    EXPECT_EQ(e.signalNumber(), SIGTERM);
  }
  signaller.join();
  EXPECT_TRUE(interrupted);
  ASSERT_GT(child, 0);
  EXPECT_TRUE(dead(child));  // killed and reaped before the exception left runInChild
}

// ---- Two children compared in step (runChildPair) --------------------------------------------

std::function<void(ChildChannel&)> counting(int rows, int differentAt = -1) {
  return [rows, differentAt](ChildChannel& c) {
    for (int i = 0; i < rows; ++i) {
      c.progress("row", i);
      c.row(std::vector<double>{static_cast<double>(i), i == differentAt ? -1.0 : 2.0 * i});
    }
  };
}

TEST(Isolation, APairOfChildrenIsComparedRowByRowInOrder) {
  // 600000 rows of 16 bytes each, more than the 8 MiB a queue may hold: the faster child waits for
  // the other.
  std::size_t pairs = 0;
  bool ordered = true;
  const PairOutcome pair = runChildPair(counting(600000), counting(600000), limits(10s),
                                        [&](std::span<const double> a, std::span<const double> b) {
                                          ordered = ordered && a[0] == static_cast<double>(pairs) && a[0] == b[0];
                                          ++pairs;
                                          return a[1] == b[1];
                                        });
  EXPECT_TRUE(pair.first.finished);
  EXPECT_TRUE(pair.second.finished);
  EXPECT_FALSE(pair.stoppedEarly);
  EXPECT_EQ(pair.comparedRows, 600000u);
  EXPECT_EQ(pairs, 600000u);
  EXPECT_TRUE(ordered);
}

TEST(Isolation, TheComparisonStopsBothChildrenAtTheFirstDifference) {
  const PairOutcome pair =
      runChildPair(counting(100000), counting(100000, 777), limits(10s),
                   [&](std::span<const double> a, std::span<const double> b) { return a[1] == b[1]; });
  EXPECT_TRUE(pair.stoppedEarly);
  EXPECT_EQ(pair.comparedRows, 778u);  // rows 0 .. 777, the last of them different
  EXPECT_EQ(pair.first.end, ChildEnd::Stopped);
  EXPECT_EQ(pair.second.end, ChildEnd::Stopped);
  EXPECT_FALSE(pair.first.failure);
}

TEST(Isolation, RowsBeyondTheShorterRunAreCountedNotCompared) {
  const PairOutcome pair = runChildPair(counting(10000), counting(6000), limits(10s),
                                        [](std::span<const double>, std::span<const double>) { return true; });
  EXPECT_EQ(pair.comparedRows, 6000u);
  EXPECT_EQ(pair.first.rows, 10000u);
  EXPECT_EQ(pair.second.rows, 6000u);
}

TEST(Isolation, AHangInOneOfAPairStopsTheOther) {
  const PairOutcome pair = runChildPair(
      [](ChildChannel& c) {
        c.progress("a call that hangs");
        for (;;) pause();
      },
      counting(1000000000), limits(300ms), [](std::span<const double>, std::span<const double>) { return true; });
  EXPECT_EQ(pair.first.end, ChildEnd::Hung);
  EXPECT_EQ(pair.second.end, ChildEnd::Stopped);
}

}  // namespace
}  // namespace flexarm::check
