#pragma once
// A CSV file with a header row, read as numbers by column name (probes.csv and the like).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace pneuma::io {

struct CsvTable {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;  // NaN for an empty cell
  std::optional<std::size_t> column(const std::string& name) const;
};

// Throws InputError naming the file and line for a cell that is not a number.
CsvTable read_csv_table(const std::filesystem::path& file);

}  // namespace pneuma::io
