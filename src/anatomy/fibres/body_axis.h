#pragma once
// The craniocaudal axis through the vertebral centre (the centroid of the vertebrae's nodes in
// the axial plane; the midpoint of the mesh if there are none), and the angle of a point about
// it, measured on each side from dorsal (0 deg) through lateral (90) to ventral (180).
#include <Eigen/Core>

#include "meshing/tet_mesh.h"

namespace pneuma::fibres {

struct BodyAxis {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  // x, y (LPS mm)
  bool from_vertebrae = false;
  // side: +1 left, -1 right (the point's own side when 0)
  double angle_deg(const Eigen::Vector3d& p, int side = 0) const;
  // unit horizontal tangent at p pointing the way the angle grows (dorsal -> ventral)
  Eigen::Vector3d ventral_tangent(const Eigen::Vector3d& p, int side = 0) const;
  Eigen::Vector3d outward(const Eigen::Vector3d& p) const;  // unit horizontal, away from the axis
};

BodyAxis body_axis(const meshing::TetMesh& mesh);

}  // namespace pneuma::fibres
