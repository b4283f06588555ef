#pragma once
// Rasterises the analytic phantom: the labelled segmentation, the CT (partial volume by
// sub-sampling, a Gaussian point-spread blur, seeded noise), and, for each breathing phase,
// the moved labels, the CT and the ground-truth displacement field.
#include <cstdint>
#include <string>

#include "anatomy/phantom/breathing_motion.h"
#include "anatomy/phantom/thorax_model.h"
#include "core/volume.h"

namespace pneuma::phantom {

Grid phantom_grid(const ThoraxModel& model, double spacing);

// For each voxel centre x of `grid`, the reference point X it shows (X = x without motion).
std::vector<Vec3> reference_points(const Grid& grid, const BreathingMotion* motion, const std::string& task = "inverse motion");

// `motion` null: the reference state. Otherwise the state the motion is set to.
LabelVolume render_labels(const ThoraxModel& model, const Grid& grid, const BreathingMotion* motion,
                          const std::string& task = "labels");
LabelVolume render_labels(const ThoraxModel& model, const Grid& grid, const std::vector<Vec3>& reference);
Volume<std::int16_t> render_ct(const ThoraxModel& model, const Grid& grid, const BreathingMotion* motion,
                               std::uint64_t noise_stream, const std::string& task = "CT");
Volume<std::int16_t> render_ct(const ThoraxModel& model, const Grid& grid, const std::vector<Vec3>& reference,
                               std::uint64_t noise_stream, const std::string& task = "CT");
// u(X) at the nodes of `grid` (reference coordinates): X moves to X + u(X).
DisplacementField render_field(const BreathingMotion& motion, const Grid& grid);

// Per-voxel deterministic standard normal noise.
double gaussian_noise(std::uint64_t seed, std::uint64_t stream, std::uint64_t index);

}  // namespace pneuma::phantom
