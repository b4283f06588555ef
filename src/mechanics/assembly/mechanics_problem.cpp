#include "mechanics/assembly/mechanics_problem.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <mutex>

#include <Eigen/Geometry>
#include <fmt/format.h>

#include "core/error.h"
#include "core/parallel.h"

namespace pneuma::mechanics {

namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d& a) {
  Eigen::Matrix3d m;
  m << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return m;
}

// Greedy colouring: each element takes the lowest colour none of its nodes has yet.
std::vector<int> colour_elements(const std::vector<std::array<int, 4>>& tets, std::size_t nodes) {
  std::vector<std::vector<std::uint64_t>> used(nodes);
  std::vector<int> colour(tets.size());
  for (std::size_t e = 0; e < tets.size(); ++e) {
    int c = 0;
    for (;; ++c) {
      const std::size_t word = static_cast<std::size_t>(c / 64);
      const std::uint64_t bit = std::uint64_t{1} << (c % 64);
      bool free = true;
      for (int v : tets[e]) {
        const auto& u = used[static_cast<std::size_t>(v)];
        if (word < u.size() && (u[word] & bit)) free = false;
      }
      if (free) break;
    }
    colour[e] = c;
    for (int v : tets[e]) {
      auto& u = used[static_cast<std::size_t>(v)];
      if (u.size() <= static_cast<std::size_t>(c / 64)) u.resize(static_cast<std::size_t>(c / 64) + 1, 0);
      u[static_cast<std::size_t>(c / 64)] |= std::uint64_t{1} << (c % 64);
    }
  }
  return colour;
}

// K(row, col) += v on a compressed pattern that contains the entry.
inline void add_entry(SparseMatrix& K, int row, int col, double v) {
  const int* rows = K.innerIndexPtr();
  const int begin = K.outerIndexPtr()[col], end = K.outerIndexPtr()[col + 1];
  const int* at = std::lower_bound(rows + begin, rows + end, row);
  K.valuePtr()[at - rows] += v;
}

}  // namespace

MechanicsProblem::MechanicsProblem(FeModel model) : model_(std::move(model)) {
  const std::size_t n_nodes = model_.points.size(), n_el = model_.tets.size();
  if (model_.law_of.size() != n_el) throw Error("mechanics model: one law per element is needed");
  for (std::size_t i = 0; i < model_.laws.size(); ++i) {
    const std::string where = "materials." + (i < model_.law_names.size() ? model_.law_names[i] : std::to_string(i));
    const auto& law = model_.laws[i];
    if (law.kind == LawKind::NeoHookean) check(law.neo_hookean, where);
    else check(law.muscle, where);
    if (law.volumetric != Volumetric::Compressible && !(law.bulk_modulus > 0))
      throw Error(where + ": bulk modulus must be > 0 MPa (or infinite for exact incompressibility)");
    if (law.volumetric == Volumetric::Mixed && !(law.stabilisation > 0 && std::isfinite(law.stabilisation)))
      throw Error(where + ": pressure stabilisation must be a positive number");
  }
  model_.fibre.resize(n_el, Eigen::Vector3d::Zero());
  model_.gamma.resize(n_el, 0.0);
  model_.activation_group_of.resize(n_el, -1);
  ref_.resize(n_el);
  std::vector<char> has_p(n_nodes, 0);
  for (std::size_t e = 0; e < n_el; ++e) {
    const auto& q = model_.tets[e];
    for (int v : q)
      if (v < 0 || static_cast<std::size_t>(v) >= n_nodes) throw Error(fmt::format("mechanics model: element {} names node {}, which does not exist", e, v));
    const int law = model_.law_of[e];
    if (law < 0 || static_cast<std::size_t>(law) >= model_.laws.size()) throw Error(fmt::format("mechanics model: element {} has no material", e));
    ref_[e] = p1_tetrahedron(model_.points[static_cast<std::size_t>(q[0])], model_.points[static_cast<std::size_t>(q[1])],
                             model_.points[static_cast<std::size_t>(q[2])], model_.points[static_cast<std::size_t>(q[3])]);
    if (!(ref_[e].volume > 0)) throw Error(fmt::format("mechanics model: element {} is inverted or flat (volume {:.3g} mm^3)", e, ref_[e].volume));
    if (model_.laws[static_cast<std::size_t>(law)].has_pressure()) {
      for (int v : q) has_p[static_cast<std::size_t>(v)] = 1;
      mixed_volume_ += ref_[e].volume;
    }
  }
  std::vector<char> fixed(3 * n_nodes, 0);
  for (const auto& s : model_.supports)
    for (int v : s.nodes) {
      if (v < 0 || static_cast<std::size_t>(v) >= n_nodes) throw Error(fmt::format("support '{}': node {} does not exist", s.name, v));
      for (int c = 0; c < 3; ++c)
        if (s.components[static_cast<std::size_t>(c)]) fixed[3 * static_cast<std::size_t>(v) + static_cast<std::size_t>(c)] = 1;
    }
  // unknowns node by node: displacement components, then the pressure
  u_free_.assign(3 * n_nodes, -1);
  p_index_of_node_.assign(n_nodes, -1);
  std::vector<std::vector<int>> node_unknowns(n_nodes);
  for (std::size_t v = 0; v < n_nodes; ++v) {
    for (std::size_t c = 0; c < 3; ++c)
      if (!fixed[3 * v + c]) {
        u_free_[3 * v + c] = free_count_++;
        is_displacement_.push_back(1);
        node_unknowns[v].push_back(u_free_[3 * v + c]);
      }
    if (has_p[v]) {
      p_index_of_node_[v] = static_cast<int>(pressure_node_.size());
      pressure_node_.push_back(static_cast<int>(v));
      p_free_.push_back(free_count_++);
      is_displacement_.push_back(0);
      node_unknowns[v].push_back(p_free_.back());
    }
  }
  // node adjacency through elements and loaded triangles, then the pattern column by column
  std::vector<std::vector<int>> adjacent(n_nodes);
  auto link = [&](const int* nodes, int n) {
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) adjacent[static_cast<std::size_t>(nodes[i])].push_back(nodes[j]);
  };
  for (const auto& q : model_.tets) link(q.data(), 4);
  for (const auto& tr : model_.tractions)
    for (const auto& t : tr.triangles)
      for (int v : t)
        if (v < 0 || static_cast<std::size_t>(v) >= n_nodes) throw Error(fmt::format("traction '{}': node {} does not exist", tr.name, v));
  for (const auto& pr : model_.pressures)
    for (const auto& t : pr.triangles) {
      for (int v : t)
        if (v < 0 || static_cast<std::size_t>(v) >= n_nodes) throw Error(fmt::format("pressure '{}': node {} does not exist", pr.name, v));
      link(t.data(), 3);
    }
  std::vector<Eigen::Index> column_size(static_cast<std::size_t>(free_count_), 0);
  for (auto& a : adjacent) {
    std::sort(a.begin(), a.end());
    a.erase(std::unique(a.begin(), a.end()), a.end());
  }
  pattern_.resize(free_count_, free_count_);
  std::vector<int> nnz_per_col(static_cast<std::size_t>(free_count_), 0);
  for (std::size_t v = 0; v < n_nodes; ++v) {
    int rows = 0;
    for (int w : adjacent[v]) rows += static_cast<int>(node_unknowns[static_cast<std::size_t>(w)].size());
    for (int col : node_unknowns[v]) nnz_per_col[static_cast<std::size_t>(col)] = rows;
  }
  pattern_.reserve(nnz_per_col);
  for (std::size_t v = 0; v < n_nodes; ++v) {
    std::vector<int> rows;
    for (int w : adjacent[v])
      for (int r : node_unknowns[static_cast<std::size_t>(w)]) rows.push_back(r);
    std::sort(rows.begin(), rows.end());
    for (int col : node_unknowns[v])
      for (int r : rows) pattern_.insert(r, col) = 0.0;
  }
  pattern_.makeCompressed();
  // colours
  const std::vector<int> colour = colour_elements(model_.tets, n_nodes);
  const int n_colours = n_el ? *std::max_element(colour.begin(), colour.end()) + 1 : 0;
  colour_start_.assign(static_cast<std::size_t>(n_colours) + 1, 0);
  for (int c : colour) ++colour_start_[static_cast<std::size_t>(c) + 1];
  for (int c = 0; c < n_colours; ++c) colour_start_[static_cast<std::size_t>(c) + 1] += colour_start_[static_cast<std::size_t>(c)];
  coloured_.resize(n_el);
  std::vector<int> fill(colour_start_.begin(), colour_start_.end() - 1);
  for (std::size_t e = 0; e < n_el; ++e) coloured_[static_cast<std::size_t>(fill[static_cast<std::size_t>(colour[e])]++)] = static_cast<int>(e);
}

void MechanicsProblem::impose_supports(MechanicsState& s, double t) const {
  for (const auto& sup : model_.supports) {
    if (!sup.prescribed()) continue;
    const Eigen::Vector3d d = sup.scale(t) * sup.displacement;
    for (int v : sup.nodes)
      for (int c = 0; c < 3; ++c)
        if (sup.components[static_cast<std::size_t>(c)]) s.u(3 * v + c) = d(c);
  }
}

MechanicsState MechanicsProblem::initial_state() const {
  return {Eigen::VectorXd::Zero(static_cast<Eigen::Index>(3 * model_.points.size())), Eigen::VectorXd::Zero(static_cast<Eigen::Index>(pressure_node_.size()))};
}

double MechanicsProblem::activation(int e, double t) const {
  const int g = model_.activation_group_of[static_cast<std::size_t>(e)];
  if (g < 0) return 0;
  return model_.gamma[static_cast<std::size_t>(e)] * model_.activation_groups[static_cast<std::size_t>(g)].alpha(t);
}

const ElementLaw& MechanicsProblem::law_of(int e) const {
  return model_.laws[static_cast<std::size_t>(model_.law_of[static_cast<std::size_t>(e)])];
}

ElementResponse MechanicsProblem::evaluate(int e, const MechanicsState& s, double t, bool tangent) const {
  const auto& q = model_.tets[static_cast<std::size_t>(e)];
  ElementState st;
  for (int a = 0; a < 4; ++a) {
    st.u[static_cast<std::size_t>(a)] = s.u.segment<3>(3 * q[static_cast<std::size_t>(a)]);
    const int pi = p_index_of_node_[static_cast<std::size_t>(q[static_cast<std::size_t>(a)])];
    st.p(a) = pi >= 0 ? s.p(pi) : 0.0;
  }
  st.fibre = model_.fibre[static_cast<std::size_t>(e)];
  st.activation = activation(e, t);
  return evaluate_element(law_of(e), ref_[static_cast<std::size_t>(e)], st, tangent);
}

std::array<int, 16> MechanicsProblem::element_unknowns(int e) const {
  std::array<int, 16> dofs;
  const auto& q = model_.tets[static_cast<std::size_t>(e)];
  for (int a = 0; a < 4; ++a) {
    for (int c = 0; c < 3; ++c) dofs[static_cast<std::size_t>(3 * a + c)] = u_free_[3 * static_cast<std::size_t>(q[static_cast<std::size_t>(a)]) + static_cast<std::size_t>(c)];
    const int pi = p_index_of_node_[static_cast<std::size_t>(q[static_cast<std::size_t>(a)])];
    dofs[static_cast<std::size_t>(12 + a)] = pi >= 0 ? p_free_[static_cast<std::size_t>(pi)] : -1;
  }
  return dofs;
}

AssemblyReport MechanicsProblem::assemble(const MechanicsState& s, double t, Eigen::VectorXd& R, SparseMatrix* K) const {
  R.setZero(free_count_);
  if (K) {
    if (K->nonZeros() != pattern_.nonZeros() || K->rows() != free_count_) *K = pattern_;
    std::fill(K->valuePtr(), K->valuePtr() + K->nonZeros(), 0.0);
  }
  std::atomic<int> bad{-1};
  for (std::size_t c = 0; c + 1 < colour_start_.size(); ++c) {
    const int begin = colour_start_[c], count = colour_start_[c + 1] - begin;
    parallel_for(count, [&](int i) {
      const int e = coloured_[static_cast<std::size_t>(begin + i)];
      const ElementLaw& law = law_of(e);
      const ElementResponse r = evaluate(e, s, t, K != nullptr);
      if (!std::isfinite(r.energy) || !r.force_u.allFinite()) {
        int expected = -1;
        bad.compare_exchange_strong(expected, e);
        return;
      }
      const auto dofs = element_unknowns(e);
      const int n = law.has_pressure() ? 16 : 12;
      for (int a = 0; a < n; ++a) {
        const int row = dofs[static_cast<std::size_t>(a)];
        if (row < 0) continue;
        R(row) += a < 12 ? r.force_u(a) : r.force_p(a - 12);
      }
      if (!K) return;
      for (int b = 0; b < n; ++b) {
        const int col = dofs[static_cast<std::size_t>(b)];
        if (col < 0) continue;
        for (int a = 0; a < n; ++a) {
          const int row = dofs[static_cast<std::size_t>(a)];
          if (row < 0) continue;
          double v;
          if (a < 12 && b < 12) v = r.k_uu(a, b);
          else if (a < 12) v = r.k_up(a, b - 12);
          else if (b < 12) v = r.k_up(b, a - 12);
          else v = r.k_pp(a - 12, b - 12);
          add_entry(*K, row, col, v);
        }
      }
    });
  }
  AssemblyReport rep;
  if (bad.load() >= 0) {
    rep.valid = false;
    rep.first_bad_element = bad.load();
    return rep;
  }
  // external loads: R = f_int - f_ext
  for (const auto& f : model_.forces) {
    const Eigen::Vector3d per_node = f.total * f.scale(t) / static_cast<double>(std::max<std::size_t>(1, f.nodes.size()));
    for (int v : f.nodes)
      for (int c = 0; c < 3; ++c)
        if (const int row = u_free_[3 * static_cast<std::size_t>(v) + static_cast<std::size_t>(c)]; row >= 0) R(row) -= per_node(c);
  }
  for (const auto& tr : model_.tractions) {
    const Eigen::Vector3d traction = tr.traction * tr.scale(t);
    for (const auto& tri : tr.triangles) {
      const Eigen::Vector3d& X0 = model_.points[static_cast<std::size_t>(tri[0])];
      const double area = 0.5 * (model_.points[static_cast<std::size_t>(tri[1])] - X0).cross(model_.points[static_cast<std::size_t>(tri[2])] - X0).norm();
      for (int v : tri)
        for (int c = 0; c < 3; ++c)
          if (const int row = u_free_[3 * static_cast<std::size_t>(v) + static_cast<std::size_t>(c)]; row >= 0) R(row) -= traction(c) * area / 3;
    }
  }
  for (const auto& pr : model_.pressures) {
    const double p = pr.pressure * pr.scale(t);
    if (p == 0) continue;
    for (const auto& tri : pr.triangles) {
      std::array<Eigen::Vector3d, 3> x;
      for (int a = 0; a < 3; ++a)
        x[static_cast<std::size_t>(a)] = model_.points[static_cast<std::size_t>(tri[static_cast<std::size_t>(a)])] + s.u.segment<3>(3 * tri[static_cast<std::size_t>(a)]);
      const Eigen::Vector3d n2 = (x[1] - x[0]).cross(x[2] - x[0]);  // twice the area times the normal
      const std::array<Eigen::Matrix3d, 3> dn = {skew(x[2] - x[1]), skew(x[0] - x[2]), skew(x[1] - x[0])};
      for (int a = 0; a < 3; ++a)
        for (int i = 0; i < 3; ++i) {
          const int row = u_free_[3 * static_cast<std::size_t>(tri[static_cast<std::size_t>(a)]) + static_cast<std::size_t>(i)];
          if (row < 0) continue;
          R(row) += p / 6 * n2(i);  // f_ext = -p n2 / 6 at each node
          if (!K) continue;
          for (int b = 0; b < 3; ++b)
            for (int j = 0; j < 3; ++j) {
              const int col = u_free_[3 * static_cast<std::size_t>(tri[static_cast<std::size_t>(b)]) + static_cast<std::size_t>(j)];
              if (col >= 0) add_entry(*K, row, col, p / 6 * dn[static_cast<std::size_t>(b)](i, j));
            }
        }
    }
  }
  double ru = 0, rp = 0;
  for (int i = 0; i < free_count_; ++i) (is_displacement_[static_cast<std::size_t>(i)] ? ru : rp) += R(i) * R(i);
  rep.residual_u_norm = std::sqrt(ru);
  rep.residual_p_norm = std::sqrt(rp);
  if (!std::isfinite(ru + rp)) rep.valid = false;
  return rep;
}

void MechanicsProblem::apply(MechanicsState& s, const Eigen::VectorXd& dx, double step) const {
  for (std::size_t k = 0; k < u_free_.size(); ++k)
    if (u_free_[k] >= 0) s.u(static_cast<Eigen::Index>(k)) += step * dx(u_free_[k]);
  for (std::size_t k = 0; k < p_free_.size(); ++k) s.p(static_cast<Eigen::Index>(k)) += step * dx(p_free_[k]);
}

ElementFields MechanicsProblem::element_fields(const MechanicsState& s, double t) const {
  const std::size_t n = model_.tets.size();
  ElementFields out{std::vector<double>(n), std::vector<double>(n), std::vector<double>(n), std::vector<Eigen::Matrix3d>(n)};
  parallel_for(static_cast<int>(n), [&](int e) {
    const ElementResponse r = evaluate(e, s, t, false);
    const auto k = static_cast<std::size_t>(e);
    out.J[k] = r.J;
    out.fibre_stretch[k] = r.fibre_stretch;
    out.active_stress[k] = r.active_stress;
    out.cauchy[k] = r.cauchy;
  });
  return out;
}

Eigen::Vector3d MechanicsProblem::support_reaction(const MechanicsState& s, double t, const std::string& name) const {
  const auto it = std::find_if(model_.supports.begin(), model_.supports.end(), [&](const FixedSupport& f) { return f.name == name; });
  if (it == model_.supports.end()) throw Error("no support named '" + name + "'");
  std::vector<char> in_set(model_.points.size(), 0);
  for (int v : it->nodes) in_set[static_cast<std::size_t>(v)] = 1;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (std::size_t e = 0; e < model_.tets.size(); ++e) {
    const auto& q = model_.tets[e];
    if (!in_set[static_cast<std::size_t>(q[0])] && !in_set[static_cast<std::size_t>(q[1])] && !in_set[static_cast<std::size_t>(q[2])] &&
        !in_set[static_cast<std::size_t>(q[3])])
      continue;
    const ElementResponse r = evaluate(static_cast<int>(e), s, t, false);
    for (int a = 0; a < 4; ++a)
      if (in_set[static_cast<std::size_t>(q[static_cast<std::size_t>(a)])]) sum += r.force_u.segment<3>(3 * a);
  }
  return sum;
}

}  // namespace pneuma::mechanics
