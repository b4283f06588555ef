#include "simulation/element_measures.h"

#include <array>

#include <Eigen/Geometry>

namespace pneuma::simulation {

double deformed_volume(const mechanics::MechanicsProblem& pb, const std::vector<int>& elements, const mechanics::MechanicsState& s) {
  const auto& m = pb.model();
  double v = 0;
  for (int e : elements) {
    const auto& q = m.tets[static_cast<std::size_t>(e)];
    std::array<Eigen::Vector3d, 4> x;
    for (int a = 0; a < 4; ++a) {
      const int n = q[static_cast<std::size_t>(a)];
      x[static_cast<std::size_t>(a)] = m.points[static_cast<std::size_t>(n)] + s.u.segment<3>(3 * n);
    }
    v += (x[1] - x[0]).dot((x[2] - x[0]).cross(x[3] - x[0])) / 6;
  }
  return v;
}

double mean_pressure(const mechanics::MechanicsProblem& pb, const std::vector<int>& elements, const mechanics::MechanicsState& s) {
  const auto& m = pb.model();
  double pv = 0, v = 0;
  for (int e : elements) {
    const auto& q = m.tets[static_cast<std::size_t>(e)];
    const int law = m.law_of[static_cast<std::size_t>(e)];
    const Eigen::Vector3d X0 = m.points[static_cast<std::size_t>(q[0])];
    const double ve = (m.points[static_cast<std::size_t>(q[1])] - X0).dot((m.points[static_cast<std::size_t>(q[2])] - X0).cross(m.points[static_cast<std::size_t>(q[3])] - X0)) / 6;
    double pe = 0;
    for (int a = 0; a < 4; ++a) {
      const int pi = pb.pressure_index(q[static_cast<std::size_t>(a)], law);
      if (pi >= 0) pe += s.p(pi) / 4;
    }
    pv += pe * ve;
    v += ve;
  }
  return v > 0 ? pv / v : 0.0;
}

}  // namespace pneuma::simulation
