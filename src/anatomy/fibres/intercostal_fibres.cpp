#include "anatomy/fibres/intercostal_fibres.h"

#include <cmath>
#include <optional>
#include <set>

#include <Eigen/Geometry>
#include <fmt/format.h>

#include "anatomy/fibres/element_field_smoothing.h"
#include "anatomy/fibres/sheet_thickness_field.h"
#include "anatomy/label_schema.h"
#include "mechanics/elements/laplace_p1.h"
#include "meshing/mesh_topology.h"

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
      // Through the sheet's thickness a second harmonic field (sheet_thickness_field.h), 1 on its outer face and 0 on its
      // inner face: its gradient is the chest wall's normal in every element, also where the
      // layers wrap the ribs and face averages tilt. A face of the sheet on anything but its own
      // layers and bones is outer when it faces away from the body axis, inner when it faces
      // it; faces at the sheet's edges (|cos| < 0.5) decide nothing. No tissue names here:
      // what lies outside and inside the sheet differs between patients and the phantom.
      const std::set<int> layers = {schema::external_intercostal(side, k), schema::internal_intercostal(side, k),
                                    schema::parasternal_intercostal(side, k)};
      const auto thickness = sheet_thickness_gradients(ctx, tets, [&](std::size_t i, int f) {
        const int nb = ctx.neighbours[static_cast<std::size_t>(elems[i])][static_cast<std::size_t>(f)];
        if (nb >= 0) {
          const int l = m.tet_label[static_cast<std::size_t>(nb)];
          if (layers.count(l) || l == upper_rib || l == upper_cart || l == lower_rib || l == lower_cart) return SheetFace::None;
        }
        const auto tri = meshing::outward_face(tets[i], f);
        const Eigen::Vector3d p0 = m.points[static_cast<std::size_t>(tri[0])], p1 = m.points[static_cast<std::size_t>(tri[1])],
                              p2 = m.points[static_cast<std::size_t>(tri[2])];
        const Eigen::Vector3d nrm = (p1 - p0).cross(p2 - p0).normalized();
        const double c = nrm.dot(ctx.axis.outward((p0 + p1 + p2) / 3));
        if (std::abs(c) < 0.5) return SheetFace::None;
        return c > 0 ? SheetFace::High : SheetFace::Low;
      });
      if (!thickness) model.notes.push_back(where + ": the sheet lacks an outer or an inner face; its normal taken as away from the body axis");
      std::vector<Eigen::Vector3d> across(elems.size()), normal(elems.size());
      for (std::size_t i = 0; i < elems.size(); ++i) {
        const Eigen::Vector3d& c = ctx.centroid[static_cast<std::size_t>(elems[i])];
        across[i] = u ? mechanics::harmonic_gradient(*u, m.points, tets[i]) : Eigen::Vector3d(0, 0, 1);
        if (!(across[i].norm() > 1e-12)) across[i] = Eigen::Vector3d(0, 0, 1);
        across[i].normalize();
        normal[i] = thickness ? (*thickness)[i] : Eigen::Vector3d::Zero();
        if (!(normal[i].norm() > 1e-9)) normal[i] = ctx.axis.outward(c);
        normal[i].normalize();
      }
      smooth_element_vectors(tets, across, p.smoothing_rounds);
      smooth_element_vectors(tets, normal, p.smoothing_rounds);
      for (std::size_t i = 0; i < elems.size(); ++i) {
        const std::size_t t = static_cast<std::size_t>(elems[i]);
        const Eigen::Vector3d& c = ctx.centroid[t];
        const Eigen::Vector3d n = normal[i];
        // the fibre lies in the sheet: a loses its through-thickness part
        Eigen::Vector3d a = across[i] - across[i].dot(n) * n;
        if (!(a.norm() > 1e-9)) a = n.cross(ctx.axis.ventral_tangent(c, side));
        a.normalize();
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
