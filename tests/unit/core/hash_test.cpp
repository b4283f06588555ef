#include "core/hash.h"

#include <gtest/gtest.h>

#include "test_support.h"

using namespace pneuma;

// FIPS 180-2 test vectors.
TEST(Sha256, KnownVectors) {
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

TEST(Sha256, FileEqualsStringAndTreeDependsOnNamesAndContent) {
  test::TempDir dir;
  test::write_text(dir / "a.txt", "abc");
  EXPECT_EQ(sha256_file(dir / "a.txt"), sha256_hex("abc"));
  test::write_text(dir / "tree/x", "1");
  test::write_text(dir / "tree/sub/y", "2");
  const std::string h1 = sha256_tree(dir / "tree");
  test::write_text(dir / "tree/sub/y", "3");
  const std::string h2 = sha256_tree(dir / "tree");
  EXPECT_NE(h1, h2);
  std::filesystem::rename(dir / "tree/sub/y", dir / "tree/sub/z");
  EXPECT_NE(sha256_tree(dir / "tree"), h2);
  EXPECT_EQ(sha256_path(dir / "a.txt"), sha256_hex("abc"));
}

TEST(Sha256, MissingFileNamesIt) {
  try {
    sha256_file("/nonexistent/file.bin");
    FAIL() << "expected an error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/file.bin"), std::string::npos);
  }
}
