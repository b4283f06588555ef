// Fuzz target: landmark pairs, DIR-Lab text and Pneuma's CSV, then their statistics. The
// first byte chooses the reader (even: DIR-Lab with the spacing of DIR-Lab case 1, odd: CSV).
#include "measure/landmark_pairs.h"
#include "fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const bool csv = (data[0] & 1) != 0;
  const std::string source = csv ? "fuzz/pairs.csv" : "fuzz/dirlab_300.txt";
  return pneuma::fuzz::check_reader(data + 1, size - 1, source, [&](const std::string& text) {
    using namespace pneuma::measure;
    if (csv) {
      const auto p = parse_landmark_csv(text, source);
      landmark_stats_json(p.reference, p.moved);
    } else {
      const auto ref = parse_dirlab_points(text, source, Eigen::Vector3d(0.97, 0.97, 2.5));
      landmark_stats_json(ref, ref);
    }
  });
}
