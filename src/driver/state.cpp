#include "driver/state.h"

#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <vector>

#include <fmt/format.h>

#include "core/atomic_output.h"
#include "core/hash.h"
#include "core/log.h"
#include "core/paths.h"

namespace pneuma::driver {
namespace fs = std::filesystem;

namespace {

constexpr const char* kStateFile = ".pneuma/state.json";

bool stat_line(const fs::path& path, std::string& out, std::int64_t& newest_ns) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return false;
  const std::int64_t mtime = static_cast<std::int64_t>(st.st_mtim.tv_sec) * 1000000000LL + st.st_mtim.tv_nsec;
  newest_ns = std::max(newest_ns, mtime);
  out += fmt::format("{}:{}:{}", static_cast<long long>(st.st_size), mtime, static_cast<unsigned long long>(st.st_ino));
  return true;
}

std::string fingerprint_with_age(const fs::path& path, std::int64_t& newest_ns) {
  std::error_code ec;
  std::string out;
  if (fs::is_directory(path, ec)) {
    std::vector<fs::path> files;
    for (const auto& e : fs::recursive_directory_iterator(path, ec))
      if (e.is_regular_file()) files.push_back(e.path());
    std::sort(files.begin(), files.end());
    out = "dir";
    for (const auto& f : files) {
      out += ";" + fs::relative(f, path).generic_string() + "=";
      if (!stat_line(f, out, newest_ns)) return {};
    }
    return sha256_hex(out);
  }
  if (!stat_line(path, out, newest_ns)) return {};
  return out;
}

std::int64_t now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

nlohmann::json to_json(const FileRecord& f) {
  return {{"port", f.port}, {"path", f.path}, {"sha256", f.sha256}, {"fingerprint", f.fingerprint}};
}

FileRecord file_from_json(const nlohmann::json& j) {
  return {j.at("port"), j.at("path"), j.at("sha256"), j.at("fingerprint")};
}

}  // namespace

std::string fingerprint(const fs::path& path) {
  std::int64_t newest = 0;
  return fingerprint_with_age(path, newest);
}

FileRecord make_file_record(const std::string& port, const fs::path& path, const fs::path& base_dir) {
  FileRecord r;
  r.port = port;
  r.path = display_path(path, base_dir).generic_string();
  std::int64_t newest = 0;
  r.fingerprint = fingerprint_with_age(path, newest);
  r.sha256 = sha256_path(path);
  // A file changed within the file system's time resolution of now could change again with
  // the same size and mtime: do not trust its fingerprint (the "racy git" problem).
  if (now_ns() - newest < 2'000'000'000LL) r.fingerprint.clear();
  return r;
}

CaseState CaseState::load(const fs::path& case_dir) {
  CaseState s;
  s.file_ = case_dir / kStateFile;
  remove_stale_temporaries(s.file_);  // a driver killed while saving
  std::error_code ec;
  if (!fs::exists(s.file_, ec)) return s;
  try {
    const nlohmann::json j = nlohmann::json::parse(read_file(s.file_));
    if (j.value("format", 0) != 1) throw std::runtime_error("unknown format");
    for (const auto& [key, rec] : j.at("jobs").items()) {
      JobRecord r;
      r.stage = rec.at("stage");
      r.stage_version = rec.at("stage_version");
      r.params_hash = rec.at("params_hash");
      r.params = rec.at("params");
      for (const auto& f : rec.at("inputs")) r.inputs.push_back(file_from_json(f));
      for (const auto& f : rec.at("outputs")) r.outputs.push_back(file_from_json(f));
      s.jobs_[key] = std::move(r);
    }
  } catch (const std::exception& e) {
    log::warn("{}: unreadable driver state ({}); every job of this case will run again", s.file_.string(), e.what());
    s.jobs_.clear();
  }
  return s;
}

void CaseState::save() const {
  nlohmann::json jobs = nlohmann::json::object();
  for (const auto& [key, r] : jobs_) {
    nlohmann::json in = nlohmann::json::array(), out = nlohmann::json::array();
    for (const auto& f : r.inputs) in.push_back(to_json(f));
    for (const auto& f : r.outputs) out.push_back(to_json(f));
    jobs[key] = {{"stage", r.stage}, {"stage_version", r.stage_version}, {"params_hash", r.params_hash},
                 {"params", r.params}, {"inputs", in}, {"outputs", out}};
  }
  const nlohmann::json j = {{"format", 1}, {"jobs", jobs}};
  write_file_atomic(file_, j.dump(1) + "\n");
}

const JobRecord* CaseState::find(const std::string& key) const {
  auto it = jobs_.find(key);
  return it == jobs_.end() ? nullptr : &it->second;
}

JobRecord* CaseState::find_mutable(const std::string& key) {
  auto it = jobs_.find(key);
  return it == jobs_.end() ? nullptr : &it->second;
}

void CaseState::put(const std::string& key, JobRecord record) {
  jobs_[key] = std::move(record);
  dirty_ = true;
}

void CaseState::erase(const std::string& key) {
  if (jobs_.erase(key)) dirty_ = true;
}

}  // namespace pneuma::driver
