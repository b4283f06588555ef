#include "driver/staleness.h"

#include <fmt/format.h>

#include "core/hash.h"
#include "core/paths.h"

namespace pneuma::driver {
namespace fs = std::filesystem;

namespace {

std::string params_difference(const nlohmann::json& before, const nlohmann::json& now) {
  std::string out;
  for (const auto& [key, value] : now.items()) {
    if (!before.contains(key))
      out += fmt::format("{}{} (new) = {}", out.empty() ? "" : ", ", key, value.dump());
    else if (before[key] != value)
      out += fmt::format("{}{}: {} -> {}", out.empty() ? "" : ", ", key, before[key].dump(), value.dump());
  }
  for (const auto& [key, value] : before.items())
    if (!now.contains(key)) out += fmt::format("{}{} removed", out.empty() ? "" : ", ", key);
  return out.empty() ? "canonical form changed" : out;
}

// True when the file's content still has the recorded hash; refreshes the fingerprint.
bool content_unchanged(FileRecord& rec, const fs::path& path, bool& refreshed, const fs::path& base_dir) {
  const std::string fp = fingerprint(path);
  if (fp.empty()) return false;
  if (!rec.fingerprint.empty() && fp == rec.fingerprint) return true;
  if (sha256_path(path) != rec.sha256) return false;
  const FileRecord now = make_file_record(rec.port, path, base_dir);
  if (now.fingerprint != rec.fingerprint) {
    rec.fingerprint = now.fingerprint;
    refreshed = true;
  }
  return true;
}

}  // namespace

Decision decide_staleness(const Job& job, CaseState& state, const fs::path& base_dir) {
  JobRecord* rec = state.find_mutable(job.key);
  if (!rec) return {true, "never completed (no record of a successful run)"};
  if (rec->stage != job.stage->name) return {true, fmt::format("stage changed: {} -> {}", rec->stage, job.stage->name)};
  if (rec->stage_version != job.stage->version)
    return {true, fmt::format("stage '{}' version changed: {} -> {}", job.stage->name, rec->stage_version, job.stage->version)};
  if (rec->params_hash != job.params_hash)
    return {true, "parameters changed: " + params_difference(rec->params, job.params)};

  bool same_inputs = rec->inputs.size() == job.inputs.size();
  for (std::size_t i = 0; same_inputs && i < job.inputs.size(); ++i)
    same_inputs = rec->inputs[i].port == job.inputs[i].port &&
                  rec->inputs[i].path == display_path(job.inputs[i].path, base_dir).generic_string();
  if (!same_inputs) return {true, "the list of inputs changed"};

  bool same_outputs = rec->outputs.size() == job.outputs.size();
  for (std::size_t i = 0; same_outputs && i < job.outputs.size(); ++i)
    same_outputs = rec->outputs[i].path == display_path(job.outputs[i].path, base_dir).generic_string();
  if (!same_outputs) return {true, "the list of outputs changed"};

  std::error_code ec;
  for (const auto& o : job.outputs)
    if (!fs::exists(o.path, ec)) return {true, fmt::format("output {} is missing", display_path(o.path, base_dir).string())};

  bool refreshed = false;
  for (std::size_t i = 0; i < job.inputs.size(); ++i)
    if (!content_unchanged(rec->inputs[i], job.inputs[i].path, refreshed, base_dir))
      return {true, fmt::format("input {} changed", rec->inputs[i].path)};
  for (std::size_t i = 0; i < job.outputs.size(); ++i)
    if (!content_unchanged(rec->outputs[i], job.outputs[i].path, refreshed, base_dir))
      return {true, fmt::format("output {} was changed outside the pipeline", rec->outputs[i].path)};
  if (refreshed) state.mark_dirty();
  return {false, fmt::format("up to date ({} inputs, {} outputs unchanged)", job.inputs.size(), job.outputs.size())};
}

}  // namespace pneuma::driver
