#include "driver/pipeline.h"

#include <algorithm>

#include <fmt/format.h>

#include "catalog.h"
#include "core/atomic_output.h"

namespace pneuma::driver {
namespace fs = std::filesystem;

bool is_safe_name(const std::string& name) {
  if (name.empty() || name.size() > 100 || name == "." || name == "..") return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' ||
           c == '.';
  });
}

const StepDef* Pipeline::find_step(const std::string& name) const {
  for (const auto& s : steps)
    if (s.name == name) return &s;
  return nullptr;
}

const CaseDef* Pipeline::find_case(const std::string& name) const {
  for (const auto& c : cases)
    if (c.name == name) return &c;
  return nullptr;
}

namespace {

std::string checked_name(const YamlDocument& doc, const YAML::Node& key, const std::string& what) {
  const std::string name = doc.as_string(key, what);
  if (!is_safe_name(name))
    doc.fail(key, fmt::format("{} '{}': use only letters, digits, '_', '-' and '.'", what, name));
  return name;
}

std::string known_stage_list() {
  std::string list;
  for (const StageSpec* s : stage_catalog()) list += (list.empty() ? "" : ", ") + s->name;
  return list;
}

void check_port_value(const YamlDocument& doc, const YAML::Node& value, const std::string& what) {
  if (value.IsScalar()) return;
  if (value.IsSequence()) {
    for (const auto& item : value)
      if (!item.IsScalar()) doc.fail(item, what + ": expected a path or a ${reference}");
    return;
  }
  doc.fail(value, fmt::format("{}: expected a path, a ${{reference}} or a list of them, found {}", what,
                              describe_node_type(value)));
}

StepDef parse_step(const YamlDocument& doc, const YAML::Node& key, const YAML::Node& node) {
  StepDef step;
  step.name = checked_name(doc, key, "step name");
  step.node = node;
  const std::string what = fmt::format("step '{}'", step.name);
  doc.require_map(node, what);
  doc.allow_keys(node, {"stage", "inputs", "outputs", "params", "matrix", "cases"}, what);

  const YAML::Node stage_node = doc.required(node, "stage", what);
  const std::string stage_name = doc.as_string(stage_node, what + " stage");
  step.stage = find_stage(stage_name);
  if (!step.stage)
    doc.fail(stage_node, fmt::format("{}: unknown stage '{}' (Pneuma's stages: {})", what, stage_name, known_stage_list()));

  if (const YAML::Node in = node["inputs"]; in.IsDefined() && !in.IsNull()) {
    doc.require_map(in, what + " inputs");
    for (auto it = in.begin(); it != in.end(); ++it) {
      const std::string port = doc.as_string(it->first, what + " input");
      if (!step.stage->find_input(port)) {
        std::string list;
        for (const auto& p : step.stage->inputs) list += (list.empty() ? "" : ", ") + p.name;
        doc.fail(it->first, fmt::format("{}: stage '{}' has no input '{}' (inputs: {})", what, stage_name, port,
                                        list.empty() ? "none" : list));
      }
      check_port_value(doc, it->second, fmt::format("{} input '{}'", what, port));
      step.inputs.emplace_back(port, it->second);
    }
  }
  if (const YAML::Node out = node["outputs"]; out.IsDefined() && !out.IsNull()) {
    doc.require_map(out, what + " outputs");
    for (auto it = out.begin(); it != out.end(); ++it) {
      const std::string port = doc.as_string(it->first, what + " output");
      if (!step.stage->find_output(port)) {
        std::string list;
        for (const auto& p : step.stage->outputs) list += (list.empty() ? "" : ", ") + p.name;
        doc.fail(it->first, fmt::format("{}: stage '{}' has no output '{}' (outputs: {})", what, stage_name, port, list));
      }
      doc.as_string(it->second, fmt::format("{} output '{}'", what, port));
      step.outputs.emplace_back(port, it->second);
    }
  }
  for (const auto& p : step.stage->inputs) {
    const bool given = std::any_of(step.inputs.begin(), step.inputs.end(), [&](auto& kv) { return kv.first == p.name; });
    if (p.required && !given)
      doc.fail(node, fmt::format("{}: stage '{}' needs input '{}' ({})", what, stage_name, p.name, p.help));
  }
  for (const auto& p : step.stage->outputs) {
    const bool given = std::any_of(step.outputs.begin(), step.outputs.end(), [&](auto& kv) { return kv.first == p.name; });
    if (p.required && !given)
      doc.fail(node, fmt::format("{}: stage '{}' needs output '{}' ({})", what, stage_name, p.name, p.help));
  }
  if (const YAML::Node params = node["params"]; params.IsDefined()) step.params = params;
  if (const YAML::Node m = node["matrix"]; m.IsDefined() && !m.IsNull()) {
    doc.require_map(m, what + " matrix");
    for (auto it = m.begin(); it != m.end(); ++it) {
      const std::string var = checked_name(doc, it->first, what + " matrix variable");
      std::vector<std::string> values = doc.as_string_list(it->second, fmt::format("{} matrix '{}'", what, var));
      if (values.empty()) doc.fail(it->second, fmt::format("{} matrix '{}': needs at least one value", what, var));
      for (const auto& v : values)
        if (!is_safe_name(v))
          doc.fail(it->second, fmt::format("{} matrix '{}': value '{}' must be a plain name (it names a folder)", what, var, v));
      step.matrix.emplace_back(var, std::move(values));
    }
  }
  if (const YAML::Node c = node["cases"]; c.IsDefined() && !c.IsNull())
    step.only_cases = doc.as_string_list(c, what + " cases");
  return step;
}

}  // namespace

Pipeline parse_pipeline(const std::string& text, const std::string& source_name, const fs::path& base_dir) {
  Pipeline p;
  p.doc = std::make_shared<YamlDocument>(YamlDocument::load_string(text, source_name));
  const YamlDocument& doc = *p.doc;
  const YAML::Node& root = doc.root();
  p.file = source_name;
  p.base_dir = fs::absolute(base_dir).lexically_normal();
  doc.require_map(root, "pipeline");
  doc.allow_keys(root, {"pneuma", "output_root", "cases", "steps", "targets", "default"}, "pipeline");

  if (const YAML::Node v = root["pneuma"]; v.IsDefined()) {
    if (doc.as_integer(v, "pneuma (schema version)") != 1) doc.fail(v, "pneuma: this driver reads schema version 1");
  }
  std::string out = "out";
  if (const YAML::Node o = root["output_root"]; o.IsDefined()) out = doc.as_string(o, "output_root");
  if (out.empty()) doc.fail(root["output_root"], "output_root: must not be empty");
  p.output_root = (p.base_dir / out).lexically_normal();
  if (p.output_root == p.base_dir)
    doc.fail(root["output_root"], "output_root: must be a folder below the pipeline's folder, not the folder itself");

  const YAML::Node cases = doc.required(root, "cases", "pipeline");
  doc.require_map(cases, "cases");
  for (auto it = cases.begin(); it != cases.end(); ++it) {
    CaseDef c;
    c.name = checked_name(doc, it->first, "case name");
    c.node = it->second;
    const std::string what = fmt::format("case '{}'", c.name);
    if (!it->second.IsNull()) {
      doc.require_map(it->second, what);
      for (auto j = it->second.begin(); j != it->second.end(); ++j) {
        const std::string key = checked_name(doc, j->first, what + " input name");
        if (c.inputs.count(key)) doc.fail(j->first, fmt::format("{}: input '{}' appears twice", what, key));
        c.inputs[key] = doc.as_string(j->second, fmt::format("{} input '{}'", what, key));
        c.input_nodes[key] = j->second;
      }
    }
    if (p.find_case(c.name)) doc.fail(it->first, fmt::format("case '{}' defined twice", c.name));
    p.cases.push_back(std::move(c));
  }
  if (p.cases.empty()) doc.fail(cases, "cases: define at least one case");

  const YAML::Node steps = doc.required(root, "steps", "pipeline");
  doc.require_map(steps, "steps");
  for (auto it = steps.begin(); it != steps.end(); ++it) {
    StepDef s = parse_step(doc, it->first, it->second);
    if (p.find_step(s.name)) doc.fail(it->first, fmt::format("step '{}' defined twice", s.name));
    for (const auto& cn : s.only_cases)
      if (!p.find_case(cn)) doc.fail(it->second["cases"], fmt::format("step '{}': unknown case '{}'", s.name, cn));
    p.steps.push_back(std::move(s));
  }

  if (const YAML::Node t = root["targets"]; t.IsDefined() && !t.IsNull()) {
    doc.require_map(t, "targets");
    for (auto it = t.begin(); it != t.end(); ++it) {
      const std::string name = checked_name(doc, it->first, "target name");
      if (p.find_step(name)) doc.fail(it->first, fmt::format("target '{}' has the name of a step", name));
      std::vector<std::string> members = doc.as_string_list(it->second, fmt::format("target '{}'", name));
      for (const auto& m : members)
        if (!p.find_step(m)) doc.fail(it->second, fmt::format("target '{}': unknown step '{}'", name, m));
      p.targets.emplace_back(name, std::move(members));
    }
  }
  if (const YAML::Node d = root["default"]; d.IsDefined() && !d.IsNull()) {
    p.default_targets = doc.as_string_list(d, "default");
    for (const auto& name : p.default_targets) {
      const bool is_target = std::any_of(p.targets.begin(), p.targets.end(), [&](auto& t) { return t.first == name; });
      if (!is_target && !p.find_step(name)) doc.fail(d, fmt::format("default: unknown step or target '{}'", name));
    }
  }
  return p;
}

Pipeline load_pipeline(const fs::path& file) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) throw ConfigError(file.string() + ": no such pipeline file");
  std::string text;
  try {
    text = read_file(file);
  } catch (const Error& e) {
    throw ConfigError(e.what());
  }
  return parse_pipeline(text, file.string(), fs::absolute(file).parent_path());
}

}  // namespace pneuma::driver
