#pragma once
// Runs the real `flexarm` executable as a child process, its stdout and stderr going to files,
// for the tests of exit statuses, error lines and Ctrl-C.
#include <filesystem>
#include <string>
#include <vector>

#include "master_test_support.hpp"
#include "tests/support/child_process.hpp"

namespace flexarm::master::testing {

using flexarm::testing::ProcessResult;

// `FLEXARM_EXECUTABLE arguments...`, output to files in `folder`.
class ChildProcess : public flexarm::testing::ChildProcess {
 public:
  ChildProcess(const std::vector<std::string>& arguments, const fs::path& folder)
      : flexarm::testing::ChildProcess(commandLine(arguments), folder) {}

 private:
  static std::vector<std::string> commandLine(const std::vector<std::string>& arguments) {
    std::vector<std::string> all{FLEXARM_EXECUTABLE};
    all.insert(all.end(), arguments.begin(), arguments.end());
    return all;
  }
};

inline ProcessResult runFlexarm(const std::vector<std::string>& arguments, const fs::path& folder) {
  ChildProcess child(arguments, folder);
  return child.wait();
}

}  // namespace flexarm::master::testing
