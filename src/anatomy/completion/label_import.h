#pragma once
// From a user's label map to Pneuma's schema: TotalSegmentator's `total` ids built in, any
// other map through a small YAML file:
//
//   labels:
//     1: {tissue: lung, side: left}
//     3: {tissue: rib}                 # all ribs in one label: split and numbered later
//     4: {tissue: rib, side: right, index: 7}
//     5: {tissue: vertebra, index: T8}
//     9: rib_left_7                    # or a TotalSegmentator class name
//
// Tissues: soft_tissue, abdomen, heart, lung, sternum, vertebra, rib, costal_cartilage,
// ignore (becomes soft tissue).
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/volume.h"

namespace pneuma::completion {

// Ids used only while completing (never written).
inline constexpr std::uint8_t kUnassignedCartilage = 250;
inline constexpr std::uint8_t kUnnumberedRib = 251;

struct LabelMap {
  std::map<std::int32_t, std::uint8_t> to_schema;  // source id -> schema id (or a temporary id)
  std::string name;                                // "TotalSegmentator total" or the file
};

LabelMap totalsegmentator_map();
// Throws ConfigError with file:line:column on a bad map.
LabelMap read_label_map(const std::filesystem::path& yaml_file);
LabelMap parse_label_map(const std::string& text, const std::string& source_name);

struct ImportResult {
  LabelVolume labels;               // schema ids (plus the temporary ids above)
  std::set<std::int32_t> unknown;   // source ids the map does not know
  std::map<std::int32_t, std::size_t> source_counts;
};
ImportResult apply_label_map(const Volume<std::int32_t>& source, const LabelMap& map);

}  // namespace pneuma::completion
