#include "simulation/fragment_sweep.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>

#include <fmt/format.h>

#include "core/error.h"

namespace pneuma::simulation {

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string cell; std::getline(ss, cell, ',');) out.push_back(cell);
  return out;
}

}  // namespace

SweepRun read_sweep_run(const std::filesystem::path& file) {
  SweepRun run;
  const std::string folder = file.parent_path().filename().string();
  static const std::regex name(R"(([a-z]+)_f([1-9][0-9]*))");
  std::smatch m;
  if (!std::regex_match(folder, m, name))
    throw InputError(fmt::format("{}: a sweep run's probes.csv sits in a folder <layer>_f<fragment> (external_f3), not '{}'", file.string(), folder));
  run.layer = m[1];
  run.fragment = std::stoi(m[2]);
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot read");
  std::string header, line, last;
  if (!std::getline(in, header)) throw InputError(file.string() + ": empty");
  int n = 1;
  while (std::getline(in, line)) {
    ++n;
    if (!line.empty()) last = line;
  }
  if (last.empty()) throw InputError(file.string() + ": no converged step");
  const auto names = split(header), values = split(last);
  if (names.size() != values.size()) throw InputError(fmt::format("{}:{}: {} values for {} columns", file.string(), n, values.size(), names.size()));
  for (std::size_t c = 0; c < names.size(); ++c) {
    const std::string& col = names[c];
    if (col.size() < 6 || col.compare(col.size() - 6, 6, "_uz_mm") != 0) continue;
    try {
      std::size_t used = 0;
      const double z = std::stod(values[c], &used);
      if (used != values[c].size() || !std::isfinite(z)) throw std::invalid_argument(values[c]);
      run.cranial_mm[col.substr(0, col.size() - 6)] = z;
    } catch (const std::exception&) {
      throw InputError(fmt::format("{}:{}: column {} is not a number: '{}'", file.string(), n, col, values[c]));
    }
  }
  if (run.cranial_mm.empty()) throw InputError(file.string() + ": no <probe>_uz_mm column: not a solve stage probes.csv");
  return run;
}

std::vector<SweepRow> sweep_table(const std::vector<SweepRun>& runs, const std::string& sternum) {
  std::map<std::string, double> scale;  // layer -> largest |sternum| displacement
  std::map<std::pair<std::string, int>, int> seen;
  for (const auto& r : runs) {
    if (++seen[{r.layer, r.fragment}] > 1) throw InputError(fmt::format("two runs of {} fragment {}", r.layer, r.fragment));
    const auto it = r.cranial_mm.find(sternum);
    if (it == r.cranial_mm.end()) throw InputError(fmt::format("the {} fragment {} run has no probe '{}' to normalise by", r.layer, r.fragment, sternum));
    scale[r.layer] = std::max(scale[r.layer], std::abs(it->second));
  }
  std::vector<SweepRow> rows;
  for (const auto& r : runs)
    for (const auto& [probe, z] : r.cranial_mm) {
      const double s = scale[r.layer];
      rows.push_back({r.layer, r.fragment, probe, z, s > 0 ? z / s : 0.0});
    }
  std::sort(rows.begin(), rows.end(), [](const SweepRow& a, const SweepRow& b) {
    return std::tie(a.layer, a.probe, a.fragment) < std::tie(b.layer, b.probe, b.fragment);
  });
  return rows;
}

std::string sweep_csv(const std::vector<SweepRow>& rows) {
  std::string out = "layer,fragment,probe,cranial_mm,normalised\n";
  for (const auto& r : rows) out += fmt::format("{},{},{},{:.9g},{:.9g}\n", r.layer, r.fragment, r.probe, r.cranial_mm, r.normalised);
  return out;
}

}  // namespace pneuma::simulation
