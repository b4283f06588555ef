#include <algorithm>
#include <cmath>

#include "anatomy/completion/completion.h"
#include "anatomy/completion/volume_ops.h"
#include "anatomy/label_schema.h"

namespace pneuma::completion {

std::vector<char> body_mask(const LabelVolume& labels, const Volume<float>* ct, const CompletionParams& p) {
  const Grid& g = labels.grid;
  std::vector<char> body(labels.data.size(), 0);
  if (ct) {
    // Tissue denser than the threshold, its largest piece, holes (the lungs) filled per slice.
    for (std::size_t v = 0; v < body.size(); ++v) body[v] = ct->data[v] > p.body_threshold_hu;
    std::vector<std::size_t> sizes;
    const auto comp = components(g, body, sizes);
    if (!sizes.empty()) {
      const int big = static_cast<int>(std::max_element(sizes.begin(), sizes.end()) - sizes.begin());
      for (std::size_t v = 0; v < body.size(); ++v) body[v] = comp[v] == big;
    }
  } else {
    // Without a CT: 15 mm around the labelled structures.
    const auto d = distance_to_labels(labels, [](std::uint8_t l) { return l != schema::kBackground; });
    for (std::size_t v = 0; v < body.size(); ++v) body[v] = d.data[v] <= 15;
  }
  for (std::size_t v = 0; v < body.size(); ++v) body[v] |= labels.data[v] != schema::kBackground;
  fill_holes_axial(g, body);
  return body;
}

void smooth_lungs(LabelVolume& labels, double sigma_mm) {
  // Nearest-neighbour resampling leaves stair steps whose size depends on the input grid; a
  // Gaussian-smoothed mask, thresholded at one half, gives the same surface whatever the
  // input spacing (and a shell of one voxel of the same volume). Voxels of other structures
  // are never taken.
  const Grid& g = labels.grid;
  for (const std::uint8_t lung : {schema::kLungLeft, schema::kLungRight}) {
    std::vector<float> f(labels.data.size());
    for (std::size_t v = 0; v < f.size(); ++v) f[v] = labels.data[v] == lung ? 1.f : 0.f;
    for (int axis = 0; axis < 3; ++axis) {
      const double s = sigma_mm / g.spacing[axis];
      const int r = std::max(1, static_cast<int>(std::ceil(3 * s)));
      std::vector<double> k(static_cast<std::size_t>(2 * r + 1));
      double total = 0;
      for (int i = -r; i <= r; ++i) total += (k[static_cast<std::size_t>(i + r)] = std::exp(-0.5 * i * i / (s * s)));
      for (auto& x : k) x /= total;
      std::vector<float> out(f.size());
      for (int kz = 0; kz < g.size[2]; ++kz)
        for (int j = 0; j < g.size[1]; ++j)
          for (int i = 0; i < g.size[0]; ++i) {
            int idx[3] = {i, j, kz};
            const int c = idx[axis];
            double acc = 0;
            for (int o = -r; o <= r; ++o) {
              idx[axis] = std::clamp(c + o, 0, g.size[static_cast<std::size_t>(axis)] - 1);
              acc += k[static_cast<std::size_t>(o + r)] * f[g.index(idx[0], idx[1], idx[2])];
            }
            out[g.index(i, j, kz)] = static_cast<float>(acc);
          }
      f.swap(out);
    }
    for (std::size_t v = 0; v < f.size(); ++v) {
      if (labels.data[v] == lung && f[v] < 0.5f) labels.data[v] = schema::kBackground;
      else if (labels.data[v] == schema::kBackground && f[v] >= 0.5f) labels.data[v] = lung;
    }
  }
}

void add_pleura(LabelVolume& labels, const CompletionParams& p) {
  // The pleural layer is the lungs' outermost shell, so it covers every lung surface: against
  // the chest wall, the diaphragm and the mediastinum alike.
  const Grid& g = labels.grid;
  for (int pass = 0; pass < std::max(1, p.pleura_voxels); ++pass) {
    std::vector<std::size_t> shell;
    for (std::size_t v = 0; v < labels.data.size(); ++v) {
      if (!schema::is_lung(labels.data[v])) continue;
      const auto c = voxel_of(g, v);
      for (const auto& d : kFaces) {
        const int a = c[0] + d[0], b = c[1] + d[1], e = c[2] + d[2];
        if (!g.contains(a, b, e) || !schema::is_lung(labels.at(a, b, e))) {
          shell.push_back(v);
          break;
        }
      }
    }
    for (std::size_t v : shell) labels.data[v] = labels.data[v] == schema::kLungLeft ? schema::kPleuraLeft : schema::kPleuraRight;
  }
}

void fill_soft_tissue(LabelVolume& labels, const std::vector<char>& body) {
  for (std::size_t v = 0; v < labels.data.size(); ++v)
    if (labels.data[v] == schema::kBackground && body[v]) labels.data[v] = schema::kSoftTissue;
}

}  // namespace pneuma::completion
