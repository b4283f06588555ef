#pragma once
// Activation maps gamma (thesis eq. 2.8: T_CE = T0 f_CE(lambda) alpha(t) gamma) as rules read
// from a YAML file, so the numbers live with their sources, not in code:
//
//   pneuma_activation: 1
//   groups:
//     external_intercostal:          # one of the muscle names (muscle_name)
//       value: 1.0                   # gamma where every ramp is at its start
//       ramps:                       # each multiplies: 1 at `from`, `to_value` at `to`, linear,
//         - {along: interspace, from: 0, to: 1, to_value: 0}   # held constant beyond both ends
//         - {along: ventral, from: 0, to: 1, to_value: 0}
//
// Coordinates: `interspace` (0 at the layer's highest interspace, 1 at its lowest), `ventral`
// (0 at the layer's dorsal extreme, 1 at its ventral extreme), `sternal` (parasternal: 0 at the
// sternum, 1 at the costochondral junction). Muscles without a rule get gamma 0.
#include <string>
#include <vector>

#include "anatomy/fibres/fibre_model.h"
#include "io/yaml_reader.h"

namespace pneuma::fibres {

struct Ramp {
  std::string along;
  double from = 0, to = 1, to_value = 0;
};
struct ActivationRule {
  Muscle muscle = Muscle::None;
  double value = 1;
  std::vector<Ramp> ramps;
};

// Errors name the file, line and column (ConfigError).
std::vector<ActivationRule> read_activation_rules(const YamlDocument& doc);

// Fills model.gamma[group] for every group with a rule (zero outside the group's elements).
void apply_activation(const std::vector<ActivationRule>& rules, FibreModel& model);

// The thesis's defaults (§3.2.1), the text of config/activation_thesis.yaml.
const char* thesis_activation_yaml();

}  // namespace pneuma::fibres
