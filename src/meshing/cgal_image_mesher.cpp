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

#include <cstring>
#include <unordered_map>

#include "core/error.h"
#include "meshing/tet_mesh.h"

namespace pneuma::meshing {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Domain = CGAL::Labeled_mesh_domain_3<K>;
using Tr = CGAL::Mesh_triangulation_3<Domain, CGAL::Default, CGAL::Sequential_tag>::type;
using C3t3 = CGAL::Mesh_complex_3_in_triangulation_3<Tr>;
using Criteria = CGAL::Mesh_criteria_3<Tr>;

// Size by subdomain (cells) and by the finer of the two sides (facets).
struct LabelSizing {
  const Domain* domain;
  std::map<int, double> size;
  double fallback;
  double of(int label) const {
    const auto it = size.find(label);
    return it == size.end() ? fallback : it->second;
  }
  K::FT operator()(const K::Point_3&, const int dim, const Domain::Index& index) const {
    if (dim == 3) return of(static_cast<int>(domain->subdomain_index(index)));
    if (dim == 2) {
      const auto patch = domain->surface_patch_index(index);
      return std::min(of(static_cast<int>(patch.first)), of(static_cast<int>(patch.second)));
    }
    return fallback;
  }
};

}  // namespace

TetMesh mesh_labelled_image(const LabelVolume& labels, const MeshCriteria& c) {
  const Grid& g = labels.grid;
  // The label buffer goes into a CGAL image in memory (both store x fastest); the image has
  // no origin of its own: mesh in image-local coordinates, shift to LPS in double afterwards.
  _image* raw = _createImage(static_cast<std::size_t>(g.size[0]), static_cast<std::size_t>(g.size[1]),
                             static_cast<std::size_t>(g.size[2]), 1, g.spacing.x(), g.spacing.y(), g.spacing.z(), 1, WK_FIXED,
                             SGN_UNSIGNED);
  if (!raw) throw Error("meshing: cannot allocate the image");
  std::memcpy(raw->data, labels.data.data(), labels.data.size());
  CGAL::Image_3 image(raw);

  CGAL::get_default_random() = CGAL::Random(c.seed);
  CGAL::Random rng(c.seed);
  const Domain domain = Domain::create_labeled_image_mesh_domain(image, CGAL::parameters::p_rng = &rng,
                                                                 CGAL::parameters::relative_error_bound = 1e-6);
  std::map<int, double> cells, facets;
  for (const auto& [label, size] : c.cell_size_per_label) cells[label] = size * c.size_scale;
  LabelSizing cell_sizing{&domain, cells, c.cell_size * c.size_scale};
  LabelSizing facet_sizing{&domain, cells, c.facet_size * c.size_scale};
  for (auto& [label, size] : facet_sizing.size) size = std::min(size, c.facet_size * c.size_scale);
  namespace p = CGAL::parameters;
  const Criteria criteria(p::facet_angle = c.facet_angle, p::facet_size = facet_sizing,
                          p::facet_distance = c.facet_distance * c.size_scale,
                          p::cell_radius_edge_ratio = c.cell_radius_edge_ratio, p::cell_size = cell_sizing);
  const C3t3 c3t3 = CGAL::make_mesh_3<C3t3>(domain, criteria, c.perturb ? p::perturb() : p::no_perturb(),
                                            c.exude ? p::exude() : p::no_exude(), p::no_odt(), p::no_lloyd());

  TetMesh mesh;
  std::unordered_map<Tr::Vertex_handle, int> index;  // in order of first use: deterministic
  auto vid = [&](Tr::Vertex_handle v) {
    const auto it = index.find(v);
    if (it != index.end()) return it->second;
    const int id = static_cast<int>(mesh.points.size());
    index.emplace(v, id);
    const auto& pt = v->point().point();
    mesh.points.push_back(g.origin + Eigen::Vector3d(CGAL::to_double(pt.x()), CGAL::to_double(pt.y()), CGAL::to_double(pt.z())));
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
