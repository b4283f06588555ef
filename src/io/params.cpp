#include "io/params.h"

#include <algorithm>

#include <fmt/format.h>

#include "core/hash.h"

namespace pneuma {

namespace {

nlohmann::json typed_value(const ParamSpec& p, const YamlDocument& doc, const YAML::Node& node) {
  const std::string what = fmt::format("parameter '{}'", p.name);
  auto check_range = [&](double v, const YAML::Node& at) {
    if (p.min && v < *p.min) doc.fail(at, fmt::format("{}: {} is below the minimum {}", what, v, *p.min));
    if (p.max && v > *p.max) doc.fail(at, fmt::format("{}: {} is above the maximum {}", what, v, *p.max));
  };
  switch (p.type) {
    case ParamSpec::Type::Bool:
      return doc.as_bool(node, what);
    case ParamSpec::Type::Integer: {
      const long long v = doc.as_integer(node, what);
      check_range(static_cast<double>(v), node);
      return v;
    }
    case ParamSpec::Type::Number: {
      const double v = doc.as_number(node, what);
      check_range(v, node);
      return v;
    }
    case ParamSpec::Type::String: {
      std::string v = doc.as_string(node, what);
      if (!p.choices.empty() && std::find(p.choices.begin(), p.choices.end(), v) == p.choices.end()) {
        std::string list;
        for (const auto& c : p.choices) list += (list.empty() ? "" : ", ") + c;
        doc.fail(node, fmt::format("{}: '{}' is not one of: {}", what, v, list));
      }
      return v;
    }
    case ParamSpec::Type::NumberList: {
      doc.require_sequence(node, what);
      nlohmann::json arr = nlohmann::json::array();
      for (const auto& item : node) {
        const double v = doc.as_number(item, what + " item");
        check_range(v, item);
        arr.push_back(v);
      }
      return arr;
    }
    case ParamSpec::Type::StringList: {
      nlohmann::json arr = nlohmann::json::array();
      for (const auto& s : doc.as_string_list(node, what)) arr.push_back(s);
      return arr;
    }
    case ParamSpec::Type::Any:
      return doc.to_json(node);
  }
  return nullptr;
}

// Numbers are stored as doubles whatever their spelling ("2" and "2.0" hash alike).
nlohmann::json normalise_default(const ParamSpec& p) {
  nlohmann::json v = nlohmann::json::parse(p.default_json);
  if (p.type == ParamSpec::Type::Number) return v.get<double>();
  if (p.type == ParamSpec::Type::NumberList) {
    nlohmann::json arr = nlohmann::json::array();
    for (const auto& x : v) arr.push_back(x.get<double>());
    return arr;
  }
  return v;
}

}  // namespace

nlohmann::json canonical_params(const StageSpec& spec, const YamlDocument& doc, const YAML::Node& params) {
  nlohmann::json out = nlohmann::json::object();
  const std::string what = fmt::format("parameters of stage '{}'", spec.name);
  if (params.IsDefined() && !params.IsNull()) {
    doc.require_map(params, what);
    for (auto it = params.begin(); it != params.end(); ++it) {
      const std::string key = doc.as_string(it->first, what);
      const ParamSpec* p = spec.find_param(key);
      if (!p) {
        std::string list;
        for (const auto& q : spec.params) list += (list.empty() ? "" : ", ") + q.name;
        doc.fail(it->first, fmt::format("unknown parameter '{}' for stage '{}' (known: {})", key, spec.name,
                                        list.empty() ? "none" : list));
      }
      if (out.contains(key)) doc.fail(it->first, fmt::format("parameter '{}' appears twice", key));
      out[key] = typed_value(*p, doc, it->second);
    }
  }
  for (const auto& p : spec.params) {
    if (out.contains(p.name)) continue;
    if (p.default_json.empty())
      doc.fail(params.IsDefined() ? params : doc.root(),
               fmt::format("stage '{}' needs parameter '{}' ({}: {})", spec.name, p.name, param_type_name(p.type), p.help));
    out[p.name] = normalise_default(p);
  }
  return out;
}

void apply_param_override(const StageSpec& spec, nlohmann::json& params, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw UsageError(fmt::format("--set '{}': expected key=value", assignment));
  const std::string key = assignment.substr(0, eq);
  const ParamSpec* p = spec.find_param(key);
  if (!p) throw UsageError(fmt::format("--set: unknown parameter '{}' for stage '{}'", key, spec.name));
  const YamlDocument doc = YamlDocument::load_string(assignment.substr(eq + 1), "--set " + key);
  params[key] = typed_value(*p, doc, doc.root());
}

std::string canonical_text(const nlohmann::json& value) { return value.dump(); }

std::string params_hash(const nlohmann::json& canonical) { return sha256_hex(canonical_text(canonical)); }

}  // namespace pneuma
