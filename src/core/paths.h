#pragma once
#include <filesystem>
#include <optional>

namespace pneuma {

// True when `path` (after resolving symlinks of its existing part) lies inside `root`.
bool path_is_within(const std::filesystem::path& root, const std::filesystem::path& path);

// Lexically normal, with symlinks of the existing prefix resolved (the path need not exist).
std::filesystem::path resolved_path(const std::filesystem::path& path);

// `path` relative to `base` when it lies below it, otherwise the normalised path itself.
std::filesystem::path display_path(const std::filesystem::path& path, const std::filesystem::path& base);

// Folder of the running executable (from /proc/self/exe).
std::filesystem::path executable_dir();

}  // namespace pneuma
