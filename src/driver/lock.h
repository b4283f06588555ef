#pragma once
// One driver per output root: an flock()ed file that the kernel releases when the process
// dies, even by kill -9, so a stale lock never blocks the next run.
#include <filesystem>

namespace pneuma::driver {

class OutputRootLock {
 public:
  // Throws Error (exit 2) naming the holder's pid when another driver holds the lock.
  explicit OutputRootLock(const std::filesystem::path& output_root);
  ~OutputRootLock();
  OutputRootLock(const OutputRootLock&) = delete;
  OutputRootLock& operator=(const OutputRootLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace pneuma::driver
