#include "measure/landmark_pairs.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "core/atomic_output.h"
#include "core/error.h"

namespace pneuma::measure {

namespace fs = std::filesystem;

namespace {

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, sep)) out.push_back(cell);
  return out;
}

double number(const std::string& text, const std::string& file, std::size_t line, const std::string& what) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  std::size_t rest = used;
  while (rest < text.size() && std::isspace(static_cast<unsigned char>(text[rest]))) ++rest;
  if (used == 0 || rest != text.size() || !std::isfinite(v))
    throw InputError(fmt::format("{}:{}: {} is not a number: '{}'", file, line, what, text));
  return v;
}

}  // namespace

std::vector<Eigen::Vector3d> read_dirlab_points(const fs::path& file, const Eigen::Vector3d& spacing) {
  return parse_dirlab_points(read_file(file), file.string(), spacing);
}

std::vector<Eigen::Vector3d> parse_dirlab_points(const std::string& text, const std::string& file, const Eigen::Vector3d& spacing) {
  if (!(spacing.array() > 0).all() || !spacing.allFinite()) throw InputError(file + ": the voxel spacing must be positive");
  std::istringstream in(text);
  std::vector<Eigen::Vector3d> pts;
  std::string line;
  std::size_t n = 0;
  while (std::getline(in, line)) {
    ++n;
    std::istringstream words(line);
    std::vector<std::string> w;
    for (std::string s; words >> s;) w.push_back(s);
    if (w.empty()) continue;
    if (w.size() != 3) throw InputError(fmt::format("{}:{}: expected three voxel indices 'x y z', found {} values", file, n, w.size()));
    Eigen::Vector3d idx;
    for (int a = 0; a < 3; ++a) idx[a] = number(w[static_cast<std::size_t>(a)], file, n, "xyz"[a] + std::string(" index"));
    const Eigen::Vector3d mm((idx.x() - 1) * spacing.x(), (idx.y() - 1) * spacing.y(), -(idx.z() - 1) * spacing.z());
    if (!mm.allFinite()) throw InputError(fmt::format("{}:{}: the voxel indices are too large to be a position", file, n));
    pts.push_back(mm);
  }
  if (pts.empty()) throw InputError(file + ": no landmarks");
  return pts;
}

LandmarkPairs read_landmark_csv(const fs::path& file) { return parse_landmark_csv(read_file(file), file.string()); }

LandmarkPairs parse_landmark_csv(const std::string& text, const std::string& file) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line)) throw InputError(file + ": empty file");
  const auto header = split(line, ',');
  const char* want[6] = {"x_ref", "y_ref", "z_ref", "x", "y", "z"};
  int col[6];
  for (int c = 0; c < 6; ++c) {
    auto it = std::find_if(header.begin(), header.end(), [&](const std::string& h) {
      std::string t = h;
      t.erase(std::remove_if(t.begin(), t.end(), [](unsigned char ch) { return std::isspace(ch); }), t.end());
      return t == want[c];
    });
    if (it == header.end()) throw InputError(fmt::format("{}:1: no column '{}' (the header must name x_ref,y_ref,z_ref,x,y,z)", file, want[c]));
    col[c] = static_cast<int>(it - header.begin());
  }
  LandmarkPairs p;
  std::size_t n = 1;
  while (std::getline(in, line)) {
    ++n;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const auto cells = split(line, ',');
    Eigen::Vector3d a, b;
    for (int c = 0; c < 6; ++c) {
      if (static_cast<std::size_t>(col[c]) >= cells.size()) throw InputError(fmt::format("{}:{}: missing column '{}'", file, n, want[c]));
      (c < 3 ? a : b)[c % 3] = number(cells[static_cast<std::size_t>(col[c])], file, n, want[c]);
    }
    p.reference.push_back(a);
    p.moved.push_back(b);
  }
  if (p.reference.empty()) throw InputError(file + ": no landmark pairs");
  return p;
}

DisplacementStats displacement_stats(const std::vector<Eigen::Vector3d>& ref, const std::vector<Eigen::Vector3d>& moved) {
  if (ref.size() != moved.size()) throw InputError(fmt::format("landmark pairs: {} reference points but {} moved ones", ref.size(), moved.size()));
  DisplacementStats s;
  s.count = ref.size();
  if (s.count == 0) return s;
  std::vector<double> d(ref.size());
  for (std::size_t i = 0; i < ref.size(); ++i) {
    d[i] = (moved[i] - ref[i]).norm();
    s.mean_mm += d[i];
    s.max_mm = std::max(s.max_mm, d[i]);
    s.mean_craniocaudal_mm += std::abs(moved[i].z() - ref[i].z());
  }
  s.mean_mm /= static_cast<double>(s.count);
  s.mean_craniocaudal_mm /= static_cast<double>(s.count);
  double sq = 0;
  for (double x : d) sq += (x - s.mean_mm) * (x - s.mean_mm);
  s.sd_mm = s.count > 1 ? std::sqrt(sq / static_cast<double>(s.count - 1)) : 0;
  return s;
}

nlohmann::json landmark_stats_json(const std::vector<Eigen::Vector3d>& ref, const std::vector<Eigen::Vector3d>& moved) {
  auto json = [](const DisplacementStats& s) {
    auto r = [](double x) { return std::round(x * 1e4) / 1e4; };
    return nlohmann::json{{"count", s.count}, {"mean_mm", r(s.mean_mm)}, {"sd_mm", r(s.sd_mm)}, {"max_mm", r(s.max_mm)},
                          {"mean_craniocaudal_mm", r(s.mean_craniocaudal_mm)}};
  };
  nlohmann::json j;
  j["all"] = json(displacement_stats(ref, moved));
  double lo = 1e300, hi = -1e300;
  for (const auto& p : ref) lo = std::min(lo, p.z()), hi = std::max(hi, p.z());
  const double third = (hi - lo) / 3;
  std::vector<Eigen::Vector3d> ar, am, br, bm;
  for (std::size_t i = 0; i < ref.size(); ++i) {
    if (ref[i].z() >= hi - third) ar.push_back(ref[i]), am.push_back(moved[i]);
    if (ref[i].z() <= lo + third) br.push_back(ref[i]), bm.push_back(moved[i]);
  }
  j["apical_third"] = json(displacement_stats(ar, am));
  j["basal_third"] = json(displacement_stats(br, bm));
  return j;
}

}  // namespace pneuma::measure
