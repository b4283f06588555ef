#include "io/csv_table.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include <fmt/format.h>

#include "core/error.h"

namespace pneuma::io {

std::optional<std::size_t> CsvTable::column(const std::string& name) const {
  const auto it = std::find(columns.begin(), columns.end(), name);
  if (it == columns.end()) return std::nullopt;
  return static_cast<std::size_t>(it - columns.begin());
}

CsvTable read_csv_table(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot open the CSV file");
  CsvTable t;
  std::string line;
  if (!std::getline(in, line)) throw InputError(file.string() + ": empty CSV file");
  auto cells = [](const std::string& l) {
    std::vector<std::string> out;
    std::string c;
    std::istringstream s(l);
    while (std::getline(s, c, ',')) {
      c.erase(std::remove(c.begin(), c.end(), '\r'), c.end());
      out.push_back(c);
    }
    if (!l.empty() && l.back() == ',') out.emplace_back();
    return out;
  };
  t.columns = cells(line);
  std::size_t n = 1;
  while (std::getline(in, line)) {
    ++n;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const auto c = cells(line);
    if (c.size() != t.columns.size())
      throw InputError(fmt::format("{}:{}: {} cells, the header has {}", file.string(), n, c.size(), t.columns.size()));
    std::vector<double> row(c.size(), std::numeric_limits<double>::quiet_NaN());
    for (std::size_t i = 0; i < c.size(); ++i) {
      if (c[i].empty()) continue;
      std::size_t used = 0;
      try {
        row[i] = std::stod(c[i], &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != c[i].size()) throw InputError(fmt::format("{}:{}: column '{}' is not a number: '{}'", file.string(), n, t.columns[i], c[i]));
    }
    t.rows.push_back(std::move(row));
  }
  return t;
}

}  // namespace pneuma::io
