// The lung's floor along a craniocaudal line, read off a CT image: a sloping lung-tissue
// interface, blurred and noisy, with a vessel in the lung and a second air pocket below.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "measure/diaphragm_image_line.h"

namespace pneuma::measure {
namespace {

// Lung (-820 HU) above the plane z = z0 + slope * y, tissue (40 HU) below, with an edge blurred
// by a Gaussian of sigma_mm (an error function across it), on a 3 mm grid.
Volume<float> sloping_floor(double z0, double slope, double sigma_mm, double noise_hu, std::uint32_t seed = 7) {
  Grid g;
  g.size = {20, 20, 40};
  g.spacing = Eigen::Vector3d(3, 3, 3);
  g.origin = Eigen::Vector3d(-30, -30, -60);
  Volume<float> ct(g);
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0, noise_hu);
  const double n = std::sqrt(1 + slope * slope);  // distance to the plane = vertical offset / n
  for (int k = 0; k < g.size[2]; ++k)
    for (int j = 0; j < g.size[1]; ++j)
      for (int i = 0; i < g.size[0]; ++i) {
        const Eigen::Vector3d p = g.point(i, j, k);
        const double above = (p.z() - (z0 + slope * p.y())) / n;  // signed distance, positive in the lung
        const double lung = 0.5 * (1 + std::erf(above / (std::sqrt(2.0) * sigma_mm)));
        ct.at(i, j, k) = static_cast<float>(lung * -820 + (1 - lung) * 40 + (noise_hu > 0 ? noise(rng) : 0));
      }
  return ct;
}

// The lung's share of the voxel layers across the edge does not depend on where the edge falls
// between them, so the floor is found to a small part of the voxel everywhere on the grid: over
// every sub-voxel position, slopes up to 2 (63 deg, past the dorsal dome's) and blurs of 1-2 mm,
// at most 0.09 mm off (a 1 mm blur sampled every 3 mm is under-sampled: what is left is aliasing).
// 0.1 mm is that bound. (A level crossing of interpolated samples was up to 0.4 mm off here.)
TEST(LungFloor, FindsASlopingBlurredEdgeToATenthOfAMillimetreAnywhereOnTheGrid) {
  for (double slope : {0.0, 0.8, 1.2, 2.0})
    for (double sigma : {1.0, 2.0}) {
      LungFloorSettings settings;
      // the window must hold the blur as the line sees it: sigma / cos(slope), 2.5 of them
      settings.blur_mm = std::max(settings.blur_mm, 2.5 * sigma * std::sqrt(1 + slope * slope));
      double worst = 0;
      for (double z0 = -10; z0 < -7; z0 += 0.5) {
        const auto ct = sloping_floor(z0, slope, sigma, 0);
        for (double y = -3; y <= 3; y += 0.25)
          for (double x = 0; x <= 3; x += 1.0) {
            const double truth = z0 + slope * y;
            const auto z = lung_floor_on_vertical_line(ct, x, y, truth + 7, settings);
            ASSERT_TRUE(z) << slope << " " << x << " " << y;
            worst = std::max(worst, std::abs(*z - truth));
          }
      }
      EXPECT_LT(worst, 0.1) << "slope " << slope << ", blur " << sigma << " mm";
    }
  // with the phantom's 12 HU noise (0.014 of the edge's contrast)
  const auto noisy = sloping_floor(-10, 1.2, 1.0, 12);
  const auto z = lung_floor_on_vertical_line(noisy, 0, 0, -5);
  ASSERT_TRUE(z);
  EXPECT_NEAR(*z, -10, 0.1);
}

TEST(LungFloor, AMovedFloorMovesTheCrossingByTheSameAmount) {
  const auto before = sloping_floor(-10, 0.8, 1.5, 0), after = sloping_floor(-25.3, 0.8, 1.5, 0);
  const auto z0 = lung_floor_on_vertical_line(before, 0, 3, -8), z1 = lung_floor_on_vertical_line(after, 0, 3, *z0);
  ASSERT_TRUE(z0 && z1);
  EXPECT_NEAR(*z0 - *z1, 15.3, 0.1);
}

TEST(LungFloor, AVesselInTheLungIsNotTheFloorAndTheNearestFloorWins) {
  auto ct = sloping_floor(-20, 0, 1.0, 0);
  // a 4 mm bright vessel in the lung at z = 0 ...
  for (int k = 0; k < ct.grid.size[2]; ++k) {
    const double z = ct.grid.point(0, 0, k).z();
    if (std::abs(z) <= 2)
      for (int j = 0; j < ct.grid.size[1]; ++j)
        for (int i = 0; i < ct.grid.size[0]; ++i) ct.at(i, j, k) = 40;
  }
  auto z = lung_floor_on_vertical_line(ct, 0, 0, 0);
  ASSERT_TRUE(z);
  EXPECT_NEAR(*z, -20, 0.1) << "under the vessel's upper edge lies lung, not tissue";
  // ... and a second lung-tissue floor 26 mm lower (an air pocket in the bowel under 12 mm of
  // tissue): the nearer one
  for (int k = 0; k < ct.grid.size[2]; ++k) {
    const double zk = ct.grid.point(0, 0, k).z();
    if (zk <= -33 && zk >= -45)
      for (int j = 0; j < ct.grid.size[1]; ++j)
        for (int i = 0; i < ct.grid.size[0]; ++i) ct.at(i, j, k) = -820;
  }
  z = lung_floor_on_vertical_line(ct, 0, 0, -48);
  ASSERT_TRUE(z);
  EXPECT_NEAR(*z, -46.5, 0.1) << "the pocket's floor, halfway between its last air voxel (-45) and tissue (-48)";
  z = lung_floor_on_vertical_line(ct, 0, 0, -24);
  ASSERT_TRUE(z);
  EXPECT_NEAR(*z, -20, 0.1);
}

TEST(LungFloor, NoneWhereTheLineMissesTheLungOrTheImage) {
  const auto ct = sloping_floor(-10, 0, 1.0, 0);
  EXPECT_FALSE(lung_floor_on_vertical_line(ct, 0, 0, 35, {.search_mm = 20})) << "all lung within reach";
  EXPECT_FALSE(lung_floor_on_vertical_line(ct, 500, 0, -10)) << "outside the image";
}

}  // namespace
}  // namespace pneuma::measure
