#pragma once
// Reading landmarks.json (written by the fibres stage, see anatomy/fibres/landmarks.h) with its
// shape checked once, so that every reader (solve, measure) can index it without meeting a
// value of the wrong type or a node that model.vtu does not have. A problem is an InputError
// naming the file and the JSON path ("landmarks.json: ribs[3].nodes[17]: ...").
#include <cstddef>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

namespace pneuma {

// The shape every entry must have:
//   a point        {"node": id, "position": [x, y, z]}         point_a, dome apexes, lateral extremes
//   a node set     [id, ...]                                    fixed_vertebral, ...
//   a face set     [[id, id, id], ...]                          contact, sternal_loading, ...
//   an opening     {"nodes": [id, ...], "hilum": point}         airway_opening_<side>
//                  {"nodes": [id, ...], "top": point}           heart_outlet
//   ribs           [{rib, side, index, nodes, lateral_extreme?, joints and neck axis?}, ...]
//   diaphragm      {left/right_dome_apex, lines: {L1..: {x, y}}, plane_X_y, plane_Z_x}
//   frame, notes, missing ([{landmark, why}])
// Ids must be below `node_count`.
void check_landmarks(const nlohmann::json& landmarks, std::size_t node_count, const std::string& source);

nlohmann::json parse_landmarks(const std::string& text, std::size_t node_count, const std::string& source);
nlohmann::json read_landmarks(const std::filesystem::path& file, std::size_t node_count);

}  // namespace pneuma
