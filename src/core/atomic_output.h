#pragma once
// Atomic writes: work goes to a temporary name in the destination's folder and is renamed
// onto the final name only by commit(). An interrupted or failed stage leaves no file under
// the final name, and a good earlier output stays untouched until the new one is complete.
#include <filesystem>
#include <optional>
#include <string>

namespace pneuma {

class AtomicOutput {
 public:
  enum class Kind { File, Directory };

  AtomicOutput(std::filesystem::path final_path, Kind kind = Kind::File);
  ~AtomicOutput();  // removes the temporary unless committed
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;
  AtomicOutput(AtomicOutput&&) noexcept;
  AtomicOutput& operator=(AtomicOutput&&) = delete;

  const std::filesystem::path& temp_path() const { return temp_; }
  const std::filesystem::path& final_path() const { return final_; }
  Kind kind() const { return kind_; }
  // Makes the temporary the final output (fsync'd file, rename). Throws on failure.
  void commit();
  void discard();

 private:
  std::filesystem::path final_;
  std::filesystem::path temp_;
  Kind kind_;
  bool active_ = true;
};

// Temporary names are ".tmp-<pid>.<final name>"; a directory output's previous tree is set
// aside as ".old-<pid>.<final name>" while the new one is renamed into place.
inline const char* temp_prefix() { return ".tmp-"; }
// The pid in `name` when it is a temporary or set-aside copy of `final_name` or of a file named
// after it (its ".meta.json" sidecar). Nested names count: a stage that writes atomically into
// its own temporary makes ".tmp-<pid>..tmp-<pid>.<final name>".
std::optional<long> temp_owner_pid(const std::string& name, const std::string& final_name);

// Removes, beside `final_path`, the temporaries of `final_path` left by processes that are gone
// (killed runs, zombies not yet reaped included), and any made by a process with this one's pid.
void remove_stale_temporaries(const std::filesystem::path& final_path);

// Writes text to a file atomically (temporary + fsync + rename).
void write_file_atomic(const std::filesystem::path& path, const std::string& content);

// Reads a whole file; throws InputError naming it.
std::string read_file(const std::filesystem::path& path);

}  // namespace pneuma
