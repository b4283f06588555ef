// CGAL meshing of a labelled image: a sphere (label 2) inside a shell (label 1).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <cstdlib>
#include <iostream>
#include <set>

#include <Eigen/Geometry>

#include "core/error.h"
#include "io/vtk_mesh_io.h"
#include "meshing/tet_mesh.h"
#include "sphere_in_shell.h"
#include "test_support.h"

using namespace pneuma;
using namespace pneuma::meshing;
using pneuma::test::sphere_in_shell;

namespace {

constexpr double kPi = 3.14159265358979323846;

double tet_volume(const TetMesh& m, const std::array<int, 4>& t) {
  const Eigen::Vector3d a = m.points[static_cast<std::size_t>(t[0])], b = m.points[static_cast<std::size_t>(t[1])],
                        c = m.points[static_cast<std::size_t>(t[2])], d = m.points[static_cast<std::size_t>(t[3])];
  return (b - a).cross(c - a).dot(d - a) / 6;
}


}  // namespace

TEST(Mesher, SphereInShellVolumesConformingInterface) {
  const double r_in = 20, r_out = 30;
  const Eigen::Vector3d origin(-100.25, 40.5, 7.0);  // an arbitrary LPS origin
  const LabelVolume l = sphere_in_shell(1.0, r_in, r_out, origin);
  MeshCriteria c;
  c.facet_size = 2.5;
  c.facet_distance = 0.3;
  c.cell_size = 3;
  const TetMesh m = mesh_labelled_image(l, c);
  ASSERT_GT(m.tets.size(), 1000u);
  std::map<int, double> vol;
  for (std::size_t t = 0; t < m.tets.size(); ++t) {
    const double v = tet_volume(m, m.tets[t]);
    ASSERT_GT(v, 0) << "inverted or flat tetrahedron " << t;
    vol[m.tet_label[t]] += v;
  }
  const double v_in = 4.0 / 3 * kPi * r_in * r_in * r_in;
  const double v_shell = 4.0 / 3 * kPi * r_out * r_out * r_out - v_in;
  EXPECT_NEAR(vol[2], v_in, 0.02 * v_in);
  EXPECT_NEAR(vol[1], v_shell, 0.02 * v_shell);
  // Points are in LPS millimetres: the centre lies where the image says.
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const auto& p : m.points) centroid += p;
  centroid /= static_cast<double>(m.points.size());
  const Eigen::Vector3d centre = origin + Eigen::Vector3d::Constant(0.5 * (l.grid.size[0] - 1));
  EXPECT_LT((centroid - centre).norm(), 1.0);
  // Conforming: the interface triangles (1|2) are faces of tetrahedra on both sides.
  std::set<std::array<int, 3>> faces_1, faces_2;
  for (std::size_t t = 0; t < m.tets.size(); ++t) {
    const auto& q = m.tets[t];
    for (int f = 0; f < 4; ++f) {
      std::array<int, 3> tri{q[static_cast<std::size_t>((f + 1) % 4)], q[static_cast<std::size_t>((f + 2) % 4)],
                             q[static_cast<std::size_t>((f + 3) % 4)]};
      std::sort(tri.begin(), tri.end());
      (m.tet_label[t] == 1 ? faces_1 : faces_2).insert(tri);
    }
  }
  int interface = 0;
  for (std::size_t f = 0; f < m.triangles.size(); ++f) {
    const auto lab = m.triangle_labels[f];
    if (std::min(lab[0], lab[1]) != 1 || std::max(lab[0], lab[1]) != 2) continue;
    ++interface;
    auto tri = m.triangles[f];
    std::sort(tri.begin(), tri.end());
    EXPECT_TRUE(faces_1.count(tri) && faces_2.count(tri)) << "interface triangle not shared";
  }
  EXPECT_GT(interface, 100);
}

TEST(Mesher, SameImageSameMesh) {
  const LabelVolume l = sphere_in_shell(1.5, 12, 18, Eigen::Vector3d::Zero());
  MeshCriteria c;
  c.cell_size = 4;
  const TetMesh a = mesh_labelled_image(l, c), b = mesh_labelled_image(l, c);
  ASSERT_EQ(a.points.size(), b.points.size());
  ASSERT_EQ(a.tets, b.tets);
  for (std::size_t i = 0; i < a.points.size(); ++i) ASSERT_EQ(a.points[i], b.points[i]);
}

TEST(MeshQuality, RegularTetrahedronAndSphereMesh) {
  const double hi_expected = std::acos(1.0 / 3) * 180 / kPi;  // 70.53 deg, every dihedral of a regular tet
  double hi = 0;
  const double lo = dihedral_min_deg({1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}, &hi);
  EXPECT_NEAR(lo, hi_expected, 1e-9);
  EXPECT_NEAR(hi, hi_expected, 1e-9);
  const LabelVolume l = sphere_in_shell(1.5, 12, 18, Eigen::Vector3d::Zero());
  MeshCriteria c;
  c.cell_size = 4;
  const TetMesh m = mesh_labelled_image(l, c);
  const MeshQuality q = mesh_quality(m);
  EXPECT_EQ(q.inverted, 0u);
  EXPECT_EQ(q.unused_nodes, 0u);
  EXPECT_EQ(q.duplicate_nodes, 0u);
  EXPECT_EQ(q.components_per_label.at(1), 1);
  EXPECT_EQ(q.components_per_label.at(2), 1);
  EXPECT_GT(q.min_dihedral_deg, 0.0);
  EXPECT_LE(q.mean_radius_edge, 3.0);
  std::cout << "sphere in shell: " << q.cells << " tets, smallest dihedral " << q.min_dihedral_deg << " deg, largest radius-edge "
            << q.max_radius_edge << "\n";
}

// Exudation removes the slivers refinement leaves (it is off by default: within one process a
// second exuded mesh of the same image differs, see tet_mesh.h).
TEST(MeshQuality, ExudationRemovesSlivers) {
  const LabelVolume l = sphere_in_shell(1.5, 12, 18, Eigen::Vector3d::Zero());
  MeshCriteria c;
  c.cell_size = 4;
  c.exude = true;
  const MeshQuality q = mesh_quality(mesh_labelled_image(l, c));
  EXPECT_GE(q.min_dihedral_deg, 5.0);
  EXPECT_EQ(q.inverted, 0u);
}

TEST(MeshFiles, VtuRoundTripKeepsPointsCellsAndLabels) {
  const LabelVolume l = sphere_in_shell(1.5, 12, 18, Eigen::Vector3d(-10, 5, 300));
  MeshCriteria c;
  c.cell_size = 4;
  const TetMesh m = mesh_labelled_image(l, c);
  test::TempDir dir;
  io::write_mesh_vtu(m, dir / "mesh.vtu");
  io::write_surfaces_vtp(m, dir / "surfaces.vtp");
  const TetMesh back = io::read_mesh_vtu(dir / "mesh.vtu");
  EXPECT_EQ(back.tets, m.tets);
  EXPECT_EQ(back.tet_label, m.tet_label);
  ASSERT_EQ(back.points.size(), m.points.size());
  for (std::size_t i = 0; i < m.points.size(); ++i) EXPECT_EQ(back.points[i], m.points[i]) << "points are written as doubles";
  EXPECT_GT(std::filesystem::file_size(dir / "surfaces.vtp"), 100u);
  test::write_text(dir / "bad.vtu", "<VTKFile>");
  EXPECT_THROW(io::read_mesh_vtu(dir / "bad.vtu"), InputError);
}
