#include "core/paths.h"

#include <regex>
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

std::map<int, std::filesystem::path> numbered_image_files(const std::filesystem::path& dir, const std::string& prefix) {
  std::map<int, std::filesystem::path> files;
  const std::regex name(prefix + "_([0-9]+)\\.(nii\\.gz|nii|nrrd|mha)");
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    std::smatch m;
    const std::string f = e.path().filename().string();
    if (std::regex_match(f, m, name)) files[std::stoi(m[1].str())] = e.path();
  }
  return files;
}

}  // namespace pneuma
