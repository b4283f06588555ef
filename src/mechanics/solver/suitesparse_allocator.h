#pragma once
// SuiteSparse's allocator for the solve stage. Its large blocks (LU and Cholesky factors,
// frontal work areas, a solve's workspace) are
//   - kept when freed and handed out again to the next request of about their size: each
//     factorisation of a solve has the same pattern and asks for the same sizes, so from the
//     second on it works in memory that is already mapped. Freed to the system, every
//     factorisation of the CPR model faulted in and zeroed 3 GB afresh, a third of its time
//     (8.5 s -> 5.7 s a factorisation; docs/solve.md);
//   - backed by transparent huge pages where the kernel offers them (madvise; a no-op
//     elsewhere): fewer TLB misses in the dense frontal kernels.
// The kept blocks never exceed the largest set of large blocks in use at once, so a solve's
// peak memory is what its factorisation needs anyway. Blocks below 4 MiB go to malloc.
#include <cstddef>

namespace pneuma::mechanics {

// Installs the allocator in SuiteSparse (once; later calls do nothing). Call before the first
// factorisation.
void install_suitesparse_allocator();

// The allocator's functions themselves (what SuiteSparse calls once installed), for tests.
namespace large_blocks {
void* allocate(std::size_t bytes);
void* allocate_zeroed(std::size_t count, std::size_t size);
void* reallocate(void* p, std::size_t bytes);
void release(void* p);

struct Stats {
  std::size_t live_bytes = 0;       // large blocks in use
  std::size_t kept_bytes = 0;       // large blocks freed and kept for reuse
  std::size_t peak_live_bytes = 0;  // the most in use at once so far
  long reused = 0;                  // requests served by a kept block
};
Stats stats();
}  // namespace large_blocks

}  // namespace pneuma::mechanics
