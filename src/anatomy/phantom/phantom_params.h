#pragma once
// Parameters of the thorax phantom. Defaults describe an adult male; each anatomical number
// names its source (ANATOMY.md in the shared material collects them):
//  [H17]  Holcombe, Wang & Grotberg, J Anat 2017;231:229 — rib arc lengths (1,042 CT subjects).
//  [NAKO] rib-cage shape model from 26,275 MRI — cage 297 x 187 x 322 mm (LR x DV x height).
//  [W87]  Wilson et al., J Appl Physiol 1987;62:1872 — rib rotation axis ~35 deg to the midplane.
//  [GRAY] Gray's Anatomy — sternum 154 mm (manubrium 51, body 102), cartilage lengths and slopes,
//         vertebral body heights 17-21 mm, discs 3-5 mm, kyphosis apex near T6.
//  [DOME] dome heights above the costophrenic line: right 55 +- 7, left 43 +- 7 mm.
//  [WADE] Wade 1954 (thesis 3.3.3) — dome excursion ~15 mm in quiet breathing.
//  [E]    estimate (no direct source): exposed as a parameter.
#include <array>
#include <cstdint>

namespace pneuma::phantom {

struct PhantomParams {
  // Grid
  double spacing = 3.0;        // mm, isotropic voxel size of the segmentation and CT
  double margin = 9.0;         // mm of air around the body
  // Size and shape
  double scale = 1.0;          // overall size factor (1 = adult male)
  double breadth_scale = 1.0;  // extra left-right factor
  double depth_scale = 1.0;    // extra dorsal-ventral factor
  double left_right_ratio = 1.0;  // left hemithorax breadth / right (asymmetry)
  double right_dome_height = 60.0;  // mm above the costophrenic line [DOME], right 1.5-3 cm above left
  double left_dome_height = 42.0;   // mm [DOME]
  // CT appearance
  double noise_hu = 12.0;      // standard deviation of the image noise (HU) [E]
  double psf_sigma = 0.6;      // mm, Gaussian blur after partial-volume sampling [E]
  int supersampling = 2;       // sub-samples per voxel edge for partial volume
  std::uint64_t seed = 1;      // noise seed (and the lung vessels' pattern)
  // Lung vessels: tubes along the common zero set of two smooth random fields on a lattice of
  // this spacing, drawn in the reference state so they move with the lung. Real lung CT shows
  // vessels and bronchi; without them the parenchyma is featureless and no registration can
  // follow it. 0 HU turns them off. [E]
  double lung_vessel_hu = 850;       // contrast of a vessel's core over the parenchyma (blood +40 vs lung -810)
  double lung_vessel_spacing = 10;   // mm between vessels, roughly
  // Breathing (4D-CT)
  int phases = 10;             // phases over one breath (0: no 4D-CT)
  double period = 5.0;         // s, one breath [thesis 3.1]
  double diaphragm_descent = 15.0;  // mm, dome apex at end-inspiration [WADE]
  double dorsal_descent_gain = 0.35; // dorsal part descends more: D(y) = D0 (1 + g (y - y_apex) / B) [thesis 3.3.2]
  double rib_rotation_upper = 3.9;  // deg about the neck axis, rib 1 at end-inspiration: theta 3.0, omega 2.5 deg
  double rib_rotation_lower = 3.05; // deg, rib 12: theta 2.6, omega 1.5 deg; linear in between (quiet breathing 1.5-3 deg)
  double field_spacing = 0.0;  // mm, grid of the written displacement fields (0: the image grid)
};

}  // namespace pneuma::phantom
