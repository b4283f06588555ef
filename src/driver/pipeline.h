#pragma once
// The pipeline.yaml model: cases (inputs per patient or phantom), steps (a Pneuma stage with
// its inputs, outputs and parameters, optionally expanded over a matrix), named targets.
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/stage_spec.h"
#include "io/yaml_reader.h"

namespace pneuma::driver {

struct CaseDef {
  std::string name;
  std::map<std::string, std::string> inputs;  // key -> path relative to the pipeline folder
  std::map<std::string, YAML::Node> input_nodes;
  YAML::Node node;
};

struct StepDef {
  std::string name;
  const StageSpec* stage = nullptr;
  std::vector<std::pair<std::string, YAML::Node>> inputs;   // port -> string or list of strings
  std::vector<std::pair<std::string, YAML::Node>> outputs;  // port -> path in the case folder
  YAML::Node params;
  std::vector<std::pair<std::string, std::vector<std::string>>> matrix;  // variable -> values
  std::vector<std::string> only_cases;  // empty: every case
  YAML::Node node;
};

struct Pipeline {
  std::filesystem::path file;
  std::filesystem::path base_dir;     // relative paths in the file are relative to this folder
  std::filesystem::path output_root;  // absolute
  std::vector<CaseDef> cases;
  std::vector<StepDef> steps;
  std::vector<std::pair<std::string, std::vector<std::string>>> targets;
  std::vector<std::string> default_targets;
  std::shared_ptr<YamlDocument> doc;

  const StepDef* find_step(const std::string& name) const;
  const CaseDef* find_case(const std::string& name) const;
};

// Parses and checks the schema (not the graph); throws ConfigError with file:line:column.
Pipeline load_pipeline(const std::filesystem::path& file);
Pipeline parse_pipeline(const std::string& text, const std::string& source_name,
                        const std::filesystem::path& base_dir);

// Names of cases, steps and targets become folder and file names.
bool is_safe_name(const std::string& name);

}  // namespace pneuma::driver
