#pragma once
// Orthogonal slice pictures of a label volume over its CT, in the radiological convention
// (patient's right on the left of an axial or coronal picture, anterior up in axial, superior up).
#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>

#include "core/volume.h"

namespace pneuma::render {

using Colour = std::array<std::uint8_t, 3>;
using Palette = std::function<Colour(int label)>;

enum class Plane { Axial, Coronal, Sagittal };

// Writes a PNG of the slice through `centre` (mm). `ct` may be null (labels on black).
void write_slice_png(const LabelVolume& labels, const Volume<std::int16_t>* ct, Plane plane, double position_mm,
                     const Palette& palette, const std::filesystem::path& file, int min_width = 480);

// A colour per TotalSegmentator id (bones ivory, lungs blue, heart red, ...).
Colour totalsegmentator_colour(int label);

}  // namespace pneuma::render
