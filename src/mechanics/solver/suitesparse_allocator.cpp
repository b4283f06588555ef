#include "mechanics/solver/suitesparse_allocator.h"

#include <malloc.h>
#include <sys/mman.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <map>
#include <mutex>

#include <suitesparse/SuiteSparse_config.h>

namespace pneuma::mechanics {

namespace {

constexpr std::size_t kHugePage = std::size_t{2} << 20;
constexpr std::size_t kLarge = std::size_t{4} << 20;  // smaller blocks: plain malloc

constexpr std::uintptr_t round_up_to_huge_page(std::uintptr_t n) { return (n + kHugePage - 1) & ~(kHugePage - 1); }

// Asks for huge pages on the whole 2 MiB pages inside [p, p + n).
void advise_huge_pages(void* p, std::size_t n) {
  const auto begin = round_up_to_huge_page(reinterpret_cast<std::uintptr_t>(p));
  const auto end = (reinterpret_cast<std::uintptr_t>(p) + n) & ~(kHugePage - 1);
  if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
}

// The large blocks in use (pointer -> capacity) and those freed and kept (capacity -> the
// block and when it was freed).
struct Kept {
  void* p;
  long freed;  // Registry::releases when it was freed: the oldest goes first
};
struct Registry {
  std::mutex mutex;
  std::map<void*, std::size_t> live;
  std::multimap<std::size_t, Kept> kept;
  long releases = 0;
  large_blocks::Stats stats;
};
Registry& registry() {
  static Registry* r = new Registry;  // never destroyed: SuiteSparse may free during exit
  return *r;
}

void mark_live(Registry& r, void* p, std::size_t capacity) {
  r.live.emplace(p, capacity);
  r.stats.live_bytes += capacity;
  r.stats.peak_live_bytes = std::max(r.stats.peak_live_bytes, r.stats.live_bytes);
}

// A kept block of at least n bytes and not much more (a small request does not take the LU
// factors' block), marked live; nullptr if none. With the mutex held.
void* take_kept(Registry& r, std::size_t n) {
  const auto it = r.kept.lower_bound(n);
  if (it == r.kept.end() || it->first > n + n / 4 + kHugePage) return nullptr;
  void* p = it->second.p;
  const std::size_t capacity = it->first;
  r.kept.erase(it);
  r.stats.kept_bytes -= capacity;
  ++r.stats.reused;
  mark_live(r, p, capacity);
  return p;
}

void free_kept(Registry& r) {
  for (const auto& [capacity, k] : r.kept) std::free(k.p);
  r.kept.clear();
  r.stats.kept_bytes = 0;
}

}  // namespace

namespace large_blocks {

void* allocate(std::size_t n) {
  if (n < kLarge) return std::malloc(n);
  Registry& r = registry();
  const std::size_t rounded = round_up_to_huge_page(n);
  std::lock_guard<std::mutex> lock(r.mutex);
  if (void* p = take_kept(r, rounded)) return p;
  void* p = std::aligned_alloc(kHugePage, rounded);
  if (!p) {  // give the kept blocks back and try once more
    free_kept(r);
    p = std::aligned_alloc(kHugePage, rounded);
    if (!p) return nullptr;
  }
  advise_huge_pages(p, rounded);
  mark_live(r, p, rounded);
  return p;
}

void release(void* p) {
  if (!p) return;
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  const auto it = r.live.find(p);
  if (it == r.live.end()) {  // a small block
    std::free(p);
    return;
  }
  const std::size_t capacity = it->second;
  r.live.erase(it);
  r.stats.live_bytes -= capacity;
  r.kept.emplace(capacity, Kept{p, ++r.releases});
  r.stats.kept_bytes += capacity;
  // keep no more than the most ever in use at once (what the next factorisation asks for),
  // freeing the longest kept first
  while (r.stats.kept_bytes > r.stats.peak_live_bytes && !r.kept.empty()) {
    auto oldest = r.kept.begin();
    for (auto k = r.kept.begin(); k != r.kept.end(); ++k)
      if (k->second.freed < oldest->second.freed) oldest = k;
    r.stats.kept_bytes -= oldest->first;
    std::free(oldest->second.p);
    r.kept.erase(oldest);
  }
}

void* allocate_zeroed(std::size_t count, std::size_t size) {
  if (size != 0 && count > SIZE_MAX / size) return nullptr;
  const std::size_t n = count * size;
  if (n < kLarge) return std::calloc(count, size);
  void* p = allocate(n);
  if (p) std::memset(p, 0, n);
  return p;
}

void* reallocate(void* p, std::size_t n) {
  if (!p) return allocate(n);
  Registry& r = registry();
  std::size_t capacity = 0;
  {
    std::lock_guard<std::mutex> lock(r.mutex);
    const auto it = r.live.find(p);
    if (it != r.live.end()) capacity = it->second;
  }
  if (capacity == 0) {  // a small block
    if (n < kLarge) return std::realloc(p, n);
    const std::size_t used = malloc_usable_size(p);
    void* q = allocate(n);
    if (!q) return nullptr;
    std::memcpy(q, p, std::min(used, n));
    std::free(p);
    return q;
  }
  if (n <= capacity) return p;  // shrinking (UMFPACK trims its factors' block at the end): kept as it is
  void* q = allocate(n);
  if (!q) return nullptr;  // p stays valid, as realloc promises
  std::memcpy(q, p, capacity);
  release(p);
  return q;
}

Stats stats() {
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  return r.stats;
}

}  // namespace large_blocks

void install_suitesparse_allocator() {
  static std::once_flag once;
  std::call_once(once, [] {
    SuiteSparse_config.malloc_func = large_blocks::allocate;
    SuiteSparse_config.calloc_func = large_blocks::allocate_zeroed;
    SuiteSparse_config.realloc_func = large_blocks::reallocate;
    SuiteSparse_config.free_func = large_blocks::release;
  });
}

}  // namespace pneuma::mechanics
