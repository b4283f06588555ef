#include "render/label_slices.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "imaging/image_io.h"

namespace pneuma::render {

Colour totalsegmentator_colour(int l) {
  if (l >= 92 && l <= 115) {  // ribs: alternate shades so that neighbours differ
    const int k = (l - 92) % 12;
    return k % 2 ? Colour{250, 240, 200} : Colour{235, 205, 150};
  }
  if (l >= 26 && l <= 50) return (l % 2) ? Colour{210, 180, 140} : Colour{190, 150, 110};
  switch (l) {
    case 10: return {120, 170, 240};
    case 11: return {70, 120, 220};
    case 12: return {140, 200, 250};
    case 13: return {100, 210, 210};
    case 14: return {60, 140, 230};
    case 51: return {220, 40, 40};
    case 5: return {150, 75, 40};
    case 6: return {240, 150, 170};
    case 1: return {150, 60, 160};
    case 18: return {240, 170, 60};
    case 116: return {250, 250, 80};
    case 117: return {120, 250, 250};
    default: break;
  }
  // anything else: a hash colour
  return Colour{static_cast<std::uint8_t>(60 + (l * 97) % 190), static_cast<std::uint8_t>(60 + (l * 57) % 190),
                static_cast<std::uint8_t>(60 + (l * 31) % 190)};
}

void write_slice_png(const LabelVolume& labels, const Volume<std::int16_t>* ct, Plane plane, double position_mm,
                     const Palette& palette, const std::filesystem::path& file, int min_width) {
  const Grid& g = labels.grid;
  // picture axes (u right, v down) and the fixed axis
  int au, av, af;
  bool flip_v;
  switch (plane) {
    case Plane::Axial: au = 0; av = 1; af = 2; flip_v = false; break;    // x right, anterior (-y) up
    case Plane::Coronal: au = 0; av = 2; af = 1; flip_v = true; break;   // x right, superior up
    default: au = 1; av = 2; af = 0; flip_v = true; break;                // anterior left, superior up
  }
  const int fixed = std::clamp(static_cast<int>(std::lround((position_mm - g.origin[af]) / g.spacing[af])), 0, g.size[af] - 1);
  // square pixels in mm
  const double mm_per_px = std::min(g.spacing[au], g.spacing[av]) /
                           std::max(1.0, std::ceil(min_width / (g.size[au] * g.spacing[au] / std::min(g.spacing[au], g.spacing[av]))));
  const int W = static_cast<int>(std::ceil(g.size[au] * g.spacing[au] / mm_per_px));
  const int H = static_cast<int>(std::ceil(g.size[av] * g.spacing[av] / mm_per_px));
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(W) * static_cast<std::size_t>(H) * 3, 0);
  for (int py = 0; py < H; ++py)
    for (int px = 0; px < W; ++px) {
      int idx[3];
      idx[af] = fixed;
      idx[au] = std::min(g.size[au] - 1, static_cast<int>(px * mm_per_px / g.spacing[au]));
      const int vv = std::min(g.size[av] - 1, static_cast<int>(py * mm_per_px / g.spacing[av]));
      idx[av] = flip_v ? g.size[av] - 1 - vv : vv;
      const std::size_t vox = g.index(idx[0], idx[1], idx[2]);
      double base = 0;
      if (ct) base = std::clamp((ct->data[vox] + 1000.0) / 1400.0, 0.0, 1.0) * 255;  // window -1000..400 HU
      double r = base, gg = base, b = base;
      const int l = labels.data[vox];
      if (l) {
        const Colour c = palette(l);
        const double alpha = ct ? 0.55 : 1.0;
        r = (1 - alpha) * r + alpha * c[0];
        gg = (1 - alpha) * gg + alpha * c[1];
        b = (1 - alpha) * b + alpha * c[2];
      }
      std::uint8_t* out = &rgb[(static_cast<std::size_t>(py) * static_cast<std::size_t>(W) + static_cast<std::size_t>(px)) * 3];
      out[0] = static_cast<std::uint8_t>(r);
      out[1] = static_cast<std::uint8_t>(gg);
      out[2] = static_cast<std::uint8_t>(b);
    }
  imaging::write_png_rgb(rgb, W, H, file);
}

}  // namespace pneuma::render
