#include "catalog.h"

namespace pneuma {

const StageSpec& mesh_stage_spec() {
  using T = ParamSpec::Type;
  using K = PortSpec::Kind;
  static const StageSpec spec{
      .name = "mesh",
      .version = "2",
      .summary = "CGAL conforming multi-material tetrahedral mesh of the tissue labels",
      .inputs =
          {
              {.name = "tissue", .help = "tissue.nii.gz from pneuma-labels"},
              {.name = "labels", .help = "labels.json beside it"},
          },
      .outputs =
          {
              {.name = "mesh", .help = "mesh.vtu: points (mm, LPS), tetrahedra, cell data label"},
              {.name = "surfaces", .help = "surfaces.vtp: boundary and interface triangles, cell data labels (both sides)"},
              {.name = "report", .help = "mesh_report.json: counts, volumes, angles, components, gates", .required = false},
              {.name = "pictures", .help = "folder of PNGs: surfaces by tissue (front, left), the volume cut open (coronal, sagittal)", .kind = K::Directory, .required = false},
          },
      .params =
          {
              {.name = "facet_angle", .type = T::Number, .default_json = "25", .help = "lower bound of surface triangle angles (deg)", .min = 1, .max = 30},
              {.name = "facet_size", .type = T::Number, .default_json = "6", .help = "upper bound of surface Delaunay ball radii (mm)", .min = 0.2, .max = 100},
              {.name = "facet_distance", .type = T::Number, .default_json = "1.5", .help = "surface approximation error (mm)", .min = 0.05, .max = 20},
              {.name = "cell_radius_edge_ratio", .type = T::Number, .default_json = "3", .help = "upper bound of the radius-edge ratio", .min = 2, .max = 10},
              {.name = "cell_size", .type = T::Number, .default_json = "12", .help = "default tetrahedron size (mm)", .min = 0.2, .max = 100},
              {.name = "cell_size_by_group", .type = T::Any,
               .default_json = R"({"bone": 4.5, "cartilage": 3, "tendon": 3, "intercostal_muscle": 2.5, "diaphragm_muscle": 3, "lung": 12, "heart": 9, "abdomen": 15, "soft_tissue": 12, "mediastinum": 10, "endothoracic": 12})",
               .help = "tetrahedron size per material group (mm)"},
              {.name = "size_scale", .type = T::Number, .default_json = "1", .help = "multiplies every size (< 1: finer)", .min = 0.05, .max = 20},
              {.name = "exude", .type = T::Bool, .default_json = "false", .help = "remove slivers by exudation (not reproducible run to run: off by default)"},
              {.name = "perturb", .type = T::Bool, .default_json = "false", .help = "remove slivers by perturbation (not reproducible run to run)"},
              {.name = "sliver_target_deg", .type = T::Number, .default_json = "12", .help = "vertex relocation improves tetrahedra whose smallest dihedral angle is below this (deg; 0: off)", .min = 0, .max = 30},
              {.name = "surface_move_mm", .type = T::Number, .default_json = "0.5", .help = "largest move of a boundary or interface vertex by the sliver removal (mm; keep below facet_distance)", .min = 0, .max = 5},
              {.name = "volume_correction", .type = T::Bool, .default_json = "true", .help = "move interfaces so each tissue keeps its voxel volume (volume_correction.h)"},
              {.name = "max_volume_offset", .type = T::Number, .default_json = "0.75", .help = "largest move of a vertex by the volume correction (mm)", .min = 0, .max = 5},
              {.name = "merge_thin_layers", .type = T::Bool, .default_json = "true", .help = "mesh each interspace's layers as one sheet and each pleural layer with its lung, then restore them (tissue_domains.h)"},
              {.name = "pleura_thickness", .type = T::Number, .default_json = "3", .help = "size of the lung's boundary elements, which become the pleural layer (mm, times size_scale)", .min = 0.3, .max = 20},
              {.name = "lung_size_growth", .type = T::Number, .default_json = "0.5", .help = "growth of the lung's element size with depth below its surface (mm per mm)", .min = 0.05, .max = 5},
              {.name = "seed", .type = T::Integer, .default_json = "1", .help = "random seed of the mesher", .min = 0, .max = 2147483647},
              {.name = "min_dihedral_deg", .type = T::Number, .default_json = "5", .help = "quality gate: smallest dihedral angle (deg)", .min = 0, .max = 60},
              {.name = "enforce_gates", .type = T::Bool, .default_json = "true", .help = "refuse to write a mesh that fails a quality gate (false: write it, list the failures in the report)"},
              {.name = "volume_tolerance", .type = T::Number, .default_json = "0.05", .help = "quality gate: per-label volume against the voxels", .min = 0, .max = 1},
          },
  };
  return spec;
}

}  // namespace pneuma
