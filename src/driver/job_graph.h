#pragma once
// Expands a pipeline into jobs (one per case, step and matrix combination), resolves
// references, and checks the graph: missing inputs, duplicate outputs, outputs outside the
// output root, cycles. Every problem is a ConfigError naming its place in pipeline.yaml.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "driver/pipeline.h"

namespace pneuma::driver {

struct JobInput {
  std::string port;
  std::filesystem::path path;  // absolute, normalised
};

struct JobOutput {
  std::string port;
  std::filesystem::path path;  // absolute, normalised, inside the case folder
  PortSpec::Kind kind = PortSpec::Kind::File;
};

struct Job {
  std::string id;        // "sample/cpr[open]"
  std::string key;       // id inside its case: "cpr[open]"
  std::string case_name;
  std::string step_name;
  const StageSpec* stage = nullptr;
  std::vector<JobInput> inputs;
  std::vector<JobOutput> outputs;
  nlohmann::json params;
  std::string params_hash;
  std::vector<std::size_t> deps;  // jobs that produce one of its inputs, sorted, unique
  std::filesystem::path case_dir;
  std::filesystem::path log_file;
  std::filesystem::path params_file;
};

struct JobGraph {
  std::vector<Job> jobs;            // in a topological order
  std::filesystem::path base_dir;
  std::filesystem::path output_root;
};

JobGraph build_job_graph(const Pipeline& pipeline);

// The jobs the targets need (with everything upstream), in topological order. Targets are
// names of targets, steps, or jobs ("cpr[open]", "sample/labels"); none means the pipeline's
// default (or every step). `only_case` restricts to one case. Unknown names: UsageError.
std::vector<std::size_t> select_jobs(const Pipeline& pipeline, const JobGraph& graph,
                                     const std::vector<std::string>& targets, const std::string& only_case);

}  // namespace pneuma::driver
