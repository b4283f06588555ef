#pragma once
// A simulation's motion: nodal displacements on a tetrahedral mesh (one results .vtu per
// time), read at arbitrary reference points by linear interpolation in the element that holds
// each point.
#include <array>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "measure/tet_locator.h"

namespace pneuma::measure {

class MeshMotion {
 public:
  MeshMotion(std::vector<Eigen::Vector3d> points, std::vector<std::array<int, 4>> tets, std::vector<int> tet_label);
  // Locates the points once; displacement() then reads them in every state.
  void set_query_points(const std::vector<Eigen::Vector3d>& query, double tolerance_mm = 0.5);
  std::size_t located() const;
  bool located(std::size_t query_index) const { return hits_[query_index].has_value(); }
  std::vector<std::optional<Eigen::Vector3d>> displacement(const std::vector<Eigen::Vector3d>& nodal_displacement) const;
  // Deformed minus reference volume of the lung and pleural-layer elements (mL, lung_region.h);
  // nullopt without lungs.
  std::optional<double> lung_volume_change_ml(const std::vector<Eigen::Vector3d>& nodal_displacement) const;

 private:
  std::vector<Eigen::Vector3d> points_;
  std::vector<std::array<int, 4>> tets_;
  std::vector<int> label_;
  TetLocator locator_;
  std::vector<std::optional<TetHit>> hits_;
};

}  // namespace pneuma::measure
