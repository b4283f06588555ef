// pneuma-mesh: see stages/mesh/spec.cpp.
#include <sys/resource.h>

#include <chrono>
#include <map>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "anatomy/label_colours.h"
#include "anatomy/label_schema.h"
#include "catalog.h"
#include "core/atomic_output.h"
#include "core/error.h"
#include "core/log.h"
#include "imaging/image_io.h"
#include "io/stage_cli.h"
#include "io/vtk_mesh_io.h"
#include "mesh_gates.h"
#include "mesh_setup.h"
#include "meshing/sliver_removal.h"
#include "meshing/tet_mesh.h"
#include "meshing/tissue_domains.h"
#include "meshing/volume_correction.h"
#include "render/mesh_render.h"

namespace fs = std::filesystem;
using namespace pneuma;

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

void write_pictures(const meshing::TetMesh& m, const fs::path& dir) {
  const render::MeshView view{m.points, m.tets, m.tet_label, m.triangles, m.triangle_labels};
  const auto palette = [](int l) { return schema::tissue_colour(l); };
  const auto wall = [](int l) {
    const auto d = schema::describe(static_cast<std::uint8_t>(l));
    using T = schema::Tissue;
    return l != 0 && d && d->tissue != T::SoftTissue && d->tissue != T::Mediastinum && d->tissue != T::Endothoracic && d->tissue != T::Abdomen && d->tissue != T::Lung && d->tissue != T::Pleura &&
           d->tissue != T::Heart;
  };
  const render::Camera front{{0, -1, 0}, {0, 0, 1}}, left{{1, 0, 0}, {0, 0, 1}};
  render::render_mesh_surfaces(view, wall, palette, {{front, dir / "surfaces_front.png"}, {left, dir / "surfaces_left.png"}});
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (const auto& p : m.points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const Eigen::Vector3d centre = 0.5 * (lo + hi);
  render::render_mesh_clipped(view, centre, {0, -1, 0}, palette, {{front, dir / "clipped_coronal.png"}});
  render::render_mesh_clipped(view, centre, {1, 0, 0}, palette, {{left, dir / "clipped_sagittal.png"}});
}

void run(StageContext& ctx) {
  const auto& p = ctx.params();
  const auto t_start = Clock::now();
  const LabelVolume tissue = imaging::read_labels(ctx.input("tissue"));
  const auto groups = mesh_stage::read_labels_json(ctx.input("labels"));
  std::size_t labelled = 0;
  for (auto l : tissue.data) {
    if (!l) continue;
    ++labelled;
    if (!groups.count(l))
      throw InputError(fmt::format("{}: label {} is in the volume but not in {}", ctx.input("tissue").string(), int(l),
                                   ctx.input("labels").string()));
  }
  if (labelled == 0) throw InputError(ctx.input("tissue").string() + ": only background, nothing to mesh");
  mesh_stage::MeshSetup setup = mesh_stage::mesh_setup(tissue, groups, p);
  const meshing::MeshingDomains& domains = setup.domains;
  const meshing::MeshCriteria& c = setup.criteria;
  log::info("meshing {} labelled voxels ({} merged sheets, {} pleural layers meshed with their lung)", labelled,
            domains.sheets.size(), domains.pleura_of_lung.size());
  auto t0 = Clock::now();
  meshing::TetMesh mesh = meshing::mesh_labelled_image(domains.image, c);
  const double t_cgal = seconds_since(t0);
  log::info("CGAL: {} nodes, {} tetrahedra in {:.1f} s", mesh.points.size(), mesh.tets.size(), t_cgal);

  t0 = Clock::now();
  meshing::SliverOptions so;
  so.target_deg = p["sliver_target_deg"];
  so.surface_move_mm = p["surface_move_mm"];
  const meshing::SliverReport sr = meshing::remove_slivers(mesh, so);
  const double t_slivers = seconds_since(t0);
  log::info("sliver removal: smallest dihedral {:.2f} -> {:.2f} deg, {} -> {} below {} deg, {} flips ({} peeled), {} vertices moved, "
            "{:.1f} s",
            sr.min_dihedral_before, sr.min_dihedral_after, sr.below_target_before, sr.below_target_after, so.target_deg, sr.flips,
            sr.peeled, sr.moved_vertices, t_slivers);
  t0 = Clock::now();
  const meshing::AssignmentReport ar = meshing::assign_tissue_labels(mesh, tissue, domains);
  const double t_assign = seconds_since(t0);
  t0 = Clock::now();
  meshing::VolumeCorrectionReport vr;
  if (p["volume_correction"].get<bool>()) {
    std::map<int, double> target;
    for (auto l : domains.image.data)
      if (l) target[l] += 1;
    for (auto& [l, v] : target) v *= tissue.grid.voxel_volume();
    meshing::VolumeCorrectionOptions vo;
    vo.max_offset_mm = p["max_volume_offset"];
    // a fifth of the gate's 5 %; four passes at most: on the thorax phantom the thick tissues are
    // within 1.1 % after them, and only thin cartilage tips were still creeping closer
    vo.tolerance = 0.01;
    vo.passes = 4;
    vr = meshing::correct_volumes(mesh, target, vo, [&](int l) { return domains.domain_of(l); });
    double worst_before = 0, worst_after = 0;
    for (const auto& [l, ratio] : vr.ratio_before) worst_before = std::max(worst_before, std::abs(ratio - 1));
    for (const auto& [l, ratio] : vr.ratio_after) worst_after = std::max(worst_after, std::abs(ratio - 1));
    log::info("volume correction: largest volume error {:.1f} % -> {:.1f} %, {} vertices moved (at most {:.2f} mm), {} moves refused",
              100 * worst_before, 100 * worst_after, vr.moved_vertices, vr.max_move_mm, vr.refused_moves);
  }

  const double t_volume = seconds_since(t0);
  t0 = Clock::now();
  const meshing::MeshQuality q = meshing::mesh_quality(mesh);
  mesh_stage::GateSettings gs;
  gs.min_dihedral_deg = p["min_dihedral_deg"];
  gs.volume_tolerance = p["volume_tolerance"];
  mesh_stage::GateResult g = mesh_stage::check_mesh(q, tissue, domains, gs);
  const double t_gates = seconds_since(t0);
  for (const auto& w : g.warnings) log::warn("{}", w);
  for (int l : ar.layers_lost) log::warn("{} has voxels but no tetrahedron: lower size_scale", schema::label_name(static_cast<std::uint8_t>(l)));

  struct rusage usage {};
  getrusage(RUSAGE_SELF, &usage);
  nlohmann::json& report = g.report;
  report["nodes"] = q.nodes;
  report["cells"] = q.cells;
  report["triangles"] = q.triangles;
  report["dihedral_deg"] = {{"min", q.min_dihedral_deg}, {"max", q.max_dihedral_deg}, {"histogram_of_smallest_10deg", q.dihedral_histogram}};
  report["radius_edge"] = {{"max", q.max_radius_edge}, {"mean", q.mean_radius_edge}};
  report["sliver_removal"] = {{"min_dihedral_before_deg", sr.min_dihedral_before}, {"min_dihedral_after_deg", sr.min_dihedral_after},
                              {"below_target_before", sr.below_target_before},   {"below_target_after", sr.below_target_after},
                              {"target_deg", so.target_deg},                     {"flips", sr.flips},
                              {"peeled", sr.peeled},                             {"moved_vertices", sr.moved_vertices},
                              {"max_surface_move_mm", sr.max_surface_move_mm},   {"passes", sr.passes}};
  nlohmann::json before = nlohmann::json::object(), after = nlohmann::json::object();
  for (const auto& [l, ratio] : vr.ratio_before) before[schema::label_name(static_cast<std::uint8_t>(l))] = ratio;
  for (const auto& [l, ratio] : vr.ratio_after) after[schema::label_name(static_cast<std::uint8_t>(l))] = ratio;
  report["volume_correction"] = {{"volume_ratio_before", before}, {"volume_ratio_after", after}, {"moved_vertices", vr.moved_vertices},
                                 {"max_move_mm", vr.max_move_mm}, {"refused_moves", vr.refused_moves}};
  nlohmann::json islands = nlohmann::json::object();
  for (const auto& [l, n] : ar.islands_joined) islands[schema::label_name(static_cast<std::uint8_t>(l))] = n;
  report["layer_islands_joined"] = islands;
  report["time_s"] = {{"cgal", t_cgal},        {"sliver_removal", t_slivers}, {"tissue_assignment", t_assign},
                      {"volume_correction", t_volume}, {"quality_and_gates", t_gates}, {"total_before_writing", seconds_since(t_start)}};
  report["peak_memory_mib"] = static_cast<double>(usage.ru_maxrss) / 1024.0;
  report["gates_failed"] = g.failures;
  log::info("{} nodes, {} tetrahedra, {} interface triangles; smallest dihedral {:.2f} deg; {:.1f} s, {:.0f} MiB", q.nodes, q.cells,
            q.triangles, q.min_dihedral_deg, seconds_since(t_start), report["peak_memory_mib"].get<double>());
  if (!g.failures.empty() && !p["enforce_gates"].get<bool>()) {
    for (const auto& f : g.failures) log::warn("gate not met (enforce_gates is off): {}", f);
  } else if (!g.failures.empty()) {
    std::string all;
    for (const auto& f : g.failures) all += "\n  " + f;
    throw Error("mesh quality gates not met (nothing written):" + all);
  }
  io::write_mesh_vtu(mesh, ctx.output("mesh"));
  io::write_surfaces_vtp(mesh, ctx.output("surfaces"));
  if (ctx.has_output("report")) write_file_atomic(ctx.output("report"), report.dump(1) + "\n");
  if (ctx.has_output("pictures")) write_pictures(mesh, ctx.output("pictures"));
}

}  // namespace

int main(int argc, char** argv) { return run_stage(mesh_stage_spec(), argc, argv, run); }
