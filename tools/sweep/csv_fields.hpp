#pragma once
// The fields of one CSV line (RFC 4180: a field in double quotes may hold commas, and "" is a
// quote), for the files a study reads back: cases files, its own output when resumed or merged.
#include <string>
#include <vector>

namespace flexarm::sweep {

// `text` without leading and trailing spaces and tabs.
std::string trimmed(const std::string& text);

// Throws flexarm::Error(Parse) "<where>: ..." for an unterminated quoted field.
std::vector<std::string> splitCsvLine(const std::string& line, const std::string& where);

}  // namespace flexarm::sweep
