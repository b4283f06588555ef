#include "anatomy/totalsegmentator_ids.h"

namespace pneuma::ts {

std::string label_name(int id) {
  switch (id) {
    case kSpleen: return "spleen";
    case kLiver: return "liver";
    case kStomach: return "stomach";
    case kLungUpperLeft: return "lung_upper_lobe_left";
    case kLungLowerLeft: return "lung_lower_lobe_left";
    case kLungUpperRight: return "lung_upper_lobe_right";
    case kLungMiddleRight: return "lung_middle_lobe_right";
    case kLungLowerRight: return "lung_lower_lobe_right";
    case kSmallBowel: return "small_bowel";
    case kHeart: return "heart";
    case kSternum: return "sternum";
    case kCostalCartilages: return "costal_cartilages";
    default: break;
  }
  if (id >= 32 && id <= 43) return "vertebrae_T" + std::to_string(44 - id);
  if (id >= 27 && id <= 31) return "vertebrae_L" + std::to_string(32 - id);
  if (id >= 92 && id <= 103) return "rib_left_" + std::to_string(id - 91);
  if (id >= 104 && id <= 115) return "rib_right_" + std::to_string(id - 103);
  return "";
}

}  // namespace pneuma::ts
