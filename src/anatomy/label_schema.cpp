#include "anatomy/label_schema.h"

#include <stdexcept>

namespace pneuma::schema {

namespace {
std::uint8_t sided(int base_left, int count, int side, int k) {
  if (k < 1 || k > count || (side != 1 && side != -1)) throw std::out_of_range("schema: index out of range");
  return static_cast<std::uint8_t>(base_left + (side > 0 ? 0 : count) + k - 1);
}
}  // namespace

std::uint8_t vertebra(int index) {
  if (index < 1 || index > 17) throw std::out_of_range("schema: vertebra index");
  return static_cast<std::uint8_t>(19 + index);
}
std::uint8_t rib(int side, int k) { return sided(40, 12, side, k); }
std::uint8_t cartilage(int side, int k) { return sided(64, 12, side, k); }
std::uint8_t external_intercostal(int side, int i) { return sided(100, 11, side, i); }
std::uint8_t internal_intercostal(int side, int i) { return sided(130, 11, side, i); }
std::uint8_t parasternal_intercostal(int side, int i) { return sided(160, 11, side, i); }
std::uint8_t lung(int side) { return side > 0 ? kLungLeft : kLungRight; }
std::uint8_t pleura(int side) { return side > 0 ? kPleuraLeft : kPleuraRight; }

std::optional<LabelInfo> describe(std::uint8_t id) {
  auto make = [&](Tissue t, int side, int index) { return LabelInfo{id, t, side, index}; };
  switch (id) {
    case kBackground: return make(Tissue::Background, 0, 0);
    case kSoftTissue: return make(Tissue::SoftTissue, 0, 0);
    case kAbdomen: return make(Tissue::Abdomen, 0, 0);
    case kHeart: return make(Tissue::Heart, 0, 0);
    case kLungLeft: return make(Tissue::Lung, 1, 0);
    case kLungRight: return make(Tissue::Lung, -1, 0);
    case kPleuraLeft: return make(Tissue::Pleura, 1, 0);
    case kPleuraRight: return make(Tissue::Pleura, -1, 0);
    case kSternum: return make(Tissue::Sternum, 0, 0);
    case kCentralTendon: return make(Tissue::CentralTendon, 0, 0);
    case kDiaphragmCostal: return make(Tissue::DiaphragmCostal, 0, 0);
    case kDiaphragmCrural: return make(Tissue::DiaphragmCrural, 0, 0);
    case kMediastinum: return make(Tissue::Mediastinum, 0, 0);
    case kEndothoracic: return make(Tissue::Endothoracic, 0, 0);
    case kDiaphragmApposition: return make(Tissue::DiaphragmCostal, 0, kAppositionIndex);
    default: break;
  }
  auto in = [&](int base, int count) { return id >= base && id < base + count; };
  auto sided_info = [&](Tissue t, int base, int count) {
    const int off = id - base;
    return make(t, off < count ? 1 : -1, off % count + 1);
  };
  if (in(20, 17)) return make(Tissue::Vertebra, 0, id - 19);
  if (in(40, 24)) return sided_info(Tissue::Rib, 40, 12);
  if (in(64, 24)) return sided_info(Tissue::CostalCartilage, 64, 12);
  if (in(100, 22)) return sided_info(Tissue::ExternalIntercostal, 100, 11);
  if (in(130, 22)) return sided_info(Tissue::InternalIntercostal, 130, 11);
  if (in(160, 22)) return sided_info(Tissue::ParasternalIntercostal, 160, 11);
  return std::nullopt;
}

std::string tissue_name(Tissue t) {
  switch (t) {
    case Tissue::Background: return "background";
    case Tissue::SoftTissue: return "soft_tissue";
    case Tissue::Abdomen: return "abdomen";
    case Tissue::Heart: return "heart";
    case Tissue::Lung: return "lung";
    case Tissue::Pleura: return "pleural_layer";
    case Tissue::Sternum: return "sternum";
    case Tissue::CentralTendon: return "central_tendon";
    case Tissue::DiaphragmCostal: return "diaphragm_costal";
    case Tissue::DiaphragmCrural: return "diaphragm_crural";
    case Tissue::Vertebra: return "vertebra";
    case Tissue::Rib: return "rib";
    case Tissue::CostalCartilage: return "costal_cartilage";
    case Tissue::ExternalIntercostal: return "external_intercostal";
    case Tissue::InternalIntercostal: return "internal_intercostal";
    case Tissue::ParasternalIntercostal: return "parasternal_intercostal";
    case Tissue::Mediastinum: return "mediastinum";
    case Tissue::Endothoracic: return "endothoracic";
  }
  return "?";
}

std::string material_group(Tissue t) {
  switch (t) {
    case Tissue::Vertebra:
    case Tissue::Rib:
    case Tissue::Sternum: return "bone";
    case Tissue::CostalCartilage: return "cartilage";
    case Tissue::CentralTendon: return "tendon";
    case Tissue::ExternalIntercostal:
    case Tissue::InternalIntercostal:
    case Tissue::ParasternalIntercostal: return "intercostal_muscle";
    case Tissue::DiaphragmCostal:
    case Tissue::DiaphragmCrural: return "diaphragm_muscle";
    case Tissue::Lung: return "lung";
    case Tissue::Pleura: return "pleura";
    case Tissue::Heart: return "heart";
    case Tissue::Abdomen: return "abdomen";
    case Tissue::SoftTissue: return "soft_tissue";
    case Tissue::Mediastinum: return "mediastinum";
    case Tissue::Endothoracic: return "endothoracic";
    case Tissue::Background: return "none";
  }
  return "?";
}

std::string vertebra_name(int index) { return index <= 12 ? "T" + std::to_string(index) : "L" + std::to_string(index - 12); }

std::string label_name(std::uint8_t id) {
  const auto d = describe(id);
  if (!d) return "unused_" + std::to_string(id);
  std::string name = tissue_name(d->tissue);
  if (d->tissue == Tissue::Vertebra) return "vertebra_" + vertebra_name(d->index);
  if (id == kDiaphragmApposition) return "diaphragm_costal_apposition";
  if (d->side) name += d->side > 0 ? "_left" : "_right";
  if (d->index) name += "_" + std::to_string(d->index);
  return name;
}

bool is_rib(std::uint8_t id) { return id >= 40 && id < 64; }
bool is_cartilage(std::uint8_t id) { return id >= 64 && id < 88; }
bool is_vertebra(std::uint8_t id) { return id >= 20 && id < 37; }
bool is_bone(std::uint8_t id) { return is_rib(id) || is_vertebra(id) || id == kSternum; }
bool is_lung(std::uint8_t id) { return id == kLungLeft || id == kLungRight; }
bool is_intercostal(std::uint8_t id) { return (id >= 100 && id < 122) || (id >= 130 && id < 152) || (id >= 160 && id < 182); }
bool is_diaphragm(std::uint8_t id) { return id == kCentralTendon || id == kDiaphragmCostal || id == kDiaphragmCrural || id == kDiaphragmApposition; }

nlohmann::json labels_json(const std::vector<std::uint8_t>& ids) {
  nlohmann::json list = nlohmann::json::array();
  for (std::uint8_t id : ids) {
    const auto d = describe(id);
    if (!d) continue;
    list.push_back({{"id", id},
                    {"name", label_name(id)},
                    {"tissue", tissue_name(d->tissue)},
                    {"side", d->side > 0 ? "left" : d->side < 0 ? "right" : "none"},
                    {"index", d->index},
                    {"material_group", material_group(d->tissue)}});
  }
  return {{"schema", "pneuma-labels-1"}, {"orientation", "LPS"}, {"labels", list}};
}

}  // namespace pneuma::schema
