#pragma once
// Helpers for tests: temporary folders, running a program and capturing its output.
#include <filesystem>
#include <string>
#include <vector>

namespace pneuma::test {

// A fresh folder under the build tree's test scratch area, removed at destruction.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& rel) const { return path_ / rel; }

 private:
  std::filesystem::path path_;
};

struct ProcessResult {
  int exit_code = -1;  // -1 when killed by a signal
  int signal = 0;
  std::string output;  // stdout and stderr, interleaved
};

// Runs argv[0] (a path) with the arguments in `cwd`; waits for it.
ProcessResult run_process(const std::vector<std::string>& argv, const std::filesystem::path& cwd,
                          const std::vector<std::string>& extra_env = {});

std::filesystem::path bin_dir();  // where pneuma and the stages are built
// Runs bin_dir()/<executable> with the arguments in `cwd`.
ProcessResult run_bin(const std::string& executable, std::vector<std::string> args, const std::filesystem::path& cwd);
void write_text(const std::filesystem::path& file, const std::string& text);
std::string read_text(const std::filesystem::path& file);

}  // namespace pneuma::test
