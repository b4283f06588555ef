#include "catalog.h"

namespace pneuma {

// A diagnostic stage: it writes its message followed by its inputs' bytes. The pipeline tests
// and the driver benchmark use it, and a user can use it to check an installation
// (`pneuma-selftest --result out.txt`).
const StageSpec& selftest_stage_spec() {
  static const StageSpec spec{
      .name = "selftest",
      .version = "1",
      .summary = "diagnostic stage: writes its message and the concatenation of its inputs",
      .inputs = {{.name = "source", .help = "files to append", .required = false, .multiple = true}},
      .outputs = {{.name = "result", .help = "the output text file"}},
      .params =
          {
              {.name = "message", .type = ParamSpec::Type::String, .default_json = "\"\"",
               .help = "text written first"},
              {.name = "sleep_ms", .type = ParamSpec::Type::Integer, .default_json = "0",
               .help = "pause before writing (ms)", .min = 0, .max = 600000},
              {.name = "fail", .type = ParamSpec::Type::Bool, .default_json = "false",
               .help = "fail with exit code 1 after writing the temporary output"},
              {.name = "crash", .type = ParamSpec::Type::Bool, .default_json = "false",
               .help = "kill itself with SIGKILL after writing the temporary output"},
              {.name = "rendezvous", .type = ParamSpec::Type::StringList, .default_json = "[]",
               .help = "[own marker, peer marker]: create the first, wait up to 20 s for the second"},
          },
  };
  return spec;
}

}  // namespace pneuma
