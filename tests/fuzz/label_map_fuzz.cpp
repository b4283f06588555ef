// Fuzz target: the labels stage's label map YAML (source ids to Pneuma's schema).
#include "anatomy/completion/label_import.h"
#include "fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return pneuma::fuzz::check_reader(data, size, "fuzz/label_map.yaml",
                                    [](const std::string& text) { pneuma::completion::parse_label_map(text, "fuzz/label_map.yaml"); });
}
