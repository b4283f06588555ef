#pragma once
// Every stage Pneuma has. pipeline.yaml can name only these: no shell commands from YAML.
#include <string>
#include <vector>

#include "core/stage_spec.h"

namespace pneuma {

const std::vector<const StageSpec*>& stage_catalog();
const StageSpec* find_stage(const std::string& name);

// The specs, one per stage folder.
const StageSpec& selftest_stage_spec();
const StageSpec& phantom_stage_spec();
const StageSpec& labels_stage_spec();
const StageSpec& mesh_stage_spec();
const StageSpec& fibres_stage_spec();
const StageSpec& solve_stage_spec();
const StageSpec& export_febio_stage_spec();
const StageSpec& sweep_stage_spec();
const StageSpec& cpr_study_stage_spec();
const StageSpec& measure_stage_spec();
const StageSpec& register_stage_spec();
const StageSpec& report_stage_spec();

}  // namespace pneuma
