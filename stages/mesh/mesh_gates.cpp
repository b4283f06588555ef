#include "mesh_gates.h"

#include <fmt/format.h>

#include "anatomy/label_schema.h"

namespace pneuma::mesh_stage {

std::map<int, double> label_thickness_voxels(const LabelVolume& l) {
  const Grid& g = l.grid;
  std::map<int, std::pair<std::size_t, std::size_t>> counts;  // voxels, interior voxels
  for (int k = 0; k < g.size[2]; ++k)
    for (int j = 0; j < g.size[1]; ++j)
      for (int i = 0; i < g.size[0]; ++i) {
        const int v = l.at(i, j, k);
        if (!v) continue;
        auto& c = counts[v];
        ++c.first;
        if (i == 0 || j == 0 || k == 0 || i + 1 == g.size[0] || j + 1 == g.size[1] || k + 1 == g.size[2]) continue;
        if (l.at(i - 1, j, k) == v && l.at(i + 1, j, k) == v && l.at(i, j - 1, k) == v && l.at(i, j + 1, k) == v &&
            l.at(i, j, k - 1) == v && l.at(i, j, k + 1) == v)
          ++c.second;
      }
  std::map<int, double> t;
  for (const auto& [label, c] : counts) {
    const double s = static_cast<double>(c.second) / static_cast<double>(c.first);
    t[label] = s >= 1 ? 1e9 : 2 / (1 - s);
  }
  return t;
}

namespace {

std::string name(int id) { return schema::label_name(static_cast<std::uint8_t>(id)); }

int get(const std::map<int, int>& m, int k) {
  const auto it = m.find(k);
  return it == m.end() ? 0 : it->second;
}

}  // namespace

GateResult check_mesh(const meshing::MeshQuality& q, const LabelVolume& tissue,
                      const meshing::MeshingDomains& domains, const GateSettings& s) {
  GateResult r;
  nlohmann::json& rep = r.report;
  const double vv = tissue.grid.voxel_volume();
  std::map<int, std::size_t> voxels;
  for (auto l : tissue.data)
    if (l) ++voxels[l];
  std::map<int, std::size_t> domain_voxels;
  for (auto l : domains.image.data)
    if (l) ++domain_voxels[l];
  const auto thickness = label_thickness_voxels(domains.image);

  // per label
  nlohmann::json labels = nlohmann::json::object();
  std::vector<std::string> broken, missing;
  for (const auto& [id, n] : voxels) {
    const double mesh_vol = q.volume_per_label.count(id) ? q.volume_per_label.at(id) : 0.0;
    const std::size_t cells = q.cells_per_label.count(id) ? q.cells_per_label.at(id) : 0;
    const int comps = get(q.components_per_label, id);
    labels[name(id)] = {{"id", id},         {"cells", cells}, {"volume_mm3", mesh_vol}, {"voxel_volume_mm3", static_cast<double>(n) * vv},
                        {"components", comps}};
    if (meshing::kept_in_one_piece(id)) {
      if (cells == 0) missing.push_back(name(id));
      else if (comps != 1) broken.push_back(fmt::format("{} ({} pieces)", name(id), comps));
    }
  }
  rep["labels"] = labels;

  // per meshing domain: the volume gate (a merged domain is the union of its tissues)
  std::map<int, double> domain_mesh_volume;
  for (const auto& [id, v] : q.volume_per_label) domain_mesh_volume[domains.domain_of(id)] += v;
  nlohmann::json dom = nlohmann::json::object();
  std::vector<std::string> off_volume;
  for (const auto& [id, n] : domain_voxels) {
    const double voxel_vol = static_cast<double>(n) * vv;
    const double ratio = domain_mesh_volume[id] / voxel_vol;
    const double t = thickness.at(id);
    const bool gated = t >= s.thick_voxels;
    std::vector<std::string> members{name(id)};
    if (domains.pleura_of_lung.count(id)) members.push_back(name(domains.pleura_of_lung.at(id)));
    if (domains.sheets.count(id)) {
      members.clear();
      for (int l : domains.sheets.at(id)) members.push_back(name(l));
    }
    dom[name(id)] = {{"tissues", members}, {"thickness_voxels", std::min(t, 1e6)}, {"volume_ratio", ratio}, {"volume_gated", gated}};
    if (gated && std::abs(ratio - 1) > s.volume_tolerance)
      off_volume.push_back(fmt::format("{} {:.1f} %", name(id), 100 * (ratio - 1)));
    if (ratio < 0.5)
      r.warnings.push_back(fmt::format("{} is too thin to mesh at these sizes ({:.1f} voxels thick, the mesh holds {:.0f} % of its volume): "
                                       "lower its group's entry in cell_size_by_group, or size_scale",
                                       name(id), std::min(t, 1e6), 100 * ratio));
  }
  rep["domains"] = dom;

  nlohmann::json gates = nlohmann::json::array();
  auto gate = [&](const std::string& what, bool ok, const std::string& detail) {
    gates.push_back({{"gate", what}, {"passed", ok}, {"detail", detail}});
    if (!ok) r.failures.push_back(what + ": " + detail);
  };
  gate("no inverted or flat tetrahedra", q.inverted == 0, fmt::format("{} found", q.inverted));
  gate("no duplicate nodes", q.duplicate_nodes == 0, fmt::format("{} found", q.duplicate_nodes));
  gate("no unused nodes", q.unused_nodes == 0, fmt::format("{} found", q.unused_nodes));
  gate(fmt::format("smallest dihedral angle >= {} deg", s.min_dihedral_deg), q.min_dihedral_deg >= s.min_dihedral_deg,
       fmt::format("{:.2f} deg", q.min_dihedral_deg));
  auto join = [](const std::vector<std::string>& v) {
    std::string out;
    for (const auto& x : v) {
      if (!out.empty()) out += ", ";
      out += x;
    }
    return out.empty() ? std::string("all") : out;
  };
  gate(fmt::format("volume within {:.0f} % of the voxels (domains >= {} voxels thick)", 100 * s.volume_tolerance, s.thick_voxels),
       off_volume.empty(), off_volume.empty() ? "all within" : join(off_volume));
  gate("ribs, intercostal layers and pleural layers present", missing.empty(), missing.empty() ? "all present" : "missing: " + join(missing));
  gate("ribs, intercostal layers and pleural layers each one piece", broken.empty(), broken.empty() ? "all connected" : join(broken));
  rep["gates"] = gates;
  return r;
}

}  // namespace pneuma::mesh_stage
