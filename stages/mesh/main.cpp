// pneuma-mesh: see stages/mesh/spec.cpp.
#include <chrono>
#include <map>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "anatomy/label_schema.h"
#include "catalog.h"
#include "core/atomic_output.h"
#include "core/error.h"
#include "core/log.h"
#include "imaging/image_io.h"
#include "io/stage_cli.h"
#include "io/vtk_mesh_io.h"
#include "meshing/tet_mesh.h"

using namespace pneuma;

namespace {

std::map<int, std::string> read_labels_json(const std::filesystem::path& file) {
  std::map<int, std::string> out;
  try {
    const auto j = nlohmann::json::parse(read_file(file));
    for (const auto& l : j.at("labels")) out[l.at("id").get<int>()] = l.at("material_group").get<std::string>();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(fmt::format("{}: not a Pneuma labels.json ({})", file.string(), e.what()));
  }
  return out;
}

void run(StageContext& ctx) {
  const auto& p = ctx.params();
  const LabelVolume tissue = imaging::read_labels(ctx.input("tissue"));
  const auto groups = read_labels_json(ctx.input("labels"));
  std::map<int, std::size_t> voxels;
  for (auto l : tissue.data)
    if (l) ++voxels[l];
  if (voxels.empty()) throw InputError(ctx.input("tissue").string() + ": only background, nothing to mesh");
  for (const auto& [id, n] : voxels)
    if (!groups.count(id))
      throw InputError(fmt::format("{}: label {} is in the volume but not in {}", ctx.input("tissue").string(), id,
                                   ctx.input("labels").string()));
  meshing::MeshCriteria c;
  c.facet_angle = p["facet_angle"];
  c.facet_size = p["facet_size"];
  c.facet_distance = p["facet_distance"];
  c.cell_radius_edge_ratio = p["cell_radius_edge_ratio"];
  c.cell_size = p["cell_size"];
  c.size_scale = p["size_scale"];
  c.exude = p["exude"];
  c.perturb = p["perturb"];
  c.seed = p["seed"].get<unsigned>();
  const auto& by_group = p["cell_size_by_group"];
  if (!by_group.is_object()) throw UsageError("parameter 'cell_size_by_group': expected a mapping of material group to size (mm)");
  for (const auto& [id, group] : groups) {
    if (!by_group.contains(group)) continue;
    if (!by_group[group].is_number() || !(by_group[group].get<double>() > 0))
      throw UsageError(fmt::format("parameter 'cell_size_by_group': {} must be a positive number", group));
    c.cell_size_per_label[id] = by_group[group].get<double>();
  }
  log::info("meshing {} labels", voxels.size());
  const auto t0 = std::chrono::steady_clock::now();
  const meshing::TetMesh mesh = meshing::mesh_labelled_image(tissue, c);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const meshing::MeshQuality q = meshing::mesh_quality(mesh);
  log::info("{} nodes, {} tetrahedra, {} triangles in {:.1f} s; smallest dihedral {:.2f} deg", q.nodes, q.cells, q.triangles,
            seconds, q.min_dihedral_deg);

  nlohmann::json report;
  report["nodes"] = q.nodes;
  report["cells"] = q.cells;
  report["triangles"] = q.triangles;
  report["dihedral_deg"] = {{"min", q.min_dihedral_deg}, {"max", q.max_dihedral_deg}, {"histogram_of_smallest_10deg", q.dihedral_histogram}};
  report["radius_edge"] = {{"max", q.max_radius_edge}, {"mean", q.mean_radius_edge}};
  nlohmann::json per = nlohmann::json::object();
  std::vector<std::string> failures;
  const double vv = tissue.grid.voxel_volume();
  for (const auto& [id, n] : voxels) {
    const double mesh_vol = q.volume_per_label.count(id) ? q.volume_per_label.at(id) : 0.0;
    const double voxel_vol = static_cast<double>(n) * vv;
    const int comps = q.components_per_label.count(id) ? q.components_per_label.at(id) : 0;
    per[schema::label_name(static_cast<std::uint8_t>(id))] = {
        {"id", id}, {"cells", q.cells_per_label.count(id) ? q.cells_per_label.at(id) : 0}, {"volume_mm3", mesh_vol},
        {"voxel_volume_mm3", voxel_vol}, {"components", comps}};
    if (comps == 0) log::warn("label {} ({}) is too thin to mesh at these sizes: lower its cell size or size_scale",
                              schema::label_name(static_cast<std::uint8_t>(id)), id);
  }
  report["labels"] = per;
  if (q.inverted) failures.push_back(fmt::format("{} inverted or flat tetrahedra", q.inverted));
  if (q.duplicate_nodes) failures.push_back(fmt::format("{} duplicate nodes", q.duplicate_nodes));
  if (q.unused_nodes) failures.push_back(fmt::format("{} unused nodes", q.unused_nodes));
  if (q.min_dihedral_deg < p["min_dihedral_deg"].get<double>())
    failures.push_back(fmt::format("smallest dihedral angle {:.2f} deg < {} (turn on exude/perturb or relax facet criteria)",
                                   q.min_dihedral_deg, p["min_dihedral_deg"].get<double>()));
  report["gates_failed"] = failures;
  if (!failures.empty()) {
    std::string all;
    for (const auto& f : failures) all += (all.empty() ? "" : "; ") + f;
    throw Error("mesh quality gates not met: " + all);
  }
  io::write_mesh_vtu(mesh, ctx.output("mesh"));
  io::write_surfaces_vtp(mesh, ctx.output("surfaces"));
  if (ctx.has_output("report")) write_file_atomic(ctx.output("report"), report.dump(1) + "\n");
}

}  // namespace

int main(int argc, char** argv) { return run_stage(mesh_stage_spec(), argc, argv, run); }
