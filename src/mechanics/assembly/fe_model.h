#pragma once
// Everything the mechanics solve needs to know about the body, independent of any file format:
// reference geometry, per-element constitutive law, fibres and activation, supports and loads.
#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "mechanics/elements/tissue_element.h"
#include "mechanics/physics/curve.h"

namespace pneuma::mechanics {

struct ActivationGroup {
  std::string name;
  Curve alpha;  // alpha(t), eq. 2.8
};

// Nodes held in the components marked true: fixed (displacement zero), or moved by a
// prescribed displacement (mm) scaled by a curve.
struct FixedSupport {
  std::string name;
  std::vector<int> nodes;
  std::array<bool, 3> components{true, true, true};
  Eigen::Vector3d displacement = Eigen::Vector3d::Zero();
  Curve scale;
  bool prescribed() const { return !displacement.isZero(0); }
};

// A total force (N) shared equally by the nodes of a set, scaled by a curve.
struct NodalForce {
  std::string name;
  std::vector<int> nodes;
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  Curve scale;
};

// A pressure (MPa) on triangles (node ids; the pressure pushes against the triangle's normal,
// (x1 - x0) x (x2 - x0)), following the deformed surface, scaled by a curve.
struct SurfacePressure {
  std::string name;
  std::vector<std::array<int, 3>> triangles;
  double pressure = 0;
  Curve scale;
};

// A dead traction (MPa, per reference area) on triangles, scaled by a curve: each node of a
// triangle carries a third of traction * area.
struct SurfaceTraction {
  std::string name;
  std::vector<std::array<int, 3>> triangles;
  Eigen::Vector3d traction = Eigen::Vector3d::Zero();
  Curve scale;
};

struct FeModel {
  std::vector<Eigen::Vector3d> points;       // reference coordinates, mm
  std::vector<std::array<int, 4>> tets;      // positively oriented
  std::vector<ElementLaw> laws;
  std::vector<std::string> law_names;
  std::vector<int> law_of;                   // per element
  std::vector<Eigen::Vector3d> fibre;        // per element (unit; zero where no muscle)
  std::vector<ActivationGroup> activation_groups;
  std::vector<int> activation_group_of;      // per element, -1 for none
  std::vector<double> gamma;                 // per element activation level 0..1
  std::vector<FixedSupport> supports;
  std::vector<NodalForce> forces;
  std::vector<SurfacePressure> pressures;
  std::vector<SurfaceTraction> tractions;
};

}  // namespace pneuma::mechanics
