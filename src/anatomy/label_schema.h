#pragma once
// Pneuma's tissue label schema: one integer volume (uint8) where each id names a tissue class
// and, where it matters, an instance (rib left 7, interspace right 5, vertebra T8). Every
// labelled volume travels with a labels.json that lists its ids (see to_json).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace pneuma::schema {

enum class Tissue {
  Background,
  SoftTissue,
  Abdomen,
  Heart,
  Lung,
  Pleura,
  Sternum,
  CentralTendon,
  DiaphragmCostal,
  DiaphragmCrural,
  Vertebra,
  Rib,
  CostalCartilage,
  ExternalIntercostal,
  InternalIntercostal,
  ParasternalIntercostal,
  Mediastinum,   // the soft tissue between the lungs: closes the pleural cavities medially
  Endothoracic,  // the soft tissue between the pleural layer and the ribs: closes them outwards
};

// side: +1 left, -1 right, 0 none. index: rib / interspace / vertebra number (T1..T12 = 1..12,
// L1..L5 = 13..17), 0 when none.
struct LabelInfo {
  std::uint8_t id = 0;
  Tissue tissue = Tissue::Background;
  int side = 0;
  int index = 0;
};

inline constexpr std::uint8_t kBackground = 0, kSoftTissue = 1, kAbdomen = 2, kHeart = 3, kLungLeft = 4, kLungRight = 5,
                              kPleuraLeft = 6, kPleuraRight = 7, kSternum = 8, kCentralTendon = 9, kDiaphragmCostal = 10,
                              kDiaphragmCrural = 11, kMediastinum = 12, kEndothoracic = 13,
                              kDiaphragmApposition = 14;  // the costal diaphragm's zone of apposition (index 1)

// The costal diaphragm's index in its zone of apposition (its other voxels have none).
inline constexpr int kAppositionIndex = 1;

std::uint8_t vertebra(int index);   // 1..17 (T1..L5) -> 20..36
std::uint8_t rib(int side, int k);  // 1..12: left 40..51, right 52..63
std::uint8_t cartilage(int side, int k);  // left 64..75, right 76..87
std::uint8_t external_intercostal(int side, int interspace);  // 1..11: left 100..110, right 111..121
std::uint8_t internal_intercostal(int side, int interspace);  // left 130..140, right 141..151
std::uint8_t parasternal_intercostal(int side, int interspace);  // left 160..170, right 171..181
std::uint8_t lung(int side);
std::uint8_t pleura(int side);

std::optional<LabelInfo> describe(std::uint8_t id);  // nullopt for unused ids
std::string tissue_name(Tissue t);
std::string label_name(std::uint8_t id);             // "rib_left_7", "external_intercostal_right_5"
std::string material_group(Tissue t);                // bone, cartilage, tendon, intercostal_muscle, ...
std::string vertebra_name(int index);                // "T8", "L2"

bool is_rib(std::uint8_t id);
bool is_cartilage(std::uint8_t id);
bool is_vertebra(std::uint8_t id);
bool is_bone(std::uint8_t id);  // ribs, vertebrae, sternum
bool is_lung(std::uint8_t id);
bool is_intercostal(std::uint8_t id);
bool is_diaphragm(std::uint8_t id);  // costal, crural, central tendon

// labels.json for the ids present in a volume.
nlohmann::json labels_json(const std::vector<std::uint8_t>& ids);

}  // namespace pneuma::schema
