#include "catalog.h"

namespace pneuma {

const StageSpec& register_stage_spec() {
  using T = ParamSpec::Type;
  using K = PortSpec::Kind;
  static const StageSpec spec{
      .name = "register",
      .version = "3",  // 2: method (demons or bspline) in the settings; 3: warm start
      .summary = "deformable registration of each 4D-CT phase to the reference phase (ITK multi-resolution diffeomorphic demons, or a B-spline free-form deformation): displacement fields for pneuma-measure",
      .inputs =
          {
              {.name = "fourdct", .help = "folder of phase images phase_NN.nii.gz (NIfTI, NRRD or MetaImage; one grid)", .kind = K::Directory},
              {.name = "tissue", .help = "tissue.nii.gz of the reference phase: the regions of the error report (with --truth)", .required = false},
              {.name = "truth", .help = "folder of ground-truth fields displacement_NN.nii.gz (the phantom's): the registration error is reported", .kind = K::Directory, .required = false},
          },
      .outputs =
          {
              {.name = "fields", .help = "folder of displacement_NN.nii.gz, phase NN to the reference phase (u carries a reference point X to X + u(X))", .kind = K::Directory},
              {.name = "report", .help = "registration_report.json: per phase iterations, final intensity mismatch, time; with --truth the error inside lungs and chest wall", .required = false},
          },
      .params =
          {
              {.name = "reference_phase", .type = T::Integer, .default_json = "0", .help = "the phase the others are registered to (end-expiration)", .min = 0, .max = 999},
              {.name = "method", .type = T::String, .default_json = "\"demons\"", .help = "demons (the default, docs/measure.md says why) or bspline (a cubic B-spline transform fitted by L-BFGS-B to the mean squared difference)", .choices = {"demons", "bspline"}},
              {.name = "warm_start", .type = T::Bool, .default_json = "true", .help = "demons: register each phase from the field of its neighbour towards the reference phase, at the finest level only (warm_iterations); the first phase on each side with the full pyramid"},
              {.name = "warm_iterations", .type = T::Integer, .default_json = "60", .help = "demons iterations of a warm-started phase (finest level)", .min = 1, .max = 10000},
              {.name = "levels", .type = T::Integer, .default_json = "3", .help = "multi-resolution levels (each halves the grid)", .min = 1, .max = 6},
              {.name = "iterations", .type = T::NumberList, .default_json = "[100, 80, 50]", .help = "iterations per level, coarsest first (one per level): demons updates or L-BFGS-B iterations", .min = 1, .max = 10000},
              {.name = "field_sigma_mm", .type = T::Number, .default_json = "3", .help = "Gaussian regularisation of the displacement field (mm)", .min = 0, .max = 100},
              {.name = "update_sigma_mm", .type = T::Number, .default_json = "3", .help = "Gaussian smoothing of each update (mm; 0: none): fluid-like regularisation", .min = 0, .max = 100},
              {.name = "first_order_exp", .type = T::Bool, .default_json = "true", .help = "compose updates as Id + u instead of exp(u): faster, not exactly diffeomorphic"},
              {.name = "image_sigma_mm", .type = T::Number, .default_json = "0", .help = "Gaussian smoothing of both images before matching (mm): damps the forces of image noise", .min = 0, .max = 20},
              {.name = "intensity_threshold", .type = T::Number, .default_json = "40", .help = "intensity difference below which a voxel exerts no force (HU)", .min = 0, .max = 1000},
              {.name = "max_step_mm", .type = T::Number, .default_json = "6", .help = "largest update of one iteration (mm)", .min = 0.01, .max = 100},
              {.name = "window", .type = T::NumberList, .default_json = "[-1000, 1200]", .help = "intensity window applied to both images before matching (HU: low, high)", .min = -10000, .max = 10000},
              {.name = "bspline_grid_mm", .type = T::Number, .default_json = "10", .help = "bspline: control-point spacing at the finest level (mm; doubled per coarser level)", .min = 1, .max = 200},
              {.name = "bspline_sampling", .type = T::Number, .default_json = "0.2", .help = "bspline: share of the voxels the metric samples (drawn once, with a fixed seed)", .min = 0.001, .max = 1},
          },
  };
  return spec;
}

}  // namespace pneuma
