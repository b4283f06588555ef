// The CGAL adapter: the only translation unit that instantiates Mesh_3 (it is heavy to
// compile). CGAL types stay here.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Image_3.h>
#include <CGAL/Labeled_mesh_domain_3.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/Random.h>
#include <CGAL/make_mesh_3.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <unordered_map>

#include "core/distance_transform.h"
#include "core/error.h"
#include "meshing/tet_mesh.h"

namespace pneuma::meshing {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Domain = CGAL::Labeled_mesh_domain_3<K>;
using Tr = CGAL::Mesh_triangulation_3<Domain, CGAL::Default, CGAL::Sequential_tag>::type;
using C3t3 = CGAL::Mesh_complex_3_in_triangulation_3<Tr>;
using Criteria = CGAL::Mesh_criteria_3<Tr>;

// Size by subdomain (cells) and by the finer of the two sides (facets); graded labels are finer
// near their boundary (depth: mm inside the graded labels, 0 elsewhere; points in the padded image).
struct LabelSizing {
  const Domain* domain;
  std::map<int, double> size;
  double fallback;
  std::map<int, MeshCriteria::Graded> graded;
  const Volume<float>* depth = nullptr;
  double of(int label, const K::Point_3& p) const {
    const auto it = size.find(label);
    double s = it == size.end() ? fallback : it->second;
    const auto g = graded.find(label);
    if (g != graded.end() && depth) {
      const Grid& grid = depth->grid;
      const int i = std::clamp(static_cast<int>(std::lround(CGAL::to_double(p.x()) / grid.spacing.x())) - 1, 0, grid.size[0] - 1);
      const int j = std::clamp(static_cast<int>(std::lround(CGAL::to_double(p.y()) / grid.spacing.y())) - 1, 0, grid.size[1] - 1);
      const int k = std::clamp(static_cast<int>(std::lround(CGAL::to_double(p.z()) / grid.spacing.z())) - 1, 0, grid.size[2] - 1);
      s = std::min(s, g->second.at_boundary + g->second.growth * depth->at(i, j, k));
    }
    return s;
  }
  K::FT operator()(const K::Point_3& p, const int dim, const Domain::Index& index) const {
    if (dim == 3) return of(static_cast<int>(domain->subdomain_index(index)), p);
    if (dim == 2) {
      const auto patch = domain->surface_patch_index(index);
      return std::min(of(static_cast<int>(patch.first), p), of(static_cast<int>(patch.second), p));
    }
    return fallback;
  }
};

// The image domain and criteria as the stage uses them, and make_mesh_3.
C3t3 make_complex(const LabelVolume& labels, const MeshCriteria& c) {
  const Grid& g = labels.grid;
  // The label buffer goes into a CGAL image in memory (both store x fastest); the image has
  // no origin of its own: mesh in image-local coordinates, shift to LPS in double afterwards
  // (image_to_world). One layer of background voxels around it puts a tissue cut by the image
  // edge where its voxels end (half a voxel beyond the last centre), as for every other boundary.
  const std::size_t nx = static_cast<std::size_t>(g.size[0]) + 2, ny = static_cast<std::size_t>(g.size[1]) + 2,
                    nz = static_cast<std::size_t>(g.size[2]) + 2;
  _image* raw = _createImage(nx, ny, nz, 1, g.spacing.x(), g.spacing.y(), g.spacing.z(), 1, WK_FIXED, SGN_UNSIGNED);
  if (!raw) throw Error("meshing: cannot allocate the image");
  auto* out = static_cast<std::uint8_t*>(raw->data);
  std::memset(out, 0, nx * ny * nz);
  for (int k = 0; k < g.size[2]; ++k)
    for (int j = 0; j < g.size[1]; ++j)
      std::memcpy(out + ((static_cast<std::size_t>(k) + 1) * ny + static_cast<std::size_t>(j) + 1) * nx + 1, &labels.at(0, j, k),
                  static_cast<std::size_t>(g.size[0]));
  CGAL::Image_3 image(raw);

  CGAL::get_default_random() = CGAL::Random(c.seed);
  CGAL::Random rng(c.seed);
  const Domain domain = Domain::create_labeled_image_mesh_domain(image, CGAL::parameters::p_rng = &rng,
                                                                 CGAL::parameters::relative_error_bound = 1e-6);
  std::map<int, double> cells;
  for (const auto& [label, size] : c.cell_size_per_label) cells[label] = size * c.size_scale;
  std::map<int, MeshCriteria::Graded> graded;
  for (const auto& [label, gr] : c.graded_per_label) graded[label] = {gr.at_boundary * c.size_scale, gr.growth};
  Volume<float> depth;
  if (!graded.empty()) {
    std::vector<char> outside(labels.data.size());
    for (std::size_t v = 0; v < outside.size(); ++v) outside[v] = !graded.count(labels.data[v]);
    depth = distance_to(g, outside);
  }
  LabelSizing cell_sizing{&domain, cells, c.cell_size * c.size_scale, graded, graded.empty() ? nullptr : &depth};
  LabelSizing facet_sizing{&domain, cells, c.facet_size * c.size_scale, graded, graded.empty() ? nullptr : &depth};
  for (auto& [label, size] : facet_sizing.size) size = std::min(size, c.facet_size * c.size_scale);
  namespace p = CGAL::parameters;
  const Criteria criteria(p::facet_angle = c.facet_angle, p::facet_size = facet_sizing,
                          p::facet_distance = c.facet_distance * c.size_scale,
                          p::cell_radius_edge_ratio = c.cell_radius_edge_ratio, p::cell_size = cell_sizing);
  return CGAL::make_mesh_3<C3t3>(domain, criteria, c.perturb ? p::perturb() : p::no_perturb(),
                                 c.exude ? p::exude() : p::no_exude(), p::no_odt(), p::no_lloyd());
}

}  // namespace

std::size_t bare_make_mesh_3(const LabelVolume& labels, const MeshCriteria& criteria) {
  return static_cast<std::size_t>(make_complex(labels, criteria).number_of_cells_in_complex());
}

TetMesh mesh_labelled_image(const LabelVolume& labels, const MeshCriteria& c) {
  const Grid& g = labels.grid;
  const C3t3 c3t3 = make_complex(labels, c);
  TetMesh mesh;
  std::unordered_map<Tr::Vertex_handle, int> index;  // in order of first use: deterministic
  auto vid = [&](Tr::Vertex_handle v) {
    const auto it = index.find(v);
    if (it != index.end()) return it->second;
    const int id = static_cast<int>(mesh.points.size());
    index.emplace(v, id);
    const auto& pt = v->point().point();
    mesh.points.push_back(g.origin - g.spacing +
                          Eigen::Vector3d(CGAL::to_double(pt.x()), CGAL::to_double(pt.y()), CGAL::to_double(pt.z())));
    return id;
  };
  for (auto cit = c3t3.cells_in_complex_begin(); cit != c3t3.cells_in_complex_end(); ++cit) {
    std::array<int, 4> t{vid(cit->vertex(0)), vid(cit->vertex(1)), vid(cit->vertex(2)), vid(cit->vertex(3))};
    mesh.tets.push_back(t);
    mesh.tet_label.push_back(static_cast<int>(c3t3.subdomain_index(cit)));
  }
  for (auto fit = c3t3.facets_in_complex_begin(); fit != c3t3.facets_in_complex_end(); ++fit) {
    const auto cell = fit->first;
    const int i = fit->second;
    const auto other = cell->neighbor(i);
    const int a = c3t3.is_in_complex(cell) ? static_cast<int>(c3t3.subdomain_index(cell)) : 0;
    const int b = c3t3.is_in_complex(other) ? static_cast<int>(c3t3.subdomain_index(other)) : 0;
    // vertices of facet i of the cell, ordered so the normal points out of `cell`
    std::array<int, 3> tri{vid(cell->vertex((i + 1) & 3)), vid(cell->vertex((i + 2) & 3)), vid(cell->vertex((i + 3) & 3))};
    if (i % 2 == 0) std::swap(tri[1], tri[2]);
    mesh.triangles.push_back(tri);
    mesh.triangle_labels.push_back({a, b});
  }
  return mesh;
}

}  // namespace pneuma::meshing
