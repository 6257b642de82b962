#pragma once
// One loaded FMI 3.0 FMU binary: the shared library, its resolved functions, and the check of
// FMI 3.0 section 2.2.5 that it was compiled against the 3.0 headers (fmi3GetVersion() == "3.0";
// FMI 3.0 has no types-platform string: its types are fixed-width). Every instance of the FMU
// shares one Fmi3Binary, which stays loaded while any instance lives.
#include <atomic>
#include <filesystem>

#include "tools/importer/fmi3_functions.hpp"
#include "tools/importer/shared_library.hpp"

namespace flexarm::importer {

inline constexpr const char* kExpectedFmi3Version = "3.0";

class Fmi3Binary {
 public:
  // Loads the library and checks it; throws flexarm::Error naming the path and what is wrong:
  // Io when it cannot be loaded, Unsupported for missing functions or another version.
  explicit Fmi3Binary(const std::filesystem::path& sharedLibrary);

  Fmi3Binary(const Fmi3Binary&) = delete;
  Fmi3Binary& operator=(const Fmi3Binary&) = delete;

  const Fmi3Functions& functions() const noexcept { return functions_; }
  const std::filesystem::path& path() const noexcept { return library_.path(); }

  // FMI 3.0 section 2.2.4: after fmi3Fatal "the importer must not call any other function for
  // any instance of the FMU", so the flag is per binary, shared by all its instances.
  bool fatalRaised() const noexcept { return fatal_.load(); }
  void raiseFatal() const noexcept { fatal_.store(true); }

 private:
  SharedLibrary library_;
  Fmi3Functions functions_;
  mutable std::atomic<bool> fatal_{false};
};

}  // namespace flexarm::importer
