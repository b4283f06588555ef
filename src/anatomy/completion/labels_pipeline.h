#pragma once
// The labels stage's work: map, number, crop, resample, complete, check.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "anatomy/completion/completion.h"
#include "anatomy/completion/label_import.h"
#include "core/volume.h"

namespace pneuma::completion {

struct LabelsOptions {
  CompletionParams completion;
  bool allow_partial = false;
  bool unknown_as_soft_tissue = false;
};

struct LabelsResult {
  LabelVolume tissue;
  std::optional<Volume<float>> ct;  // on the tissue grid, when a CT was given
  nlohmann::json report;
  std::vector<std::string> missing;
};

// Throws InputError (naming what is wrong) on unknown ids, an empty segmentation, or missing
// required structures without allow_partial.
LabelsResult build_tissue_labels(const Volume<std::int32_t>& segmentation, const Volume<float>* ct, const LabelMap& map,
                                 const LabelsOptions& options);

// The structures a full thorax model needs, by name.
std::vector<std::string> missing_structures(const LabelVolume& tissue);

// Checks on a completed volume (also the report's "checks").
nlohmann::json check_tissue_labels(const LabelVolume& tissue);

}  // namespace pneuma::completion
