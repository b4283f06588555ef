#pragma once
// Completing what CT cannot segment, one rule per file. Every thickness and rule is a
// parameter; defaults from anatomy (ANATOMY.md; [E] marks estimates).
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/volume.h"

namespace pneuma::completion {

struct CompletionParams {
  double spacing = 1.5;                 // mm, isotropic output voxels
  double crop_margin = 15;              // mm around the thoracic structures
  double abdomen_extent = 60;           // mm kept below the lowest lung voxel
  double body_threshold_hu = -500;      // CT body outline
  int pleura_voxels = 1;                // pleural layer: the lungs' outer voxel shell
  double lung_smoothing = 3.0;          // mm, Gaussian smoothing of the lung surfaces (0: none)
  double diaphragm_thickness = 5;       // mm [ANATOMY: 1.7 at FRC, 4.5 at TLC; >= 2 voxels]
  double diaphragm_margin = 12;         // mm the sheet reaches beyond the lung/heart footprint
  double diaphragm_sternal_reach = 0;   // mm: the sheet is carried from its rim to the costal margin within this distance (0: not; docs/labels.md)
  double diaphragm_apposition_reach = 0;  // mm: the zone of apposition lines the rib cage where a rib or cartilage is this near (0: none; docs/labels.md)
  double diaphragm_apposition_thickness = 3;  // mm [ANATOMY: 1.7 +- 0.2 at FRC; two voxels, the least a mesh layer resolves]
  double central_tendon_fraction = 0.3; // of the sheet's area [E]
  double crus_reach = 8;                // mm around L1-L3 (right) / L1-L2 (left)
  double external_thickness = 3.0;      // mm [E 2-4]
  double internal_thickness = 2.5;      // mm [E 1.5-3]
  double intercostal_reach = 25;        // mm: farthest a sheet voxel lies from its ribs
  double intercostal_gap_max = 30;      // mm: widest rib-to-rib gap (distance to one rib plus to the other) a sheet spans
  double external_dorsal_limit = 10;    // mm from the vertebrae: external layers start at the tubercles
  double internal_dorsal_limit = 45;    // mm from the vertebrae: internal layers start at the rib angles
  bool build_missing_cartilage = true;
  double cartilage_radius = 4;          // mm, for cartilage built where missing
  bool mediastinum = true;              // label the soft tissue between the lungs as mediastinum
  double endothoracic_depth = 10;       // mm: soft tissue this near a pleural layer becomes endothoracic (0: none)
};

// The ribs of a map that gave all ribs one label: split by connected components, side by
// the midline, numbered by the vertebra level of their head (or cranio-caudally per side).
std::vector<std::string> number_ribs(LabelVolume& labels);
// Costal-cartilage voxels to the rib each is attached to (geodesic, through cartilage).
std::vector<std::string> assign_cartilages(LabelVolume& labels);
// Cartilage for ribs 1-10 that have none: to the sternum (1-7) or the cartilage above (8-10).
std::vector<std::string> build_missing_cartilage(LabelVolume& labels, const CompletionParams& p);
// Body outline from the CT (or, without one, around the labelled structures).
std::vector<char> body_mask(const LabelVolume& labels, const Volume<float>* ct, const CompletionParams& p);
// Removes the stair steps that resampling leaves on the lung surfaces (Gaussian, sigma in mm).
void smooth_lungs(LabelVolume& labels, double sigma_mm);
void add_pleura(LabelVolume& labels, const CompletionParams& p);
// Diaphragm (costal, crural, central tendon) and the abdomen below it.
nlohmann::json add_diaphragm_and_abdomen(LabelVolume& labels, const std::vector<char>& body, const CompletionParams& p);
// External and internal intercostal layers (and parasternal) in every interspace present.
nlohmann::json add_intercostals(LabelVolume& labels, const std::vector<char>& body, const CompletionParams& p);
// Remaining body voxels become soft tissue.
void fill_soft_tissue(LabelVolume& labels, const std::vector<char>& body);
// The soft tissue between the pleural cavities becomes mediastinum, and the soft tissue within
// endothoracic_depth of a pleural layer outside it endothoracic (mediastinum.cpp); volumes and
// what the pleural layers face.
nlohmann::json add_mediastinum(LabelVolume& labels, const CompletionParams& p);

}  // namespace pneuma::completion
