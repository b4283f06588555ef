#include "anatomy/phantom/phantom_render.h"

#include <cmath>

#include "anatomy/phantom/phantom_checks.h"
#include "core/gaussian_blur.h"
#include "core/parallel.h"
#include "core/splitmix.h"
#include "core/progress.h"

namespace pneuma::phantom {

double gaussian_noise(std::uint64_t seed, std::uint64_t stream, std::uint64_t index) {
  const std::uint64_t a = splitmix64(seed * 0x100000001B3ULL ^ splitmix64(stream) ^ splitmix64(index * 2 + 1));
  const std::uint64_t b = splitmix64(a);
  const double u1 = (static_cast<double>(a >> 11) + 0.5) / 9007199254740992.0;
  const double u2 = (static_cast<double>(b >> 11) + 0.5) / 9007199254740992.0;
  return std::sqrt(-2 * std::log(u1)) * std::cos(6.283185307179586 * u2);  // Box-Muller
}

Grid phantom_grid(const ThoraxModel& model, double spacing) {
  Grid g;
  const double m = model.params().margin;
  const Vec3 lo = model.box_min() - Vec3::Constant(m), hi = model.box_max() + Vec3::Constant(m);
  for (int a = 0; a < 3; ++a) {
    // Snap the origin to the spacing so that grids of one phantom nest.
    g.origin[a] = std::floor(lo[a] / spacing) * spacing;
    g.size[a] = static_cast<int>(std::ceil((hi[a] - g.origin[a]) / spacing)) + 1;
    g.spacing[a] = spacing;
  }
  return g;
}

std::vector<Vec3> reference_points(const Grid& grid, const BreathingMotion* motion, const std::string& task) {
  std::vector<Vec3> out(grid.voxel_count());
  Progress progress(task, grid.size[2]);
  parallel_for(grid.size[2], [&](int k) {
    for (int j = 0; j < grid.size[1]; ++j)
      for (int i = 0; i < grid.size[0]; ++i) {
        const Vec3 x = grid.point(i, j, k);
        out[grid.index(i, j, k)] = motion ? motion->inverse(x) : x;
      }
  }, motion ? std::function<void(int)>([&](int done) { progress.update(done); }) : std::function<void(int)>());
  if (motion) progress.finish();
  return out;
}

LabelVolume render_labels(const ThoraxModel& model, const Grid& grid, const std::vector<Vec3>& reference) {
  LabelVolume out(grid, 0);
  parallel_for(grid.size[2], [&](int k) {
    for (int j = 0; j < grid.size[1]; ++j)
      for (int i = 0; i < grid.size[0]; ++i) {
        const std::size_t v = grid.index(i, j, k);
        out.data[v] = model.label_at(reference[v]);
      }
  });
  keep_largest_components(out);
  return out;
}

LabelVolume render_labels(const ThoraxModel& model, const Grid& grid, const BreathingMotion* motion,
                          const std::string& task) {
  return render_labels(model, grid, reference_points(grid, motion, task));
}

Volume<std::int16_t> render_ct(const ThoraxModel& model, const Grid& grid, const std::vector<Vec3>& reference,
                               std::uint64_t noise_stream, const std::string& task) {
  const auto& p = model.params();
  const int ss = std::max(1, p.supersampling);
  Volume<float> hu(grid, 0.f);
  Progress progress(task, grid.size[2]);
  parallel_for(grid.size[2], [&](int k) {
    for (int j = 0; j < grid.size[1]; ++j)
      for (int i = 0; i < grid.size[0]; ++i) {
        // Sub-samples are offsets around the reference point (|grad u| << 1).
        const Vec3& X = reference[grid.index(i, j, k)];
        double acc = 0;
        for (int a = 0; a < ss; ++a)
          for (int b = 0; b < ss; ++b)
            for (int c = 0; c < ss; ++c) {
              const Vec3 off((a + 0.5) / ss - 0.5, (b + 0.5) / ss - 0.5, (c + 0.5) / ss - 0.5);
              acc += model.hu_at(X + off.cwiseProduct(grid.spacing));
            }
        hu.at(i, j, k) = static_cast<float>(acc / (ss * ss * ss));
      }
  }, [&](int done) { progress.update(done); });
  progress.finish();
  gaussian_blur(hu, p.psf_sigma);
  Volume<std::int16_t> out(grid, 0);
  for (std::size_t v = 0; v < hu.data.size(); ++v) {
    const double value = hu.data[v] + p.noise_hu * gaussian_noise(p.seed, noise_stream, v);
    out.data[v] = static_cast<std::int16_t>(std::clamp(std::lround(value), -1024L, 3071L));
  }
  return out;
}

Volume<std::int16_t> render_ct(const ThoraxModel& model, const Grid& grid, const BreathingMotion* motion,
                               std::uint64_t noise_stream, const std::string& task) {
  return render_ct(model, grid, reference_points(grid, motion), noise_stream, task);
}

DisplacementField render_field(const BreathingMotion& motion, const Grid& grid) {
  DisplacementField out(grid, Vec3f::Zero());
  parallel_for(grid.size[2], [&](int k) {
    for (int j = 0; j < grid.size[1]; ++j)
      for (int i = 0; i < grid.size[0]; ++i) out.at(i, j, k) = motion.displacement(grid.point(i, j, k)).cast<float>();
  });
  return out;
}

}  // namespace pneuma::phantom
