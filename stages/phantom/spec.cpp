#include "catalog.h"

namespace pneuma {

const StageSpec& phantom_stage_spec() {
  using T = ParamSpec::Type;
  static const StageSpec spec{
      .name = "phantom",
      .version = "2",  // 2: lung vessels in the CT
      .summary = "synthetic adult-male thorax: TotalSegmentator-labelled segmentation, CT, and a 4D-CT with known motion",
      .inputs = {},
      .outputs =
          {
              {.name = "segmentation", .help = "labels in TotalSegmentator 'total' ids (.nii.gz)"},
              {.name = "ct", .help = "CT image in HU on the same grid (.nii.gz)"},
              {.name = "fourdct", .help = "4D-CT folder: phase_NN.nii.gz, displacement_NN.nii.gz, labels_NN.nii.gz, ground_truth.json",
               .kind = PortSpec::Kind::Directory, .required = false},
              {.name = "report", .help = "phantom_report.json: grid, volumes per label, checks", .required = false},
              {.name = "pictures", .help = "folder of PNG slices with label colours", .kind = PortSpec::Kind::Directory,
               .required = false},
          },
      .params =
          {
              {.name = "spacing", .type = T::Number, .default_json = "3.0", .help = "voxel size (mm)", .min = 0.5, .max = 10},
              {.name = "scale", .type = T::Number, .default_json = "1.0", .help = "overall size factor (1 = adult male)", .min = 0.5, .max = 1.5},
              {.name = "breadth_scale", .type = T::Number, .default_json = "1.0", .help = "extra left-right size factor", .min = 0.7, .max = 1.4},
              {.name = "depth_scale", .type = T::Number, .default_json = "1.0", .help = "extra dorsal-ventral size factor", .min = 0.7, .max = 1.4},
              {.name = "left_right_ratio", .type = T::Number, .default_json = "1.0", .help = "left / right hemithorax breadth (asymmetry)", .min = 0.8, .max = 1.2},
              {.name = "right_dome_height", .type = T::Number, .default_json = "60.0", .help = "right dome above the costophrenic line (mm)", .min = 20, .max = 90},
              {.name = "left_dome_height", .type = T::Number, .default_json = "42.0", .help = "left dome above the costophrenic line (mm)", .min = 20, .max = 90},
              {.name = "noise_hu", .type = T::Number, .default_json = "12.0", .help = "CT noise standard deviation (HU)", .min = 0, .max = 200},
              {.name = "lung_vessel_hu", .type = T::Number, .default_json = "850", .help = "contrast of the lung vessels over the parenchyma (HU; 0: featureless lungs)", .min = 0, .max = 2000},
              {.name = "lung_vessel_spacing", .type = T::Number, .default_json = "10", .help = "rough distance between lung vessels (mm)", .min = 3, .max = 100},
              {.name = "psf_sigma", .type = T::Number, .default_json = "0.6", .help = "CT blur after partial-volume sampling (mm)", .min = 0, .max = 5},
              {.name = "supersampling", .type = T::Integer, .default_json = "2", .help = "sub-samples per voxel edge (partial volume)", .min = 1, .max = 4},
              {.name = "seed", .type = T::Integer, .default_json = "1", .help = "noise seed", .min = 0, .max = 2147483647},
              {.name = "phases", .type = T::Integer, .default_json = "10", .help = "4D-CT phases over one breath (0: none)", .min = 0, .max = 40},
              {.name = "period", .type = T::Number, .default_json = "5.0", .help = "breath duration (s)", .min = 1, .max = 20},
              {.name = "diaphragm_descent", .type = T::Number, .default_json = "15.0", .help = "dome apex descent at end-inspiration (mm)", .min = 0, .max = 60},
              {.name = "dorsal_descent_gain", .type = T::Number, .default_json = "0.35", .help = "extra descent per half-depth dorsal of the apex", .min = 0, .max = 1},
              {.name = "rib_rotation_upper", .type = T::Number, .default_json = "3.9", .help = "rib 1 rotation about its neck axis at end-inspiration (deg)", .min = 0, .max = 15},
              {.name = "rib_rotation_lower", .type = T::Number, .default_json = "3.05", .help = "rib 12 rotation (deg); linear in between", .min = 0, .max = 15},
              {.name = "write_fields", .type = T::Bool, .default_json = "true", .help = "write the ground-truth displacement fields (large)"},
              {.name = "field_spacing", .type = T::Number, .default_json = "0.0", .help = "grid of the written displacement fields (mm; 0: the image grid)", .min = 0, .max = 20},
              {.name = "line_offset_ventral", .type = T::Number, .default_json = "30.0", .help = "diaphragm line L2: ventral offset from L1 (mm)", .min = 0, .max = 100},
              {.name = "line_offset_dorsal", .type = T::Number, .default_json = "30.0", .help = "diaphragm line L3: dorsal offset from L1 (mm)", .min = 0, .max = 100},
          },
  };
  return spec;
}

}  // namespace pneuma
