#include "driver/lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include <fmt/format.h>

#include "core/error.h"

namespace pneuma::driver {
namespace fs = std::filesystem;

OutputRootLock::OutputRootLock(const fs::path& output_root) {
  std::error_code ec;
  fs::create_directories(output_root, ec);
  if (ec) throw Error(fmt::format("{}: cannot create the output folder: {}", output_root.string(), ec.message()), kExitUsage);
  const fs::path file = output_root / ".pneuma.lock";
  fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw Error(fmt::format("{}: cannot open the lock file: {}", file.string(), std::strerror(errno)), kExitUsage);
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    char buf[32] = {0};
    const ssize_t n = ::pread(fd_, buf, sizeof(buf) - 1, 0);
    const std::string holder = n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : "unknown";
    ::close(fd_);
    fd_ = -1;
    throw Error(fmt::format("another pneuma driver (pid {}) is working on {}; wait for it to finish or stop it",
                            holder.substr(0, holder.find('\n')), output_root.string()),
                kExitUsage);
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd_, 0) == 0) {
    [[maybe_unused]] const ssize_t w = ::pwrite(fd_, pid.data(), pid.size(), 0);
  }
}

OutputRootLock::~OutputRootLock() {
  if (fd_ >= 0) {
    [[maybe_unused]] const int r = ::ftruncate(fd_, 0);
    ::flock(fd_, LOCK_UN);
    ::close(fd_);
  }
}

}  // namespace pneuma::driver
