#include "catalog.h"

namespace pneuma {

const StageSpec& export_febio_stage_spec() {
  static const StageSpec spec{
      .name = "export-febio",
      .version = "1",
      .summary = "write the solve stage's model of a scenario as an FEBio 4.0 input deck (.feb), to cross-check a Pneuma result in FEBio",
      .inputs =
          {
              {.name = "model", .help = "model.vtu from pneuma-fibres"},
              {.name = "landmarks", .help = "landmarks.json from pneuma-fibres"},
              {.name = "scenario", .help = "scenario YAML, as for pneuma-solve"},
          },
      .outputs =
          {
              {.name = "febio", .help = "the FEBio deck (.feb XML); its opening comment lists where FEBio's laws differ from Pneuma's (docs/solve.md)"},
          },
      .params = {},
  };
  return spec;
}

}  // namespace pneuma
