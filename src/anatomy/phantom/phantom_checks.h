#pragma once
// Measurements of a rendered phantom: volumes per label, connectivity, thickness — for the
// report and the tests.
#include <map>

#include <nlohmann/json.hpp>

#include "anatomy/phantom/thorax_model.h"
#include "core/volume.h"

namespace pneuma::phantom {

std::map<int, std::size_t> voxel_counts(const LabelVolume& labels);
double lung_volume_ml(const LabelVolume& labels);
// Volume change (mL) of the reference lungs under a displacement field on the same grid: the
// integral of (det F - 1), with differences kept inside the lungs at their boundary. Unlike a
// voxel count of moved labels it has no rasterisation error.
double lung_volume_change_ml(const DisplacementField& field, const LabelVolume& reference);
// Number of 6-connected components of one label.
int connected_components(const LabelVolume& labels, int label);
std::vector<std::size_t> component_sizes(const LabelVolume& labels, int label);  // largest first
// Fraction of a label's voxels that survive a morphological opening by a 2x2x2 cube: a
// structure at least two voxels thick everywhere keeps (nearly) all of them.
double fraction_two_voxels_thick(const LabelVolume& labels, int label);
// Whether labels a and b share a face anywhere.
bool labels_touch(const LabelVolume& labels, int a, int b);

// Rasterisation can leave a few voxels of a structure cut off from it: they become
// unlabelled soft tissue (every structure keeps its largest piece; the costal-cartilage
// label, which holds all cartilages, loses only specks under 4 voxels). Returns the count.
std::size_t keep_largest_components(LabelVolume& labels);

nlohmann::json phantom_report(const ThoraxModel& model, const LabelVolume& labels);

}  // namespace pneuma::phantom
