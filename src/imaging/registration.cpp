#include "imaging/registration.h"

#include <fmt/format.h>

#include "core/error.h"
#include "core/gaussian_blur.h"

namespace pneuma::imaging {

namespace {

detail::RawGrid raw_grid(const Volume<float>& fixed, const Volume<float>& moving) {
  const Grid& g = fixed.grid;
  if (!(g == moving.grid))
    throw InputError(fmt::format("registration: the phases are on different grids ({}x{}x{} and {}x{}x{} voxels, or other spacing or origin)",
                                 g.size[0], g.size[1], g.size[2], moving.grid.size[0], moving.grid.size[1], moving.grid.size[2]));
  detail::RawGrid raw;
  for (int a = 0; a < 3; ++a) {
    raw.size[static_cast<std::size_t>(a)] = g.size[static_cast<std::size_t>(a)];
    raw.spacing[static_cast<std::size_t>(a)] = g.spacing[a];
    raw.origin[static_cast<std::size_t>(a)] = g.origin[a];
  }
  return raw;
}

DisplacementField to_field(const Grid& g, const std::vector<float>& d) {
  DisplacementField field(g, Vec3f::Zero());
  for (std::size_t i = 0; i < field.data.size(); ++i) field.data[i] = Vec3f(d[3 * i], d[3 * i + 1], d[3 * i + 2]);
  return field;
}

// The inverse of to_field: 3 floats a voxel, x fastest.
std::vector<float> to_raw(const DisplacementField& field) {
  std::vector<float> d(3 * field.data.size());
  for (std::size_t i = 0; i < field.data.size(); ++i)
    for (int a = 0; a < 3; ++a) d[3 * i + static_cast<std::size_t>(a)] = field.data[i][a];
  return d;
}

}  // namespace

DisplacementField register_demons(const Volume<float>& fixed, const Volume<float>& moving, const DemonsSettings& settings,
                                  DemonsReport* report, const std::function<void(unsigned, unsigned, double)>& progress,
                                  const DisplacementField* initial) {
  const detail::RawGrid raw = raw_grid(fixed, moving);
  if (initial && !(initial->grid == fixed.grid)) throw InputError("registration: the initial field is not on the phases' grid");
  const std::vector<float> start = initial ? to_raw(*initial) : std::vector<float>{};
  // Image noise exerts forces of its own in flat tissue; smoothing both images first damps them.
  const auto smoothed = [&](const Volume<float>& v) {
    if (settings.image_sigma_mm <= 0) return v;
    Volume<float> out = v;
    gaussian_blur(out, settings.image_sigma_mm);
    return out;
  };
  return to_field(fixed.grid, detail::demons_register_raw(raw, smoothed(fixed).data, smoothed(moving).data, settings, report, progress, start));
}

DisplacementField register_bspline(const Volume<float>& fixed, const Volume<float>& moving, const BsplineSettings& settings,
                                   BsplineReport* report, const std::function<void(unsigned, unsigned, double)>& progress) {
  const detail::RawGrid raw = raw_grid(fixed, moving);
  return to_field(fixed.grid, detail::bspline_register_raw(raw, fixed.data, moving.data, settings, report, progress));
}

}  // namespace pneuma::imaging
