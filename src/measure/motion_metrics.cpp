#include "measure/motion_metrics.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "measure/diaphragm_line.h"

namespace pneuma::measure {

namespace {
const char* kLines[3] = {"L1", "L2", "L3"};
const char* side_name(int side) { return side > 0 ? "left" : "right"; }
double round6(double x) { return std::round(x * 1e6) / 1e6 + 0.0; }  // + 0.0: no "-0"
nlohmann::json opt(const std::optional<double>& v) { return v ? nlohmann::json(round6(*v)) : nlohmann::json(nullptr); }
std::string csv(const std::optional<double>& v) { return v ? fmt::format("{:.6g}", *v + 0.0) : ""; }
// D/D1 on line l; nullopt where either is missing or D1 is too small to divide by.
std::optional<double> d_over_d1(const FrameMetrics& f, std::size_t l) {
  if (!f.D_mm[l] || !f.D_mm[0] || std::abs(*f.D_mm[0]) <= 1e-6) return std::nullopt;
  return *f.D_mm[l] / *f.D_mm[0];
}
}  // namespace

std::vector<Eigen::Vector3d> MeasureReference::all_points() const {
  std::vector<Eigen::Vector3d> all;
  for (const auto& r : ribs) all.insert(all.end(), r.points.begin(), r.points.end());
  for (const auto& p : line_top)
    if (p) all.push_back(*p);
  if (dome_apex) all.push_back(*dome_apex);
  if (sternum) all.push_back(*sternum);
  all.insert(all.end(), sternal_load.begin(), sternal_load.end());
  for (const auto& patch : line_patch)
    if (patch) all.insert(all.end(), patch->points.begin(), patch->points.end());
  return all;
}

FrameMetrics measure_frame(const MeasureReference& ref, const std::vector<std::optional<Eigen::Vector3d>>& u) {
  FrameMetrics f;
  std::size_t at = 0;
  for (const auto& rib : ref.ribs) {
    FrameMetrics::Rib out{.side = rib.side, .index = rib.index};
    std::vector<Eigen::Vector3d> from, disp;
    for (const auto& p : rib.points) {
      if (u[at]) {
        from.push_back(p);
        disp.push_back(*u[at]);
      }
      ++at;
    }
    out.points_used = from.size();
    if (from.size() >= 3 && 2 * from.size() >= rib.points.size()) out.rotation = rib_rotation(from, disp, rib.side);
    f.ribs.push_back(out);
  }
  for (std::size_t l = 0; l < 3; ++l)
    if (ref.line_top[l]) {
      if (u[at]) f.D_mm[l] = -u[at]->z();
      ++at;
    }
  if (ref.dome_apex) {
    if (u[at]) f.mtddcd_mm = -u[at]->z();
    ++at;
  }
  if (ref.sternum) {
    if (u[at]) {
      f.sternum_displacement_mm = *u[at];
      f.sternum_ventral_mm = -u[at]->y();  // +y is dorsal (LPS)
    }
    ++at;
  }
  double load = 0;
  int reached = 0;
  for (std::size_t k = 0; k < ref.sternal_load.size(); ++k, ++at)
    if (u[at]) load += u[at]->y(), ++reached;
  if (reached) f.sternal_load_dorsal_mm = load / reached;
  // D where the moved diaphragm crosses each line, when the motion reaches all of it around the line
  for (std::size_t l = 0; l < 3; ++l) {
    if (!ref.line_patch[l]) continue;
    const auto& patch = *ref.line_patch[l];
    std::vector<Eigen::Vector3d> moved;
    moved.reserve(patch.points.size());
    for (const auto& p : patch.points) {
      if (u[at]) moved.push_back(p + *u[at]);
      ++at;
    }
    if (!ref.line_top[l] || moved.size() != patch.points.size()) continue;
    const std::vector<char> all_tets(patch.tets.size(), 1);
    if (const auto top = top_on_vertical_line(moved, patch.tets, all_tets, patch.x, patch.y)) f.D_mm[l] = ref.line_top[l]->z() - top->z();
  }
  return f;
}

std::size_t peak_frame(const std::vector<FrameMetrics>& frames) {
  auto best = [&](auto value) -> std::optional<std::size_t> {
    std::optional<std::size_t> b;
    for (std::size_t i = 0; i < frames.size(); ++i) {
      const std::optional<double> v = value(frames[i]);
      if (v && (!b || *v > *value(frames[*b]))) b = i;
    }
    return b;
  };
  const bool cpr = std::any_of(frames.begin(), frames.end(), [](const FrameMetrics& f) { return f.heart_volume_change_ml.has_value(); });
  if (cpr)
    if (auto i = best([](const FrameMetrics& f) {
          if (f.sternal_load_dorsal_mm) return f.sternal_load_dorsal_mm;
          return f.sternum_ventral_mm ? std::optional<double>(-*f.sternum_ventral_mm) : std::nullopt;
        });
        i)
      return *i;
  if (auto i = best([](const FrameMetrics& f) { return f.mtddcd_mm; }); i && frames[*i].mtddcd_mm && std::abs(*frames[*i].mtddcd_mm) > 1e-9) return *i;
  if (auto i = best([](const FrameMetrics& f) { return f.lung_volume_change_ml; }); i) return *i;
  return frames.empty() ? 0 : frames.size() - 1;
}

static nlohmann::json frame_json(const FrameMetrics& f) {
  nlohmann::json j;
  j["time_s"] = round6(f.time_s);
  j["name"] = f.name;
  nlohmann::json ribs = nlohmann::json::array();
  for (const auto& r : f.ribs) {
    nlohmann::json x{{"side", side_name(r.side)}, {"index", r.index}, {"points", r.points_used}};
    if (r.rotation) {
      x["theta_deg"] = round6(r.rotation->theta_deg);
      x["omega_deg"] = round6(r.rotation->omega_deg);
      x["rotation_deg"] = round6(r.rotation->rotation_deg);
      x["fit_rms_mm"] = round6(r.rotation->fit_rms_mm);
    } else {
      x["theta_deg"] = x["omega_deg"] = x["rotation_deg"] = nullptr;
    }
    ribs.push_back(x);
  }
  j["ribs"] = ribs;
  nlohmann::json D = nlohmann::json::object(), ratio = nlohmann::json::object();
  for (std::size_t l = 0; l < 3; ++l) {
    D[kLines[l]] = opt(f.D_mm[l]);
    ratio[kLines[l]] = opt(d_over_d1(f, l));
  }
  j["D_mm"] = D;
  j["D_over_D1"] = ratio;
  if (f.D_field_mm[0] || f.D_field_mm[1] || f.D_field_mm[2]) {
    nlohmann::json field = nlohmann::json::object();
    for (std::size_t l = 0; l < 3; ++l) field[kLines[l]] = opt(f.D_field_mm[l]);
    j["D_field_mm"] = field;
  }
  j["mtddcd_mm"] = opt(f.mtddcd_mm);
  if (f.mtddcd_field_mm) j["mtddcd_field_mm"] = opt(f.mtddcd_field_mm);
  if (f.sternum_displacement_mm)
    j["sternum_displacement_mm"] = {round6(f.sternum_displacement_mm->x()), round6(f.sternum_displacement_mm->y()), round6(f.sternum_displacement_mm->z())};
  else
    j["sternum_displacement_mm"] = nullptr;
  j["sternum_ventral_mm"] = opt(f.sternum_ventral_mm);
  j["sternal_load_dorsal_mm"] = opt(f.sternal_load_dorsal_mm);
  const bool ratio_ok = f.mtddcd_mm && f.sternum_ventral_mm && std::abs(*f.sternum_ventral_mm) > 1e-6;
  j["mtddcd_over_sternum_ventral"] = ratio_ok ? nlohmann::json(round6(*f.mtddcd_mm / *f.sternum_ventral_mm)) : nlohmann::json(nullptr);
  j["lung_volume_change_ml"] = opt(f.lung_volume_change_ml);
  j["air_in_ml"] = opt(f.air_in_ml);
  j["alveolar_pressure_cmH2O"] = opt(f.alveolar_pressure_cmH2O);
  j["pleural_pressure_cmH2O"] = opt(f.pleural_pressure_cmH2O);
  if (f.heart_volume_change_ml || f.heart_pressure_mmHg) {
    j["heart_volume_change_ml"] = opt(f.heart_volume_change_ml);
    j["heart_pressure_mmHg"] = opt(f.heart_pressure_mmHg);
  }
  return j;
}

nlohmann::json frames_json(const std::vector<FrameMetrics>& frames) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& f : frames) a.push_back(frame_json(f));
  return a;
}

nlohmann::json peak_summary_json(const std::vector<FrameMetrics>& frames) {
  if (frames.empty()) return nullptr;
  const std::size_t i = peak_frame(frames);
  nlohmann::json j = frame_json(frames[i]);
  j["frame"] = i;
  return j;
}

std::string ribs_csv(const std::vector<FrameMetrics>& frames) {
  std::string s = "time_s,frame,side,rib,theta_deg,omega_deg,rotation_deg,fit_rms_mm,points\n";
  for (const auto& f : frames)
    for (const auto& r : f.ribs) {
      auto v = [&](double RibRotation::*m) { return r.rotation ? fmt::format("{:.6g}", (*r.rotation).*m) : std::string(); };
      s += fmt::format("{:.6g},{},{},{},{},{},{},{},{}\n", f.time_s, f.name, side_name(r.side), r.index, v(&RibRotation::theta_deg),
                       v(&RibRotation::omega_deg), v(&RibRotation::rotation_deg), v(&RibRotation::fit_rms_mm), r.points_used);
    }
  return s;
}

std::string timeline_csv(const std::vector<FrameMetrics>& frames) {
  std::string s =
      "time_s,frame,D_L1_mm,D_L2_mm,D_L3_mm,D_L2_over_D1,D_L3_over_D1,mtddcd_mm,sternum_ventral_mm,lung_volume_change_ml,"
      "air_in_ml,alveolar_pressure_cmH2O,pleural_pressure_cmH2O,heart_volume_change_ml,heart_pressure_mmHg,sternal_load_dorsal_mm\n";
  for (const auto& f : frames) {
    s += fmt::format("{:.6g},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", f.time_s, f.name, csv(f.D_mm[0]), csv(f.D_mm[1]), csv(f.D_mm[2]),
                     csv(d_over_d1(f, 1)), csv(d_over_d1(f, 2)), csv(f.mtddcd_mm), csv(f.sternum_ventral_mm), csv(f.lung_volume_change_ml),
                     csv(f.air_in_ml), csv(f.alveolar_pressure_cmH2O), csv(f.pleural_pressure_cmH2O), csv(f.heart_volume_change_ml), csv(f.heart_pressure_mmHg),
                     csv(f.sternal_load_dorsal_mm));
  }
  return s;
}

}  // namespace pneuma::measure
