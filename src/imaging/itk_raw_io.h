#pragma once
// The ITK side of image I/O, on plain buffers. It is kept free of Eigen: ITK carries its own
// copy of Eigen, which must not meet the system one in a translation unit.
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace pneuma::imaging::detail {

enum class PixelKind { UInt8, Int16, Int32, Float32 };

struct RawGrid {
  std::array<int, 3> size{0, 0, 0};
  std::array<double, 3> spacing{1, 1, 1};
  std::array<double, 3> origin{0, 0, 0};
  std::array<double, 9> direction{1, 0, 0, 0, 1, 0, 0, 0, 1};  // row-major
};

struct RawImage {
  RawGrid grid;
  PixelKind kind = PixelKind::UInt8;
  int components = 1;
  std::vector<std::uint8_t> bytes;
};

// 3D scalar or vector image (components 1 or 3); the file type follows the extension.
void write_raw(const RawGrid& grid, PixelKind kind, int components, const void* data, const std::filesystem::path& file);
RawImage read_raw(const std::filesystem::path& file, PixelKind kind, int components);
// What a file holds, before reading it all.
struct RawInfo {
  int dimension = 0;
  int components = 0;
  bool integer = false;
  std::string component_type;  // ITK's name, e.g. "unsigned_char", "float"
};
RawInfo probe_raw(const std::filesystem::path& file);

// Reads any scalar 3D image converted to the given kind (Int32 for labels, Float32 for
// intensities); `path` may be a DICOM series folder (the first series in it).
RawImage read_raw_converted(const std::filesystem::path& path, PixelKind kind);

// A CT as a DICOM series (one file a slice, int16 HU, identity directions) with the given
// extra tags ("gggg|eeee" -> value): the privacy test writes patient fields this way.
void write_dicom_series_raw(const RawGrid& grid, const std::vector<std::int16_t>& hu, const std::filesystem::path& dir,
                            const std::vector<std::pair<std::string, std::string>>& tags);

void write_png_rgb_raw(const std::uint8_t* rgb, int width, int height, const std::filesystem::path& file);

}  // namespace pneuma::imaging::detail
