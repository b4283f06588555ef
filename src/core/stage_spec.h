#pragma once
// What a stage is, as data: its name, version, ports and parameters. The driver reads the
// same specs as the stage executables, so it can check a pipeline before running anything.
#include <optional>
#include <string>
#include <vector>

namespace pneuma {

struct PortSpec {
  enum class Kind { File, Directory };
  std::string name;     // command-line option --<name> and the key in pipeline.yaml
  std::string help;
  Kind kind = Kind::File;
  bool required = true;
  bool multiple = false;  // inputs only: the option may be given several times
};

struct ParamSpec {
  enum class Type { Bool, Integer, Number, String, NumberList, StringList, Any };
  std::string name;
  Type type = Type::Number;
  std::string default_json;  // JSON text of the default; empty means required
  std::string help;          // with units, e.g. "voxel spacing (mm)"
  std::optional<double> min;  // for Integer / Number / NumberList
  std::optional<double> max;
  std::vector<std::string> choices;  // for String, when it is an enumeration
};

struct StageSpec {
  std::string name;     // executable pneuma-<name>
  std::string version;  // bump when the stage's outputs for the same inputs change
  std::string summary;
  std::vector<PortSpec> inputs;
  std::vector<PortSpec> outputs;
  std::vector<ParamSpec> params;

  const PortSpec* find_input(const std::string& port) const;
  const PortSpec* find_output(const std::string& port) const;
  const ParamSpec* find_param(const std::string& param) const;
  std::string executable() const { return "pneuma-" + name; }
};

const char* param_type_name(ParamSpec::Type type);

}  // namespace pneuma
