#include "catalog.h"

namespace pneuma {

const std::vector<const StageSpec*>& stage_catalog() {
  static const std::vector<const StageSpec*> all = {
      &labels_stage_spec(),
      &mesh_stage_spec(),
      &fibres_stage_spec(),
      &solve_stage_spec(),
      &export_febio_stage_spec(),
      &sweep_stage_spec(),
      &cpr_study_stage_spec(),
      &register_stage_spec(),
      &measure_stage_spec(),
      &report_stage_spec(),
      &phantom_stage_spec(),
      &selftest_stage_spec(),
  };
  return all;
}

const StageSpec* find_stage(const std::string& name) {
  for (const StageSpec* s : stage_catalog())
    if (s->name == name) return s;
  return nullptr;
}

}  // namespace pneuma
