#include "anatomy/fibres/intercostal_fibres.h"

#include <cmath>
#include <optional>
#include <set>

#include <Eigen/Geometry>
#include <fmt/format.h>

#include "anatomy/label_schema.h"
#include "mechanics/elements/laplace_p1.h"

namespace pneuma::fibres {

namespace {
constexpr double kRad = 3.14159265358979323846 / 180;
}

void intercostal_fibres(const MeshContext& ctx, const FibreParams& p, FibreModel& model) {
  const auto& m = ctx.mesh;
  model.fibre.assign(m.tets.size(), Eigen::Vector3d::Zero());
  for (int side : {+1, -1})
    for (int k = 1; k <= 11; ++k) {
      std::vector<int> elems;
      for (std::size_t t = 0; t < m.tets.size(); ++t)
        if (model.side[t] == side && model.interspace[t] == k) elems.push_back(static_cast<int>(t));
      if (elems.empty()) continue;
      const int upper_rib = schema::rib(side, k), upper_cart = schema::cartilage(side, k);
      const int lower_rib = schema::rib(side, k + 1), lower_cart = schema::cartilage(side, k + 1);
      std::vector<std::array<int, 4>> tets;
      for (int t : elems) tets.push_back(m.tets[static_cast<std::size_t>(t)]);
      std::map<int, double> fixed;
      for (const auto& q : tets)
        for (int v : q) {
          const bool up = ctx.touches(v, [&](int l) { return l == upper_rib || l == upper_cart; });
          const bool down = ctx.touches(v, [&](int l) { return l == lower_rib || l == lower_cart; });
          if (up != down) fixed[v] = up ? 1.0 : 0.0;
        }
      bool has_up = false, has_down = false;
      for (const auto& [v, u] : fixed) (u > 0.5 ? has_up : has_down) = true;
      const std::string where = fmt::format("interspace {} {}", k, side > 0 ? "left" : "right");
      std::optional<mechanics::HarmonicField> u;
      if (has_up && has_down) u = mechanics::solve_harmonic(m.points, tets, fixed);
      else model.notes.push_back(where + ": the sheet does not touch both ribs; across-interspace direction taken as cranial");
      // the sheet's faces on the soft tissue outside and the pleura or lung inside, turned to face
      // away from the body axis: their mean near an element is the chest wall's normal there
      std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> faces;
      const std::set<int> layers = {schema::external_intercostal(side, k), schema::internal_intercostal(side, k),
                                    schema::parasternal_intercostal(side, k)};
      for (std::size_t f = 0; f < m.triangles.size(); ++f) {
        const auto [la, lb] = m.triangle_labels[f];
        const bool in_a = layers.count(la) > 0, in_b = layers.count(lb) > 0;
        if (in_a == in_b) continue;
        const auto other = schema::describe(static_cast<std::uint8_t>(in_a ? lb : la));
        using T = schema::Tissue;
        if (!other || !(other->tissue == T::SoftTissue || other->tissue == T::Pleura || other->tissue == T::Lung)) continue;
        const auto& tri = m.triangles[f];
        const Eigen::Vector3d p0 = m.points[static_cast<std::size_t>(tri[0])], p1 = m.points[static_cast<std::size_t>(tri[1])],
                              p2 = m.points[static_cast<std::size_t>(tri[2])];
        const Eigen::Vector3d fc = (p0 + p1 + p2) / 3;
        Eigen::Vector3d nrm = (p1 - p0).cross(p2 - p0);  // length: twice the area, a weight
        if (nrm.dot(ctx.axis.outward(fc)) < 0) nrm = -nrm;
        faces.emplace_back(fc, nrm);
      }
      for (std::size_t i = 0; i < elems.size(); ++i) {
        const std::size_t t = static_cast<std::size_t>(elems[i]);
        const Eigen::Vector3d& c = ctx.centroid[t];
        Eigen::Vector3d a = u ? mechanics::harmonic_gradient(*u, m.points, tets[i]) : Eigen::Vector3d(0, 0, 1);
        if (!(a.norm() > 1e-12)) a = Eigen::Vector3d(0, 0, 1);
        a.normalize();
        Eigen::Vector3d n = Eigen::Vector3d::Zero();
        for (const auto& [fc, nrm] : faces)
          if ((fc - c).squaredNorm() < 36) n += nrm;
        if (!(n.norm() > 0)) n = ctx.axis.outward(c);
        n.normalize();
        n -= n.dot(a) * a;
        if (!(n.norm() > 1e-9)) n = ctx.axis.outward(c).cross(a).cross(a).normalized();
        n.normalize();
        Eigen::Vector3d tdir = a.cross(n);
        if (tdir.dot(ctx.axis.ventral_tangent(c, side)) < 0) tdir = -tdir;
        double b = p.external_angle_deg;
        double along = 1;
        if (model.muscle[t] == Muscle::Internal) b = p.internal_angle_deg, along = -1;
        if (model.muscle[t] == Muscle::Parasternal) b = p.parasternal_angle_deg, along = -1;
        model.fibre[t] = (along * std::cos(b * kRad) * tdir - std::sin(b * kRad) * a).normalized();
      }
    }
}

}  // namespace pneuma::fibres
