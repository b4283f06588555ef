// The solve stage's SuiteSparse allocator (suitesparse_allocator.h): large blocks are kept when
// freed and handed out again, contents survive a reallocation, zeroed blocks are zero even when
// reused, small blocks pass through to malloc; and UMFPACK factorises through it to the same
// answer as through the C library's allocator.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>

#include <Eigen/SparseCore>
#include <Eigen/UmfPackSupport>

#include "mechanics/solver/linear_solver.h"
#include "mechanics/solver/suitesparse_allocator.h"

using namespace pneuma::mechanics;

namespace {
constexpr std::size_t MiB = std::size_t{1} << 20;
}

TEST(SuiteSparseAllocator, AFreedLargeBlockIsHandedOutAgainForTheSameSize) {
  const auto before = large_blocks::stats();
  void* a = large_blocks::allocate(40 * MiB);
  ASSERT_NE(a, nullptr);
  std::memset(a, 1, 40 * MiB);
  large_blocks::release(a);
  EXPECT_GE(large_blocks::stats().kept_bytes, 40 * MiB);
  void* b = large_blocks::allocate(40 * MiB - 100);  // the same size, rounded to whole huge pages
  EXPECT_EQ(b, a);
  EXPECT_EQ(large_blocks::stats().reused, before.reused + 1);
  large_blocks::release(b);
}

TEST(SuiteSparseAllocator, ASmallRequestDoesNotTakeABigKeptBlock) {
  void* big = large_blocks::allocate(64 * MiB);
  large_blocks::release(big);
  void* small = large_blocks::allocate(8 * MiB);
  EXPECT_NE(small, big);
  void* again = large_blocks::allocate(64 * MiB);
  EXPECT_EQ(again, big);
  large_blocks::release(small);
  large_blocks::release(again);
}

TEST(SuiteSparseAllocator, KeepsNoMoreThanTheMostEverInUse) {
  void* a = large_blocks::allocate(16 * MiB);
  void* b = large_blocks::allocate(16 * MiB);
  large_blocks::release(a);
  large_blocks::release(b);
  const auto s = large_blocks::stats();
  EXPECT_LE(s.kept_bytes, s.peak_live_bytes);
  EXPECT_EQ(s.live_bytes, 0u);
}

TEST(SuiteSparseAllocator, ReusedZeroedBlocksAreZero) {
  void* a = large_blocks::allocate(12 * MiB);
  std::memset(a, 0xAB, 12 * MiB);
  large_blocks::release(a);
  const long reused = large_blocks::stats().reused;
  auto* z = static_cast<unsigned char*>(large_blocks::allocate_zeroed(12 * MiB / 8, 8));
  ASSERT_NE(z, nullptr);
  EXPECT_EQ(large_blocks::stats().reused, reused + 1);  // a kept block, written before
  std::size_t nonzero = 0;
  for (std::size_t i = 0; i < 12 * MiB; ++i) nonzero += z[i] != 0;
  EXPECT_EQ(nonzero, 0u);
  large_blocks::release(z);
}

TEST(SuiteSparseAllocator, ReallocationKeepsTheContents) {
  // small -> large, large -> larger, large -> smaller (kept in place), large -> freed
  auto* p = static_cast<std::uint32_t*>(large_blocks::allocate(1000 * sizeof(std::uint32_t)));
  for (std::uint32_t i = 0; i < 1000; ++i) p[i] = i * 7;
  p = static_cast<std::uint32_t*>(large_blocks::reallocate(p, 6 * MiB));
  ASSERT_NE(p, nullptr);
  for (std::uint32_t i = 0; i < 1000; ++i) ASSERT_EQ(p[i], i * 7);
  const std::size_t n = 6 * MiB / sizeof(std::uint32_t);
  for (std::size_t i = 0; i < n; ++i) p[i] = static_cast<std::uint32_t>(i ^ 0x5a5a);
  p = static_cast<std::uint32_t*>(large_blocks::reallocate(p, 20 * MiB));
  ASSERT_NE(p, nullptr);
  for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(p[i], static_cast<std::uint32_t>(i ^ 0x5a5a));
  void* before = p;
  p = static_cast<std::uint32_t*>(large_blocks::reallocate(p, 5 * MiB));
  EXPECT_EQ(static_cast<void*>(p), before);
  for (std::size_t i = 0; i < 5 * MiB / sizeof(std::uint32_t); ++i) ASSERT_EQ(p[i], static_cast<std::uint32_t>(i ^ 0x5a5a));
  large_blocks::release(p);
  EXPECT_EQ(large_blocks::stats().live_bytes, 0u);
}

TEST(SuiteSparseAllocator, UmfpackThroughItSolvesAsThroughMalloc) {
  // a 3D Laplacian with a skew part, large enough for UMFPACK's blocks to be large ones
  const int m = 28, n = m * m * m;
  std::vector<Eigen::Triplet<double>> t;
  auto id = [&](int i, int j, int k) { return (i * m + j) * m + k; };
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j)
      for (int k = 0; k < m; ++k) {
        const int r = id(i, j, k);
        t.emplace_back(r, r, 6.5);
        if (i > 0) t.emplace_back(r, id(i - 1, j, k), -1.1);
        if (i + 1 < m) t.emplace_back(r, id(i + 1, j, k), -0.9);
        if (j > 0) t.emplace_back(r, id(i, j - 1, k), -1);
        if (j + 1 < m) t.emplace_back(r, id(i, j + 1, k), -1);
        if (k > 0) t.emplace_back(r, id(i, j, k - 1), -1);
        if (k + 1 < m) t.emplace_back(r, id(i, j, k + 1), -1);
      }
  Eigen::SparseMatrix<double, Eigen::ColMajor, int> K(n, n);
  K.setFromTriplets(t.begin(), t.end());
  Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, -1, 2);
  // the C library's allocator, unless an earlier test in this process installed the stage's
  Eigen::UmfPackLU<Eigen::SparseMatrix<double, Eigen::ColMajor, int>> plain;
  plain.compute(K);
  ASSERT_EQ(plain.info(), Eigen::Success);
  const Eigen::VectorXd x_plain = plain.solve(b);
  auto solver = make_linear_solver(LinearSolverKind::Umfpack, false);
  Eigen::VectorXd x;
  for (int repeat = 0; repeat < 3; ++repeat) {  // the second and third in reused blocks
    ASSERT_TRUE(solver->factorise(K));
    x = solver->solve(b);
    EXPECT_LE((K * x - b).norm(), 1e-12 * b.norm());
  }
  EXPECT_GT(large_blocks::stats().reused, 0);
  EXPECT_LE((x - x_plain).norm(), 1e-12 * x_plain.norm());
}
