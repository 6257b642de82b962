#include "tools/report/csv_table.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>

#include "common/error.hpp"

namespace flexarm::report {
namespace {

std::vector<std::string> splitFields(const std::string& line) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) return fields;
    start = comma + 1;
  }
}

double toNumber(const std::string& text) {
  double value = std::numeric_limits<double>::quiet_NaN();
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size()) return std::numeric_limits<double>::quiet_NaN();
  return value;
}

}  // namespace

std::size_t CsvTable::columnIndex(const std::string& name) const {
  for (std::size_t c = 0; c < header.size(); ++c)
    if (header[c] == name) return c;
  throw Error(ErrorCode::InvalidArgument, "report: no column '" + name + "' in a table");
}

std::vector<double> CsvTable::numbers(const std::string& name) const {
  const std::size_t c = columnIndex(name);
  std::vector<double> values;
  values.reserve(rows.size());
  for (const auto& row : rows) values.push_back(c < row.size() ? toNumber(row[c]) : std::numeric_limits<double>::quiet_NaN());
  return values;
}

CsvTable readCsv(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw Error(ErrorCode::Io, "report: cannot read " + file.string());
  CsvTable table;
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line.front() == '#') continue;
    if (table.header.empty()) {
      table.header = splitFields(line);
    } else {
      table.rows.push_back(splitFields(line));
    }
  }
  if (table.header.empty()) throw Error(ErrorCode::Parse, "report: " + file.string() + " has no header");
  return table;
}

void writeCsv(const std::filesystem::path& file, const CsvTable& table) {
  std::ofstream out(file, std::ios::binary);
  auto line = [&out](const std::vector<std::string>& fields) {
    for (std::size_t i = 0; i < fields.size(); ++i) out << (i ? "," : "") << fields[i];
    out << '\n';
  };
  line(table.header);
  for (const auto& row : table.rows) line(row);
  if (!out) throw Error(ErrorCode::Io, "report: cannot write " + file.string());
}

}  // namespace flexarm::report
