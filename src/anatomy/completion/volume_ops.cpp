#include "anatomy/completion/volume_ops.h"

#include <deque>

namespace pneuma::completion {

std::vector<char> mask_where(const LabelVolume& l, const std::function<bool(std::uint8_t)>& pred) {
  std::vector<char> m(l.data.size());
  for (std::size_t v = 0; v < m.size(); ++v) m[v] = pred(l.data[v]);
  return m;
}

Volume<float> distance_to_labels(const LabelVolume& l, const std::function<bool(std::uint8_t)>& pred) {
  return distance_to(l.grid, mask_where(l, pred));
}

std::vector<int> components(const Grid& g, const std::vector<char>& mask, std::vector<std::size_t>& sizes) {
  std::vector<int> comp(mask.size(), -1);
  sizes.clear();
  std::deque<std::size_t> q;
  for (std::size_t s = 0; s < mask.size(); ++s) {
    if (!mask[s] || comp[s] >= 0) continue;
    const int id = static_cast<int>(sizes.size());
    sizes.push_back(0);
    comp[s] = id;
    q.push_back(s);
    while (!q.empty()) {
      const std::size_t v = q.front();
      q.pop_front();
      ++sizes.back();
      const auto c = voxel_of(g, v);
      for (const auto& d : kFaces) {
        const int a = c[0] + d[0], b = c[1] + d[1], e = c[2] + d[2];
        if (!g.contains(a, b, e)) continue;
        const std::size_t n = g.index(a, b, e);
        if (mask[n] && comp[n] < 0) {
          comp[n] = id;
          q.push_back(n);
        }
      }
    }
  }
  return comp;
}

void fill_holes_axial(const Grid& g, std::vector<char>& mask) {
  const int nx = g.size[0], ny = g.size[1];
  std::vector<char> outside(static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny));
  std::deque<std::pair<int, int>> q;
  for (int k = 0; k < g.size[2]; ++k) {
    std::fill(outside.begin(), outside.end(), 0);
    auto push = [&](int i, int j) {
      const std::size_t s = static_cast<std::size_t>(j) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(i);
      if (outside[s] || mask[g.index(i, j, k)]) return;
      outside[s] = 1;
      q.emplace_back(i, j);
    };
    for (int i = 0; i < nx; ++i) {
      push(i, 0);
      push(i, ny - 1);
    }
    for (int j = 0; j < ny; ++j) {
      push(0, j);
      push(nx - 1, j);
    }
    while (!q.empty()) {
      const auto [i, j] = q.front();
      q.pop_front();
      if (i > 0) push(i - 1, j);
      if (i + 1 < nx) push(i + 1, j);
      if (j > 0) push(i, j - 1);
      if (j + 1 < ny) push(i, j + 1);
    }
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        if (!outside[static_cast<std::size_t>(j) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(i)]) mask[g.index(i, j, k)] = 1;
  }
}

}  // namespace pneuma::completion
