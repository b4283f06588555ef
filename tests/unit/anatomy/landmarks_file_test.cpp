#include "anatomy/landmarks_file.h"

#include <gtest/gtest.h>

#include "core/error.h"

using namespace pneuma;

namespace {

const char* kGood = R"({"frame": "LPS, mm", "notes": ["n"], "missing": [{"landmark": "sternal_loading", "why": "no sternum"}],
 "point_a": {"node": 3, "position": [1, 2, 3]},
 "ribs": [{"rib": "rib_left_1", "side": "left", "index": 1, "label": 40, "nodes": [0, 1, 2],
           "lateral_extreme": {"node": 1, "position": [1, 0, 0]}, "neck_axis": [1, 0, 0], "head_at_vertebra": true}],
 "diaphragm": {"right_dome_apex": {"node": 2, "position": [0, 0, 1]}, "lines": {"L1": {"x": 5, "y": 5}}, "plane_Z_x": 5},
 "airway_opening_left": {"nodes": [2, 3], "hilum": {"node": 2, "position": [0, 0, 1]}},
 "fixed_vertebral": [0, 1], "contact": [[0, 1, 3], [1, 2, 3]], "empty_set": [],
 "scalene_origin_left": {"position": [30, 0, 50], "outside_model": true}})";

// The message for `good` with one JSON-pointer value replaced.
std::string problem(const std::string& pointer, const nlohmann::json& value) {
  nlohmann::json j = nlohmann::json::parse(kGood);
  j[nlohmann::json::json_pointer(pointer)] = value;
  try {
    check_landmarks(j, 4, "model/landmarks.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

}  // namespace

TEST(LandmarksFile, AcceptsTheFibresStageShapes) {
  EXPECT_NO_THROW(parse_landmarks(kGood, 4, "landmarks.json"));
}

TEST(LandmarksFile, NamesTheFileAndThePathOfAWrongValue) {
  EXPECT_EQ(problem("/ribs/0/nodes/1", "7"), "model/landmarks.json: ribs[0].nodes[1]: must be a node id (an integer)");
  EXPECT_EQ(problem("/ribs/0/nodes/1", 4), "model/landmarks.json: ribs[0].nodes[1]: node 4 is not in model.vtu (4 nodes)");
  EXPECT_EQ(problem("/ribs/0/side", "up"), "model/landmarks.json: ribs[0].side: must be \"left\" or \"right\"");
  EXPECT_EQ(problem("/point_a/position", nlohmann::json::array({1, 2})), "model/landmarks.json: point_a.position: must be three numbers [x, y, z]");
  EXPECT_EQ(problem("/diaphragm/lines/L1", nlohmann::json{{"x", 1}}),
            "model/landmarks.json: diaphragm.lines.L1: must be a vertical line {\"x\": mm, \"y\": mm}");
  EXPECT_EQ(problem("/contact/1", nlohmann::json::array({1, 2})), "model/landmarks.json: contact[1]: must be a triangle of three node ids");
  EXPECT_EQ(problem("/fixed_vertebral/0", -1), "model/landmarks.json: fixed_vertebral[0]: node -1 is not in model.vtu (4 nodes)");
  EXPECT_EQ(problem("/missing/0/why", 3), "model/landmarks.json: missing[0].why: must be a string");
  EXPECT_EQ(problem("/point_a", 5), "model/landmarks.json: point_a: is not a point, a node set or a face set");
  EXPECT_EQ(problem("/ribs/0/colour", "red"), "model/landmarks.json: ribs[0].colour: is not a rib entry");
  // a point outside the model (a muscle's origin) has a position and no node, and says so
  EXPECT_EQ(problem("/scalene_origin_left", nlohmann::json{{"position", {30, 0, 50}}}),
            "model/landmarks.json: scalene_origin_left: must be a point {\"node\": id, \"position\": [x, y, z]}");
  EXPECT_EQ(problem("/scalene_origin_left/position", nlohmann::json::array({30, 0})),
            "model/landmarks.json: scalene_origin_left.position: must be three numbers [x, y, z]");
}

TEST(LandmarksFile, RefusesTextThatIsNotALandmarksObject) {
  EXPECT_THROW(parse_landmarks("[1, 2]", 4, "l.json"), InputError);
  try {
    parse_landmarks("{\"ribs\": [", 4, "l.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("l.json: not valid JSON"), std::string::npos) << e.what();
  }
}
