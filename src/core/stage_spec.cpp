#include "core/stage_spec.h"

namespace pneuma {

namespace {
template <typename T>
const T* find_named(const std::vector<T>& items, const std::string& name) {
  for (const auto& item : items)
    if (item.name == name) return &item;
  return nullptr;
}
}  // namespace

const PortSpec* StageSpec::find_input(const std::string& port) const { return find_named(inputs, port); }
const PortSpec* StageSpec::find_output(const std::string& port) const { return find_named(outputs, port); }
const ParamSpec* StageSpec::find_param(const std::string& param) const { return find_named(params, param); }

const char* param_type_name(ParamSpec::Type type) {
  switch (type) {
    case ParamSpec::Type::Bool: return "true or false";
    case ParamSpec::Type::Integer: return "an integer";
    case ParamSpec::Type::Number: return "a number";
    case ParamSpec::Type::String: return "a string";
    case ParamSpec::Type::NumberList: return "a list of numbers";
    case ParamSpec::Type::StringList: return "a list of strings";
    case ParamSpec::Type::Any: return "any value";
  }
  return "?";
}

}  // namespace pneuma
