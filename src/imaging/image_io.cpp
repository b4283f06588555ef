#include "imaging/image_io.h"

#include <cmath>
#include <cstring>

#include "core/error.h"
#include "imaging/itk_raw_io.h"
#include "imaging/reorient.h"

#include <fmt/format.h>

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

namespace {

OrientedGrid oriented(const detail::RawGrid& r) {
  OrientedGrid g;
  g.size = r.size;
  g.spacing = r.spacing;
  g.origin = r.origin;
  g.direction = r.direction;
  return g;
}

void check_geometry(const detail::RawGrid& g, const fs::path& file) {
  const char* axis = "xyz";
  for (std::size_t a = 0; a < 3; ++a) {
    if (g.size[a] < 1) throw InputError(fmt::format("{}: empty image (size {} along {})", file.string(), g.size[a], axis[a]));
    const double s = g.spacing[a];
    if (!(s > 1e-3) || !(s < 100) || !std::isfinite(s))
      throw InputError(fmt::format("{}: voxel spacing {} mm along {} is not plausible (expected 0.001-100 mm)", file.string(), s, axis[a]));
    if (!std::isfinite(g.origin[a])) throw InputError(fmt::format("{}: the origin is not a finite number", file.string()));
  }
}

template <typename T>
std::vector<T> as_vector(const detail::RawImage& raw) {
  std::vector<T> v(raw.bytes.size() / sizeof(T));
  std::memcpy(static_cast<void*>(v.data()), raw.bytes.data(), raw.bytes.size());
  return v;
}

}  // namespace

Volume<std::int32_t> read_label_image(const fs::path& file, std::string* orientation) {
  const detail::RawInfo info = detail::probe_raw(file);
  if (info.component_type == "dicom") throw InputError(file.string() + ": a DICOM folder is an image, not a label map");
  if (info.dimension != 3)
    throw InputError(fmt::format("{}: a {}D image; a label volume must be 3D", file.string(), info.dimension));
  if (info.components != 1)
    throw InputError(fmt::format("{}: {} components per voxel (an RGB or vector image?); a label volume has one", file.string(), info.components));
  if (!info.integer)
    throw InputError(fmt::format("{}: voxels are {} values; a label volume must hold integers", file.string(), info.component_type));
  const detail::RawImage raw = detail::read_raw_converted(file, PixelKind::Int32);
  check_geometry(raw.grid, file);
  const OrientedGrid g = oriented(raw.grid);
  if (orientation) *orientation = orientation_code(g);
  return to_lps(g, as_vector<std::int32_t>(raw), false);
}

Volume<float> read_intensity_image(const fs::path& path, std::string* orientation) {
  const detail::RawInfo info = detail::probe_raw(path);
  if (info.dimension != 3) throw InputError(fmt::format("{}: a {}D image; a 3D volume is needed", path.string(), info.dimension));
  if (info.components != 1)
    throw InputError(fmt::format("{}: {} components per voxel; a CT has one", path.string(), info.components));
  const detail::RawImage raw = detail::read_raw_converted(path, PixelKind::Float32);
  check_geometry(raw.grid, path);
  const OrientedGrid g = oriented(raw.grid);
  if (orientation) *orientation = orientation_code(g);
  return to_lps(g, as_vector<float>(raw), true);
}

void write_png_rgb(const std::vector<std::uint8_t>& rgb, int width, int height, const fs::path& file) {
  detail::write_png_rgb_raw(rgb.data(), width, height, file);
}

}  // namespace pneuma::imaging
