#include "measure/measure_reference.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <fmt/format.h>

#include "anatomy/label_schema.h"
#include "core/error.h"
#include "measure/diaphragm_line.h"
#include "measure/tissue_lookup.h"

namespace pneuma::measure {

namespace {

std::optional<Eigen::Vector3d> position(const nlohmann::json& j, const char* key) {
  if (!j.is_object() || !j.contains(key) || !j[key].is_object() || !j[key].contains("position")) return std::nullopt;
  const auto& p = j[key]["position"];
  if (!p.is_array() || p.size() != 3) return std::nullopt;
  return Eigen::Vector3d(p[0].get<double>(), p[1].get<double>(), p[2].get<double>());
}

// The diaphragm's tetrahedra with a node within kLinePatchRadius (in x, y) of the line through
// (x, y), nodes renumbered: wide enough for the surface to slide past the line, as the
// dorsal dome does by several millimetres in a breath.
constexpr double kLinePatchRadius = 25;  // mm

MeasureReference::LinePatch line_patch(const meshing::TetMesh& model, const std::vector<char>& keep, double x, double y) {
  MeasureReference::LinePatch patch{.x = x, .y = y, .points = {}, .tets = {}};
  std::vector<int> renumbered(model.points.size(), -1);
  for (std::size_t t = 0; t < model.tets.size(); ++t) {
    if (!keep[t]) continue;
    const auto& q = model.tets[t];
    const bool near = std::any_of(q.begin(), q.end(), [&](int v) {
      const auto& p = model.points[static_cast<std::size_t>(v)];
      return std::hypot(p.x() - x, p.y() - y) <= kLinePatchRadius;
    });
    if (!near) continue;
    std::array<int, 4> local{};
    for (int k = 0; k < 4; ++k) {
      int& r = renumbered[static_cast<std::size_t>(q[static_cast<std::size_t>(k)])];
      if (r < 0) {
        r = static_cast<int>(patch.points.size());
        patch.points.push_back(model.points[static_cast<std::size_t>(q[static_cast<std::size_t>(k)])]);
      }
      local[static_cast<std::size_t>(k)] = r;
    }
    patch.tets.push_back(local);
  }
  return patch;
}

}  // namespace

MeasureReference reference_from_model(const meshing::TetMesh& model, const nlohmann::json& lm) {
  MeasureReference ref;
  const std::size_t n = model.points.size();
  if (lm.contains("ribs") && lm["ribs"].is_array())
    for (const auto& r : lm["ribs"]) {
      MeasureReference::Rib rib;
      rib.side = r.value("side", std::string()) == "left" ? 1 : -1;
      rib.index = r.value("index", 0);
      if (!r.contains("nodes") || !r["nodes"].is_array()) continue;
      for (const auto& id : r["nodes"]) {
        const auto node = id.get<long long>();
        if (node < 0 || static_cast<std::size_t>(node) >= n)
          throw InputError(fmt::format("landmarks.json: rib {} {}: node {} is not in model.vtu ({} nodes)", rib.side > 0 ? "left" : "right", rib.index, node, n));
        rib.points.push_back(model.points[static_cast<std::size_t>(node)]);
      }
      if (rib.points.size() >= 3) ref.ribs.push_back(std::move(rib));
    }
  if (ref.ribs.empty()) ref.notes.push_back("no rib node sets in landmarks.json: no rib angles");
  const nlohmann::json d = lm.value("diaphragm", nlohmann::json::object());
  std::vector<char> keep(model.tets.size());
  bool any = false;
  for (std::size_t t = 0; t < model.tets.size(); ++t) any |= (keep[t] = schema::is_diaphragm(static_cast<std::uint8_t>(model.tet_label[t]))) != 0;
  const char* names[3] = {"L1", "L2", "L3"};
  for (int l = 0; l < 3; ++l) {
    if (!d.contains("lines") || !d["lines"].contains(names[l])) {
      ref.notes.push_back(fmt::format("landmarks.json has no line {}", names[l]));
      continue;
    }
    const auto& line = d["lines"][names[l]];
    if (!any) {
      ref.notes.push_back("model.vtu has no diaphragm: no D along L1-L3");
      break;
    }
    const double x = line["x"].get<double>(), y = line["y"].get<double>();
    ref.line_top[static_cast<std::size_t>(l)] = top_on_vertical_line(model.points, model.tets, keep, x, y);
    if (!ref.line_top[static_cast<std::size_t>(l)]) ref.notes.push_back(fmt::format("line {} misses the diaphragm", names[l]));
    else ref.line_patch[static_cast<std::size_t>(l)] = line_patch(model, keep, x, y);
  }
  ref.dome_apex = position(d, "right_dome_apex");
  if (!ref.dome_apex) ref.notes.push_back("landmarks.json has no right dome apex: no MTDDCD");
  ref.sternum = position(lm, "point_a");
  if (!ref.sternum) ref.notes.push_back("landmarks.json has no point_a: no sternum displacement");
  // The CPR loading surface, a face set: its distinct nodes (no note when absent: only CPR uses it).
  if (lm.contains("sternal_loading") && lm["sternal_loading"].is_array()) {
    std::vector<long long> nodes;
    for (const auto& face : lm["sternal_loading"]) {
      if (!face.is_array()) throw InputError("landmarks.json: sternal_loading: a face is not a list of node ids");
      for (const auto& id : face) {
        if (!id.is_number_integer()) throw InputError("landmarks.json: sternal_loading: a node id is not an integer: " + id.dump());
        nodes.push_back(id.get<long long>());
      }
    }
    std::sort(nodes.begin(), nodes.end());
    nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
    for (const long long node : nodes) {
      if (node < 0 || static_cast<std::size_t>(node) >= n)
        throw InputError(fmt::format("landmarks.json: sternal_loading: node {} is not in model.vtu ({} nodes)", node, n));
      ref.sternal_load.push_back(model.points[static_cast<std::size_t>(node)]);
    }
  }
  return ref;
}

std::vector<MeasureReference::Rib> rib_voxel_points(const LabelVolume& tissue, const Grid& g, std::size_t min_points) {
  std::map<std::uint8_t, MeasureReference::Rib> by_id;
  for (int k = 0; k < g.size[2]; ++k)
    for (int j = 0; j < g.size[1]; ++j)
      for (int i = 0; i < g.size[0]; ++i) {
        const Eigen::Vector3d p = g.point(i, j, k);
        const auto found = tissue_at(tissue, p);
        if (!found || !schema::is_rib(*found)) continue;
        const std::uint8_t id = *found;
        auto& rib = by_id[id];
        if (rib.points.empty()) {
          const auto info = schema::describe(id);
          rib.side = info->side;
          rib.index = info->index;
        }
        rib.points.push_back(p);
      }
  std::vector<MeasureReference::Rib> out;
  for (auto& [id, rib] : by_id)
    if (rib.points.size() >= min_points) out.push_back(std::move(rib));
  return out;
}

}  // namespace pneuma::measure
