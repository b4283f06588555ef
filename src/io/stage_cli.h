#pragma once
// The stage contract shared by every pneuma-<stage> executable: --help and --version;
// explicit input and output paths (--<port> PATH); parameters from --params FILE and
// --set key=value, checked against the stage's spec; outputs written under temporary names
// and renamed into place only when the whole stage succeeded; a <output>.meta.json
// provenance sidecar beside each output; exit 0 on success, non-zero with a clear message.
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/stage_spec.h"

namespace pneuma {

class StageContext {
 public:
  const StageSpec& spec() const { return *spec_; }
  const nlohmann::json& params() const { return params_; }

  bool has_input(const std::string& port) const;
  const std::filesystem::path& input(const std::string& port) const;  // the single path of a port
  const std::vector<std::filesystem::path>& inputs(const std::string& port) const;

  bool has_output(const std::string& port) const;
  // Where the stage writes this output: a temporary path (file, or an existing empty folder
  // for folder outputs). It becomes the final path when the stage returns normally.
  const std::filesystem::path& output(const std::string& port) const;
  // The final name, for messages only.
  const std::filesystem::path& final_output(const std::string& port) const;

 private:
  friend int run_stage(const StageSpec&, int, char**, const std::function<void(StageContext&)>&);
  const StageSpec* spec_ = nullptr;
  nlohmann::json params_;
  std::map<std::string, std::vector<std::filesystem::path>> inputs_;
  std::map<std::string, std::filesystem::path> outputs_temp_;
  std::map<std::string, std::filesystem::path> outputs_final_;
};

using StageBody = std::function<void(StageContext&)>;

// Runs a stage: parses the command line, checks it, calls `body`, commits the outputs.
// Returns the process exit code.
int run_stage(const StageSpec& spec, int argc, char** argv, const StageBody& body);

// Text of the provenance sidecar for an output (deterministic: no time stamps, no host names).
nlohmann::json provenance_record(const StageSpec& spec, const nlohmann::json& params,
                                 const std::map<std::string, std::vector<std::filesystem::path>>& inputs,
                                 const std::map<std::string, std::string>& input_hashes);

}  // namespace pneuma
