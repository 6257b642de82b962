#pragma once
// A CSV file as the master and the studies write it: '#' comment lines, a header, then rows of
// comma-separated fields without quoting (the report reads only files the project wrote).
#include <filesystem>
#include <string>
#include <vector>

namespace flexarm::report {

struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;

  // Throws flexarm::Error naming the column when it is absent.
  std::size_t columnIndex(const std::string& name) const;
  // The column as numbers ("nan" and unparsable fields are NaN).
  std::vector<double> numbers(const std::string& name) const;
};

// Throws flexarm::Error(Io) when the file cannot be read.
CsvTable readCsv(const std::filesystem::path& file);
void writeCsv(const std::filesystem::path& file, const CsvTable& table);

}  // namespace flexarm::report
