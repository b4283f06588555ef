#pragma once
// The phantom's ground truth, in the measurement definitions of DESIGN.md: per-rib
// bucket-handle (theta) and pump-handle (omega) angles, diaphragm displacement D along L1-L3
// in plane Z, MTDDCD, the sternum's dorsal-ventral displacement, per phase.
#include <vector>

#include <nlohmann/json.hpp>

#include "anatomy/phantom/breathing_motion.h"
#include "anatomy/phantom/thorax_model.h"

namespace pneuma::phantom {

struct DiaphragmLines {
  double plane_z_x = 0;                 // sagittal plane Z through the right dome apex
  std::array<double, 3> y{0, 0, 0};     // L1 (apex), L2 (ventral), L3 (dorsal)
};

DiaphragmLines diaphragm_lines(const ThoraxModel& model, double ventral_offset, double dorsal_offset);

// One phase's entries; `motion` must be set to that phase.
nlohmann::json phase_ground_truth(const ThoraxModel& model, const BreathingMotion& motion, const DiaphragmLines& lines);

// Static description: rib joints and neck axes, lines, landmarks.
nlohmann::json anatomy_summary(const ThoraxModel& model, const DiaphragmLines& lines);

double neck_axis_angle_to_midsagittal_deg(const Rib& rib);

}  // namespace pneuma::phantom
