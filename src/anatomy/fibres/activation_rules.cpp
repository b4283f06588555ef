#include "anatomy/fibres/activation_rules.h"

#include <algorithm>

#include <fmt/format.h>

#include "activation_thesis_yaml.h"

namespace pneuma::fibres {

namespace {

Muscle muscle_from(const YamlDocument& doc, const YAML::Node& key) {
  const std::string name = doc.as_string(key, "a muscle group");
  for (Muscle m : {Muscle::External, Muscle::Internal, Muscle::Parasternal, Muscle::DiaphragmCostal, Muscle::DiaphragmCrural})
    if (muscle_name(m) == name) return m;
  doc.fail(key, fmt::format("unknown muscle group '{}' (expected external_intercostal, internal_intercostal, "
                            "parasternal_intercostal, diaphragm_costal or diaphragm_crural)", name));
}

double coordinate(const FibreModel& m, std::size_t t, const std::string& along) {
  if (along == "interspace") return m.interspace_position[t];
  if (along == "ventral") return m.ventral[t];
  return m.sternal_position[t];  // "sternal"
}

}  // namespace

std::vector<ActivationRule> read_activation_rules(const YamlDocument& doc) {
  const YAML::Node& root = doc.root();
  doc.require_map(root, "the activation rules");
  doc.allow_keys(root, {"pneuma_activation", "groups"}, "the activation rules");
  if (doc.as_integer(doc.required(root, "pneuma_activation", "the activation rules"), "pneuma_activation") != 1)
    doc.fail(root["pneuma_activation"], "unsupported pneuma_activation version (expected 1)");
  const YAML::Node groups = doc.required(root, "groups", "the activation rules");
  doc.require_map(groups, "groups");
  std::vector<ActivationRule> rules;
  for (const auto& kv : groups) {
    ActivationRule r;
    r.muscle = muscle_from(doc, kv.first);
    const std::string what = "group '" + kv.first.as<std::string>() + "'";
    doc.require_map(kv.second, what);
    doc.allow_keys(kv.second, {"value", "ramps"}, what);
    if (kv.second["value"]) r.value = doc.as_number(kv.second["value"], what + " value");
    if (r.value < 0 || r.value > 1) doc.fail(kv.second["value"], what + ": value must lie in 0..1");
    if (kv.second["ramps"]) {
      doc.require_sequence(kv.second["ramps"], what + " ramps");
      for (const auto& rn : kv.second["ramps"]) {
        doc.require_map(rn, what + " ramp");
        doc.allow_keys(rn, {"along", "from", "to", "to_value"}, what + " ramp");
        Ramp ramp;
        ramp.along = doc.as_string(doc.required(rn, "along", what + " ramp"), "along");
        if (ramp.along != "interspace" && ramp.along != "ventral" && ramp.along != "sternal")
          doc.fail(rn["along"], "along: expected interspace, ventral or sternal");
        ramp.from = doc.as_number(doc.required(rn, "from", what + " ramp"), "from");
        ramp.to = doc.as_number(doc.required(rn, "to", what + " ramp"), "to");
        ramp.to_value = doc.as_number(doc.required(rn, "to_value", what + " ramp"), "to_value");
        if (ramp.from == ramp.to) doc.fail(rn["to"], "a ramp needs from != to");
        if (ramp.to_value < 0 || ramp.to_value > 1) doc.fail(rn["to_value"], "to_value must lie in 0..1");
        r.ramps.push_back(ramp);
      }
    }
    rules.push_back(r);
  }
  return rules;
}

void apply_activation(const std::vector<ActivationRule>& rules, FibreModel& model) {
  const std::size_t n = model.muscle.size();
  for (const auto& r : rules) {
    auto& g = model.gamma[muscle_name(r.muscle)];
    g.assign(n, 0.0);
    for (std::size_t t = 0; t < n; ++t) {
      if (model.muscle[t] != r.muscle) continue;
      double v = r.value;
      for (const auto& ramp : r.ramps) {
        const double s = std::clamp((coordinate(model, t, ramp.along) - ramp.from) / (ramp.to - ramp.from), 0.0, 1.0);
        v *= 1 + s * (ramp.to_value - 1);
      }
      g[t] = v;
    }
  }
}

const char* thesis_activation_yaml() { return kActivationThesisYaml; }

}  // namespace pneuma::fibres
