#include "anatomy/completion/label_import.h"

#include <fmt/format.h>

#include "anatomy/label_schema.h"
#include "anatomy/totalsegmentator_ids.h"
#include "core/atomic_output.h"
#include "io/yaml_reader.h"

namespace pneuma::completion {

namespace {

// The schema id for a TotalSegmentator class id (nullopt: not a thoracic structure we model,
// which becomes soft tissue or abdomen).
std::optional<std::uint8_t> from_totalsegmentator(int id) {
  if (id == ts::kLungUpperLeft || id == ts::kLungLowerLeft) return schema::kLungLeft;
  if (id == ts::kLungUpperRight || id == ts::kLungMiddleRight || id == ts::kLungLowerRight) return schema::kLungRight;
  if (id >= 32 && id <= 43) return schema::vertebra(44 - id);  // T12..T1
  if (id >= 27 && id <= 31) return schema::vertebra(12 + 32 - id);  // L5..L1
  if (id >= 92 && id <= 103) return schema::rib(1, id - 91);
  if (id >= 104 && id <= 115) return schema::rib(-1, id - 103);
  if (id == ts::kSternum) return schema::kSternum;
  if (id == ts::kCostalCartilages) return kUnassignedCartilage;
  if (id == ts::kHeart || id == 61) return schema::kHeart;  // heart, left atrial appendage
  // abdominal organs: spleen, kidneys, gallbladder, liver, stomach, pancreas, adrenals,
  // bowel, bladder, prostate, kidney cysts, portal/splenic vein
  if ((id >= 1 && id <= 9) || (id >= 18 && id <= 24) || id == 64) return schema::kAbdomen;
  return std::nullopt;
}

std::optional<std::uint8_t> tissue_to_schema(const YamlDocument& doc, const YAML::Node& value, const std::string& what) {
  if (value.IsScalar()) {
    // a TotalSegmentator class name
    for (int id = 1; id <= 117; ++id)
      if (ts::label_name(id) == value.Scalar()) {
        const auto s = from_totalsegmentator(id);
        return s ? *s : schema::kSoftTissue;
      }
    doc.fail(value, fmt::format("{}: '{}' is not a TotalSegmentator class name (or give {{tissue: ...}})", what, value.Scalar()));
  }
  doc.require_map(value, what);
  doc.allow_keys(value, {"tissue", "side", "index"}, what);
  const std::string tissue = doc.as_string(doc.required(value, "tissue", what), what + " tissue");
  int side = 0;
  if (const YAML::Node s = value["side"]; s.IsDefined()) {
    const std::string v = doc.as_string(s, what + " side");
    if (v == "left") side = 1;
    else if (v == "right") side = -1;
    else doc.fail(s, fmt::format("{} side: expected left or right, found '{}'", what, v));
  }
  int index = 0;
  if (const YAML::Node i = value["index"]; i.IsDefined()) {
    if (tissue == "vertebra" && i.IsScalar() && !i.Scalar().empty() && (i.Scalar()[0] == 'T' || i.Scalar()[0] == 'L')) {
      const std::string v = i.Scalar();
      try {
        const int n = std::stoi(v.substr(1));
        index = v[0] == 'T' ? n : 12 + n;
        if ((v[0] == 'T' && (n < 1 || n > 12)) || (v[0] == 'L' && (n < 1 || n > 5))) throw std::out_of_range("");
      } catch (const std::exception&) {
        doc.fail(i, fmt::format("{} index: '{}' is not a vertebra (T1-T12, L1-L5)", what, v));
      }
    } else {
      index = static_cast<int>(doc.as_integer(i, what + " index"));
    }
  }
  auto need = [&](bool ok, const std::string& msg) {
    if (!ok) doc.fail(value, what + ": " + msg);
  };
  if (tissue == "soft_tissue" || tissue == "ignore") return schema::kSoftTissue;
  if (tissue == "abdomen") return schema::kAbdomen;
  if (tissue == "heart") return schema::kHeart;
  if (tissue == "sternum") return schema::kSternum;
  if (tissue == "lung") {
    need(side != 0, "a lung needs side: left or right");
    return schema::lung(side);
  }
  if (tissue == "vertebra") {
    need(index >= 1 && index <= 17, "a vertebra needs index T1-T12 or L1-L5 (or 1-17)");
    return schema::vertebra(index);
  }
  if (tissue == "rib") {
    if (side == 0 && index == 0) return kUnnumberedRib;
    need(side != 0 && index >= 1 && index <= 12, "a numbered rib needs side and index 1-12 (or neither, to number them)");
    return schema::rib(side, index);
  }
  if (tissue == "costal_cartilage") {
    if (side == 0 && index == 0) return kUnassignedCartilage;
    need(side != 0 && index >= 1 && index <= 12, "a costal cartilage needs side and index 1-12 (or neither)");
    return schema::cartilage(side, index);
  }
  doc.fail(value["tissue"], fmt::format(
      "{}: unknown tissue '{}' (expected soft_tissue, abdomen, heart, lung, sternum, vertebra, rib, costal_cartilage, ignore)",
      what, tissue));
}

}  // namespace

LabelMap totalsegmentator_map() {
  LabelMap m;
  m.name = "TotalSegmentator total";
  for (int id = 1; id <= 117; ++id) {
    const auto s = from_totalsegmentator(id);
    m.to_schema[id] = s ? *s : schema::kSoftTissue;
  }
  return m;
}

LabelMap parse_label_map(const std::string& text, const std::string& source_name) {
  const YamlDocument doc = YamlDocument::load_string(text, source_name);
  doc.require_map(doc.root(), "label map");
  doc.allow_keys(doc.root(), {"labels"}, "label map");
  const YAML::Node labels = doc.required(doc.root(), "labels", "label map");
  doc.require_map(labels, "labels");
  LabelMap m;
  m.name = source_name;
  for (auto it = labels.begin(); it != labels.end(); ++it) {
    const long long id = doc.as_integer(it->first, "label id");
    if (id < 1 || id > 1000000) doc.fail(it->first, fmt::format("label id {} out of range (1-1000000)", id));
    const std::string what = fmt::format("label {}", id);
    if (m.to_schema.count(static_cast<std::int32_t>(id))) doc.fail(it->first, what + " appears twice");
    m.to_schema[static_cast<std::int32_t>(id)] = *tissue_to_schema(doc, it->second, what);
  }
  if (m.to_schema.empty()) doc.fail(labels, "labels: the map is empty");
  return m;
}

LabelMap read_label_map(const std::filesystem::path& file) {
  std::string text;
  try {
    text = read_file(file);
  } catch (const Error& e) {
    throw ConfigError(e.what());
  }
  return parse_label_map(text, file.string());
}

ImportResult apply_label_map(const Volume<std::int32_t>& source, const LabelMap& map) {
  ImportResult r;
  r.labels = LabelVolume(source.grid, schema::kBackground);
  for (std::size_t v = 0; v < source.data.size(); ++v) {
    const std::int32_t id = source.data[v];
    if (id == 0) continue;
    ++r.source_counts[id];
    const auto it = map.to_schema.find(id);
    if (it == map.to_schema.end()) {
      r.unknown.insert(id);
      continue;
    }
    r.labels.data[v] = it->second;
  }
  return r;
}

}  // namespace pneuma::completion
