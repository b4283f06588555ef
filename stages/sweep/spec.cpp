#include "catalog.h"

namespace pneuma {

const StageSpec& sweep_stage_spec() {
  using K = PortSpec::Kind;
  using T = ParamSpec::Type;
  static const StageSpec spec{
      .name = "sweep",
      .version = "1",
      .summary = "the fragment sweep of thesis §2.2.3: the solves' end displacements of the sternum and the ribs' lateral extremes, "
                 "normalised by the largest sternum displacement, as a table and plots like Fig. 2-13 to 2-18",
      .inputs =
          {
              {.name = "probes", .help = "probes.csv of one fragment's solve, in a folder <layer>_f<fragment> (repeat for every run)", .multiple = true},
          },
      .outputs =
          {
              {.name = "table", .help = "sweep.csv: layer, fragment, probe, cranial displacement (mm), normalised"},
              {.name = "plots", .help = "folder of PNGs per layer: the sternum, ribs 1-5 and ribs 6-10 (lateral extremes, left and right averaged) against the fragment", .kind = K::Directory},
          },
      .params =
          {
              {.name = "sternum", .type = T::String, .default_json = "\"point_a\"", .help = "the probe that normalises (the mid-sternum landmark)"},
          },
  };
  return spec;
}

}  // namespace pneuma
