#include "catalog.h"

namespace pneuma {

const StageSpec& labels_stage_spec() {
  using T = ParamSpec::Type;
  using K = PortSpec::Kind;
  static const StageSpec spec{
      .name = "labels",
      .version = "5",  // 4: the mediastinum and the endothoracic lining; 5: the zone of apposition inside the ribs, the abdomen between and around the lower ribs the wall's
      .summary = "import a thorax segmentation into Pneuma's label schema and build what CT cannot see "
                 "(intercostal layers, diaphragm, central tendon, pleural layer, abdomen)",
      .inputs =
          {
              {.name = "segmentation", .help = "label image (NIfTI, NRRD, MetaImage), TotalSegmentator ids unless --label_map"},
              {.name = "ct", .help = "CT image on the segmentation's grid (for the body outline)", .required = false},
              {.name = "ct_dicom", .help = "CT as a DICOM series folder (instead of --ct)", .kind = K::Directory, .required = false},
              {.name = "label_map", .help = "YAML map of the segmentation's ids to Pneuma tissues", .required = false},
          },
      .outputs =
          {
              {.name = "tissue", .help = "tissue.nii.gz: Pneuma label ids (uint8, LPS)"},
              {.name = "labels", .help = "labels.json: each id with tissue, side, index, material group"},
              {.name = "report", .help = "labels_report.json: volumes, imported vs derived, missing, checks", .required = false},
              {.name = "overlays", .help = "folder of PNG overlays (axial, coronal, sagittal)", .kind = K::Directory, .required = false},
          },
      .params =
          {
              {.name = "spacing", .type = T::Number, .default_json = "1.5", .help = "output voxel size (mm)", .min = 0.3, .max = 5},
              {.name = "allow_partial", .type = T::Bool, .default_json = "false", .help = "build what exists when required structures are missing"},
              {.name = "unknown_as_soft_tissue", .type = T::Bool, .default_json = "false", .help = "label ids the map does not know become soft tissue"},
              {.name = "resample_ct", .type = T::Bool, .default_json = "false", .help = "resample a CT on another grid onto the segmentation's"},
              {.name = "crop_margin", .type = T::Number, .default_json = "15", .help = "margin around the thoracic structures (mm)", .min = 0, .max = 100},
              {.name = "abdomen_extent", .type = T::Number, .default_json = "60", .help = "kept below the lowest lung voxel (mm)", .min = 0, .max = 300},
              {.name = "body_threshold_hu", .type = T::Number, .default_json = "-500", .help = "CT body outline threshold (HU)", .min = -1000, .max = 0},
              {.name = "pleura_voxels", .type = T::Integer, .default_json = "1", .help = "pleural layer thickness (voxels of the lungs' shell)", .min = 1, .max = 3},
              {.name = "lung_smoothing", .type = T::Number, .default_json = "3.0", .help = "Gaussian smoothing of the lung surfaces (mm; 0: none)", .min = 0, .max = 10},
              {.name = "diaphragm_thickness", .type = T::Number, .default_json = "5", .help = "diaphragm sheet (mm)", .min = 1, .max = 15},
              {.name = "diaphragm_margin", .type = T::Number, .default_json = "12", .help = "sheet beyond the lung/heart footprint (mm)", .min = 0, .max = 50},
              {.name = "diaphragm_apposition_reach", .type = T::Number, .default_json = "0", .help = "the diaphragm's zone of apposition: the abdomen's layer just inside the ribs becomes costal diaphragm wherever a rib or cartilage is within this distance, and the abdomen between and outside the lower ribs soft tissue (mm; 0: none, the default: docs/labels.md)", .min = 0, .max = 40},
              {.name = "diaphragm_apposition_thickness", .type = T::Number, .default_json = "3", .help = "the zone of apposition's thickness along the ribs' inner surface (mm; ANATOMY.md: 1.7 at FRC, and two voxels are the least a mesh layer resolves)", .min = 1, .max = 15},
              {.name = "diaphragm_sternal_reach", .type = T::Number, .default_json = "0", .help = "the sheet is carried from its ventral rim down to the costal margin (xiphoid, cartilages 7-10) within this distance (mm; 0: not, the default for now: docs/labels.md); 60 reaches it on the sample", .min = 0, .max = 150},
              {.name = "central_tendon_fraction", .type = T::Number, .default_json = "0.3", .help = "central tendon share of the sheet", .min = 0, .max = 0.9},
              {.name = "crus_reach", .type = T::Number, .default_json = "8", .help = "crura around L1-L3 (mm)", .min = 0, .max = 40},
              {.name = "external_thickness", .type = T::Number, .default_json = "3.0", .help = "external intercostal layer (mm)", .min = 0.5, .max = 10},
              {.name = "internal_thickness", .type = T::Number, .default_json = "2.5", .help = "internal intercostal layer (mm)", .min = 0.5, .max = 10},
              {.name = "intercostal_reach", .type = T::Number, .default_json = "25", .help = "farthest a sheet voxel lies from its ribs (mm)", .min = 5, .max = 60},
              {.name = "intercostal_gap_max", .type = T::Number, .default_json = "30", .help = "widest gap between the two ribs a sheet spans, the distances to both added (mm; not between cartilages): no sheet lids over the lung apex where rib arcs face each other across it", .min = 5, .max = 120},
              {.name = "external_dorsal_limit", .type = T::Number, .default_json = "10", .help = "external layers start this far from the vertebrae (mm)", .min = 0, .max = 100},
              {.name = "internal_dorsal_limit", .type = T::Number, .default_json = "45", .help = "internal layers start this far from the vertebrae (mm)", .min = 0, .max = 150},
              {.name = "build_missing_cartilage", .type = T::Bool, .default_json = "true", .help = "build costal cartilage where a rib has none"},
              {.name = "cartilage_radius", .type = T::Number, .default_json = "4", .help = "radius of built cartilage (mm)", .min = 1, .max = 10},
              {.name = "mediastinum", .type = T::Bool, .default_json = "true", .help = "label the soft tissue between the lungs (inside the convex hull of lungs, pleura and heart, ventral of the vertebrae) as mediastinum"},
              {.name = "endothoracic_depth", .type = T::Number, .default_json = "10", .help = "soft tissue within this distance of a pleural layer (outside the mediastinum) becomes endothoracic: the chest wall's inner lining (mm; 0: none)", .min = 0, .max = 50},
          },
  };
  return spec;
}

}  // namespace pneuma
