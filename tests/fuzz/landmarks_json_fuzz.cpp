// Fuzz target: landmarks.json, checked against a small model and read by the measure stage.
#include "anatomy/label_schema.h"
#include "anatomy/landmarks_file.h"
#include "measure/measure_reference.h"
#include "fuzz_target.h"

namespace {

// A unit cube of diaphragm (five tetrahedra) with 8 nodes: enough for lines to hit it.
pneuma::meshing::TetMesh cube() {
  pneuma::meshing::TetMesh m;
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i) m.points.emplace_back(10.0 * i, 10.0 * j, 10.0 * k);
  m.tets = {{0, 1, 3, 5}, {0, 3, 2, 6}, {0, 5, 6, 4}, {3, 6, 5, 7}, {0, 3, 6, 5}};
  m.tet_label.assign(m.tets.size(), pneuma::schema::kDiaphragmCostal);
  return m;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const pneuma::meshing::TetMesh model = cube();
  return pneuma::fuzz::check_reader(data, size, "fuzz/landmarks.json", [](const std::string& text) {
    const auto lm = pneuma::parse_landmarks(text, model.points.size(), "fuzz/landmarks.json");
    pneuma::measure::reference_from_model(model, lm);
  });
}
