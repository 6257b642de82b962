#pragma once
// Shared helpers of the checker's tests: where the FMUs and cross-check sets are, hand-built FMU
// archives, and the error rules of a report.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "tests/tools/zip_builder.hpp"
#include "tools/check/check_fmu.hpp"

namespace flexarm::check::testing {

namespace fs = std::filesystem;

// <folder>/<name>.fmu. Built by appending to a named path: GCC 12 at -O2 warns falsely
// (-Warray-bounds) on path(literal) / (name + ".fmu") once inlined.
inline fs::path fmuIn(const char* folder, const std::string& name) {
  fs::path file(folder);
  file /= name;
  file += ".fmu";
  return file;
}
// The project's packaged FMUs: "FlexibleArm", "BangBangTorque", ...
inline fs::path projectFmu(const std::string& id) { return fmuIn(FLEXARM_FMU_OUTPUT_DIR, id); }
// The Dahlquist FMUs of tests/data: "dahlquist", "dahlquist_stale_guid", ...
inline fs::path dataFmu(const std::string& name) { return fmuIn(FLEXARM_TEST_FMU_DIR, name); }
// The rogue Dahlquist variants of tests/check/rogue.
inline fs::path rogueFmu(const std::string& name) { return fmuIn(FLEXARM_ROGUE_FMU_DIR, name); }
// The Decay FMUs of tests/check_fmus: "decay", "decay_model_exchange", ...
inline fs::path decayFmu(const std::string& name) { return fmuIn(FLEXARM_CHECK_FMU_DIR, name); }
// A file of the build's cross-check set of a project FMU: crossCheckFile("FlexibleArm", "_ref.csv").
inline fs::path crossCheckFile(const std::string& model, const std::string& suffix) {
  return fs::path(FLEXARM_CROSSCHECK_DIR) / model / (model + suffix);
}
// A file of a project FMU's unzipped layout: stagedFile("BangBangTorque", "modelDescription.xml").
inline fs::path stagedFile(const std::string& id, const std::string& relative) {
  return fs::path(FLEXARM_FMU_STAGING_DIR) / id / relative;
}

inline std::string readBytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

inline void writeBytes(const fs::path& file, const std::string& bytes) {
  std::ofstream out(file, std::ios::binary);
  out << bytes;
  if (!out) throw std::runtime_error("cannot write " + file.string());
}

// Replaces the first occurrence of `from`; throws when it is not there (the test would be vacuous).
inline std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  if (at == std::string::npos) throw std::runtime_error("'" + from + "' not found");
  return text.replace(at, from.size(), to);
}

// The entries of the BangBangTorque FMU as its build packaged them (description, binary,
// documentation), for hand-built variants.
inline std::map<std::string, std::string> bangBangEntries() {
  return {{"modelDescription.xml", readBytes(stagedFile("BangBangTorque", "modelDescription.xml"))},
          {"binaries/linux64/BangBangTorque.so", readBytes(stagedFile("BangBangTorque", "binaries/linux64/BangBangTorque.so"))},
          {"documentation/index.html", readBytes(stagedFile("BangBangTorque", "documentation/index.html"))}};
}

inline fs::path buildFmu(const fs::path& file, const std::map<std::string, std::string>& entries) {
  flexarm::testing::ZipBuilder zip(file);
  for (const auto& [name, bytes] : entries) zip.addFile(name, bytes);
  zip.close();
  return file;
}

// A folder of its own for one test, removed with it.
class ScratchFolder {
 public:
  ScratchFolder() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    // A parameterised test's names hold '/': one folder, not a tree that would outlive the test.
    std::string name = "flexarm-check-test-" + std::string(info->test_suite_name()) + "-" + info->name();
    std::replace(name.begin(), name.end(), '/', '-');
    path_ = fs::temp_directory_path() / name;
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~ScratchFolder() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

inline std::vector<std::string> errorRules(const CheckReport& report) { return report.rules(Severity::Error); }

// The report as text, for failure messages.
inline std::string shown(const CheckReport& report) { return formatCheckReport(report); }

}  // namespace flexarm::check::testing
