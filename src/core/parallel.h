#pragma once
// A minimal static parallel-for over [0, n) on the machine's cores. Each index is handled by
// exactly one thread, so results that depend only on the index are deterministic.
#include <algorithm>
#include <atomic>
#include <functional>
#include <thread>
#include <vector>

namespace pneuma {

inline int worker_count() {
  const unsigned hw = std::thread::hardware_concurrency();
  return static_cast<int>(std::clamp(hw, 1u, 8u));
}

// Calls body(i) for each i; chunks are taken dynamically. progress(done) is called from the
// calling thread only, after each of its chunks.
inline void parallel_for(int n, const std::function<void(int)>& body, const std::function<void(int)>& progress = {}) {
  std::atomic<int> next{0};
  std::atomic<int> done{0};
  auto work = [&](bool report) {
    for (;;) {
      const int i = next.fetch_add(1);
      if (i >= n) break;
      body(i);
      const int d = done.fetch_add(1) + 1;
      if (report && progress) progress(d);
    }
  };
  std::vector<std::thread> threads;
  for (int t = 1; t < worker_count(); ++t) threads.emplace_back(work, false);
  work(true);
  for (auto& t : threads) t.join();
  if (progress) progress(n);
}

}  // namespace pneuma
