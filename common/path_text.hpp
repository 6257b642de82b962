#pragma once
// A path as UTF-8 bytes, the form libzip and libxml2 take file names in on every platform (on
// Windows they widen it themselves), and std::fopen of a path: path::c_str() is wchar_t there.
#include <cstdio>
#include <filesystem>
#include <string>

namespace flexarm {

inline std::string utf8Path(const std::filesystem::path& path) {
  const std::u8string text = path.u8string();
  return std::string(text.begin(), text.end());
}

inline std::FILE* openFile(const std::filesystem::path& path, const char* mode) {
#if defined(_WIN32)
  const std::wstring wideMode(mode, mode + std::char_traits<char>::length(mode));
  return ::_wfopen(path.c_str(), wideMode.c_str());
#else
  return std::fopen(path.c_str(), mode);
#endif
}

}  // namespace flexarm
