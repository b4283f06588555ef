#include "core/distance_transform.h"

#include <cmath>

#include <gtest/gtest.h>

using namespace pneuma;

// Against brute force on an anisotropic grid with a few scattered sites.
TEST(DistanceTransform, EqualsBruteForceEuclideanDistance) {
  Grid g;
  g.size = {17, 11, 9};
  g.spacing = Eigen::Vector3d(1.0, 2.5, 0.7);
  std::vector<char> inside(g.voxel_count(), 0);
  const int sites[4][3] = {{2, 3, 1}, {15, 0, 8}, {8, 10, 4}, {9, 5, 5}};
  for (const auto& s : sites) inside[g.index(s[0], s[1], s[2])] = 1;
  const Volume<float> d = distance_to(g, inside);
  for (int k = 0; k < g.size[2]; ++k)
    for (int j = 0; j < g.size[1]; ++j)
      for (int i = 0; i < g.size[0]; ++i) {
        double best = 1e30;
        for (const auto& s : sites) best = std::min(best, (g.point(i, j, k) - g.point(s[0], s[1], s[2])).norm());
        ASSERT_NEAR(d.at(i, j, k), best, 1e-4) << i << " " << j << " " << k;
      }
}

TEST(DistanceTransform, NoSiteMeansInfinity) {
  Grid g;
  g.size = {4, 4, 4};
  const Volume<float> d = distance_to(g, std::vector<char>(g.voxel_count(), 0));
  EXPECT_TRUE(std::isinf(d.data[0]));
}
