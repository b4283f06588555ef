#include "io/yaml_reader.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "core/utf8.h"

namespace pneuma {

namespace {

std::string mark_string(const std::string& source, const YAML::Mark& mark) {
  if (mark.is_null()) return source;
  return fmt::format("{}:{}:{}", source, mark.line + 1, mark.column + 1);
}

bool is_plain_scalar(const YAML::Node& node) { return node.IsScalar() && node.Tag() != "!"; }

}  // namespace

std::string describe_node_type(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null: return "nothing";
    case YAML::NodeType::Scalar: return fmt::format("'{}'", node.Scalar());
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Map: return "a mapping";
    default: return "an undefined value";
  }
}

YamlDocument YamlDocument::load_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ConfigError(file.string() + ": cannot open for reading");
  std::stringstream text;
  text << in.rdbuf();
  return load_string(text.str(), file.string());
}

YamlDocument YamlDocument::load_string(const std::string& text, std::string source_name) {
  // YAML is Unicode text. Without this check a stray Latin-1 byte passes yaml-cpp and fails
  // much later, where the parameters become JSON, in a message that names no file.
  const bool utf16_or_32 = text.size() >= 2 && (text.compare(0, 2, "\xFF\xFE") == 0 || text.compare(0, 2, "\xFE\xFF") == 0 ||
                                                 text.compare(0, 2, std::string("\0\0", 2)) == 0 || text[1] == '\0');
  if (const auto bad = first_invalid_utf8(text); bad && !utf16_or_32) {
    const std::size_t newline = *bad == 0 ? std::string::npos : text.rfind('\n', *bad - 1);
    const std::size_t line_begin = newline == std::string::npos ? 0 : newline + 1;
    const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(line_begin), '\n');
    const std::size_t column = *bad - line_begin + 1;
    throw ConfigError(fmt::format("{}:{}:{}: not UTF-8 text (byte 0x{:02X}): save the file as UTF-8", source_name, line, column,
                                  static_cast<unsigned char>(text[*bad])));
  }
  try {
    YAML::Node root = YAML::Load(text);
    return YamlDocument(root, std::move(source_name));
  } catch (const YAML::Exception& e) {
    throw ConfigError(fmt::format("{}: invalid YAML: {}", mark_string(source_name, e.mark), e.msg));
  }
}

std::string YamlDocument::where(const YAML::Node& node) const {
  if (!node.IsDefined()) return source_;  // a key that is absent has no position
  return mark_string(source_, node.Mark());
}

void YamlDocument::fail(const YAML::Node& at, const std::string& message) const {
  throw ConfigError(where(at) + ": " + message);
}

void YamlDocument::require_map(const YAML::Node& node, const std::string& what) const {
  if (!node.IsMap()) fail(node, fmt::format("{}: expected a mapping (key: value), found {}", what, describe_node_type(node)));
}

void YamlDocument::require_sequence(const YAML::Node& node, const std::string& what) const {
  if (!node.IsSequence()) fail(node, fmt::format("{}: expected a list, found {}", what, describe_node_type(node)));
}

void YamlDocument::allow_keys(const YAML::Node& map, const std::vector<std::string>& allowed,
                              const std::string& what) const {
  std::set<std::string> seen;
  for (auto it = map.begin(); it != map.end(); ++it) {
    if (!it->first.IsScalar()) fail(it->first, what + ": keys must be plain names");
    const std::string key = it->first.Scalar();
    if (!seen.insert(key).second) fail(it->first, fmt::format("{}: key '{}' appears twice", what, key));
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      fail(it->first, fmt::format("{}: unknown key '{}' (expected one of: {})", what, key, list));
    }
  }
}

YAML::Node YamlDocument::required(const YAML::Node& map, const std::string& key, const std::string& what) const {
  const YAML::Node value = map[key];
  if (!value.IsDefined() || value.IsNull())
    fail(map, fmt::format("{}: missing required key '{}'", what, key));
  return value;
}

std::string YamlDocument::as_string(const YAML::Node& node, const std::string& what) const {
  if (!node.IsScalar()) fail(node, fmt::format("{}: expected a string, found {}", what, describe_node_type(node)));
  return node.Scalar();
}

double YamlDocument::as_number(const YAML::Node& node, const std::string& what) const {
  if (is_plain_scalar(node)) {
    try {
      const std::string s = node.Scalar();
      std::size_t used = 0;
      const double v = std::stod(s, &used);
      if (used == s.size() && std::isfinite(v)) return v;
      if (used == s.size())
        fail(node, fmt::format("{}: expected a finite number, found '{}'", what, s));
    } catch (const std::logic_error&) {
    }
  }
  fail(node, fmt::format("{}: expected a number, found {}", what, describe_node_type(node)));
}

long long YamlDocument::as_integer(const YAML::Node& node, const std::string& what) const {
  if (is_plain_scalar(node)) {
    try {
      const std::string s = node.Scalar();
      std::size_t used = 0;
      const long long v = std::stoll(s, &used);
      if (used == s.size()) return v;
    } catch (const std::logic_error&) {
    }
  }
  fail(node, fmt::format("{}: expected an integer, found {}", what, describe_node_type(node)));
}

bool YamlDocument::as_bool(const YAML::Node& node, const std::string& what) const {
  if (is_plain_scalar(node)) {
    const std::string& s = node.Scalar();
    if (s == "true") return true;
    if (s == "false") return false;
  }
  fail(node, fmt::format("{}: expected true or false, found {}", what, describe_node_type(node)));
}

std::vector<std::string> YamlDocument::as_string_list(const YAML::Node& node, const std::string& what) const {
  std::vector<std::string> out;
  if (node.IsScalar()) {
    out.push_back(node.Scalar());
    return out;
  }
  require_sequence(node, what);
  for (const auto& item : node) out.push_back(as_string(item, what + " item"));
  return out;
}

nlohmann::json YamlDocument::to_json(const YAML::Node& node) const {
  switch (node.Type()) {
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined:
      return nullptr;
    case YAML::NodeType::Sequence: {
      nlohmann::json arr = nlohmann::json::array();
      for (const auto& item : node) arr.push_back(to_json(item));
      return arr;
    }
    case YAML::NodeType::Map: {
      nlohmann::json obj = nlohmann::json::object();
      for (auto it = node.begin(); it != node.end(); ++it) {
        const std::string key = as_string(it->first, "key");
        if (obj.contains(key)) fail(it->first, fmt::format("key '{}' appears twice", key));
        obj[key] = to_json(it->second);
      }
      return obj;
    }
    case YAML::NodeType::Scalar: {
      const std::string& s = node.Scalar();
      if (!is_plain_scalar(node)) return s;
      if (s == "true") return true;
      if (s == "false") return false;
      if (s == "null" || s == "~") return nullptr;
      try {
        std::size_t used = 0;
        const long long i = std::stoll(s, &used);
        if (used == s.size()) return i;
      } catch (const std::logic_error&) {
      }
      try {
        std::size_t used = 0;
        const double d = std::stod(s, &used);
        if (used == s.size() && std::isfinite(d)) return d;
      } catch (const std::logic_error&) {
      }
      return s;
    }
  }
  return nullptr;
}

}  // namespace pneuma
