#pragma once
// Reading YAML configuration with positions: every schema error says file:line:column,
// the key, and what was expected (a UsageError, exit code 2).
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <initializer_list>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/error.h"

namespace pneuma {

class ConfigError : public UsageError {
 public:
  using UsageError::UsageError;
};

class YamlDocument {
 public:
  static YamlDocument load_file(const std::filesystem::path& file);
  static YamlDocument load_string(const std::string& text, std::string source_name);

  const YAML::Node& root() const { return root_; }
  const std::string& source() const { return source_; }

  // "file:line:column" of a node (1-based).
  std::string where(const YAML::Node& node) const;
  [[noreturn]] void fail(const YAML::Node& at, const std::string& message) const;

  // Schema helpers; `what` names the thing being read ("step 'mesh'").
  void require_map(const YAML::Node& node, const std::string& what) const;
  void require_sequence(const YAML::Node& node, const std::string& what) const;
  // Fails on the first key not in `allowed`, pointing at that key.
  void allow_keys(const YAML::Node& map, const std::vector<std::string>& allowed,
                  const std::string& what) const;
  YAML::Node required(const YAML::Node& map, const std::string& key, const std::string& what) const;

  std::string as_string(const YAML::Node& node, const std::string& what) const;
  double as_number(const YAML::Node& node, const std::string& what) const;
  long long as_integer(const YAML::Node& node, const std::string& what) const;
  bool as_bool(const YAML::Node& node, const std::string& what) const;
  std::vector<std::string> as_string_list(const YAML::Node& node, const std::string& what) const;

  // Untyped conversion for free-form values: quoted scalars stay strings; plain scalars become
  // bool, integer or number when they read as one.
  nlohmann::json to_json(const YAML::Node& node) const;

 private:
  YamlDocument(YAML::Node root, std::string source) : root_(std::move(root)), source_(std::move(source)) {}
  YAML::Node root_;
  std::string source_;
};

// Key positions are on the key node: iterate a map to get them.
std::string describe_node_type(const YAML::Node& node);

}  // namespace pneuma
