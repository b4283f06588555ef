#include "catalog.h"

namespace pneuma {

const StageSpec& report_stage_spec() {
  using T = ParamSpec::Type;
  using K = PortSpec::Kind;
  static const StageSpec spec{
      .name = "report",
      .version = "4",  // 4: the solves' load budgets (--solver_log); 3: sign-aware checks (signed rib rotation, the dome-over-sternum ratio needs both inspiratory, the alveolar minimum over inspiration); 2: CPR runs (their curves, the cpr_ targets, --cpr_study's comparisons); breathing sections without them
      .summary = "the validation report: metrics of simulations, 4D-CT and landmarks against the literature's targets (report.html, self-contained; report.json)",
      .inputs =
          {
              {.name = "metrics", .help = "metrics.json from pneuma-measure (one per motion: simulation, 4D-CT, ground truth, landmarks)", .multiple = true},
              {.name = "targets", .help = "validation targets YAML (default: config/validation_targets.yaml)", .required = false},
              {.name = "registration", .help = "registration_report.json from pneuma-register (its error against a ground truth)", .required = false, .multiple = true},
              {.name = "cpr_study", .help = "cpr_study.json from pneuma-cpr-study: the thesis's comparisons across the airway schedules, shown in the CPR section", .required = false},
              {.name = "solver_log", .help = "solver_log.json from pneuma-solve: its load budget (where the muscles' work went) as a table and a chart", .required = false, .multiple = true},
              {.name = "pictures", .help = "folders of PNGs to show (renderings of the undeformed and deformed geometry)", .kind = K::Directory, .required = false, .multiple = true},
          },
      .outputs =
          {
              {.name = "report", .help = "report.html: one self-contained page (charts and pictures inline), opens offline"},
              {.name = "summary", .help = "report.json: every check with its value, band, source and within/outside mark", .required = false},
          },
      .params =
          {
              {.name = "title", .type = T::String, .default_json = "\"Pneuma validation report\"", .help = "the page's title"},
          },
  };
  return spec;
}

}  // namespace pneuma
