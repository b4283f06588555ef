#include "anatomy/fibres/element_field_smoothing.h"

#include <unordered_map>

namespace pneuma::fibres {

void smooth_element_vectors(const std::vector<std::array<int, 4>>& tets, std::vector<Eigen::Vector3d>& field, int rounds) {
  std::unordered_map<int, int> slot;  // node -> dense index, in first-seen order
  for (const auto& q : tets)
    for (int v : q) slot.emplace(v, static_cast<int>(slot.size()));
  std::vector<Eigen::Vector3d> at_node(slot.size());
  for (int r = 0; r < rounds; ++r) {
    for (auto& s : at_node) s.setZero();  // Eigen does not zero by default
    for (std::size_t i = 0; i < tets.size(); ++i)
      for (int v : tets[i]) at_node[static_cast<std::size_t>(slot.at(v))] += field[i];
    for (std::size_t i = 0; i < tets.size(); ++i) {
      Eigen::Vector3d s = Eigen::Vector3d::Zero();
      for (int v : tets[i]) s += at_node[static_cast<std::size_t>(slot.at(v))].normalized();
      if (s.norm() > 1e-12) field[i] = s.normalized();
    }
  }
}

}  // namespace pneuma::fibres
