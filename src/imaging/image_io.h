#pragma once
// Medical image files through ITK (NIfTI .nii/.nii.gz, NRRD, MetaImage). ITK types stop here:
// callers see pneuma::Volume. Writes are atomic (temporary name, then rename).
#include <filesystem>
#include <string>

#include "core/volume.h"

namespace pneuma::imaging {

void write_labels(const LabelVolume& labels, const std::filesystem::path& file);
void write_ct(const Volume<std::int16_t>& ct, const std::filesystem::path& file);
void write_float(const Volume<float>& image, const std::filesystem::path& file);
void write_displacement(const DisplacementField& field, const std::filesystem::path& file);

// Reads; throws InputError naming the file. Images must have identity direction cosines
// (LPS); anything else is refused here (the labels stage reorients).
LabelVolume read_labels(const std::filesystem::path& file);
Volume<std::int16_t> read_ct(const std::filesystem::path& file);
DisplacementField read_displacement(const std::filesystem::path& file);

// Any 3D label image (integer voxels; NIfTI, NRRD, MetaImage) in any orientation, brought to
// LPS exactly. Throws InputError naming the file and the problem: not 3D, several components
// (RGB), floating-point voxels, absurd spacing. `orientation` receives the original code.
Volume<std::int32_t> read_label_image(const std::filesystem::path& file, std::string* orientation = nullptr);
// An intensity image (a file, or a DICOM series folder), brought to LPS.
Volume<float> read_intensity_image(const std::filesystem::path& path, std::string* orientation = nullptr);

// PNG (8-bit RGB), for pictures; data is width*height*3, row 0 at the top.
void write_png_rgb(const std::vector<std::uint8_t>& rgb, int width, int height, const std::filesystem::path& file);

}  // namespace pneuma::imaging
