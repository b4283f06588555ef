#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <functional>
#include <limits>

#include "anatomy/completion/completion.h"
#include "anatomy/completion/volume_ops.h"
#include "anatomy/label_schema.h"
#include "core/convex_hull_2d.h"

namespace pneuma::completion {

namespace {

bool thoracic_content(std::uint8_t l) {
  return schema::is_lung(l) || l == schema::kPleuraLeft || l == schema::kPleuraRight || l == schema::kHeart;
}
// The zone of apposition keeps this far (mm) from the vertebrae, where the crura and the psoas
// lie beside the spine, not the rib cage [estimate: two vertebral half-widths].
constexpr double kAppositionSpineClearance = 20;

bool replaceable(std::uint8_t l) { return l == schema::kBackground || l == schema::kSoftTissue || l == schema::kAbdomen; }

// 2D morphology on a column mask by a disc of radius r (mm).
std::vector<char> dilate2d(const Grid& g, const std::vector<char>& m, double r) {
  const int nx = g.size[0], ny = g.size[1];
  std::vector<char> out(m.size(), 0);
  const int ri = static_cast<int>(std::ceil(r / g.spacing.x())), rj = static_cast<int>(std::ceil(r / g.spacing.y()));
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      if (!m[static_cast<std::size_t>(j * nx + i)]) continue;
      for (int dj = -rj; dj <= rj; ++dj)
        for (int di = -ri; di <= ri; ++di) {
          const int a = i + di, b = j + dj;
          if (a < 0 || b < 0 || a >= nx || b >= ny) continue;
          if (std::hypot(di * g.spacing.x(), dj * g.spacing.y()) <= r) out[static_cast<std::size_t>(b * nx + a)] = 1;
        }
    }
  return out;
}
std::vector<char> erode2d(const Grid& g, const std::vector<char>& m, double r) {
  std::vector<char> inv(m.size());
  for (std::size_t s = 0; s < m.size(); ++s) inv[s] = !m[s];
  auto d = dilate2d(g, inv, r);
  for (auto& x : d) x = !x;
  return d;
}

// How far each voxel lies inside the rib cage's inner surface (mm; NaN where no wall is found):
// per axial slice, about the centre of the convex hull of the rib and cartilage voxels within
// `slab` mm above or below it (a slice alone cuts too few ribs for a steady centre), the wall's
// inner radius in each direction is the least radius of the slice's own rib and cartilage voxels
// there; across an interspace (none in the slice, some within twice the slab above and below: an
// interspace as wide as the intercostal sheets' widest, 30 mm) it runs linearly from the rib above
// to the rib below. Below the lowest rib or cartilage of a direction,
// or above the highest, there is no wall. A voxel's depth is the wall's radius less its own: zero
// or below, it is in the wall or outside it (the labels' abdomen reaches between and around the
// lower ribs to the skin).
std::vector<double> depth_inside_rib_cage(const LabelVolume& labels, const std::function<bool(std::uint8_t)>& is_cage, double slab) {
  const Grid& g = labels.grid;
  const int nx = g.size[0], ny = g.size[1], nz = g.size[2];
  constexpr int kBins = 360;
  constexpr double kPi = 3.14159265358979323846;
  constexpr double kNone = std::numeric_limits<double>::infinity();
  std::vector<std::vector<Eigen::Vector2d>> per_slice(static_cast<std::size_t>(nz));
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        if (is_cage(labels.at(i, j, k))) per_slice[static_cast<std::size_t>(k)].emplace_back(i * g.spacing.x(), j * g.spacing.y());
  const int dk = static_cast<int>(std::ceil(slab / g.spacing.z()));
  std::vector<Eigen::Vector2d> centre(static_cast<std::size_t>(nz));
  std::vector<char> has_centre(static_cast<std::size_t>(nz), 0);
  for (int k = 0; k < nz; ++k) {
    std::vector<Eigen::Vector2d> pts;
    for (int q = std::max(0, k - dk); q <= std::min(nz - 1, k + dk); ++q)
      pts.insert(pts.end(), per_slice[static_cast<std::size_t>(q)].begin(), per_slice[static_cast<std::size_t>(q)].end());
    const auto hull = convex_hull_2d(pts);
    if (hull.size() < 3) continue;
    Eigen::Vector2d c = Eigen::Vector2d::Zero();
    for (const auto& h : hull) c += h / static_cast<double>(hull.size());
    centre[static_cast<std::size_t>(k)] = c;
    has_centre[static_cast<std::size_t>(k)] = 1;
  }
  auto bin_of = [&](const Eigen::Vector2d& d) {
    const double a = std::atan2(d.y(), d.x());
    return std::clamp(static_cast<int>(std::floor((a + kPi) / (2 * kPi) * kBins)), 0, kBins - 1);
  };
  // per slice and direction: the least radius of the slice's own cage voxels, about the slice's centre
  std::vector<std::array<double, kBins>> own(static_cast<std::size_t>(nz));
  for (int k = 0; k < nz; ++k) {
    auto& row = own[static_cast<std::size_t>(k)];
    row.fill(kNone);
    if (!has_centre[static_cast<std::size_t>(k)]) continue;
    const Eigen::Vector2d& c = centre[static_cast<std::size_t>(k)];
    // each voxel covers the directions of its footprint (its half-diagonal seen from the centre)
    const double half_width = 0.5 * std::hypot(g.spacing.x(), g.spacing.y());
    for (const auto& q : per_slice[static_cast<std::size_t>(k)]) {
      const Eigen::Vector2d d = q - c;
      const double r = d.norm();
      const int b = bin_of(d);
      const int spread = static_cast<int>(std::ceil(std::atan2(half_width, std::max(r, half_width)) / (2 * kPi) * kBins));
      for (int o = -spread; o <= spread; ++o) {
        auto& x = row[static_cast<std::size_t>((b + o + kBins) % kBins)];
        x = std::min(x, r);
      }
    }
  }
  std::vector<double> depth(labels.data.size(), std::numeric_limits<double>::quiet_NaN());
  for (int k = 0; k < nz; ++k) {
    if (!has_centre[static_cast<std::size_t>(k)]) continue;
    std::array<double, kBins> wall;
    for (int b = 0; b < kBins; ++b) {
      double r = own[static_cast<std::size_t>(k)][static_cast<std::size_t>(b)];
      if (r == kNone) {
        int above = -1, below = -1;
        for (int q = k + 1; q <= std::min(nz - 1, k + 2 * dk) && above < 0; ++q)
          if (own[static_cast<std::size_t>(q)][static_cast<std::size_t>(b)] != kNone) above = q;
        for (int q = k - 1; q >= std::max(0, k - 2 * dk) && below < 0; --q)
          if (own[static_cast<std::size_t>(q)][static_cast<std::size_t>(b)] != kNone) below = q;
        if (above >= 0 && below >= 0) {
          const double t = static_cast<double>(k - below) / (above - below);
          r = (1 - t) * own[static_cast<std::size_t>(below)][static_cast<std::size_t>(b)] + t * own[static_cast<std::size_t>(above)][static_cast<std::size_t>(b)];
        }
      }
      wall[static_cast<std::size_t>(b)] = r;
    }
    const Eigen::Vector2d& c = centre[static_cast<std::size_t>(k)];
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const Eigen::Vector2d d = Eigen::Vector2d(i * g.spacing.x(), j * g.spacing.y()) - c;
        const double r = wall[static_cast<std::size_t>(bin_of(d))];
        if (r != kNone) depth[g.index(i, j, k)] = r - d.norm();
      }
  }
  return depth;
}

// The sheet's heights (voxel k, per column) carried from its rim down to its ventral insertion,
// the costal margin: the xiphoid (the sternum) and the cartilages of ribs 7-10, each column's
// lowest voxel of them an insertion point. A column between the rim and the margin takes its
// height on the straight line from its nearest insertion point (within `reach` mm) through it to
// the rim behind it. The ray must meet the sheet beyond the column, not before it.
nlohmann::json bridge_to_costal_margin(const LabelVolume& labels, const std::vector<char>& body, std::vector<char>& domain, std::vector<double>& h,
                                       double reach) {
  const Grid& g = labels.grid;
  const int nx = g.size[0], ny = g.size[1], nz = g.size[2];
  const std::size_t ncol = static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny);
  nlohmann::json report;
  if (reach <= 0) {
    report["built"] = false;
    report["why"] = "diaphragm_sternal_reach is 0";
    return report;
  }
  std::array<bool, 256> margin_label{};
  margin_label[schema::kSternum] = true;
  for (int side : {1, -1})
    for (int k = 7; k <= 10; ++k) margin_label[schema::cartilage(side, k)] = true;
  std::vector<int> lowest(ncol, -1);  // per column: the lowest margin voxel
  bool sternum = false;
  for (int k = nz - 1; k >= 0; --k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        if (const std::uint8_t l = labels.at(i, j, k); margin_label[l]) {
          lowest[static_cast<std::size_t>(j * nx + i)] = k;
          sternum |= l == schema::kSternum;
        }
  struct Insertion {
    Eigen::Vector2d at;
    double height;
  };
  std::vector<Insertion> insertions;
  for (std::size_t c = 0; c < ncol; ++c)
    if (lowest[c] >= 0 && !domain[c])
      insertions.push_back({Eigen::Vector2d(static_cast<double>(c % static_cast<std::size_t>(nx)), static_cast<double>(c / static_cast<std::size_t>(nx))),
                            lowest[c] + 1.0});  // the sheet's top voxel then lies just under it
  if (!sternum || insertions.empty()) {
    report["built"] = false;
    report["why"] = !sternum ? "no sternum" : "the sheet already reaches under the costal margin";
    return report;
  }
  const double reach_vox = reach / g.spacing.x(), step = 0.5;
  std::vector<std::pair<std::size_t, double>> added;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const std::size_t s = static_cast<std::size_t>(j * nx + i);
      if (domain[s]) continue;
      const Eigen::Vector2d x(i, j);
      const Insertion* from = nullptr;
      double best = reach_vox;
      for (const auto& in : insertions)
        if (const double d = (x - in.at).norm(); d <= best) {
          best = d;
          from = &in;
        }
      if (!from) continue;
      if (best < 1e-9) {
        added.emplace_back(s, from->height);
        continue;
      }
      if (!body[g.index(i, j, std::clamp(static_cast<int>(from->height) - 1, 0, nz - 1))]) continue;
      const Eigen::Vector2d dir = (x - from->at) / best;
      double hit_at = -1, hit_h = 0;
      for (double t = step; t <= reach_vox; t += step) {
        const int a = static_cast<int>(std::lround(from->at.x() + t * dir.x())), b = static_cast<int>(std::lround(from->at.y() + t * dir.y()));
        if (a < 0 || b < 0 || a >= nx || b >= ny) break;
        const std::size_t c = static_cast<std::size_t>(b * nx + a);
        if (domain[c] && h[c] >= 0) {
          if (t < best) break;  // the sheet lies between the insertion and this column
          hit_at = t;
          hit_h = h[c];
          break;
        }
      }
      if (hit_at < 0) continue;
      added.emplace_back(s, from->height + (hit_h - from->height) * best / hit_at);
    }
  for (const auto& [s, height] : added) {
    domain[s] = 1;
    h[s] = height;
  }
  report["built"] = true;
  report["columns"] = added.size();
  report["insertion_columns"] = insertions.size();
  return report;
}

}  // namespace

nlohmann::json add_diaphragm_and_abdomen(LabelVolume& labels, const std::vector<char>& body, const CompletionParams& p) {
  const Grid& g = labels.grid;
  const int nx = g.size[0], ny = g.size[1], nz = g.size[2];
  const std::size_t ncol = static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny);
  nlohmann::json report;
  // 1. The lowest thoracic voxel of every column: the lung bases and the heart's underside.
  std::vector<double> base(ncol, -1);
  std::vector<char> footprint(ncol, 0), heart_fp(ncol, 0);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      for (int k = 0; k < nz; ++k) {
        const std::uint8_t l = labels.at(i, j, k);
        if (thoracic_content(l)) {
          base[static_cast<std::size_t>(j * nx + i)] = k;
          footprint[static_cast<std::size_t>(j * nx + i)] = 1;
          if (l == schema::kHeart) heart_fp[static_cast<std::size_t>(j * nx + i)] = 1;
          break;
        }
      }
  if (std::none_of(footprint.begin(), footprint.end(), [](char c) { return c; })) {
    report["built"] = false;
    report["why"] = "no lungs or heart to rest on";
    return report;
  }
  // 2. The sheet's extent: the footprint closed (gaps between lungs and heart) and grown to the wall.
  std::vector<char> domain = erode2d(g, dilate2d(g, footprint, 30), 30);
  for (std::size_t s = 0; s < ncol; ++s) domain[s] |= footprint[s];
  domain = dilate2d(g, domain, p.diaphragm_margin);
  // 3. Heights where no lung or heart is above (the mediastinum, the rim): the lowest known
  // base within 30 mm, so the sheet runs under the lungs' deepest edges and never rises into
  // the mediastinum.
  std::vector<double> h = base;
  {
    const int ri = static_cast<int>(std::ceil(30 / g.spacing.x())), rj = static_cast<int>(std::ceil(30 / g.spacing.y()));
    // Under the heart alone, the sheet is no higher than the lung bases around: where the
    // heart's underside curves up (dorsally, at its edges) the mediastinum lies between them.
    std::vector<double> lung_base(ncol, -1);
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        for (int k = 0; k < nz; ++k) {
          const std::uint8_t l = labels.at(i, j, k);
          if (schema::is_lung(l) || l == schema::kPleuraLeft || l == schema::kPleuraRight) {
            lung_base[static_cast<std::size_t>(j * nx + i)] = k;
            break;
          }
        }
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const std::size_t s = static_cast<std::size_t>(j * nx + i);
        if (!footprint[s] || lung_base[s] >= 0) continue;
        for (int dj = -rj; dj <= rj; ++dj)
          for (int di = -ri; di <= ri; ++di) {
            const int a = i + di, b = j + dj;
            if (a < 0 || b < 0 || a >= nx || b >= ny) continue;
            const double lb = lung_base[static_cast<std::size_t>(b * nx + a)];
            if (lb >= 0 && lb < h[s]) h[s] = lb;
          }
      }
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const std::size_t s = static_cast<std::size_t>(j * nx + i);
        if (!domain[s] || footprint[s]) continue;
        double low = -1;
        for (int dj = -rj; dj <= rj; ++dj)
          for (int di = -ri; di <= ri; ++di) {
            const int a = i + di, b = j + dj;
            if (a < 0 || b < 0 || a >= nx || b >= ny) continue;
            const std::size_t t = static_cast<std::size_t>(b * nx + a);
            if (footprint[t] && (low < 0 || h[t] < low)) low = h[t];
          }
        h[s] = low;
      }
    // what is still unknown takes the nearest known height
    std::deque<std::size_t> q;
    for (std::size_t s = 0; s < ncol; ++s)
      if (domain[s] && h[s] >= 0) q.push_back(s);
    while (!q.empty()) {
      const std::size_t s = q.front();
      q.pop_front();
      const int i = static_cast<int>(s % static_cast<std::size_t>(nx)), j = static_cast<int>(s / static_cast<std::size_t>(nx));
      const int nb[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
      for (const auto& d : nb) {
        const int a = i + d[0], b = j + d[1];
        if (a < 0 || b < 0 || a >= nx || b >= ny) continue;
        const std::size_t t = static_cast<std::size_t>(b * nx + a);
        if (domain[t] && h[t] < 0) {
          h[t] = h[s];
          q.push_back(t);
        }
      }
    }
  }
  // 3b. The ventral insertion: the sheet's ventral rim, laid under the lung bases, stops short
  // of the xiphoid and the costal margin, which lie lower and further forward, so the sheet
  // would end free in the soft tissue (and fold when it contracts). It is carried down to them.
  const nlohmann::json sternal = bridge_to_costal_margin(labels, body, domain, h, p.diaphragm_sternal_reach);
  // 4. The sheet below those heights.
  const int thick = std::max(2, static_cast<int>(std::lround(p.diaphragm_thickness / g.spacing.z())));
  std::vector<int> sheet_top(ncol, -1);
  std::size_t sheet_voxels = 0;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const std::size_t s = static_cast<std::size_t>(j * nx + i);
      if (!domain[s] || h[s] < 0) continue;
      const int top = static_cast<int>(std::floor(h[s])) - 1;
      sheet_top[s] = top;
      for (int k = top; k > top - thick && k >= 0; --k) {
        const std::size_t v = g.index(i, j, k);
        if (!body[v] || !replaceable(labels.data[v])) continue;
        labels.data[v] = schema::kDiaphragmCostal;
        ++sheet_voxels;
      }
    }
  // 5. Crura: beside the lumbar vertebrae (right L1-L3, left L1-L2), ventral to their centre,
  // below the sheet.
  std::size_t crural = 0;
  {
    std::vector<char> lumbar(labels.data.size(), 0);
    std::vector<int> slice_level(static_cast<std::size_t>(nz), 0);  // which of L1-L3 a slice cuts
    std::vector<std::map<int, std::size_t>> per_slice(static_cast<std::size_t>(nz));
    std::map<int, std::pair<double, double>> y_acc;
    for (std::size_t v = 0; v < labels.data.size(); ++v) {
      const std::uint8_t l = labels.data[v];
      if (l < schema::vertebra(13) || l > schema::vertebra(15)) continue;
      lumbar[v] = 1;
      const auto c = voxel_of(g, v);
      ++per_slice[static_cast<std::size_t>(c[2])][l - 19];
      auto& a = y_acc[l - 19];
      a.first += g.point(c[0], c[1], c[2]).y();
      a.second += 1;
    }
    for (int k = 0; k < nz; ++k) {
      std::size_t best = 0;
      for (const auto& [L, n] : per_slice[static_cast<std::size_t>(k)])
        if (n > best) {
          best = n;
          slice_level[static_cast<std::size_t>(k)] = L;
        }
    }
    if (!y_acc.empty()) {
      const auto d = distance_to(g, lumbar);
      for (std::size_t v = 0; v < labels.data.size(); ++v) {
        if (d.data[v] > p.crus_reach || !body[v] || !replaceable(labels.data[v])) continue;
        const auto c = voxel_of(g, v);
        const int level = slice_level[static_cast<std::size_t>(c[2])];
        if (level == 0) continue;
        const Eigen::Vector3d x = g.point(c[0], c[1], c[2]);
        if (x.x() > 0 && level > 14) continue;  // the left crus reaches L2 only
        const auto& a = y_acc[level];
        if (x.y() > a.first / a.second) continue;  // ventral half only
        const std::size_t s = static_cast<std::size_t>(c[1] * nx + c[0]);
        if (sheet_top[s] >= 0 && c[2] > sheet_top[s]) continue;
        labels.data[v] = schema::kDiaphragmCrural;
        ++crural;
      }
    }
  }
  // 6. Central tendon: the sheet columns nearest its centre (under the heart, else ventral-central).
  Eigen::Vector2d centre(0, 0);
  {
    double n = 0, ymin = 1e30, ymax = -1e30;
    bool heart = std::any_of(heart_fp.begin(), heart_fp.end(), [](char c) { return c; });
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const std::size_t s = static_cast<std::size_t>(j * nx + i);
        if (!(heart ? heart_fp[s] : domain[s])) continue;
        const auto pt = g.point(i, j, 0);
        centre += Eigen::Vector2d(pt.x(), pt.y());
        ++n;
        ymin = std::min(ymin, pt.y());
        ymax = std::max(ymax, pt.y());
      }
    centre /= std::max(1.0, n);
    if (!heart) centre.y() -= 0.2 * (ymax - ymin);
  }
  std::vector<std::pair<double, std::size_t>> cols;
  for (std::size_t s = 0; s < ncol; ++s)
    if (sheet_top[s] >= 0) {
      const int i = static_cast<int>(s % static_cast<std::size_t>(nx)), j = static_cast<int>(s / static_cast<std::size_t>(nx));
      const auto pt = g.point(i, j, 0);
      cols.emplace_back(std::hypot(pt.x() - centre.x(), pt.y() - centre.y()), s);
    }
  std::sort(cols.begin(), cols.end());
  const std::size_t n_tendon = static_cast<std::size_t>(p.central_tendon_fraction * static_cast<double>(cols.size()));
  std::size_t tendon = 0;
  for (std::size_t c = 0; c < n_tendon; ++c) {
    const std::size_t s = cols[c].second;
    const int i = static_cast<int>(s % static_cast<std::size_t>(nx)), j = static_cast<int>(s / static_cast<std::size_t>(nx));
    for (int k = sheet_top[s]; k > sheet_top[s] - thick && k >= 0; --k)
      if (labels.at(i, j, k) == schema::kDiaphragmCostal) {
        labels.at(i, j, k) = schema::kCentralTendon;
        ++tendon;
      }
  }
  // 7. The abdomen: what lies below the sheet inside the body (away from the skin), and the
  // abdominal organs the segmentation named.
  const auto skin = distance_to(g, [&] {
    std::vector<char> out(labels.data.size());
    for (std::size_t v = 0; v < out.size(); ++v) out[v] = !body[v];
    return out;
  }());
  int lowest_sheet = nz;
  for (std::size_t s = 0; s < ncol; ++s)
    if (sheet_top[s] >= 0) lowest_sheet = std::min(lowest_sheet, sheet_top[s] - thick);
  std::size_t abdomen = 0;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const std::size_t v = g.index(i, j, k);
        std::uint8_t& l = labels.data[v];
        if (!body[v] || !(l == schema::kBackground || l == schema::kSoftTissue || l == schema::kAbdomen)) continue;
        const std::size_t s = static_cast<std::size_t>(j * nx + i);
        const bool below_sheet = sheet_top[s] >= 0 ? k <= sheet_top[s] - thick : k < lowest_sheet;
        if (below_sheet && (l == schema::kAbdomen || skin.data[v] >= 15)) {
          l = schema::kAbdomen;
          ++abdomen;
        } else if (l == schema::kAbdomen) {
          l = schema::kSoftTissue;  // an organ above the sheet (should not happen): soft tissue
        }
      }
  // 8. Where the lung base is steep (the costophrenic recesses) the abdomen of one column can
  // touch the lung of the next: those abdomen voxels, and the next layers behind them up to the
  // sheet's thickness, become diaphragm, so the sheet is closed.
  std::size_t closed = 0;
  std::vector<char> fresh(labels.data.size(), 0);
  for (int pass = 0; pass < thick; ++pass) {
    std::vector<std::size_t> turn;
    for (std::size_t v = 0; v < labels.data.size(); ++v) {
      if (labels.data[v] != schema::kAbdomen) continue;
      const auto c = voxel_of(g, v);
      for (const auto& d : kFaces) {
        const int a = c[0] + d[0], b = c[1] + d[1], e = c[2] + d[2];
        if (!g.contains(a, b, e)) continue;
        const std::size_t n = g.index(a, b, e);
        if ((pass == 0 && thoracic_content(labels.data[n])) || (pass > 0 && fresh[n] == pass)) {
          turn.push_back(v);
          break;
        }
      }
    }
    for (std::size_t v : turn) {
      labels.data[v] = schema::kDiaphragmCostal;
      fresh[v] = static_cast<char>(pass + 1);
    }
    closed += turn.size();
    abdomen -= turn.size();
  }
  // 9. The zone of apposition (diaphragm_apposition_reach > 0): below the costophrenic angle the
  // diaphragm lines the inner surface of the lower rib cage down to its insertion on the ribs
  // and their cartilages, so that its fibres there run craniocaudally along the wall and their
  // shortening pulls the dome down like a piston (De Troyer & Wilson 2016; ANATOMY.md: about
  // 30 % of the inner rib-cage area). Here: the abdomen's outer layer, diaphragm_apposition_thickness
  // deep, wherever a rib or a cartilage is within the reach (which spans the interspaces between
  // them), away from the spine (the crura's side), above the lowest rib or cartilage of its
  // direction. It ends by itself at the costal margin, below which the abdomen meets the
  // abdominal wall, not the ribs. The abdomen between and around the lower ribs, out to the skin,
  // is the wall's first.
  std::size_t apposition = 0, wall = 0;
  if (p.diaphragm_apposition_reach > 0) {
    const auto is_cage = [](std::uint8_t l) { return schema::is_rib(l) || schema::is_cartilage(l); };
    const auto cage = distance_to_labels(labels, is_cage);
    const auto spine = distance_to_labels(labels, [](std::uint8_t l) { return schema::is_vertebra(l); });
    const auto depth = depth_inside_rib_cage(labels, is_cage, p.diaphragm_apposition_reach);
    // the abdomen between and around the lower ribs (a voxel or more out from their inner surface)
    // is the wall's: intercostal and abdominal-wall muscle and fat, not the abdomen's contents. A
    // voxel of tolerance: an oblique rib's innermost voxel in a direction can lie beside the voxels
    // that touch its inner face, which must not leave a gap between the rib and the zone
    const double voxel = g.spacing.maxCoeff();
    for (std::size_t v = 0; v < labels.data.size(); ++v)
      if (labels.data[v] == schema::kAbdomen && cage.data[v] <= p.diaphragm_apposition_reach && std::isfinite(depth[v]) && depth[v] <= -voxel) {
        labels.data[v] = schema::kSoftTissue;
        ++wall;
      }
    // the zone: the abdomen's outer layer, as thick as the zone, along the wall's inner surface
    const auto outside = distance_to_labels(labels, [](std::uint8_t l) { return l != schema::kAbdomen; });
    for (std::size_t v = 0; v < labels.data.size(); ++v) {
      if (labels.data[v] != schema::kAbdomen || cage.data[v] > p.diaphragm_apposition_reach || !std::isfinite(depth[v])) continue;
      if (outside.data[v] > p.diaphragm_apposition_thickness || spine.data[v] <= kAppositionSpineClearance) continue;
      labels.data[v] = schema::kDiaphragmApposition;
      ++apposition;
    }
    abdomen -= apposition + wall;
  }
  report["built"] = true;
  report["apposition_voxels"] = apposition;
  report["apposition_wall_voxels"] = wall;
  report["closing_voxels"] = closed;
  report["sheet_columns"] = cols.size();
  report["thickness_voxels"] = thick;
  report["costal_voxels"] = sheet_voxels - tendon;
  report["central_tendon_voxels"] = tendon;
  report["crural_voxels"] = crural;
  report["sternal_part"] = sternal;
  report["abdomen_voxels"] = abdomen;
  return report;
}

}  // namespace pneuma::completion
