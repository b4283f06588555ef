#include "anatomy/landmarks_file.h"

#include <cmath>

#include <fmt/format.h>

#include "core/atomic_output.h"
#include "core/error.h"

namespace pneuma {

namespace {

using nlohmann::json;

class Checker {
 public:
  Checker(std::size_t node_count, const std::string& source) : n_(node_count), source_(source) {}

  [[noreturn]] void fail(const std::string& path, const std::string& problem) const {
    throw InputError(fmt::format("{}: {}: {}", source_, path, problem));
  }

  void number(const json& j, const std::string& path) const {
    if (!j.is_number() || !std::isfinite(j.get<double>())) fail(path, "must be a finite number");
  }
  void string(const json& j, const std::string& path) const {
    if (!j.is_string()) fail(path, "must be a string");
  }
  void vec3(const json& j, const std::string& path) const {
    if (!j.is_array() || j.size() != 3) fail(path, "must be three numbers [x, y, z]");
    for (std::size_t a = 0; a < 3; ++a) number(j[a], fmt::format("{}[{}]", path, a));
  }
  void node(const json& j, const std::string& path) const {
    if (!j.is_number_integer()) fail(path, "must be a node id (an integer)");
    const auto id = j.get<long long>();
    if (id < 0 || static_cast<unsigned long long>(id) >= n_) fail(path, fmt::format("node {} is not in model.vtu ({} nodes)", id, n_));
  }
  void node_set(const json& j, const std::string& path) const {
    if (!j.is_array()) fail(path, "must be a list of node ids");
    for (std::size_t i = 0; i < j.size(); ++i) node(j[i], fmt::format("{}[{}]", path, i));
  }
  void face(const json& j, const std::string& path) const {
    if (!j.is_array() || j.size() != 3) fail(path, "must be a triangle of three node ids");
    node_set(j, path);
  }
  // a point of the mesh, or one outside it ({"position": [x, y, z], "outside_model": true}: a
  // muscle's origin above the model)
  void point(const json& j, const std::string& path) const {
    object(j, path);
    if (j.value("outside_model", false) && j.contains("position") && !j.contains("node")) {
      vec3(j["position"], path + ".position");
      return;
    }
    if (!j.contains("node") || !j.contains("position")) fail(path, "must be a point {\"node\": id, \"position\": [x, y, z]}");
    node(j["node"], path + ".node");
    vec3(j["position"], path + ".position");
  }
  void object(const json& j, const std::string& path) const {
    if (!j.is_object()) fail(path, "must be an object");
  }

  // A list at the top level is a node set or a face set, decided by its first entry.
  void set(const json& j, const std::string& path) const {
    if (!j.empty() && j[0].is_array())
      for (std::size_t i = 0; i < j.size(); ++i) face(j[i], fmt::format("{}[{}]", path, i));
    else
      node_set(j, path);
  }

  void rib(const json& r, const std::string& path) const {
    object(r, path);
    for (const auto& [key, v] : r.items()) {
      const std::string p = path + "." + key;
      if (key == "rib" || key == "neck_axis_from") string(v, p);
      else if (key == "side") {
        if (v != "left" && v != "right") fail(p, "must be \"left\" or \"right\"");
      } else if (key == "index" || key == "label") {
        if (!v.is_number_integer() || v.get<long long>() < 0 || v.get<long long>() > 255) fail(p, "must be an integer 0-255");
      } else if (key == "nodes") node_set(v, p);
      else if (key == "lateral_extreme") point(v, p);
      else if (key == "costovertebral_joint" || key == "costotransverse_joint" || key == "neck_axis") vec3(v, p);
      else if (key == "head_at_vertebra") {
        if (!v.is_boolean()) fail(p, "must be true or false");
      } else fail(p, "is not a rib entry");
    }
    for (const char* key : {"side", "index", "nodes"})
      if (!r.contains(key)) fail(path, fmt::format("has no '{}'", key));
  }

  void diaphragm(const json& d, const std::string& path) const {
    object(d, path);
    for (const auto& [key, v] : d.items()) {
      const std::string p = path + "." + key;
      if (key == "left_dome_apex" || key == "right_dome_apex") point(v, p);
      else if (key == "plane_X_y" || key == "plane_Z_x") number(v, p);
      else if (key == "lines") {
        object(v, p);
        for (const auto& [name, line] : v.items()) {
          const std::string lp = p + "." + name;
          object(line, lp);
          if (!line.contains("x") || !line.contains("y")) fail(lp, "must be a vertical line {\"x\": mm, \"y\": mm}");
          number(line["x"], lp + ".x");
          number(line["y"], lp + ".y");
        }
      } else fail(p, "is not a diaphragm entry");
    }
  }

  void top(const json& lm) const {
    if (!lm.is_object()) fail("(top level)", "must be an object of landmark sets");
    for (const auto& [key, v] : lm.items()) {
      if (key == "frame") string(v, key);
      else if (key == "notes") {
        if (!v.is_array()) fail(key, "must be a list of strings");
        for (std::size_t i = 0; i < v.size(); ++i) string(v[i], fmt::format("notes[{}]", i));
      } else if (key == "missing") {
        if (!v.is_array()) fail(key, "must be a list");
        for (std::size_t i = 0; i < v.size(); ++i) {
          const std::string p = fmt::format("missing[{}]", i);
          object(v[i], p);
          if (!v[i].contains("landmark") || !v[i].contains("why")) fail(p, "must be {\"landmark\": name, \"why\": reason}");
          string(v[i]["landmark"], p + ".landmark");
          string(v[i]["why"], p + ".why");
        }
      } else if (key == "ribs") {
        if (!v.is_array()) fail(key, "must be a list of ribs");
        for (std::size_t i = 0; i < v.size(); ++i) rib(v[i], fmt::format("ribs[{}]", i));
      } else if (key == "diaphragm") diaphragm(v, key);
      else if (v.is_array()) set(v, key);
      else if (v.is_object() && v.contains("position")) point(v, key);
      else if (v.is_object() && v.contains("nodes")) {
        for (const auto& [sub, x] : v.items()) {
          if (sub == "nodes") node_set(x, key + ".nodes");
          else if (sub == "hilum" || sub == "top") point(x, key + "." + sub);
          else fail(key + "." + sub, "is not part of a node set");
        }
      } else fail(key, "is not a point, a node set or a face set");
    }
  }

 private:
  std::size_t n_;
  std::string source_;
};

}  // namespace

void check_landmarks(const nlohmann::json& landmarks, std::size_t node_count, const std::string& source) {
  Checker(node_count, source).top(landmarks);
}

nlohmann::json parse_landmarks(const std::string& text, std::size_t node_count, const std::string& source) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const std::exception& e) {
    throw InputError(source + ": not valid JSON: " + e.what());
  }
  check_landmarks(j, node_count, source);
  return j;
}

nlohmann::json read_landmarks(const std::filesystem::path& file, std::size_t node_count) {
  return parse_landmarks(read_file(file), node_count, file.string());
}

}  // namespace pneuma
