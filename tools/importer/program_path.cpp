#include "tools/importer/program_path.hpp"

#if defined(_WIN32)
#include <windows.h>

#include <vector>
#endif

namespace flexarm::importer {

std::optional<std::filesystem::path> runningProgramPath() {
#if defined(_WIN32)
  std::vector<wchar_t> buffer(MAX_PATH);
  for (;;) {
    const DWORD length = ::GetModuleFileNameW(nullptr, buffer.data(), static_cast<DWORD>(buffer.size()));
    if (length == 0) return std::nullopt;
    if (length < buffer.size()) return std::filesystem::path(std::wstring(buffer.data(), length));
    if (buffer.size() >= 32768) return std::nullopt;  // the longest path Windows has
    buffer.resize(buffer.size() * 2);
  }
#else
  std::error_code error;
  std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) return std::nullopt;
  return self;
#endif
}

ProgramData programData(const std::filesystem::path& program) {
  const std::filesystem::path prefix = program.parent_path().parent_path();
  const std::filesystem::path installed = prefix / "share" / "flexarm";
  std::error_code ignored;
  if (std::filesystem::is_directory(installed, ignored)) return {installed.lexically_normal(), true};
  return {prefix.lexically_normal(), false};
}

ProgramData runningProgramData() {
  const std::optional<std::filesystem::path> self = runningProgramPath();
  return programData(self ? *self : std::filesystem::current_path() / "flexarm");
}

}  // namespace flexarm::importer
