#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "anatomy/completion/completion.h"
#include "anatomy/completion/volume_ops.h"
#include "anatomy/label_schema.h"

namespace pneuma::completion {

namespace {

struct Box {
  std::array<int, 3> lo{0, 0, 0}, hi{-1, -1, -1};
  bool empty() const { return hi[0] < lo[0]; }
};

// Mean of `value` over `mask` voxels in a cube of half-width r (box sums along each axis).
std::vector<float> local_mean(const Grid& g, const std::vector<float>& value, const std::vector<char>& mask, int r) {
  std::vector<double> sum(value.size()), cnt(value.size());
  for (std::size_t v = 0; v < value.size(); ++v) {
    sum[v] = mask[v] ? value[v] : 0;
    cnt[v] = mask[v] ? 1 : 0;
  }
  std::vector<double> ts(value.size()), tc(value.size());
  for (int axis = 0; axis < 3; ++axis) {
    for (int k = 0; k < g.size[2]; ++k)
      for (int j = 0; j < g.size[1]; ++j)
        for (int i = 0; i < g.size[0]; ++i) {
          int idx[3] = {i, j, k};
          const int c = idx[axis];
          double s = 0, n = 0;
          for (int o = std::max(0, c - r); o <= std::min(g.size[static_cast<std::size_t>(axis)] - 1, c + r); ++o) {
            idx[axis] = o;
            s += sum[g.index(idx[0], idx[1], idx[2])];
            n += cnt[g.index(idx[0], idx[1], idx[2])];
          }
          ts[g.index(i, j, k)] = s;
          tc[g.index(i, j, k)] = n;
        }
    sum.swap(ts);
    cnt.swap(tc);
  }
  std::vector<float> out(value.size());
  for (std::size_t v = 0; v < out.size(); ++v) out[v] = cnt[v] > 0 ? static_cast<float>(sum[v] / cnt[v]) : 0.f;
  return out;
}

bool free_voxel(std::uint8_t l) { return l == schema::kBackground || l == schema::kSoftTissue; }

}  // namespace

nlohmann::json add_intercostals(LabelVolume& labels, const std::vector<char>& body, const CompletionParams& p) {
  const Grid& g = labels.grid;
  nlohmann::json report = nlohmann::json::object();
  // Depth below the inner chest wall: the distance to the lungs; without lungs (a partial
  // segmentation), the depth below the skin counted inwards.
  const bool have_lungs = std::any_of(labels.data.begin(), labels.data.end(), [](std::uint8_t l) { return schema::is_lung(l); });
  Volume<float> d_lung;
  if (have_lungs) {
    d_lung = distance_to_labels(labels, [](std::uint8_t l) {
      return schema::is_lung(l) || l == schema::kPleuraLeft || l == schema::kPleuraRight;
    });
  } else {
    std::vector<char> outside(body.size());
    for (std::size_t v = 0; v < body.size(); ++v) outside[v] = !body[v];
    d_lung = distance_to(g, outside);
    for (auto& d : d_lung.data) d = 1000.f - d;
  }
  report["depth_reference"] = have_lungs ? "lungs" : "skin (no lungs)";
  const Volume<float> d_vert = distance_to_labels(labels, [](std::uint8_t l) { return schema::is_vertebra(l); });
  const bool have_vertebrae = std::any_of(labels.data.begin(), labels.data.end(), [](std::uint8_t l) { return schema::is_vertebra(l); });
  // Bounding boxes of each rib with its cartilage.
  std::map<std::uint8_t, Box> boxes;
  for (std::size_t v = 0; v < labels.data.size(); ++v) {
    const std::uint8_t l = labels.data[v];
    if (!schema::is_rib(l) && !schema::is_cartilage(l)) continue;
    const auto info = schema::describe(l);
    Box& b = boxes[schema::rib(info->side, info->index)];
    const auto c = voxel_of(g, v);
    if (b.empty()) {
      b.lo = c;
      b.hi = c;
    }
    for (int a = 0; a < 3; ++a) {
      b.lo[static_cast<std::size_t>(a)] = std::min(b.lo[static_cast<std::size_t>(a)], c[static_cast<std::size_t>(a)]);
      b.hi[static_cast<std::size_t>(a)] = std::max(b.hi[static_cast<std::size_t>(a)], c[static_cast<std::size_t>(a)]);
    }
  }
  const double H = p.external_thickness + p.internal_thickness;
  const double split = (p.internal_thickness - p.external_thickness) / 2;
  for (int side : {1, -1})
    for (int k = 1; k <= 11; ++k) {
      const std::uint8_t ra = schema::rib(side, k), rb = schema::rib(side, k + 1);
      if (!boxes.count(ra) || !boxes.count(rb)) continue;
      // Work in the box around both ribs, grown by the reach.
      Box box;
      const int grow = static_cast<int>(std::ceil(p.intercostal_reach / g.spacing.minCoeff()));
      for (int a = 0; a < 3; ++a) {
        const std::size_t A = static_cast<std::size_t>(a);
        box.lo[A] = std::max(0, std::min(boxes[ra].lo[A], boxes[rb].lo[A]) - grow);
        box.hi[A] = std::min(g.size[A] - 1, std::max(boxes[ra].hi[A], boxes[rb].hi[A]) + grow);
      }
      Grid sub;
      for (int a = 0; a < 3; ++a) sub.size[static_cast<std::size_t>(a)] = box.hi[static_cast<std::size_t>(a)] - box.lo[static_cast<std::size_t>(a)] + 1;
      sub.spacing = g.spacing;
      sub.origin = g.point(box.lo[0], box.lo[1], box.lo[2]);
      // Visits every voxel of the box with its index there (v) and in the whole volume (gv).
      auto each_voxel = [&](const std::function<void(int, int, int, std::size_t, std::size_t)>& f) {
        for (int kk = 0; kk < sub.size[2]; ++kk)
          for (int j = 0; j < sub.size[1]; ++j)
            for (int i = 0; i < sub.size[0]; ++i)
              f(i, j, kk, sub.index(i, j, kk), g.index(i + box.lo[0], j + box.lo[1], kk + box.lo[2]));
      };
      auto sub_mask = [&](const std::function<bool(std::uint8_t)>& pred) {
        std::vector<char> m(sub.voxel_count());
        each_voxel([&](int, int, int, std::size_t v, std::size_t gv) { m[v] = pred(labels.data[gv]); });
        return m;
      };
      const std::uint8_t ca = schema::cartilage(side, k), cb = schema::cartilage(side, k + 1);
      const auto bone_a = distance_to(sub, sub_mask([&](std::uint8_t l) { return l == ra; }));
      const auto cart_a = distance_to(sub, sub_mask([&](std::uint8_t l) { return l == ca; }));
      const auto bone_b = distance_to(sub, sub_mask([&](std::uint8_t l) { return l == rb; }));
      const auto cart_b = distance_to(sub, sub_mask([&](std::uint8_t l) { return l == cb; }));
      const auto other = distance_to(sub, sub_mask([&](std::uint8_t l) {
        if (!schema::is_rib(l) && !schema::is_cartilage(l)) return false;
        return l != ra && l != rb && l != ca && l != cb;
      }));
      // The rib layer's depth below the lungs, locally: the mean lung distance of the two ribs'
      // voxels nearby. The sheet is the band of that depth between the ribs: where the nearest
      // points of the two ribs lie on opposite sides (their distance gradients oppose).
      std::vector<char> rib_voxels(sub.voxel_count(), 0);
      std::vector<float> depth(sub.voxel_count(), 0.f);
      each_voxel([&](int, int, int, std::size_t v, std::size_t gv) {
        depth[v] = d_lung.data[gv];
        rib_voxels[v] = bone_a.data[v] == 0 || bone_b.data[v] == 0 || cart_a.data[v] == 0 || cart_b.data[v] == 0;
      });
      const auto layer_mid = local_mean(sub, depth, rib_voxels, static_cast<int>(std::ceil(8.0 / g.spacing.minCoeff())));
      auto grad = [&](const Volume<float>& f, const Volume<float>& f2, int i, int j, int kk) {
        Eigen::Vector3d out;
        const int c[3] = {i, j, kk};
        for (int a = 0; a < 3; ++a) {
          int lo[3] = {c[0], c[1], c[2]}, hi[3] = {c[0], c[1], c[2]};
          lo[a] = std::max(0, c[a] - 1);
          hi[a] = std::min(sub.size[static_cast<std::size_t>(a)] - 1, c[a] + 1);
          const std::size_t L = sub.index(lo[0], lo[1], lo[2]), Hh = sub.index(hi[0], hi[1], hi[2]);
          out[a] = (std::min(f.data[Hh], f2.data[Hh]) - std::min(f.data[L], f2.data[L])) / std::max(1, hi[a] - lo[a]);
        }
        return out;
      };
      std::vector<char> sheet(sub.voxel_count(), 0);
      std::size_t n_too_wide = 0;
      std::vector<float> mid(sub.voxel_count(), 0.f);
      each_voxel([&](int i, int j, int kk, std::size_t v, std::size_t gv) {
        if (!body[gv] || !free_voxel(labels.data[gv])) return;
        const float da = std::min(bone_a.data[v], cart_a.data[v]), db = std::min(bone_b.data[v], cart_b.data[v]);
        if (std::max(da, db) > p.intercostal_reach || other.data[v] <= std::max(da, db)) return;
        // across a wide gap the two ribs' nearest points are different arcs of the cage (rib 1's
        // front and back over the lung apex), not the two edges of one interspace; between the
        // cartilages (the first interspace at the sternum is wide) the gap is what it is
        const bool on_cartilages = cart_a.data[v] < bone_a.data[v] && cart_b.data[v] < bone_b.data[v];
        if (!on_cartilages && da + db > p.intercostal_gap_max) {
          ++n_too_wide;
          return;
        }
        if (std::abs(depth[v] - layer_mid[v]) > 0.5 * H) return;
        const Eigen::Vector3d ga = grad(bone_a, cart_a, i, j, kk), gb = grad(bone_b, cart_b, i, j, kk);
        if (ga.norm() < 1e-6 || gb.norm() < 1e-6 || ga.dot(gb) / (ga.norm() * gb.norm()) > -0.3) return;
        sheet[v] = 1;
        mid[v] = layer_mid[v];
      });
      std::size_t n_ext = 0, n_int = 0, n_para = 0, n_membrane = 0;
      each_voxel([&](int, int, int, std::size_t v, std::size_t gv) {
        if (!sheet[v]) return;
        const bool inner = depth[v] < mid[v] + split;
        const bool between_cartilages = cart_a.data[v] < bone_a.data[v] && cart_b.data[v] < bone_b.data[v];
        const double dv = have_vertebrae ? d_vert.data[gv] : 1e9;
        std::uint8_t l = schema::kSoftTissue;  // a membrane
        if (inner) {
          if (between_cartilages && k <= 6) l = schema::parasternal_intercostal(side, k);
          else if (dv >= p.internal_dorsal_limit) l = schema::internal_intercostal(side, k);
        } else if (!between_cartilages && dv >= p.external_dorsal_limit) {
          l = schema::external_intercostal(side, k);
        }
        labels.data[gv] = l;
        if (l == schema::kSoftTissue) ++n_membrane;
        else if (schema::describe(l)->tissue == schema::Tissue::ExternalIntercostal) ++n_ext;
        else if (schema::describe(l)->tissue == schema::Tissue::InternalIntercostal) ++n_int;
        else ++n_para;
      });
      report[fmt::format("{}_{}", side > 0 ? "left" : "right", k)] = {
          {"external_voxels", n_ext}, {"internal_voxels", n_int}, {"parasternal_voxels", n_para}, {"membrane_voxels", n_membrane}, {"too_wide_voxels", n_too_wide}};
    }
  return report;
}

}  // namespace pneuma::completion
