#include "imaging/image_io.h"

#include <cmath>
#include <cstring>

#include "core/error.h"
#include "imaging/itk_raw_io.h"

namespace pneuma::imaging {
namespace fs = std::filesystem;
using detail::PixelKind;

namespace {

detail::RawGrid raw(const Grid& g) {
  detail::RawGrid r;
  for (std::size_t a = 0; a < 3; ++a) {
    r.size[a] = g.size[a];
    r.spacing[a] = g.spacing[static_cast<Eigen::Index>(a)];
    r.origin[a] = g.origin[static_cast<Eigen::Index>(a)];
  }
  return r;
}

template <typename T>
Volume<T> from_raw(const detail::RawImage& img, const fs::path& file, std::size_t elem_size) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      if (std::abs(img.grid.direction[static_cast<std::size_t>(3 * r + c)] - (r == c ? 1.0 : 0.0)) > 1e-6)
        throw InputError(file.string() + ": the image is not in LPS orientation with identity direction cosines");
  Grid g;
  for (std::size_t a = 0; a < 3; ++a) {
    g.size[a] = img.grid.size[a];
    g.spacing[static_cast<Eigen::Index>(a)] = img.grid.spacing[a];
    g.origin[static_cast<Eigen::Index>(a)] = img.grid.origin[a];
  }
  Volume<T> v(g);
  if (img.bytes.size() != v.data.size() * elem_size) throw InputError(file.string() + ": unexpected pixel buffer size");
  std::memcpy(static_cast<void*>(v.data.data()), img.bytes.data(), img.bytes.size());
  return v;
}

}  // namespace

void write_labels(const LabelVolume& v, const fs::path& file) { detail::write_raw(raw(v.grid), PixelKind::UInt8, 1, v.data.data(), file); }
void write_ct(const Volume<std::int16_t>& v, const fs::path& file) { detail::write_raw(raw(v.grid), PixelKind::Int16, 1, v.data.data(), file); }
void write_float(const Volume<float>& v, const fs::path& file) { detail::write_raw(raw(v.grid), PixelKind::Float32, 1, v.data.data(), file); }

void write_displacement(const DisplacementField& f, const fs::path& file) {
  static_assert(sizeof(Vec3f) == 3 * sizeof(float), "Vec3f must be three packed floats");
  detail::write_raw(raw(f.grid), PixelKind::Float32, 3, f.data.data(), file);
}

LabelVolume read_labels(const fs::path& file) {
  return from_raw<std::uint8_t>(detail::read_raw(file, PixelKind::UInt8, 1), file, 1);
}
Volume<std::int16_t> read_ct(const fs::path& file) {
  return from_raw<std::int16_t>(detail::read_raw(file, PixelKind::Int16, 1), file, 2);
}
DisplacementField read_displacement(const fs::path& file) {
  return from_raw<Vec3f>(detail::read_raw(file, PixelKind::Float32, 3), file, sizeof(Vec3f));
}

void write_png_rgb(const std::vector<std::uint8_t>& rgb, int width, int height, const fs::path& file) {
  detail::write_png_rgb_raw(rgb.data(), width, height, file);
}

}  // namespace pneuma::imaging
