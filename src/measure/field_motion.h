#pragma once
// An image motion: a displacement field on a regular grid (a registered 4D-CT phase, or a
// phantom's ground truth), u(X) carrying reference point X to X + u(X).
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "core/volume.h"

namespace pneuma::measure {

// Trilinear samples; nullopt for points outside the grid.
std::vector<std::optional<Eigen::Vector3d>> sample_field(const DisplacementField& field, const std::vector<Eigen::Vector3d>& points);

// The lung's volume change (mL) as the integral of det(I + grad u) - 1 over the field's voxels
// that lie in a lung or its pleural layer in `tissue` (nearest tissue voxel; lung_region.h); central differences inside the grid.
// nullopt when no voxel is lung.
std::optional<double> field_lung_volume_change_ml(const DisplacementField& field, const LabelVolume& tissue);

}  // namespace pneuma::measure
