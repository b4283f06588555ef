#include "anatomy/phantom/ground_truth.h"

#include <cmath>

#include "anatomy/totalsegmentator_ids.h"

namespace pneuma::phantom {

namespace {
nlohmann::json vec(const Vec3& v) {
  auto r = [](double x) { return std::round(x * 1e4) / 1e4; };
  return nlohmann::json::array({r(v.x()), r(v.y()), r(v.z())});
}
double round4(double x) { return std::round(x * 1e4) / 1e4; }
const char* side_name(int side) { return side > 0 ? "left" : "right"; }
}  // namespace

double neck_axis_angle_to_midsagittal_deg(const Rib& rib) {
  // Angle between a line and the midsagittal plane (normal: left-right axis).
  return std::asin(std::abs(rib.neck_axis.x())) * 180 / 3.14159265358979323846;
}

DiaphragmLines diaphragm_lines(const ThoraxModel& model, double ventral_offset, double dorsal_offset) {
  DiaphragmLines l;
  const Vec3 apex = model.right_dome_apex();
  l.plane_z_x = apex.x();
  l.y = {apex.y(), apex.y() - ventral_offset, apex.y() + dorsal_offset};  // +y is dorsal (LPS)
  return l;
}

nlohmann::json phase_ground_truth(const ThoraxModel& model, const BreathingMotion& motion, const DiaphragmLines& lines) {
  nlohmann::json j;
  j["amplitude"] = round4(motion.amplitude_now());
  nlohmann::json ribs = nlohmann::json::array();
  for (const auto& r : motion.rib_rotations())
    ribs.push_back({{"side", side_name(r.side)}, {"index", r.index}, {"rotation_deg", round4(r.angle_deg)},
                    {"theta_deg", round4(r.theta_deg)}, {"omega_deg", round4(r.omega_deg)}});
  j["ribs"] = ribs;
  // D: craniocaudal displacement of the upper diaphragm surface along each line (positive caudal).
  nlohmann::json D = nlohmann::json::object();
  const char* names[3] = {"L1", "L2", "L3"};
  for (int i = 0; i < 3; ++i) D[names[i]] = round4(motion.descent_at(lines.plane_z_x, lines.y[static_cast<std::size_t>(i)]));
  j["D_mm"] = D;
  const double d1 = D["L1"].get<double>();
  nlohmann::json ratio = nlohmann::json::object();
  for (int i = 0; i < 3; ++i) ratio[names[i]] = d1 > 0 ? round4(D[names[i]].get<double>() / d1) : 1.0;
  j["D_over_D1"] = ratio;
  const Vec3 apex = model.right_dome_apex();
  const double mtddcd = motion.descent_at(apex.x(), apex.y());
  j["mtddcd_mm"] = round4(mtddcd);
  const Vec3 a = model.mid_sternum();
  const Vec3 ua = motion.sternum_motion().displacement(a);
  j["sternum_displacement_mm"] = vec(ua);
  const double ventral = -ua.y();  // LPS: +y is dorsal
  j["sternum_ventral_mm"] = round4(ventral);
  j["mtddcd_over_sternum_ventral"] = ventral > 1e-9 ? round4(mtddcd / ventral) : 0.0;
  return j;
}

nlohmann::json anatomy_summary(const ThoraxModel& model, const DiaphragmLines& lines) {
  nlohmann::json j;
  nlohmann::json ribs = nlohmann::json::array();
  for (const auto& r : model.ribs())
    ribs.push_back({{"side", side_name(r.side)},
                    {"index", r.index},
                    {"label", ts::rib(r.side, r.index)},
                    {"costovertebral_joint", vec(r.head)},
                    {"costotransverse_joint", vec(r.tubercle)},
                    {"neck_axis", vec(r.neck_axis)},
                    {"neck_axis_angle_to_midsagittal_deg", round4(neck_axis_angle_to_midsagittal_deg(r))},
                    {"costochondral_junction", vec(r.ventral_end)},
                    {"lateral_extreme", vec(r.lateral_extreme)},
                    {"arc_length_mm", round4(r.arc_length)}});
  j["ribs"] = ribs;
  nlohmann::json cart = nlohmann::json::array();
  for (const auto& c : model.cartilages())
    cart.push_back({{"side", side_name(c.side)}, {"index", c.index}, {"length_mm", round4(c.length)},
                    {"joins", c.joins == 0 ? "sternum" : (c.joins < 0 ? "free" : "cartilage " + std::to_string(c.joins))}});
  j["costal_cartilages"] = cart;
  j["sternum"] = {{"top_z", round4(model.sternum_top_z())}, {"bottom_z", round4(model.sternum_bottom_z())},
                  {"length_mm", round4(model.sternum_top_z() - model.sternum_bottom_z())},
                  {"point_a", vec(model.mid_sternum())}};
  j["diaphragm"] = {{"right_dome_apex", vec(model.right_dome_apex())},
                    {"left_dome_apex", vec(model.left_dome_apex())},
                    {"plane_Z_x", round4(lines.plane_z_x)},
                    {"lines", {{"L1", {{"x", round4(lines.plane_z_x)}, {"y", round4(lines.y[0])}}},
                               {"L2", {{"x", round4(lines.plane_z_x)}, {"y", round4(lines.y[1])}}},
                               {"L3", {{"x", round4(lines.plane_z_x)}, {"y", round4(lines.y[2])}}}}}};
  return j;
}

}  // namespace pneuma::phantom
