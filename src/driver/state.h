#pragma once
// What the driver remembers about each job that completed, kept in the case folder
// (<output_root>/<case>/.pneuma/state.json). A job is recorded only after it exited 0 and all
// its outputs exist, so an interrupted job is never taken as complete.
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace pneuma::driver {

// Cheap identity of a file or folder tree from stat() alone (size, mtime, inode). When it is
// unchanged the recorded content hash is trusted; otherwise the content is hashed again.
std::string fingerprint(const std::filesystem::path& path);

struct FileRecord {
  std::string port;
  std::string path;         // relative to the pipeline folder
  std::string sha256;
  std::string fingerprint;  // empty when it was too fresh to trust (written this very second)
};

struct JobRecord {
  std::string stage;
  std::string stage_version;
  std::string params_hash;
  nlohmann::json params;
  std::vector<FileRecord> inputs;
  std::vector<FileRecord> outputs;
};

class CaseState {
 public:
  static CaseState load(const std::filesystem::path& case_dir);  // missing or unreadable: empty
  void save() const;                                             // atomic

  const JobRecord* find(const std::string& job_key) const;
  void put(const std::string& job_key, JobRecord record);
  void erase(const std::string& job_key);
  JobRecord* find_mutable(const std::string& job_key);
  bool dirty() const { return dirty_; }
  void mark_dirty() { dirty_ = true; }

 private:
  std::filesystem::path file_;
  std::map<std::string, JobRecord> jobs_;
  bool dirty_ = false;
};

// A file record for `path` now: its hash, and its fingerprint if old enough to be trusted.
FileRecord make_file_record(const std::string& port, const std::filesystem::path& path,
                            const std::filesystem::path& base_dir);

}  // namespace pneuma::driver
