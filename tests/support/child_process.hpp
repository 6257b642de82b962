#pragma once
// A real program run as a child process for the tests of exit statuses, error lines and signals:
// stdin from /dev/null, stdout and stderr to files in a given folder, and optionally another
// working folder and environment overrides (the hostile-file tests give the child a private
// TMPDIR and working folder, so that "nothing written outside its temporary folder" is exact).
#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

extern char** environ;

namespace flexarm::testing {

struct ProcessResult {
  int exitStatus = -1;  // the exit code, or -1 when killed by a signal
  int signal = 0;       // the signal that ended it, if any
  long peakKibibytes = 0;  // the largest resident set of the program and of every child it waited for
  std::string standardOutput;
  std::string standardError;
};

struct ChildOptions {
  std::filesystem::path workingFolder;                            // empty: the test's own
  std::vector<std::pair<std::string, std::string>> environment;  // NAME, value: replaced or added
};

class ChildProcess {
 public:
  // Starts commandLine[0] with the rest as its arguments; output goes to files in `outputFolder`.
  ChildProcess(std::vector<std::string> commandLine, const std::filesystem::path& outputFolder,
               const ChildOptions& options = {})
      : out_(outputFolder / "stdout.txt"), err_(outputFolder / "stderr.txt") {
    if (commandLine.empty()) throw std::invalid_argument("ChildProcess: empty command line");
    std::vector<char*> argv;
    for (auto& a : commandLine) argv.push_back(a.data());
    argv.push_back(nullptr);
    std::vector<std::string> environment = mergedEnvironment(options.environment);
    std::vector<char*> envp;
    for (auto& e : environment) envp.push_back(e.data());
    envp.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, out_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    if (!options.workingFolder.empty())
      posix_spawn_file_actions_addchdir_np(&actions, options.workingFolder.c_str());
    const int failed = posix_spawn(&pid_, argv[0], &actions, nullptr, argv.data(), envp.data());
    posix_spawn_file_actions_destroy(&actions);
    if (failed != 0) throw std::runtime_error("cannot start " + commandLine[0]);
  }
  ~ChildProcess() {
    if (pid_ > 0) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  void signal(int number) { kill(pid_, number); }
  pid_t pid() const { return pid_; }

  ProcessResult wait() {
    int status = 0;
    struct rusage usage{};
    wait4(pid_, &status, 0, &usage);
    pid_ = -1;
    ProcessResult result;
    result.peakKibibytes = usage.ru_maxrss;  // Linux: kibibytes, the largest of it and its waited-for children
    if (WIFEXITED(status)) result.exitStatus = WEXITSTATUS(status);
    if (WIFSIGNALED(status)) result.signal = WTERMSIG(status);
    result.standardOutput = contents(out_);
    result.standardError = contents(err_);
    return result;
  }

 private:
  static std::vector<std::string> mergedEnvironment(const std::vector<std::pair<std::string, std::string>>& overrides) {
    std::vector<std::string> environment;
    for (char** e = environ; *e != nullptr; ++e) {
      bool replaced = false;
      for (const auto& [name, value] : overrides)
        replaced = replaced || (std::strncmp(*e, name.c_str(), name.size()) == 0 && (*e)[name.size()] == '=');
      if (!replaced) environment.emplace_back(*e);
    }
    for (const auto& [name, value] : overrides) environment.push_back(name + "=" + value);
    return environment;
  }
  static std::string contents(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }

  std::filesystem::path out_, err_;
  pid_t pid_ = -1;
};

}  // namespace flexarm::testing
