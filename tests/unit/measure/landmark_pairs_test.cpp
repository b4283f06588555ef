// Landmark-pair readers (DIR-Lab text, Pneuma CSV) and their statistics; DIR-Lab's published
// mean displacements reproduced from ../shared/data/dirlab (skipped when absent).
#include <filesystem>

#include <gtest/gtest.h>

#include "measure/landmark_pairs.h"
#include "test_support.h"

namespace fs = std::filesystem;

namespace pneuma::measure {
namespace {

TEST(LandmarkPairs, DirLabIndicesBecomeMillimetresWithZCranial) {
  test::TempDir dir;
  test::write_text(dir / "a.txt", "1\t1\t1\n11\t21\t5\n\n");
  const auto p = read_dirlab_points(dir / "a.txt", Eigen::Vector3d(0.97, 1.1, 2.5));
  ASSERT_EQ(p.size(), 2u);
  EXPECT_LT(p[0].norm(), 1e-12);
  EXPECT_LT((p[1] - Eigen::Vector3d(9.7, 22.0, -10.0)).norm(), 1e-12);
}

TEST(LandmarkPairs, ABadLineIsNamedWithItsNumber) {
  test::TempDir dir;
  test::write_text(dir / "bad.txt", "1 2 3\n4 five 6\n");
  try {
    read_dirlab_points(dir / "bad.txt", Eigen::Vector3d::Ones());
    FAIL() << "no error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("bad.txt:2"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("five"), std::string::npos) << e.what();
  }
  test::write_text(dir / "short.txt", "1 2\n");
  EXPECT_THROW(read_dirlab_points(dir / "short.txt", Eigen::Vector3d::Ones()), std::exception);
  EXPECT_THROW(read_dirlab_points(dir / "short.txt", Eigen::Vector3d(1, 0, 1)), std::exception);  // spacing
}

TEST(LandmarkPairs, CsvPairsAndTheirStatistics) {
  test::TempDir dir;
  // Three pairs: displacements 5 (3-4-0), 0 and 13 (12-0-5 with z): mean 6, SD sqrt(((−1)²+6²+7²)/2).
  test::write_text(dir / "p.csv", "x_ref,y_ref,z_ref,x,y,z\n0,0,0,3,4,0\n1,1,50,1,1,50\n0,0,100,12,0,95\n");
  const auto p = read_landmark_csv(dir / "p.csv");
  ASSERT_EQ(p.reference.size(), 3u);
  const auto s = displacement_stats(p.reference, p.moved);
  EXPECT_DOUBLE_EQ(s.mean_mm, 6);
  EXPECT_NEAR(s.sd_mm, std::sqrt((1.0 + 36 + 49) / 2), 1e-12);
  EXPECT_DOUBLE_EQ(s.max_mm, 13);
  EXPECT_NEAR(s.mean_craniocaudal_mm, 5.0 / 3, 1e-12);
  const auto j = landmark_stats_json(p.reference, p.moved);
  EXPECT_EQ(j["apical_third"]["count"].get<int>(), 1);  // z = 100
  EXPECT_DOUBLE_EQ(j["apical_third"]["mean_mm"].get<double>(), 13);
  EXPECT_DOUBLE_EQ(j["basal_third"]["mean_mm"].get<double>(), 5);
  test::write_text(dir / "nohead.csv", "1,2,3,4,5,6\n");
  EXPECT_THROW(read_landmark_csv(dir / "nohead.csv"), std::exception);
}

TEST(LandmarkPairs, ReproducesDirLabsPublishedMeanDisplacements) {
  const fs::path data = fs::path(PNEUMA_SOURCE_DIR) / ".." / "shared" / "data" / "dirlab";
  if (!fs::exists(data / "case1_300_T00_xyz.txt")) GTEST_SKIP() << "../shared/data is absent: DIR-Lab reproduction not tested";
  // Castillo et al. 2009, as DIR-Lab publishes them (../shared/data/README.md): mean and SD (mm).
  const double mean[10] = {3.89, 4.34, 6.94, 9.83, 7.48, 10.89, 11.03, 14.99, 7.92, 7.30};
  const double sd[10] = {2.78, 3.90, 4.05, 4.86, 5.51, 6.97, 7.43, 9.01, 3.98, 6.35};
  const double xy[10] = {0.97, 1.16, 1.15, 1.13, 1.10, 0.97, 0.97, 0.97, 0.97, 0.97};
  for (int c = 1; c <= 10; ++c) {
    const Eigen::Vector3d spacing(xy[c - 1], xy[c - 1], 2.5);
    const auto a = read_dirlab_points(data / ("case" + std::to_string(c) + "_300_T00_xyz.txt"), spacing);
    const auto b = read_dirlab_points(data / ("case" + std::to_string(c) + "_300_T50_xyz.txt"), spacing);
    ASSERT_EQ(a.size(), 300u);
    const auto s = displacement_stats(a, b);
    // Published to 0.01 mm: within rounding.
    EXPECT_NEAR(s.mean_mm, mean[c - 1], 0.005 + 1e-9) << "case " << c;
    EXPECT_NEAR(s.sd_mm, sd[c - 1], 0.005 + 1e-9) << "case " << c;
  }
}

}  // namespace
}  // namespace pneuma::measure
