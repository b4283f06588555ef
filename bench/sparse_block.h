#pragma once
// A block of a sparse matrix picked by index maps, for the benchmarks that take a solve-stage
// tangent apart (its displacement and pressure blocks).
#include <vector>

#include <Eigen/SparseCore>

namespace pneuma::bench {

using Sparse = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

// K's entries whose row and column are in the block: row_index / col_index map each of K's
// rows / columns to the block's (-1: not in the block).
inline Sparse sparse_block(const Sparse& K, const std::vector<int>& row_index, int n_rows, const std::vector<int>& col_index, int n_cols) {
  std::vector<Eigen::Triplet<double, int>> t;
  for (int c = 0; c < K.outerSize(); ++c) {
    const int cc = col_index[static_cast<std::size_t>(c)];
    if (cc < 0) continue;
    for (Sparse::InnerIterator it(K, c); it; ++it)
      if (const int rr = row_index[static_cast<std::size_t>(it.row())]; rr >= 0) t.emplace_back(rr, cc, it.value());
  }
  Sparse B(n_rows, n_cols);
  B.setFromTriplets(t.begin(), t.end());
  return B;
}

}  // namespace pneuma::bench
