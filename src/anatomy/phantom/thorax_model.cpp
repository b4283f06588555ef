#include "anatomy/phantom/thorax_model.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>

#include "anatomy/totalsegmentator_ids.h"
#include "core/splitmix.h"

namespace pneuma::phantom {

namespace {

constexpr double kPi = 3.14159265358979323846;
double deg(double d) { return d * kPi / 180.0; }
double lerp(double a, double b, double t) { return a + (b - a) * t; }
double clamp01(double t) { return std::clamp(t, 0.0, 1.0); }
double sq(double v) { return v * v; }

// Per-rib tables, index 0 = rib 1.
// Arc length head -> costochondral junction [H17].
constexpr std::array<double, 12> kArc = {113, 213, 266, 294, 309, 314, 312, 300, 280, 248, 195, 106};
// Half-breadth of the rib-centreline ellipse at the lateral extreme (mm): cage 297 mm wide [NAKO].
constexpr std::array<double, 12> kHalfBreadth = {62, 95, 115, 128, 137, 143, 147, 149, 148, 144, 136, 120};
// Half-depth of that ellipse (mm): cage 187 mm deep [NAKO].
constexpr std::array<double, 12> kHalfDepth = {41, 63, 74, 81, 86, 90, 93, 94, 93, 90, 85, 75};
// Ribs 8-12: how far the costochondral end lies below the head, relative to rib 7 (8-10) or
// absolute (floating 11-12), mm [E]. Ribs 1-7 end where their cartilage reaches its notch.
constexpr std::array<double, 5> kLowerDrop = {2, 0, -6, 55, 30};
// Rise of the costal cartilage from the rib end to the sternum (mm): 1st slopes down, 2nd
// horizontal, 3rd rises slightly, the rest angle upward [GRAY].
constexpr std::array<double, 7> kCartilageRise = {-10, 0, 6, 14, 22, 32, 42};

}  // namespace

ThoraxModel::ThoraxModel(const PhantomParams& p) : p_(p), tubes_(8.0, 10.0) {
  // Rasterising a 6-8 mm tube on a 3 mm grid breaks its face-connectivity where it runs
  // obliquely; growing the cross-section by a third of a voxel keeps each rib one piece.
  raster_inflation_ = 0.3 * p.spacing;
  if (!(p.scale > 0.3 && p.scale < 3)) throw std::invalid_argument("phantom: scale must be in (0.3, 3)");
  sx_ = p.scale * p.breadth_scale;
  sy_ = p.scale * p.depth_scale;
  sz_ = p.scale;
  build_spine();
  build_sternum_frame();
  build_ribs();
  build_sternum_and_cartilages();
  build_soft_tissue();
}

double ThoraxModel::spine_y(double z) const {
  const double top = vertebrae_.front().z_center, bottom = vertebrae_.back().z_center;
  // Thoracic kyphosis, apex near T6-T7 [GRAY]: up to 12 mm dorsal.
  return 12.0 * sy_ * std::sin(kPi * clamp01((top - z) / (top - bottom)));
}

void ThoraxModel::build_spine() {
  // Vertebral body heights 17 (T1) -> 23 mm (T12), discs 3 -> 5.4 mm [GRAY]; lumbar 25-27 mm.
  double z = 0;
  for (int k = 1; k <= 15; ++k) {
    Vertebra v;
    const bool lumbar = k > 12;
    const int n = lumbar ? k - 12 : k;
    v.name = (lumbar ? "L" : "T") + std::to_string(n);
    v.label = lumbar ? ts::lumbar_vertebra(n) : ts::thoracic_vertebra(n);
    v.height = sz_ * (lumbar ? 24.0 + n : 17.0 + 0.55 * (k - 1));
    v.half_width = sx_ * (lumbar ? 19.0 + n : 13.0 + 0.45 * (k - 1));
    v.half_depth = sy_ * (lumbar ? 13.0 + n : 9.0 + 0.4 * (k - 1));
    v.z_center = z - v.height / 2;
    const double disc = sz_ * (lumbar ? 8.0 : 3.0 + 0.22 * (k - 1));
    z -= v.height + disc;
    vertebrae_.push_back(v);
  }
  for (auto& v : vertebrae_) v.y_center = 0;  // set after spine_y can be evaluated
  for (auto& v : vertebrae_) v.y_center = spine_y(v.z_center);
}

std::optional<std::uint8_t> ThoraxModel::vertebra_label(const Vec3& x, double grow) const {
  for (std::size_t i = 0; i < vertebrae_.size(); ++i) {
    const Vertebra& v = vertebrae_[i];
    const double dz = x.z() - v.z_center;
    if (std::abs(dz) > v.height / 2 + grow + 30) continue;
    const double yc = v.y_center;
    // body: elliptic cylinder
    if (std::abs(dz) <= v.height / 2 + grow &&
        sq(x.x() / (v.half_width + grow)) + sq((x.y() - yc) / (v.half_depth + grow)) <= 1)
      return v.label;
    // neural arch: a ring behind the body around the canal
    const double ycc = yc + v.half_depth + 8.0 * sy_;
    const double r = std::hypot(x.x(), x.y() - ycc);
    if (std::abs(dz) <= 0.4 * v.height + grow && x.y() >= yc + v.half_depth - 3 && r >= 7.0 - grow &&
        r <= 12.0 + grow)
      return v.label;
    // spinous process, sloping caudally
    const double ds = x.y() - (ycc + 11);
    if (ds >= -grow && ds <= 30 * sy_ + grow && std::abs(x.x()) <= 4 + grow &&
        std::abs(dz + 0.45 * ds) <= 0.3 * v.height + grow)
      return v.label;
    // transverse processes: towards the rib tubercle (T1-T10), short elsewhere
    const int k = static_cast<int>(i) + 1;
    for (int side : {-1, 1}) {
      Vec3 a(side * 10.0 * sx_, ycc + 2, v.z_center + 0.1 * v.height);
      Vec3 b;
      if (k <= 10) {
        // The process tip meets the tubercle from behind (the costotransverse joint).
        const Rib& rb = rib(side, k);
        Vec3 dorsal = Vec3(0, 1, 0) - rb.neck_axis.y() * rb.neck_axis;
        b = rb.tubercle + 8.5 * dorsal.normalized();
      } else {
        b = a + Vec3(side * 22.0 * sx_, 6.0, 0);
      }
      const Vec3 ab = b - a;
      const double t = std::clamp((x - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
      if ((x - (a + t * ab)).norm() <= 4.5 + grow) return v.label;
    }
  }
  return std::nullopt;
}

TubeHit ThoraxModel::tube_at(const Vec3& x) const { return tubes_.query(x, raster_inflation_); }

const Rib& ThoraxModel::rib(int side, int index) const {
  for (const auto& r : ribs_)
    if (r.side == side && r.index == index) return r;
  throw std::out_of_range("phantom: no such rib");
}

void ThoraxModel::build_ribs() {
  for (int side : {-1, 1}) {
    for (int k = 1; k <= 12; ++k) {
      const Vertebra& v = vertebrae_[static_cast<std::size_t>(k - 1)];
      Rib r;
      r.side = side;
      r.index = k;
      const double z_top = v.z_center + v.height / 2;
      const double zh = (k == 1 || k >= 10) ? z_top - 4 * sz_ : z_top + 1 * sz_;
      r.head = Vec3(side * (0.85 * v.half_width + 2), v.y_center + 0.45 * v.half_depth, zh);
      // Neck axis ~35 deg to the midsagittal plane [W87]: 40 deg (rib 1) to 30 deg (rib 12).
      const double alpha = deg(40.0 - (k - 1) * 10.0 / 11.0);
      r.neck_axis = Vec3(side * std::sin(alpha), std::cos(alpha), -0.08).normalized();
      r.tubercle = r.head + (k >= 11 ? 20.0 : 25.0) * sz_ * r.neck_axis;
      const double asym = side > 0 ? p_.left_right_ratio : 1.0;
      r.A = kHalfBreadth[static_cast<std::size_t>(k - 1)] * sx_ * asym;
      // Depth: ribs 1-7 reach the front of the chest at their sternal notch; lower ribs keep
      // the table's proportions to rib 7.
      const double back = r.tubercle.y() + 8 * sy_;
      if (k <= 7) {
        r.B = 0.5 * (back - sternum_back_y(notch_z_[static_cast<std::size_t>(k)]));
      } else {
        const Rib& r7 = ribs_.back();
        r.B = r7.B * kHalfDepth[static_cast<std::size_t>(k - 1)] / kHalfDepth[6];
      }
      r.y_c = back - r.B;
      double drop;
      if (k <= 7)
        drop = zh - (notch_z_[static_cast<std::size_t>(k)] - kCartilageRise[static_cast<std::size_t>(k - 1)] * sz_);
      else if (k <= 10)
        drop = drop7_ + kLowerDrop[static_cast<std::size_t>(k - 8)] * sz_;
      else
        drop = kLowerDrop[static_cast<std::size_t>(k - 8)] * sz_;
      if (k == 7) drop7_ = drop;
      const double target = kArc[static_cast<std::size_t>(k - 1)] * p_.scale;
      const double psi_g = std::asin(std::min(0.95, (std::abs(r.tubercle.x()) + 22 * sx_) / r.A));
      auto ellipse = [&](double psi) { return Vec3(side * r.A * std::sin(psi), r.y_c + r.B * std::cos(psi), 0); };
      auto build = [&](double psi_e) {
        std::vector<Vec3> ctl{r.head, r.tubercle};
        const double step = deg(15);
        for (double psi = psi_g; psi < psi_e - 0.3 * step; psi += step) ctl.push_back(ellipse(psi));
        ctl.push_back(ellipse(psi_e));
        // heights: fall with the fraction of transverse path length
        std::vector<double> len{0};
        for (std::size_t i = 1; i < ctl.size(); ++i) {
          Vec3 a = ctl[i - 1], b = ctl[i];
          a.z() = b.z() = 0;
          len.push_back(len.back() + (b - a).norm());
        }
        for (std::size_t i = 2; i < ctl.size(); ++i) ctl[i].z() = zh - drop * std::pow(len[i] / len.back(), 1.2);
        ctl[1].z() = r.tubercle.z();
        return catmull_rom(ctl, 0.5);
      };
      double lo = psi_g + deg(20), hi = deg(200);
      for (int it = 0; it < 40; ++it) {
        const double mid = 0.5 * (lo + hi);
        (polyline_length(build(mid)) < target ? lo : hi) = mid;
      }
      const std::vector<Vec3> centre = build(0.5 * (lo + hi));
      r.arc_length = polyline_length(centre);
      r.ventral_end = centre.back();
      r.lateral_extreme = *std::max_element(centre.begin(), centre.end(),
                                            [](const Vec3& a, const Vec3& b) { return std::abs(a.x()) < std::abs(b.x()); });
      TubeShape shape;
      shape.centreline = centre;
      const double A = r.A, B = r.B, yc = r.y_c;
      shape.outward = [A, B, yc](const Vec3& q) { return Vec3(q.x() / (A * A), (q.y() - yc) / (B * B), 0); };
      // Rib cross-section: 8 -> 6.5 mm thick, 10 mm high at the head -> 14 mm [E; ANATOMY 12-15 x 6-8].
      shape.half_thickness = [](double w) { return 4.0 - 0.75 * w; };
      shape.half_height = [](double w) { return w < 0.1 ? 5.0 + 20.0 * w : 7.0; };
      r.tube = tubes_.add(shape);
      tube_owner_.emplace_back(0, static_cast<int>(ribs_.size()));
      ribs_.push_back(r);
    }
  }
  // Chest-wall levels: each rib's ellipse at the height of its lateral extreme (right side
  // values; the left is scaled by left_right_ratio where used).
  for (int k = 1; k <= 12; ++k) {
    const Rib& r = rib(-1, k);
    chest_levels_.push_back({0.5 * (r.lateral_extreme.z() + rib(1, k).lateral_extreme.z()), {r.A, r.B, r.y_c}});
  }
}

ThoraxModel::Ellipse ThoraxModel::chest_at(double z) const {
  const auto& L = chest_levels_;
  if (z >= L.front().first) return L.front().second;
  if (z <= L.back().first) return L.back().second;
  for (std::size_t i = 1; i < L.size(); ++i)
    if (z >= L[i].first) {
      const double t = (L[i - 1].first - z) / (L[i - 1].first - L[i].first);
      return {lerp(L[i - 1].second.A, L[i].second.A, t), lerp(L[i - 1].second.B, L[i].second.B, t),
              lerp(L[i - 1].second.y_c, L[i].second.y_c, t)};
    }
  return L.back().second;
}

double ThoraxModel::sternum_half_width(double z) const {
  // manubrium 52 -> 30 mm wide, body ~30 mm, xiphoid tapering [GRAY].
  if (z >= manubrium_bottom_) return lerp(15.0, 26.0, clamp01((z - manubrium_bottom_) / (sternum_top_ - manubrium_bottom_))) * sx_;
  if (z >= xiphoid_top_) {
    const double t = (manubrium_bottom_ - z) / (manubrium_bottom_ - xiphoid_top_);
    return (t < 0.6 ? lerp(15.0, 16.5, t / 0.6) : lerp(16.5, 13.0, (t - 0.6) / 0.4)) * sx_;
  }
  return lerp(9.0, 3.5, clamp01((xiphoid_top_ - z) / (xiphoid_top_ - sternum_bottom_))) * sx_;
}

double ThoraxModel::sternum_half_thickness(double z) const {
  if (z >= manubrium_bottom_) return 6.5;
  if (z >= xiphoid_top_) return 5.5;
  return 3.6;
}

double ThoraxModel::sternum_back_y(double z) const {
  // The centre line is stored (decreasing z); beyond the ends, extrapolate the end slopes.
  const auto& s = sternum_back_;
  auto seg = [&](std::size_t i) {
    const double t = (z - s[i].first) / (s[i + 1].first - s[i].first);
    return lerp(s[i].second, s[i + 1].second, t);
  };
  if (z >= s.front().first) return seg(0);
  for (std::size_t i = 0; i + 1 < s.size(); ++i)
    if (z >= s[i + 1].first) return seg(i);
  return seg(s.size() - 2);
}

Vec3 ThoraxModel::sternal_attachment(int side, int k) const { return sternal_points_[side > 0 ? 1 : 0][static_cast<std::size_t>(k)]; }

bool ThoraxModel::in_sternum(const Vec3& x, double grow) const {
  if (x.z() > sternum_top_ + grow || x.z() < sternum_bottom_ - grow) return false;
  const double yc = sternum_back_y(x.z());
  return sq(x.x() / (sternum_half_width(x.z()) + grow)) + sq((x.y() - yc) / (sternum_half_thickness(x.z()) + grow)) <= 1;
}

void ThoraxModel::build_sternum_frame() {
  // Sternum levels [GRAY]: jugular notch at the T2/T3 disc, sternal angle (2nd cartilage) at
  // T4/T5, xiphisternal joint at T9; 154 mm with the xiphoid. Notches 3-7 evenly on the body.
  auto top_of = [&](int k) { return vertebrae_[static_cast<std::size_t>(k - 1)].z_center + vertebrae_[static_cast<std::size_t>(k - 1)].height / 2; };
  auto bottom_of = [&](int k) { return vertebrae_[static_cast<std::size_t>(k - 1)].z_center - vertebrae_[static_cast<std::size_t>(k - 1)].height / 2; };
  sternum_top_ = bottom_of(2) + 4 * sz_;
  manubrium_bottom_ = 0.5 * (bottom_of(4) + top_of(5));
  xiphoid_top_ = vertebrae_[8].z_center;
  sternum_bottom_ = xiphoid_top_ - 40 * sz_;
  notch_z_[1] = sternum_top_ - 14 * sz_;
  notch_z_[2] = manubrium_bottom_;
  for (int k = 3; k <= 7; ++k) notch_z_[static_cast<std::size_t>(k)] = lerp(manubrium_bottom_, xiphoid_top_ + 6 * sz_, (k - 2) / 5.0);
  // Posterior-surface centre line: ~70 mm in front of the vertebral centre at the top,
  // ~150 mm at the xiphoid (an inclined plate) [E].
  sternum_back_.emplace_back(sternum_top_, spine_y(sternum_top_) - 70 * sy_);
  sternum_back_.emplace_back(xiphoid_top_, spine_y(xiphoid_top_) - 150 * sy_);
}

void ThoraxModel::build_sternum_and_cartilages() {
  const auto& zs = notch_z_;
  mid_sternum_ = Vec3(0, sternum_back_y(0.5 * (manubrium_bottom_ + xiphoid_top_)), 0.5 * (manubrium_bottom_ + xiphoid_top_));

  for (int side : {-1, 1}) {
    for (int k = 1; k <= 7; ++k) {
      const double z = zs[static_cast<std::size_t>(k)];
      sternal_points_[side > 0 ? 1 : 0][static_cast<std::size_t>(k)] =
          Vec3(side * (sternum_half_width(z) - 3), sternum_back_y(z), z);
    }
    for (int k = 1; k <= 12; ++k) {
      const Rib& r = rib(side, k);
      const auto samples = tubes_.samples_of(r.tube);
      const Vec3 t_end = samples.back()->t;
      Cartilage c;
      c.side = side;
      c.index = k;
      c.start = r.ventral_end;
      std::vector<Vec3> ctl{r.ventral_end};
      if (k <= 10) {
        Vec3 end;
        if (k <= 7) {
          end = sternal_attachment(side, k);
          c.joins = 0;
        } else {
          // Join the cartilage above at 55 % of its length.
          const Cartilage& above = cartilages_.back();
          const auto s = tubes_.samples_of(above.tube);
          const auto* j = *std::min_element(s.begin(), s.end(), [](const TubeSample* a, const TubeSample* b) {
            return std::abs(a->w - 0.55) < std::abs(b->w - 0.55);
          });
          end = j->p;
          c.joins = k - 1;
          c.join_w = j->w;
        }
        const double gap = (end - r.ventral_end).norm();
        if (gap > 30) {
          ctl.push_back(r.ventral_end + std::min(8.0, 0.2 * gap) * t_end);
          // Bend along the front of the chest wall on the way.
          Vec3 mid = 0.5 * (r.ventral_end + end);
          const double psi = std::acos(std::clamp((mid.y() - r.y_c) / r.B, -1.0, 1.0));
          const Vec3 on_wall(side * r.A * std::sin(psi), r.y_c + r.B * std::cos(psi), mid.z());
          ctl.push_back(0.5 * (mid + on_wall));
        }
        ctl.push_back(end);
      } else {
        c.joins = -1;  // floating ribs: a short free tip
        ctl.push_back(r.ventral_end + 16.0 * t_end);
      }
      c.end = ctl.back();
      TubeShape shape;
      shape.centreline = catmull_rom(ctl, 0.5);
      c.length = polyline_length(shape.centreline);
      const double A = r.A, B = r.B, yc = r.y_c;
      shape.outward = [A, B, yc](const Vec3& q) { return Vec3(q.x() / (A * A), (q.y() - yc) / (B * B), 0); };
      shape.half_thickness = [](double) { return 3.6; };
      shape.half_height = [](double) { return 5.0; };
      c.tube = tubes_.add(shape);
      tube_owner_.emplace_back(1, static_cast<int>(cartilages_.size()));
      cartilages_.push_back(c);
    }
  }
}

void ThoraxModel::build_soft_tissue() {
  // Diaphragm: costophrenic line from the xiphoid level (ventral) to L1 (dorsal), two domes.
  y_front_ = 1e9;
  y_back_ = -1e9;
  for (const auto& r : ribs_) {
    if (r.index >= 7 && r.index <= 10) y_front_ = std::min(y_front_, r.y_c - r.B);
    y_back_ = std::max(y_back_, r.y_c + r.B);
  }
  // Attachments: the back of the xiphoid ventrally, L1 dorsally; the domes stand on the level
  // of the lateral costophrenic angles (the T10/T11 disc) [E].
  z_margin_front_ = xiphoid_top_ - 25 * sz_;
  const Vertebra& l1 = vertebrae_[12];
  z_margin_back_ = l1.z_center + l1.height / 2;
  z_dome_base_ = 0.5 * (vertebrae_[9].z_center - vertebrae_[9].height / 2 + vertebrae_[10].z_center + vertebrae_[10].height / 2);
  const Rib& r8 = rib(-1, 8);
  // Domes: find the apexes numerically.
  auto find_apex = [&](double x0) {
    Vec3 best(x0, r8.y_c, -1e9);
    for (double x = x0 - 60; x <= x0 + 60; x += 1)
      for (double y = r8.y_c - r8.B; y <= r8.y_c + r8.B; y += 1) {
        const double z = diaphragm_z(x, y);
        if (z > best.z()) best = Vec3(x, y, z);
      }
    return best;
  };
  right_apex_ = find_apex(-0.45 * r8.A);
  left_apex_ = find_apex(0.45 * r8.A * p_.left_right_ratio);

  // Heart: an ellipsoid at T5-T8 behind the sternum, apex to the left, ventrally and down.
  const Vertebra& t7 = vertebrae_[6];
  const double zh = t7.z_center + 5 * sz_;
  heart_center_ = Vec3(28 * sx_, sternum_back_y(zh) + 62 * sy_, zh);
  const Vec3 l = Vec3(0.62, -0.50, -0.60).normalized();
  const Vec3 m = l.cross(Vec3(0, 0, 1)).normalized();
  const Vec3 n = l.cross(m).normalized();
  heart_axes_.col(0) = l;
  heart_axes_.col(1) = m;
  heart_axes_.col(2) = n;
  heart_radii_ = Vec3(64, 50, 44) * p_.scale;

  // Lung fissures.
  fissure_z_back_ = vertebrae_[3].z_center;           // oblique fissure starts dorsally at T4
  fissure_z_front_ = z_margin_front_ + 20 * sz_;      // and reaches the diaphragm ventrally
  horizontal_fissure_z_ = 0.5 * (sternal_attachment(-1, 4).z() + sternal_attachment(-1, 4).z());
  lung_apex_z_ = rib(-1, 1).head.z() + 14 * sz_;

  // Bounding box of the body.
  double xmax = 0, ymin = 1e9, ymax = -1e9;
  for (const auto& [z, e] : chest_levels_) {
    xmax = std::max(xmax, e.A * std::max(1.0, p_.left_right_ratio) + 26);
    ymin = std::min(ymin, e.y_c - e.B - 22);
  }
  for (const auto& v : vertebrae_) ymax = std::max(ymax, v.y_center + v.half_depth + 58 * sy_);
  box_min_ = Vec3(-xmax, ymin, vertebrae_.back().z_center - vertebrae_.back().height / 2);
  box_max_ = Vec3(xmax, ymax, 22 * sz_);
}

double ThoraxModel::diaphragm_z(double x, double y) const {
  const double t = clamp01((y - y_front_) / (y_back_ - y_front_));
  const double base = lerp(z_margin_front_, z_margin_back_, t);
  const Rib& r8 = rib(-1, 8);
  const double sxr = 0.32 * r8.A, syr = 0.65 * r8.B;
  const double yd = r8.y_c + 0.15 * r8.B;
  const double xr = -0.45 * r8.A, xl = 0.45 * r8.A * p_.left_right_ratio;
  const double gr = std::exp(-sq(x - xr) / (2 * sq(sxr)) - sq(y - yd) / (2 * sq(syr)));
  const double gl = std::exp(-sq(x - xl) / (2 * sq(sxr)) - sq(y - yd) / (2 * sq(syr)));
  // Under each dome the height is measured from the costophrenic line at the dome's centre,
  // so that the domes keep their heights above it (right higher than left) while the line
  // itself slopes from the xiphoid down to L1.
  const double base_d = z_dome_base_;
  const double g = std::min(1.0, gr + gl);
  return (1 - g) * base + gr * (base_d + p_.right_dome_height * sz_) + gl * (base_d + p_.left_dome_height * sz_);
}

double ThoraxModel::attachment_taper(double x, double y) const {
  const double z = diaphragm_z(x, y);
  const Ellipse e = chest_at(z);
  const double A = (x > 0 ? e.A * p_.left_right_ratio : e.A) - 12, B = e.B - 12;
  const double q = std::sqrt(sq(x / A) + sq((y - e.y_c) / B));
  const double to_wall = (1 - q) * std::min(A, B);
  const Vertebra& l1 = vertebrae_[12];
  const double to_spine = std::hypot(x, y - spine_y(z)) - l1.half_width - 8;
  const double t = std::clamp(std::min(to_wall, to_spine) / 15.0, 0.0, 1.0);
  return t * t * (3 - 2 * t);  // smoothstep
}

bool ThoraxModel::in_heart(const Vec3& x, double grow) const {
  const Vec3 d = heart_axes_.transpose() * (x - heart_center_);
  if (sq(d.x() / (heart_radii_.x() + grow)) + sq(d.y() / (heart_radii_.y() + grow)) + sq(d.z() / (heart_radii_.z() + grow)) > 1)
    return false;
  // It rests on the central tendon and stays behind the sternum.
  if (x.z() < diaphragm_z(x.x(), x.y()) + 4 - grow) return false;
  if (x.y() < sternum_back_y(x.z()) + sternum_half_thickness(x.z()) + 3 - grow) return false;
  return true;
}

bool ThoraxModel::in_body(const Vec3& x) const {
  if (x.z() < box_min_.z() || x.z() > box_max_.z()) return false;
  const Ellipse e = chest_at(x.z());
  const double A = (x.x() > 0 ? e.A * p_.left_right_ratio : e.A) + 24;
  const double back = spine_y(x.z()) + vertebrae_[6].half_depth + 56 * sy_ - e.y_c;
  const double By = x.y() > e.y_c ? back : e.B + 20;
  return sq(x.x() / A) + sq((x.y() - e.y_c) / By) <= 1;
}

double ThoraxModel::body_depth(const Vec3& x) const {
  const Ellipse e = chest_at(x.z());
  const double A = (x.x() > 0 ? e.A * p_.left_right_ratio : e.A) + 24;
  const double back = spine_y(x.z()) + vertebrae_[6].half_depth + 56 * sy_ - e.y_c;
  const double By = x.y() > e.y_c ? back : e.B + 20;
  const double q = std::sqrt(sq(x.x() / A) + sq((x.y() - e.y_c) / By));
  return (1 - q) * std::min(A, By);
}

bool ThoraxModel::in_abdomen(const Vec3& x) const {
  const Ellipse e = chest_at(x.z());
  const double A = (x.x() > 0 ? e.A * p_.left_right_ratio : e.A) - 12;
  if (sq(x.x() / A) + sq((x.y() - e.y_c) / (e.B - 12)) > 1) return false;
  if (x.z() > diaphragm_z(x.x(), x.y())) return false;
  return !vertebra_label(x, 5).has_value();
}

std::uint8_t ThoraxModel::abdominal_label(const Vec3& x) const {
  const double zd = diaphragm_z(x.x(), x.y());
  if (x.z() > zd - 5) return 0;  // the diaphragm muscle lies between lungs and abdomen
  const Ellipse e = chest_at(x.z());
  const double A = (x.x() > 0 ? e.A * p_.left_right_ratio : e.A) - 14;
  if (sq(x.x() / A) + sq((x.y() - e.y_c) / (e.B - 14)) > 1) return 0;
  if (vertebra_label(x, 9)) return 0;
  // psoas and crura beside the spine stay unlabelled soft tissue
  if (std::abs(x.x()) < 42 * sx_ && x.y() > spine_y(x.z()) - 4) return 0;
  const double zr = right_apex_.z();
  // Liver: right upper quadrant, its left lobe crossing the midline high up.
  const double x_lim = lerp(55.0, -25.0, clamp01((zr - x.z()) / 150.0)) * sx_;
  const double z_low = zr - 175 * sz_ + 0.35 * (x.x() + 120 * sx_);
  if (x.x() < x_lim && x.z() > z_low) return ts::kLiver;
  const double zl = left_apex_.z();
  if (x.x() > 50 * sx_ && x.y() >= e.y_c + 0.3 * e.B && x.z() > zl - 110 * sz_) return ts::kSpleen;
  if (x.x() > 5 * sx_ && x.y() < e.y_c + 0.3 * e.B && x.z() > zl - 120 * sz_) return ts::kStomach;
  if (x.z() < vertebrae_[12].z_center + vertebrae_[12].height / 2) return ts::kSmallBowel;
  return 0;
}

std::uint8_t ThoraxModel::lung_label(const Vec3& x, const TubeHit& hit) const {
  const double zd = diaphragm_z(x.x(), x.y());
  if (x.z() <= zd || x.z() > lung_apex_z_) return 0;
  Ellipse e = chest_at(x.z());
  const int side = x.x() > 0 ? 1 : -1;
  // inner chest wall: rib half-thickness + intercostal muscle + a pleural gap inside the ribs
  double A = (side > 0 ? e.A * p_.left_right_ratio : e.A) - 10;
  double B = e.B - 10;
  const double z1 = chest_levels_.front().first;
  if (x.z() > z1) {  // the apex: a dome over the first rib
    const double f = std::sqrt(std::max(0.0, 1 - sq((x.z() - z1) / (lung_apex_z_ - z1))));
    A *= f;
    B *= f;
    e.y_c += (1 - f) * 0.4 * B;
  }
  if (A <= 0 || B <= 0 || sq(x.x() / A) + sq((x.y() - e.y_c) / B) > 1) return 0;
  // mediastinum, spine, heart, bones and cartilages (with clearance for the pleura and wall)
  const double sy = spine_y(x.z());
  if (std::abs(x.x()) < 15 * sx_ && x.y() < sy + 20) return 0;
  if (hit.tube >= 0 || hit.clearance < 5.5) return 0;
  if (vertebra_label(x, 7)) return 0;
  if (in_sternum(x, 6)) return 0;
  if (in_heart(x, 5)) return 0;
  // lobes: oblique fissure from T4 dorsally to the diaphragm ventrally; horizontal fissure (right)
  const double t = clamp01((y_back_ - x.y()) / (y_back_ - y_front_));
  const double zf = lerp(fissure_z_back_, fissure_z_front_, t);
  if (x.z() < zf) return side > 0 ? ts::kLungLowerLeft : ts::kLungLowerRight;
  if (side > 0) return ts::kLungUpperLeft;
  if (x.z() < horizontal_fissure_z_ && x.y() < e.y_c) return ts::kLungMiddleRight;
  return ts::kLungUpperRight;
}

std::uint8_t ThoraxModel::label_at(const Vec3& x) const {
  if (x.z() < box_min_.z() || x.z() > box_max_.z()) return 0;
  // Ribs before vertebrae: at the joints the rib head and neck keep their voxels.
  const TubeHit hit = tube_at(x);
  if (hit.tube >= 0) {
    const auto [kind, idx] = tube_owner(hit.tube);
    if (kind == 0) {
      const Rib& r = ribs_[static_cast<std::size_t>(idx)];
      return ts::rib(r.side, r.index);
    }
    if (!vertebra_label(x, 0)) return ts::kCostalCartilages;
  }
  if (auto v = vertebra_label(x, 0)) return *v;
  if (in_sternum(x, 0)) return ts::kSternum;
  if (in_heart(x, 0)) return ts::kHeart;
  if (const auto l = lung_label(x, hit)) return l;
  return abdominal_label(x);
}

namespace {

// Smooth value noise in [-1, 1]: random values on an integer lattice, blended with C1 weights.
double value_noise(const Vec3& q, std::uint64_t seed) {
  const Eigen::Vector3d f = q.array().floor();
  const Eigen::Vector3d t = q - f;
  const Eigen::Vector3d w = t.array().square() * (3 - 2 * t.array());
  double out = 0;
  for (int c = 0; c < 8; ++c) {
    const long long i = static_cast<long long>(f.x()) + (c & 1), j = static_cast<long long>(f.y()) + ((c >> 1) & 1),
                    k = static_cast<long long>(f.z()) + ((c >> 2) & 1);
    const std::uint64_t h = splitmix64(seed ^ splitmix64(static_cast<std::uint64_t>(i) * 73856093ULL ^ splitmix64(static_cast<std::uint64_t>(j) * 19349663ULL ^
                                                                                                 static_cast<std::uint64_t>(k) * 83492791ULL)));
    const double v = static_cast<double>(h >> 11) / 4503599627370496.0 - 1;  // [-1, 1)
    out += v * ((c & 1) ? w.x() : 1 - w.x()) * (((c >> 1) & 1) ? w.y() : 1 - w.y()) * (((c >> 2) & 1) ? w.z() : 1 - w.z());
  }
  return out;
}

}  // namespace

double ThoraxModel::lung_vessel(const Vec3& x) const {
  if (p_.lung_vessel_hu <= 0) return 0;
  // Where two independent smooth fields both vanish: curves, thickened into tubes a few mm wide.
  const Vec3 q = x / p_.lung_vessel_spacing;
  const double a = value_noise(q, splitmix64(p_.seed * 2 + 101)), b = value_noise(q + Vec3(0.37, 0.61, 0.19), splitmix64(p_.seed * 2 + 202));
  return std::max(0.0, 1 - std::sqrt(a * a + b * b) / 0.25);
}

double ThoraxModel::hu_at(const Vec3& x) const {
  // CT numbers (no contrast), ANATOMY.md: cortical bone +700..+1400, trabecular +150..+250,
  // cartilage +80..+130, muscle ~+50, fat -50..-100, blood +30..+65, lung -780..-820 (denser
  // dorsally), air -1000.
  const std::uint8_t l = label_at(x);
  if (ts::is_vertebra(l)) return 330;
  if (ts::is_rib(l)) {
    const TubeHit h = tube_at(x);
    return h.radius > 0.72 ? 1150 : 240;  // cortex around a trabecular core
  }
  if (ts::is_lung(l)) {
    const Ellipse e = chest_at(x.z());
    return -810 + 25 * std::clamp((x.y() - e.y_c) / e.B, -1.0, 1.0) + p_.lung_vessel_hu * lung_vessel(x);
  }
  switch (l) {
    case ts::kCostalCartilages: return 110;
    case ts::kSternum: return 420;
    case ts::kHeart: return 45;
    case ts::kLiver: return 60;
    case ts::kSpleen: return 50;
    case ts::kStomach: return 25;
    case ts::kSmallBowel: return 30;
    default: break;
  }
  if (!in_body(x)) return -1000;
  return body_depth(x) < 10 ? -90 : 45;  // subcutaneous fat, then muscle
}

}  // namespace pneuma::phantom
