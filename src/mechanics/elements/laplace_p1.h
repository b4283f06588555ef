#pragma once
// Harmonic fields on a set of tetrahedra: -div grad u = 0 with u fixed on some nodes (Dirichlet)
// and zero flux elsewhere, in linear (P1) elements, solved with a sparse Cholesky factorisation.
// The anatomy rules use them for robust local directions on muscle sheets (fibres).
#include <array>
#include <map>
#include <vector>

#include <Eigen/Core>

namespace pneuma::mechanics {

struct HarmonicField {
  std::vector<int> nodes;            // the mesh nodes of the subset, increasing
  std::vector<double> value;         // u at those nodes
  std::map<int, int> local;          // mesh node -> index in `nodes`
  double at(int node) const { return value[static_cast<std::size_t>(local.at(node))]; }
};

// `tets`: the subset's elements (mesh node ids); `fixed`: node -> value, at least one node of
// each connected piece (a piece without one is given the mean of the fixed values).
HarmonicField solve_harmonic(const std::vector<Eigen::Vector3d>& points, const std::vector<std::array<int, 4>>& tets,
                             const std::map<int, double>& fixed);

// The gradient of the P1 field over one element of the subset.
Eigen::Vector3d harmonic_gradient(const HarmonicField& u, const std::vector<Eigen::Vector3d>& points, const std::array<int, 4>& tet);

}  // namespace pneuma::mechanics
