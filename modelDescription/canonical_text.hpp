#pragma once
// The canonical text that a description's fingerprint hashes (guid.hpp, fmi3_export.hpp): one
// "key=<length>:<value>" record per field, so that no two different descriptions give the same
// text. Internal to modelDescription/.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "modelDescription/lexical.hpp"

namespace flexarm::md {

// Writes "key=<length>:<value>\n" records; an absent optional is "key!\n", so that absent and
// empty differ and no value can imitate a following record.
class CanonicalText {
 public:
  void text(std::string_view key, std::string_view value) {
    out_ += key;
    out_ += '=';
    out_ += std::to_string(value.size());
    out_ += ':';
    out_ += value;
    out_ += '\n';
  }
  void absent(std::string_view key) {
    out_ += key;
    out_ += "!\n";
  }
  void flag(std::string_view key, bool value) { text(key, value ? "true" : "false"); }
  void number(std::string_view key, double value) { text(key, formatDouble17(value)); }
  void integer(std::string_view key, std::int64_t value) { text(key, std::to_string(value)); }
  void optionalNumber(std::string_view key, const std::optional<double>& value) {
    value ? number(key, *value) : absent(key);
  }
  template <typename Int>
  void optionalInteger(std::string_view key, const std::optional<Int>& value) {
    value ? integer(key, static_cast<std::int64_t>(*value)) : absent(key);
  }
  void optionalText(std::string_view key, const std::optional<std::string>& value) {
    value ? text(key, *value) : absent(key);
  }
  // Opens a list: its length first, so that list boundaries are unambiguous.
  void count(std::string_view key, std::size_t n) { integer(key, static_cast<std::int64_t>(n)); }

  const std::string& str() const { return out_; }

 private:
  std::string out_;
};

}  // namespace flexarm::md
