// The committed sample_data/phantom is exactly what scripts/make-sample-data.sh generates.
#include <gtest/gtest.h>

#include <map>

#include "core/hash.h"
#include "test_support.h"

namespace fs = std::filesystem;

TEST(SampleData, GeneratorReproducesTheCommittedFiles) {
  const fs::path committed = fs::path(PNEUMA_SOURCE_DIR) / "sample_data" / "phantom";
  ASSERT_TRUE(fs::exists(committed / "segmentation.nii.gz")) << committed;
  pneuma::test::TempDir dir;
  const auto r = pneuma::test::run_process(
      {"/bin/bash", (fs::path(PNEUMA_SOURCE_DIR) / "scripts" / "make-sample-data.sh").string(), dir.path().string()},
      dir.path(), {"PNEUMA_BUILD_DIR=" + fs::path(PNEUMA_TEST_BIN_DIR).parent_path().string()});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::map<std::string, std::string> want, got;
  for (const auto& e : fs::recursive_directory_iterator(committed))
    if (e.is_regular_file() && e.path().filename() != "README.md")
      want[fs::relative(e.path(), committed).string()] = pneuma::sha256_file(e.path());
  for (const auto& e : fs::recursive_directory_iterator(dir.path()))
    if (e.is_regular_file()) got[fs::relative(e.path(), dir.path()).string()] = pneuma::sha256_file(e.path());
  EXPECT_EQ(want, got);
}
