#include "measure/mesh_motion.h"

#include <Eigen/Dense>

#include "anatomy/label_schema.h"
#include "measure/lung_region.h"
#include "core/error.h"

namespace pneuma::measure {

MeshMotion::MeshMotion(std::vector<Eigen::Vector3d> points, std::vector<std::array<int, 4>> tets, std::vector<int> tet_label)
    : points_(std::move(points)), tets_(std::move(tets)), label_(std::move(tet_label)), locator_(points_, tets_) {}

void MeshMotion::set_query_points(const std::vector<Eigen::Vector3d>& query, double tolerance_mm) {
  hits_.clear();
  for (const auto& q : query) hits_.push_back(locator_.locate(q, tolerance_mm));
}

std::size_t MeshMotion::located() const {
  std::size_t n = 0;
  for (const auto& h : hits_) n += h.has_value();
  return n;
}

std::vector<std::optional<Eigen::Vector3d>> MeshMotion::displacement(const std::vector<Eigen::Vector3d>& u) const {
  if (u.size() != points_.size()) throw Error("mesh motion: displacement has the wrong number of nodes");
  std::vector<std::optional<Eigen::Vector3d>> out(hits_.size());
  for (std::size_t i = 0; i < hits_.size(); ++i) {
    if (!hits_[i]) continue;
    Eigen::Vector3d v = Eigen::Vector3d::Zero();
    for (int a = 0; a < 4; ++a) v += hits_[i]->weight[static_cast<std::size_t>(a)] * u[static_cast<std::size_t>(tets_[static_cast<std::size_t>(hits_[i]->tet)][static_cast<std::size_t>(a)])];
    out[i] = v;
  }
  return out;
}

std::optional<double> MeshMotion::lung_volume_change_ml(const std::vector<Eigen::Vector3d>& u) const {
  double change = 0;
  bool any = false;
  for (std::size_t t = 0; t < tets_.size(); ++t) {
    if (!counts_as_lung(static_cast<std::uint8_t>(label_[t]))) continue;
    any = true;
    const auto& q = tets_[t];
    auto vol = [&](bool deformed) {
      auto x = [&](int a) {
        const auto n = static_cast<std::size_t>(q[static_cast<std::size_t>(a)]);
        return deformed ? Eigen::Vector3d(points_[n] + u[n]) : points_[n];
      };
      Eigen::Matrix3d m;
      m << x(1) - x(0), x(2) - x(0), x(3) - x(0);
      return m.determinant() / 6;
    };
    change += vol(true) - vol(false);
  }
  if (!any) return std::nullopt;
  return change / 1000;  // mm^3 -> mL
}

}  // namespace pneuma::measure
