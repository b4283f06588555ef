#pragma once
#include <filesystem>
#include <map>
#include <optional>
#include <string>

namespace pneuma {

// True when `path` (after resolving symlinks of its existing part) lies inside `root`.
bool path_is_within(const std::filesystem::path& root, const std::filesystem::path& path);

// Lexically normal, with symlinks of the existing prefix resolved (the path need not exist).
std::filesystem::path resolved_path(const std::filesystem::path& path);

// `path` relative to `base` when it lies below it, otherwise the normalised path itself.
std::filesystem::path display_path(const std::filesystem::path& path, const std::filesystem::path& base);

// The files <prefix>_NN.<image extension> (nii.gz, nii, nrrd, mha) of a folder, by NN: the
// phases of a 4D-CT and their displacement fields.
std::map<int, std::filesystem::path> numbered_image_files(const std::filesystem::path& dir, const std::string& prefix);

// Folder of the running executable (from /proc/self/exe).
std::filesystem::path executable_dir();

}  // namespace pneuma
