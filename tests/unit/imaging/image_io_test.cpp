// Image import: orientation handling, pixel-type checks, DICOM series, real TotalSegmentator
// files (skipped when ../shared/data is absent).
#include "imaging/image_io.h"

#include <gtest/gtest.h>

#include <map>

#include "core/error.h"
#include "imaging/itk_raw_io.h"
#include "test_support.h"

using namespace pneuma;
namespace fs = std::filesystem;

namespace {

fs::path shared_data() { return fs::path(PNEUMA_SOURCE_DIR) / ".." / "shared" / "data"; }

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(ImageIo, LabelsRoundTripInLps) {
  test::TempDir dir;
  Grid g;
  g.size = {4, 3, 2};
  g.spacing = Eigen::Vector3d(1, 2, 3);
  g.origin = Eigen::Vector3d(-5, 7, 100);
  LabelVolume v(g);
  for (std::size_t i = 0; i < v.data.size(); ++i) v.data[i] = static_cast<std::uint8_t>(i);
  imaging::write_labels(v, dir / "l.nii.gz");
  std::string orientation;
  const auto back = imaging::read_label_image(dir / "l.nii.gz", &orientation);
  EXPECT_EQ(orientation, "LPS");
  EXPECT_TRUE(back.grid == g);
  for (std::size_t i = 0; i < v.data.size(); ++i) EXPECT_EQ(back.data[i], v.data[i]);
}

TEST(ImageIo, RasImageIsFlippedExactlyIntoLps) {
  test::TempDir dir;
  // A RAS image: index x runs to the patient's right (-x world), y anterior (-y world).
  imaging::detail::RawGrid rg;
  rg.size = {3, 2, 2};
  rg.spacing = {1, 1, 2};
  rg.origin = {10, 20, 0};
  rg.direction = {-1, 0, 0, 0, -1, 0, 0, 0, 1};
  std::vector<std::int32_t> data(12);
  for (int i = 0; i < 12; ++i) data[static_cast<std::size_t>(i)] = i + 1;
  imaging::detail::write_raw(rg, imaging::detail::PixelKind::Int32, 1, data.data(), dir / "ras.nrrd");
  std::string orientation;
  const auto v = imaging::read_label_image(dir / "ras.nrrd", &orientation);
  EXPECT_EQ(orientation, "RAS");
  // The voxel at RAS index (0,0,0) sits at world (10,20,0): in LPS it is the last x and y.
  EXPECT_EQ(v.grid.origin, Eigen::Vector3d(8, 19, 0));
  EXPECT_EQ(v.at(2, 1, 0), 1);
  EXPECT_EQ(v.at(0, 0, 1), 12);
}

TEST(ImageIo, WrongKindsOfImageAreRefusedByName) {
  test::TempDir dir;
  Grid g;
  g.size = {4, 4, 4};
  imaging::write_float(Volume<float>(g, 1.5f), dir / "float.nii.gz");
  EXPECT_NE(error_of([&] { imaging::read_label_image(dir / "float.nii.gz"); }).find("float values; a label volume must hold integers"),
            std::string::npos);
  imaging::write_displacement(DisplacementField(g, Vec3f::Zero()), dir / "vec.nii.gz");
  EXPECT_NE(error_of([&] { imaging::read_label_image(dir / "vec.nii.gz"); }).find("3 components per voxel"), std::string::npos);
  imaging::write_png_rgb(std::vector<std::uint8_t>(4 * 4 * 3, 0), 4, 4, dir / "flat.png");
  EXPECT_NE(error_of([&] { imaging::read_label_image(dir / "flat.png"); }).find("2D image"), std::string::npos);
  Grid bad = g;
  bad.spacing = Eigen::Vector3d(1, 1e6, 1);
  imaging::write_labels(LabelVolume(bad, 1), dir / "huge.nii.gz");
  EXPECT_NE(error_of([&] { imaging::read_label_image(dir / "huge.nii.gz"); }).find("1000000 mm along y is not plausible"),
            std::string::npos);
  test::write_text(dir / "junk.nii.gz", "not an image at all");
  EXPECT_NE(error_of([&] { imaging::read_label_image(dir / "junk.nii.gz"); }).find("junk.nii.gz"), std::string::npos);
  EXPECT_NE(error_of([&] { imaging::read_label_image(dir / "missing.nii.gz"); }).find("no such file"), std::string::npos);
}

TEST(ImageIo, RealTotalSegmentatorOutputImports) {
  const fs::path seg = shared_data() / "totalsegmentator" / "example_seg_fast_force_split.nii.gz";
  if (!fs::exists(seg)) GTEST_SKIP() << "../shared/data is absent: real-data import not tested";
  std::string orientation;
  const auto v = imaging::read_label_image(seg, &orientation);
  EXPECT_EQ(orientation, "RAS");
  EXPECT_EQ(v.grid.size, (std::array<int, 3>{122, 101, 112}));
  std::map<int, int> counts;
  for (int x : v.data) ++counts[x];
  EXPECT_GT(counts[98], 0) << "rib_left_7";
  EXPECT_GT(counts[11], 0) << "lung_lower_lobe_left";
  EXPECT_EQ(counts[51], 0) << "no heart in this file";
  // Left ribs lie at +x (patient's left) once in LPS.
  double x_left = 0, n = 0;
  for (int k = 0; k < v.grid.size[2]; ++k)
    for (int j = 0; j < v.grid.size[1]; ++j)
      for (int i = 0; i < v.grid.size[0]; ++i)
        if (v.at(i, j, k) == 98) {
          x_left += v.grid.point(i, j, k).x();
          ++n;
        }
  double x_right = 0, m = 0;
  for (int k = 0; k < v.grid.size[2]; ++k)
    for (int j = 0; j < v.grid.size[1]; ++j)
      for (int i = 0; i < v.grid.size[0]; ++i)
        if (v.at(i, j, k) == 110) {
          x_right += v.grid.point(i, j, k).x();
          ++m;
        }
  EXPECT_GT(x_left / n, x_right / m) << "left ribs must be at larger LPS x";
}

TEST(ImageIo, DicomSeriesReadsAsHounsfieldUnits) {
  const fs::path dicom = shared_data() / "totalsegmentator" / "example_ct_dicom";
  if (!fs::exists(dicom)) GTEST_SKIP() << "../shared/data is absent: DICOM input not tested";
  const auto ct = imaging::read_intensity_image(dicom);
  EXPECT_EQ(ct.grid.size[0], 512);
  EXPECT_EQ(ct.grid.size[2], 20);
  EXPECT_NEAR(ct.grid.spacing.x(), 0.98, 0.02);
  const auto [lo, hi] = std::minmax_element(ct.data.begin(), ct.data.end());
  EXPECT_LE(*lo, -900);  // air
  EXPECT_GE(*hi, 700);   // bone
}
