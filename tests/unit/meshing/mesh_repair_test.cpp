// The deterministic mesh repairs after CGAL: flips, sliver removal, volume correction, and the
// thorax's thin tissues restored from merged meshing domains.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include <Eigen/Geometry>

#include "anatomy/label_schema.h"
#include "meshing/mesh_topology.h"
#include "meshing/sliver_flips.h"
#include "meshing/sliver_removal.h"
#include "meshing/tet_mesh.h"
#include "meshing/tissue_domains.h"
#include "meshing/volume_correction.h"
#include "sphere_in_shell.h"

using namespace pneuma;
using namespace pneuma::meshing;
using pneuma::test::sphere_in_shell;

namespace {

TetMesh sphere_mesh() {
  MeshCriteria c;
  c.cell_size = 4;
  return mesh_labelled_image(sphere_in_shell(1.5, 12, 18), c);
}

std::map<int, double> volumes(const TetMesh& m) {
  std::map<int, double> v;
  for (std::size_t t = 0; t < m.tets.size(); ++t) v[m.tet_label[t]] += tet_volume(m, static_cast<int>(t));
  return v;
}

// Every interface triangle is a face of a tetrahedron on each of its two sides.
void expect_conforming(const TetMesh& m) {
  std::map<std::array<int, 3>, std::set<int>> sides;
  for (std::size_t t = 0; t < m.tets.size(); ++t)
    for (int f = 0; f < 4; ++f) {
      auto k = outward_face(m.tets[t], f);
      std::sort(k.begin(), k.end());
      sides[k].insert(m.tet_label[t]);
    }
  for (std::size_t i = 0; i < m.triangles.size(); ++i) {
    auto k = m.triangles[i];
    std::sort(k.begin(), k.end());
    const auto& s = sides[k];
    ASSERT_TRUE(s.count(m.triangle_labels[i][0])) << "triangle " << i;
    if (m.triangle_labels[i][1] != 0) {
      ASSERT_TRUE(s.count(m.triangle_labels[i][1])) << "triangle " << i;
    }
  }
}

}  // namespace

TEST(MeshTopology, OutwardFacesAndNeighbours) {
  TetMesh m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
  m.tets = {{0, 1, 2, 3}, {1, 2, 3, 4}};
  m.tet_label = {1, 2};
  ASSERT_GT(tet_volume(m, 0), 0);
  if (tet_volume(m, 1) < 0) std::swap(m.tets[1][0], m.tets[1][1]);
  for (int t = 0; t < 2; ++t) {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (int v : m.tets[static_cast<std::size_t>(t)]) centre += m.points[static_cast<std::size_t>(v)] / 4;
    for (int f = 0; f < 4; ++f) {
      const auto tri = outward_face(m.tets[static_cast<std::size_t>(t)], f);
      const Eigen::Vector3d& a = m.points[static_cast<std::size_t>(tri[0])];
      const Eigen::Vector3d n = (m.points[static_cast<std::size_t>(tri[1])] - a).cross(m.points[static_cast<std::size_t>(tri[2])] - a);
      EXPECT_GT(n.dot(a - centre), 0) << "face " << f << " of tet " << t << " points inwards";
    }
  }
  const auto nb = face_neighbours(m);
  EXPECT_EQ(nb[0][0], 1);  // face (1,2,3) is shared
  EXPECT_EQ(std::count(nb[0].begin(), nb[0].end(), -1), 3);
  rebuild_interface_triangles(m, nb);
  EXPECT_EQ(m.triangles.size(), 7u);  // 6 on the boundary, 1 interface once
  int interfaces = 0;
  for (const auto& l : m.triangle_labels) interfaces += l[1] != 0;
  EXPECT_EQ(interfaces, 1);
}

TEST(SliverFlips, TwoThreeFlipReplacesASliverAndKeepsTheVolume) {
  // a flat tetrahedron under a tall one: the edge d-e pierces their shared face
  TetMesh m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.3, 0.3, -0.02}, {0.3, 0.3, 1}};
  m.tets = {{0, 1, 2, 3}, {0, 1, 2, 4}};
  m.tet_label = {5, 5};
  for (int t = 0; t < 2; ++t)
    if (tet_volume(m, t) < 0) std::swap(m.tets[static_cast<std::size_t>(t)][0], m.tets[static_cast<std::size_t>(t)][1]);
  const double before = volumes(m)[5];
  const FlipCounts c = flip_slivers(m, 12);
  EXPECT_EQ(c.flips23, 1u);
  ASSERT_EQ(m.tets.size(), 3u);
  for (int t = 0; t < 3; ++t) EXPECT_GT(tet_volume(m, t), 0);
  EXPECT_NEAR(volumes(m)[5], before, 1e-12);
  // a face between two tissues is never flipped
  m.tets = {{0, 1, 2, 3}, {0, 1, 2, 4}};
  m.tet_label = {5, 6};
  for (int t = 0; t < 2; ++t)
    if (tet_volume(m, t) < 0) std::swap(m.tets[static_cast<std::size_t>(t)][0], m.tets[static_cast<std::size_t>(t)][1]);
  EXPECT_EQ(flip_slivers(m, 12).flips23, 0u);
}

TEST(SliverRemoval, LiftsTheSmallestAngleKeepsVolumesAndRepeatsExactly) {
  TetMesh a = sphere_mesh();
  const auto v0 = volumes(a);
  TetMesh b = a;
  SliverOptions o;
  o.surface_move_mm = 0.3;
  const SliverReport r = remove_slivers(a, o);
  std::cout << "sphere in shell: smallest dihedral " << r.min_dihedral_before << " -> " << r.min_dihedral_after << " deg, " << r.flips
            << " flips, " << r.moved_vertices << " vertices moved\n";
  EXPECT_LT(r.min_dihedral_before, 5.0);  // CGAL refinement alone leaves slivers
  EXPECT_GE(r.min_dihedral_after, 5.0);
  const MeshQuality q = mesh_quality(a);
  EXPECT_NEAR(q.min_dihedral_deg, r.min_dihedral_after, 1e-9);
  EXPECT_EQ(q.inverted, 0u);
  EXPECT_EQ(q.unused_nodes, 0u);
  EXPECT_LE(r.max_surface_move_mm, 0.3 + 1e-12);
  for (const auto& [label, v] : v0) EXPECT_NEAR(volumes(a)[label], v, 0.005 * v) << "label " << label;
  rebuild_interface_triangles(a, face_neighbours(a));
  expect_conforming(a);
  remove_slivers(b, o);
  ASSERT_EQ(a.tets, b.tets);
  ASSERT_EQ(a.points.size(), b.points.size());
  for (std::size_t i = 0; i < a.points.size(); ++i) ASSERT_EQ(a.points[i], b.points[i]);
}

TEST(VolumeCorrection, RestoresATargetVolumeWithinBoundedMoves) {
  TetMesh m = sphere_mesh();
  remove_slivers(m, SliverOptions{});
  const auto v0 = volumes(m);
  // ask the inner ball for 3 % more volume and the shell for its own
  const std::map<int, double> target{{2, 1.03 * v0.at(2)}, {1, v0.at(1)}};
  VolumeCorrectionOptions o;
  o.max_offset_mm = 0.75;
  const VolumeCorrectionReport r = correct_volumes(m, target, o);
  EXPECT_NEAR(r.ratio_before.at(2), 1 / 1.03, 1e-9);
  EXPECT_NEAR(volumes(m)[2], target.at(2), 0.003 * target.at(2));
  EXPECT_NEAR(volumes(m)[1], target.at(1), 0.003 * target.at(1));
  EXPECT_LE(r.max_move_mm, 0.75 + 1e-12);
  const MeshQuality q = mesh_quality(m);
  EXPECT_EQ(q.inverted, 0u);
  EXPECT_GE(q.min_dihedral_deg, 5.0);
  // a 3 % radius-like growth of a 12 mm ball is about 0.12 mm: the moves are that small
  EXPECT_LT(r.max_move_mm, 0.5);
}

TEST(TissueDomains, PleuraIsTheLungsOuterLayerAndSheetsSplitIntoLayers) {
  namespace s = schema;
  // a right lung with its one-voxel pleural shell, in soft tissue; beside it a two-layer slab
  Grid g;
  g.size = {56, 40, 40};
  g.spacing = Eigen::Vector3d::Constant(1.0);
  LabelVolume l(g, s::kSoftTissue);
  const Eigen::Vector3d c(18, 20, 20);
  const auto ext = s::external_intercostal(-1, 5), intl = s::internal_intercostal(-1, 5);
  for (int k = 0; k < 40; ++k)
    for (int j = 0; j < 40; ++j)
      for (int i = 0; i < 56; ++i) {
        const double r = (g.point(i, j, k) - c).norm();
        if (r <= 11) l.at(i, j, k) = s::kLungRight;
        else if (r <= 12) l.at(i, j, k) = s::kPleuraRight;
        if (j > 6 && j < 33 && k > 6 && k < 33) {
          if (i >= 38 && i < 42) l.at(i, j, k) = ext;
          if (i >= 42 && i < 46) l.at(i, j, k) = intl;
        }
      }
  const MeshingDomains d = thorax_meshing_domains(l);
  ASSERT_EQ(d.pleura_of_lung.at(s::kLungRight), s::kPleuraRight);
  ASSERT_EQ(d.sheets.size(), 1u);
  EXPECT_EQ(d.domain_of(intl), ext);
  EXPECT_EQ(d.domain_of(s::kPleuraRight), s::kLungRight);
  for (auto v : d.image.data) ASSERT_NE(v, s::kPleuraRight);
  MeshCriteria c2;
  c2.cell_size = 3;
  c2.facet_size = 3;
  c2.facet_distance = 0.5;
  c2.graded_per_label[s::kLungRight] = {1.5, 0.5};
  TetMesh m = mesh_labelled_image(d.image, c2);
  remove_slivers(m, SliverOptions{});
  const AssignmentReport r = assign_tissue_labels(m, l, d);
  EXPECT_TRUE(r.layers_lost.empty());
  const MeshQuality q = mesh_quality(m);
  EXPECT_EQ(q.components_per_label.at(s::kPleuraRight), 1);
  EXPECT_EQ(q.components_per_label.at(ext), 1);
  EXPECT_EQ(q.components_per_label.at(intl), 1);
  EXPECT_GT(q.cells_per_label.at(s::kLungRight), 0u);
  // the pleura covers the lung: no lung tetrahedron touches anything but lung or pleura
  for (std::size_t i = 0; i < m.triangles.size(); ++i) {
    const auto [a, b] = m.triangle_labels[i];
    if (a == s::kLungRight || b == s::kLungRight) {
      EXPECT_TRUE(a == s::kPleuraRight || b == s::kPleuraRight) << a << "|" << b;
    }
  }
  // each layer takes about its voxel volume (4 mm each of an 8 mm slab)
  const double slab = 26.0 * 26 * 4;
  EXPECT_NEAR(q.volume_per_label.at(ext), slab, 0.15 * slab);
  EXPECT_NEAR(q.volume_per_label.at(intl), slab, 0.15 * slab);
  expect_conforming(m);
}
