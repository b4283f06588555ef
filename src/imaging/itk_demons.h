#pragma once
// The ITK side of deformable registration, on plain buffers (no Eigen here: itk_raw_io.h says
// why). Multi-resolution diffeomorphic demons (Vercauteren et al. 2009) as ITK implements it.
#include <functional>
#include <string>
#include <vector>

#include "imaging/itk_raw_io.h"

namespace pneuma::imaging::detail {

struct RawDemonsSettings {
  unsigned levels = 3;                      // pyramid levels, coarsest first
  std::vector<unsigned> iterations{60, 40, 20};  // per level, coarsest first
  double field_sigma_voxels = 1.5;          // Gaussian regularisation of the displacement field
  double update_sigma_voxels = 0;           // of each update (0: none)
  double max_step_voxels = 2.0;             // largest update per iteration
  double intensity_threshold = 0.001;       // |fixed - moving| below which a voxel exerts no force
  double image_sigma_mm = 0;                // Gaussian smoothing of both images before matching (registration.h)
  bool first_order_exp = false;             // compose with Id + u instead of exp(u): faster, not exactly diffeomorphic
  double intensity_low = -1000, intensity_high = 400;  // window applied to both images (HU)
};

struct RawDemonsReport {
  double final_metric = 0;               // mean squared intensity difference, last iteration
  unsigned iterations_run = 0;
};

// Registers `moving` to `fixed` (same grid): returns the displacement field D on the fixed
// grid, 3 floats a voxel (x fastest), with moving(X + D(X)) ~ fixed(X). `progress` receives
// (level, iteration, metric) after each iteration. `initial` (3 floats a voxel, or empty) is
// the field to start from, resampled to the coarsest level.
std::vector<float> demons_register_raw(const RawGrid& grid, const std::vector<float>& fixed, const std::vector<float>& moving,
                                       const RawDemonsSettings& settings, RawDemonsReport* report,
                                       const std::function<void(unsigned, unsigned, double)>& progress, const std::vector<float>& initial = {});

}  // namespace pneuma::imaging::detail
