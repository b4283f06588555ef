#pragma once
// SHA-256 content hashes (hex) for provenance and staleness.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

namespace pneuma {

class Sha256 {
 public:
  Sha256();
  ~Sha256();
  Sha256(const Sha256&) = delete;
  Sha256& operator=(const Sha256&) = delete;
  void update(const void* data, std::size_t size);
  void update(std::string_view text) { update(text.data(), text.size()); }
  std::string hex_digest();  // finishes the hash; call once

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

std::string sha256_hex(std::string_view text);
// Hash of a file's bytes; throws InputError naming the file when it cannot be read.
std::string sha256_file(const std::filesystem::path& file);
// Hash of a directory tree: sorted relative paths with the hash of each regular file.
std::string sha256_tree(const std::filesystem::path& dir);
// File or directory, whichever the path is.
std::string sha256_path(const std::filesystem::path& path);

}  // namespace pneuma
