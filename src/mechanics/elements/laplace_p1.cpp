#include "mechanics/elements/laplace_p1.h"

#include <algorithm>
#include <set>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include "core/error.h"
#include "mechanics/elements/p1_tetrahedron.h"

namespace pneuma::mechanics {

HarmonicField solve_harmonic(const std::vector<Eigen::Vector3d>& points, const std::vector<std::array<int, 4>>& tets,
                             const std::map<int, double>& fixed) {
  HarmonicField u;
  std::set<int> node_set;
  for (const auto& t : tets) node_set.insert(t.begin(), t.end());
  u.nodes.assign(node_set.begin(), node_set.end());
  for (std::size_t i = 0; i < u.nodes.size(); ++i) u.local[u.nodes[i]] = static_cast<int>(i);
  const int n = static_cast<int>(u.nodes.size());
  u.value.assign(u.nodes.size(), 0.0);
  if (n == 0) return u;
  // unknowns: the free nodes, numbered in node order
  std::vector<int> unknown(u.nodes.size(), -1);
  int n_free = 0;
  double mean_fixed = 0;
  int n_fixed = 0;
  for (std::size_t i = 0; i < u.nodes.size(); ++i) {
    const auto it = fixed.find(u.nodes[i]);
    if (it == fixed.end()) unknown[i] = n_free++;
    else {
      u.value[i] = it->second;
      mean_fixed += it->second;
      ++n_fixed;
    }
  }
  if (n_fixed == 0) throw Error("harmonic field: no fixed value on the subset");
  mean_fixed /= n_fixed;
  if (n_free == 0) return u;
  std::vector<Eigen::Triplet<double>> k;
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n_free);
  for (const auto& t : tets) {
    const P1Tetrahedron e = p1_tetrahedron(points[static_cast<std::size_t>(t[0])], points[static_cast<std::size_t>(t[1])],
                                           points[static_cast<std::size_t>(t[2])], points[static_cast<std::size_t>(t[3])]);
    const double vol = std::abs(e.volume);
    for (int a = 0; a < 4; ++a) {
      const int ia = u.local[t[static_cast<std::size_t>(a)]];
      const int ra = unknown[static_cast<std::size_t>(ia)];
      if (ra < 0) continue;
      for (int b = 0; b < 4; ++b) {
        const int ib = u.local[t[static_cast<std::size_t>(b)]];
        const double kab = vol * e.gradient[static_cast<std::size_t>(a)].dot(e.gradient[static_cast<std::size_t>(b)]);
        const int rb = unknown[static_cast<std::size_t>(ib)];
        if (rb >= 0) k.emplace_back(ra, rb, kab);
        else rhs[ra] -= kab * u.value[static_cast<std::size_t>(ib)];
      }
    }
  }
  // a tiny diagonal shift ties pieces with no fixed node to the mean of the fixed values
  const double shift = 1e-12;
  for (int i = 0; i < n_free; ++i) {
    k.emplace_back(i, i, shift);
    rhs[i] += shift * mean_fixed;
  }
  Eigen::SparseMatrix<double> a(n_free, n_free);
  a.setFromTriplets(k.begin(), k.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(a);
  if (ldlt.info() != Eigen::Success) throw Error("harmonic field: the factorisation failed");
  const Eigen::VectorXd x = ldlt.solve(rhs);
  for (std::size_t i = 0; i < u.nodes.size(); ++i)
    if (unknown[i] >= 0) u.value[i] = x[unknown[i]];
  return u;
}

Eigen::Vector3d harmonic_gradient(const HarmonicField& u, const std::vector<Eigen::Vector3d>& points, const std::array<int, 4>& t) {
  const P1Tetrahedron e = p1_tetrahedron(points[static_cast<std::size_t>(t[0])], points[static_cast<std::size_t>(t[1])],
                                         points[static_cast<std::size_t>(t[2])], points[static_cast<std::size_t>(t[3])]);
  Eigen::Vector3d g = Eigen::Vector3d::Zero();
  for (int a = 0; a < 4; ++a) g += u.at(t[static_cast<std::size_t>(a)]) * e.gradient[static_cast<std::size_t>(a)];
  return g;
}

}  // namespace pneuma::mechanics
