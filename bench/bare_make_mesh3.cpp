// The mesh stage's baseline: the same domains and criteria as pneuma-mesh (its defaults, or
// --set overrides), handed to CGAL's make_mesh_3 with nothing around it. Prints the cell count.
//   usage: bench_bare_make_mesh3 --tissue tissue.nii.gz --labels labels.json [--set key=value ...]
// (--set exude=true --set perturb=true gives CGAL's own default optimisation.)
#include <cstdio>
#include <string>
#include <vector>

#include "catalog.h"
#include "core/error.h"
#include "imaging/image_io.h"
#include "io/params.h"
#include "mesh/mesh_setup.h"
#include "meshing/tet_mesh.h"

int main(int argc, char** argv) {
  using namespace pneuma;
  std::string tissue, labels;
  std::vector<std::string> sets;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--tissue") tissue = argv[i + 1];
    else if (a == "--labels") labels = argv[i + 1];
    else if (a == "--set") sets.emplace_back(argv[i + 1]);
  }
  if (tissue.empty() || labels.empty()) {
    std::fprintf(stderr, "usage: bench_bare_make_mesh3 --tissue FILE --labels FILE [--set key=value ...]\n");
    return 2;
  }
  try {
    const StageSpec& spec = mesh_stage_spec();
    const YamlDocument doc = YamlDocument::load_string("{}", "(defaults)");
    nlohmann::json params = canonical_params(spec, doc, doc.root());
    for (const auto& s : sets) apply_param_override(spec, params, s);
    const LabelVolume volume = imaging::read_labels(tissue);
    const auto setup = mesh_stage::mesh_setup(volume, mesh_stage::read_labels_json(labels), params);
    std::printf("%zu cells\n", meshing::bare_make_mesh_3(setup.domains.image, setup.criteria));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_bare_make_mesh3: %s\n", e.what());
    return 1;
  }
  return 0;
}
