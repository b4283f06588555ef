#include <algorithm>
#include <cmath>

#include "anatomy/completion/completion.h"
#include "core/gaussian_blur.h"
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
  for (const std::uint8_t lung : {schema::kLungLeft, schema::kLungRight}) {
    Volume<float> mask(labels.grid, 0.f);
    for (std::size_t v = 0; v < mask.data.size(); ++v) mask.data[v] = labels.data[v] == lung ? 1.f : 0.f;
    gaussian_blur(mask, sigma_mm);
    const std::vector<float>& f = mask.data;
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
