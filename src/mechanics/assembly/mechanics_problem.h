#pragma once
// The discrete nonlinear problem of an FeModel: degrees of freedom (displacement at every
// node, pressure at the nodes of mixed elements), supports removed from the unknowns, a fixed
// sparsity pattern, and parallel assembly of the residual and the tangent.
//
// Parallel and deterministic: elements are coloured so that no two of one colour share a
// node; colours are assembled one after the other, the elements of a colour on all cores. Each
// matrix entry and residual entry is therefore summed in the same order on every run.
#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "mechanics/assembly/fe_model.h"
#include "mechanics/elements/p1_tetrahedron.h"

namespace pneuma::mechanics {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

struct MechanicsState {
  Eigen::VectorXd u;  // 3 per node, mm
  Eigen::VectorXd p;  // per pressure node, MPa
};

// What one assembly found besides the numbers.
struct AssemblyReport {
  bool valid = true;             // false: an element inverted or produced a non-finite value
  int first_bad_element = -1;
  double residual_u_norm = 0;    // N
  double residual_p_norm = 0;    // mm^3 (constraint residual)
};

struct ElementFields {
  std::vector<double> J, fibre_stretch, active_stress;
  std::vector<Eigen::Matrix3d> cauchy;
};

class MechanicsProblem {
 public:
  // Throws pneuma::Error if an element has non-positive volume or a parameter is invalid.
  explicit MechanicsProblem(FeModel model);

  const FeModel& model() const { return model_; }
  int unknowns() const { return free_count_; }
  int pressure_nodes() const { return static_cast<int>(pressure_node_.size()); }
  int colours() const { return static_cast<int>(colour_start_.size()) - 1; }
  bool symmetric() const { return model_.pressures.empty(); }  // follower pressure makes K non-symmetric
  bool has_pressure() const { return !pressure_node_.empty(); }
  const std::vector<int>& pressure_node_ids() const { return pressure_node_; }
  double mixed_volume() const { return mixed_volume_; }  // reference volume of the mixed (u, p) elements, mm^3

  MechanicsState initial_state() const;

  // Residual (free unknowns) at time t; with K != nullptr also the tangent on the fixed pattern.
  AssemblyReport assemble(const MechanicsState& s, double t, Eigen::VectorXd& residual, SparseMatrix* K) const;

  // writes the supports' prescribed displacements at time t into s (fixed components only)
  void impose_supports(MechanicsState& s, double t) const;

  // s += step * dx over the free unknowns
  void apply(MechanicsState& s, const Eigen::VectorXd& dx, double step) const;

  // the unknowns' part in displacement (true) or pressure (false)
  const std::vector<char>& is_displacement() const { return is_displacement_; }

  ElementFields element_fields(const MechanicsState& s, double t) const;

  // the reaction force (N) the supports of `support` carry at s (the internal force summed over its nodes)
  Eigen::Vector3d support_reaction(const MechanicsState& s, double t, const std::string& support) const;

 private:
  double activation(int element, double t) const;
  const ElementLaw& law_of(int element) const;
  ElementResponse evaluate(int element, const MechanicsState& s, double t, bool tangent) const;
  std::array<int, 16> element_unknowns(int e) const;

  FeModel model_;
  std::vector<P1Tetrahedron> ref_;
  std::vector<int> u_free_;          // 3 per node: unknown index or -1 (supported)
  std::vector<int> p_index_of_node_; // per node: index into state.p or -1
  std::vector<int> pressure_node_;   // per pressure index: node id
  std::vector<int> p_free_;          // per pressure index: unknown index
  std::vector<char> is_displacement_;
  int free_count_ = 0;
  double mixed_volume_ = 0;
  SparseMatrix pattern_;
  std::vector<int> colour_start_;    // elements of colour c: coloured_[colour_start_[c] .. colour_start_[c + 1])
  std::vector<int> coloured_;
};

}  // namespace pneuma::mechanics
