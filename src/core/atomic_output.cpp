#include "core/atomic_output.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <fstream>
#include <sstream>
#include <system_error>
#include <vector>

#include "core/error.h"

namespace pneuma {
namespace fs = std::filesystem;

namespace {

fs::path temp_name_for(const fs::path& final_path) {
  // Hidden, in the same folder (so rename is atomic), unique per process, and ending in the
  // final name so that format detection by extension (ITK, VTK) still works.
  const std::string name = temp_prefix() + std::to_string(::getpid()) + "." + final_path.filename().string();
  return final_path.parent_path() / name;
}

void fsync_path(const fs::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
}

void fsync_tree(const fs::path& dir) {
  for (const auto& entry : fs::recursive_directory_iterator(dir))
    if (entry.is_regular_file()) fsync_path(entry.path());
}

// Whether process `pid` still runs. A killed process whose parent died too stays a zombie until
// init reaps it, and init may be slow to (some container inits never are); kill(pid, 0) still
// succeeds on a zombie, so its state in /proc decides.
bool process_is_running(long pid) {
  if (pid <= 0 || ::kill(static_cast<pid_t>(pid), 0) != 0) return false;
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(stat, line)) return true;  // no /proc: trust kill()
  const std::size_t paren = line.rfind(')');    // the command name may hold spaces and ')'
  if (paren == std::string::npos || paren + 2 >= line.size()) return true;
  const char state = line[paren + 2];
  return state != 'Z' && state != 'X';
}

}  // namespace

std::optional<long> temp_owner_pid(const std::string& name, const std::string& final_name) {
  for (const char* prefix_text : {temp_prefix(), ".old-"}) {
    const std::string prefix = prefix_text;
    if (name.rfind(prefix, 0) != 0) continue;
    const std::size_t dot = name.find('.', prefix.size());
    if (dot == std::string::npos || dot == prefix.size()) return std::nullopt;
    const std::string digits = name.substr(prefix.size(), dot - prefix.size());
    if (digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 18) return std::nullopt;
    const std::string rest = name.substr(dot + 1);
    if (rest.rfind(final_name, 0) == 0 || temp_owner_pid(rest, final_name)) return std::stol(digits);
    return std::nullopt;
  }
  return std::nullopt;
}

void remove_stale_temporaries(const fs::path& final_path) {
  std::error_code ec;
  const fs::path dir = final_path.parent_path().empty() ? fs::path(".") : final_path.parent_path();
  if (!fs::is_directory(dir, ec)) return;
  std::vector<fs::path> stale;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const auto pid = temp_owner_pid(entry.path().filename().string(), final_path.filename().string());
    if (pid && (*pid == ::getpid() || !process_is_running(*pid))) stale.push_back(entry.path());
  }
  for (const auto& p : stale) fs::remove_all(p, ec);
}

AtomicOutput::AtomicOutput(fs::path final_path, Kind kind)
    : final_(std::move(final_path)), temp_(temp_name_for(final_)), kind_(kind) {
  std::error_code ec;
  if (!final_.parent_path().empty()) fs::create_directories(final_.parent_path(), ec);
  if (ec) throw Error(final_.parent_path().string() + ": cannot create folder: " + ec.message());
  fs::remove_all(temp_, ec);  // a leftover from a killed run with the same pid
  if (kind_ == Kind::Directory) {
    fs::create_directories(temp_, ec);
    if (ec) throw Error(temp_.string() + ": cannot create folder: " + ec.message());
  }
}

AtomicOutput::AtomicOutput(AtomicOutput&& other) noexcept
    : final_(std::move(other.final_)), temp_(std::move(other.temp_)), kind_(other.kind_),
      active_(other.active_) {
  other.active_ = false;
}

AtomicOutput::~AtomicOutput() { discard(); }

void AtomicOutput::discard() {
  if (!active_) return;
  std::error_code ec;
  fs::remove_all(temp_, ec);
  active_ = false;
}

void AtomicOutput::commit() {
  if (!active_) throw Error("internal: " + final_.string() + " committed twice");
  std::error_code ec;
  if (!fs::exists(temp_, ec))
    throw Error(final_.string() + ": the stage did not write this output");
  if (kind_ == Kind::File) {
    fsync_path(temp_);
    fs::rename(temp_, final_, ec);  // atomic replacement of an existing file
    if (ec) throw Error(final_.string() + ": cannot rename the finished output into place: " + ec.message());
  } else {
    fsync_tree(temp_);
    // A directory cannot replace a non-empty one atomically: move the old one aside first.
    const fs::path old = final_.parent_path() / (".old-" + std::to_string(::getpid()) + "." + final_.filename().string());
    fs::remove_all(old, ec);
    const bool had_old = fs::exists(final_);
    if (had_old) fs::rename(final_, old, ec);
    if (ec) throw Error(final_.string() + ": cannot move the previous output aside: " + ec.message());
    fs::rename(temp_, final_, ec);
    if (ec) throw Error(final_.string() + ": cannot rename the finished output into place: " + ec.message());
    if (had_old) fs::remove_all(old, ec);
  }
  fsync_path(final_.parent_path().empty() ? fs::path(".") : final_.parent_path());
  active_ = false;
}

void write_file_atomic(const fs::path& path, const std::string& content) {
  AtomicOutput out(path);
  {
    std::ofstream f(out.temp_path(), std::ios::binary | std::ios::trunc);
    if (!f) throw Error(path.string() + ": cannot open for writing");
    f << content;
    f.flush();
    if (!f) throw Error(path.string() + ": write failed (disk full?)");
  }
  out.commit();
}

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": cannot open for reading");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace pneuma
