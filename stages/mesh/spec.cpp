#include "catalog.h"

namespace pneuma {

const StageSpec& mesh_stage_spec() {
  using T = ParamSpec::Type;
  static const StageSpec spec{
      .name = "mesh",
      .version = "1",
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
          },
      .params =
          {
              {.name = "facet_angle", .type = T::Number, .default_json = "25", .help = "lower bound of surface triangle angles (deg)", .min = 1, .max = 30},
              {.name = "facet_size", .type = T::Number, .default_json = "4", .help = "upper bound of surface Delaunay ball radii (mm)", .min = 0.2, .max = 100},
              {.name = "facet_distance", .type = T::Number, .default_json = "1", .help = "surface approximation error (mm)", .min = 0.05, .max = 20},
              {.name = "cell_radius_edge_ratio", .type = T::Number, .default_json = "3", .help = "upper bound of the radius-edge ratio", .min = 2, .max = 10},
              {.name = "cell_size", .type = T::Number, .default_json = "8", .help = "default tetrahedron size (mm)", .min = 0.2, .max = 100},
              {.name = "cell_size_by_group", .type = T::Any,
               .default_json = R"({"bone": 3, "cartilage": 2, "tendon": 2, "intercostal_muscle": 1.5, "diaphragm_muscle": 2, "pleura": 1.5, "lung": 8, "heart": 6, "abdomen": 10, "soft_tissue": 8})",
               .help = "tetrahedron size per material group (mm)"},
              {.name = "size_scale", .type = T::Number, .default_json = "1", .help = "multiplies every size (< 1: finer)", .min = 0.05, .max = 20},
              {.name = "exude", .type = T::Bool, .default_json = "false", .help = "remove slivers by exudation (not reproducible run to run: off by default)"},
              {.name = "perturb", .type = T::Bool, .default_json = "false", .help = "remove slivers by perturbation (not reproducible run to run)"},
              {.name = "seed", .type = T::Integer, .default_json = "1", .help = "random seed of the mesher", .min = 0, .max = 2147483647},
              {.name = "min_dihedral_deg", .type = T::Number, .default_json = "5", .help = "quality gate: smallest dihedral angle (deg)", .min = 0, .max = 60},
              {.name = "volume_tolerance", .type = T::Number, .default_json = "0.05", .help = "quality gate: per-label volume against the voxels", .min = 0, .max = 1},
          },
  };
  return spec;
}

}  // namespace pneuma
