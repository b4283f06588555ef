// Fuzz target: pipeline.yaml, parsed, expanded into jobs and selected as `pneuma run` does.
#include <filesystem>
#include <fstream>

#include "driver/job_graph.h"
#include "driver/pipeline.h"
#include "fuzz_target.h"

namespace {

// The pipeline's folder: it holds a.txt (the seeds' case input) so that graphs get past the
// check that case inputs exist. Nothing is written there by the target.
std::filesystem::path pipeline_folder() {
  const auto dir = std::filesystem::temp_directory_path() / "pneuma-fuzz-pipeline";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "a.txt") << "A";
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path folder = pipeline_folder();
  return pneuma::fuzz::check_reader(data, size, "fuzz/pipeline.yaml", [](const std::string& text) {
    const auto p = pneuma::driver::parse_pipeline(text, "fuzz/pipeline.yaml", folder);
    const auto g = pneuma::driver::build_job_graph(p);
    pneuma::driver::select_jobs(p, g, {}, "");
  });
}
