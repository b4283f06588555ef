#pragma once
// Checks a stage's parameters against its spec and returns them in canonical form: every
// parameter present (defaults filled in), typed, keys sorted. The canonical JSON text is
// what the driver hashes, so equal parameters always give equal hashes.
#include <yaml-cpp/yaml.h>

#include <string>

#include <nlohmann/json.hpp>

#include "core/stage_spec.h"
#include "io/yaml_reader.h"

namespace pneuma {

// `params` may be undefined or null (all defaults). Errors point into `doc`.
nlohmann::json canonical_params(const StageSpec& spec, const YamlDocument& doc, const YAML::Node& params);

// Applies a command-line override "key=value" (value read as YAML) to canonical params.
void apply_param_override(const StageSpec& spec, nlohmann::json& params, const std::string& assignment);

std::string canonical_text(const nlohmann::json& value);
std::string params_hash(const nlohmann::json& canonical);

}  // namespace pneuma
