#include "core/paths.h"

#include <gtest/gtest.h>

#include "test_support.h"

using namespace pneuma;
namespace fs = std::filesystem;

TEST(Paths, WithinRootLexicallyAndThroughSymlinks) {
  test::TempDir dir;
  fs::create_directories(dir / "root/case");
  EXPECT_TRUE(path_is_within(dir / "root", dir / "root/case/x.txt"));
  EXPECT_TRUE(path_is_within(dir / "root", dir / "root/not/yet/there.txt"));
  EXPECT_FALSE(path_is_within(dir / "root", dir / "root/../elsewhere.txt"));
  EXPECT_FALSE(path_is_within(dir / "root", dir / "rootless/x.txt"));
  fs::create_directories(dir / "outside");
  fs::create_directory_symlink(dir / "outside", dir / "root/link");
  EXPECT_FALSE(path_is_within(dir / "root", dir / "root/link/x.txt"));
}

TEST(Paths, DisplayPathIsRelativeBelowTheBase) {
  EXPECT_EQ(display_path("/a/b/c.txt", "/a"), fs::path("b/c.txt"));
  EXPECT_EQ(display_path("/x/c.txt", "/a"), fs::path("/x/c.txt"));
}
