#include "core/paths.h"

#include <system_error>

namespace pneuma {
namespace fs = std::filesystem;

fs::path resolved_path(const fs::path& path) {
  std::error_code ec;
  fs::path p = fs::weakly_canonical(fs::absolute(path), ec);
  if (ec) p = fs::absolute(path).lexically_normal();
  return p;
}

bool path_is_within(const fs::path& root, const fs::path& path) {
  const fs::path r = resolved_path(root);
  const fs::path p = resolved_path(path);
  auto ri = r.begin();
  auto pi = p.begin();
  for (; ri != r.end(); ++ri, ++pi) {
    if (ri->empty()) continue;  // trailing separator
    if (pi == p.end() || *ri != *pi) return false;
  }
  return true;
}

fs::path display_path(const fs::path& path, const fs::path& base) {
  const fs::path p = fs::absolute(path).lexically_normal();
  const fs::path b = fs::absolute(base).lexically_normal();
  const fs::path rel = p.lexically_relative(b);
  if (!rel.empty() && *rel.begin() != "..") return rel;
  return p;
}

fs::path executable_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::current_path() : exe.parent_path();
}

}  // namespace pneuma
