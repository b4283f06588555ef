#include "anatomy/fibres/diaphragm_fibres.h"

#include <cmath>
#include <functional>
#include <map>

#include <fmt/format.h>

#include "anatomy/fibres/element_field_smoothing.h"
#include "anatomy/fibres/sheet_thickness_field.h"
#include "anatomy/label_schema.h"
#include "mechanics/elements/laplace_p1.h"

namespace pneuma::fibres {

namespace {

// What each part of the diaphragm inserts on: the costal part on the ribs, their cartilages, the
// xiphoid and the chest wall's muscles between the ribs, or the endothoracic lining over them
// (the labels' soft tissue inside the ribs: laterally the sheet's rim meets the chest wall only
// through it, and without it the fibres there ran along the rim); the crural (lumbar) part on the
// vertebrae. Not soft tissue: the diaphragm also meets the mediastinum next to the tendon, which
// is no attachment. Solving each part with its own insertion keeps the costal fibres off the
// spine, which they would otherwise run to wherever the costal part borders the crura.
bool costal_attachment(int label) {
  const auto d = schema::describe(static_cast<std::uint8_t>(label));
  using T = schema::Tissue;
  return d && (d->tissue == T::Rib || d->tissue == T::CostalCartilage || d->tissue == T::Sternum ||
               d->tissue == T::ExternalIntercostal || d->tissue == T::InternalIntercostal || d->tissue == T::Endothoracic);
}
bool crural_attachment(int label) {
  const auto d = schema::describe(static_cast<std::uint8_t>(label));
  return d && d->tissue == schema::Tissue::Vertebra;
}

// The sheet's two faces: the thoracic one (on the pleura, lungs, heart or mediastinum) and the
// abdominal one. Faces on the tendon, the attachments or soft tissue decide nothing.
bool above_sheet(int label) {
  const auto d = schema::describe(static_cast<std::uint8_t>(label));
  using T = schema::Tissue;
  return d && (d->tissue == T::Pleura || d->tissue == T::Lung || d->tissue == T::Heart || d->tissue == T::Mediastinum);
}
bool below_sheet(int label) {
  const auto d = schema::describe(static_cast<std::uint8_t>(label));
  return d && d->tissue == schema::Tissue::Abdomen;
}

// A sheet's normal in each of its elements (sheet_thickness_field.h: 0 on the faces whose
// neighbour `side` calls Low, 1 on those it calls High), smoothed; zero where the sheet has not
// both.
std::vector<Eigen::Vector3d> thickness_normals(const MeshContext& ctx, const std::vector<int>& elems, const std::vector<std::array<int, 4>>& tets,
                                               const std::function<SheetFace(int)>& side) {
  const auto thickness = sheet_thickness_gradients(ctx, tets, [&](std::size_t i, int f) {
    const int nb = ctx.neighbours[static_cast<std::size_t>(elems[i])][static_cast<std::size_t>(f)];
    return nb < 0 ? SheetFace::None : side(ctx.mesh.tet_label[static_cast<std::size_t>(nb)]);
  });
  std::vector<Eigen::Vector3d> normal(elems.size(), Eigen::Vector3d::Zero());
  if (!thickness) return normal;
  for (std::size_t i = 0; i < elems.size(); ++i)
    if ((*thickness)[i].norm() > 1e-12) normal[i] = (*thickness)[i].normalized();
  smooth_element_vectors(tets, normal, 2);
  return normal;
}

// The dome's two faces: the thoracic one (on the pleura, lungs, heart or mediastinum) and the
// abdominal one. Faces on the tendon, the attachments or soft tissue decide nothing.
std::vector<Eigen::Vector3d> sheet_normals(const MeshContext& ctx, const std::vector<int>& elems, const std::vector<std::array<int, 4>>& tets) {
  return thickness_normals(ctx, elems, tets, [](int l) { return above_sheet(l) ? SheetFace::Low : (below_sheet(l) ? SheetFace::High : SheetFace::None); });
}

// The zone of apposition's faces: the outer one on the chest wall (the ribs, cartilages,
// intercostal layers and the lining, or the wall's soft tissue where the labels gave the
// abdomen's reach through it to the wall), the inner one on the abdomen.
std::vector<Eigen::Vector3d> zone_normals(const MeshContext& ctx, const std::vector<int>& elems, const std::vector<std::array<int, 4>>& tets) {
  return thickness_normals(ctx, elems, tets, [](int l) {
    const auto d = schema::describe(static_cast<std::uint8_t>(l));
    if (costal_attachment(l) || (d && d->tissue == schema::Tissue::SoftTissue)) return SheetFace::Low;
    return below_sheet(l) ? SheetFace::High : SheetFace::None;
  });
}

}  // namespace

void diaphragm_fibres(const MeshContext& ctx, FibreModel& model) {
  const auto& m = ctx.mesh;
  std::vector<int> elems;
  std::vector<std::array<int, 4>> tets;
  for (std::size_t t = 0; t < m.tets.size(); ++t)
    if (model.muscle[t] == Muscle::DiaphragmCostal || model.muscle[t] == Muscle::DiaphragmCrural) {
      elems.push_back(static_cast<int>(t));
      tets.push_back(m.tets[t]);
    }
  if (elems.empty()) {
    model.notes.push_back("diaphragm: no muscular diaphragm in the mesh");
    return;
  }
  // The insertion is the sheet's lower border on the chest wall and spine, where it meets both an
  // attachment tissue and the abdomen (or soft tissue): fixing every node that touches the chest
  // wall would also fix the zone of apposition's outer face, and turn the fibres across the sheet.
  const auto below = [](int l) {
    const auto d = schema::describe(static_cast<std::uint8_t>(l));
    return d && (d->tissue == schema::Tissue::Abdomen || d->tissue == schema::Tissue::SoftTissue);
  };
  std::vector<char> done(elems.size(), 0);
  // The zone of apposition (labels' diaphragm_apposition_reach): its fibres run craniocaudally
  // along the rib cage, in the sheet: the vertical direction with its part along the zone's own
  // normal taken out. The zone follows the ribs' inner faces and the interspaces between them, so
  // its normal tilts by tens of degrees from the horizontal outward direction; a fibre that is
  // vertical there crosses the 3 mm sheet, and its shortening squeezes the sheet through its
  // thickness instead of pulling the dome down. Where the zone has no normal (no face on both the
  // wall and the abdomen) the horizontal outward direction stands in. The zone is left out of
  // the dome's harmonic field, whose rim it is.
  const auto apposition = [](int l) { return l == schema::kDiaphragmApposition; };
  std::vector<std::size_t> zone;  // positions in elems
  std::vector<int> zone_elems;
  std::vector<std::array<int, 4>> zone_tets;
  for (std::size_t i = 0; i < elems.size(); ++i)
    if (apposition(m.tet_label[static_cast<std::size_t>(elems[i])])) zone.push_back(i), zone_elems.push_back(elems[i]), zone_tets.push_back(tets[i]);
  const auto zone_normal = zone_normals(ctx, zone_elems, zone_tets);
  std::size_t without_normal = 0;
  const Eigen::Vector3d up(0, 0, 1);
  for (std::size_t z = 0; z < zone.size(); ++z) {
    const std::size_t t = static_cast<std::size_t>(zone_elems[z]);
    Eigen::Vector3d n = zone_normal[z];
    if (!(n.norm() > 0.5) || std::abs(up.dot(n)) > 0.95) n = ctx.axis.outward(ctx.centroid[t]), ++without_normal;
    model.fibre[t] = (up - up.dot(n) * n).normalized();
    done[zone[z]] = 1;
  }
  if (without_normal > 0)
    model.notes.push_back(fmt::format("diaphragm: {} of {} elements of the zone of apposition have no sheet normal (no face on both the chest "
                                      "wall and the abdomen, or a horizontal sheet); their fibres are the vertical without its horizontal outward part",
                                      without_normal, zone_elems.size()));
  for (const Muscle part : {Muscle::DiaphragmCostal, Muscle::DiaphragmCrural}) {
    const auto inserts_on = part == Muscle::DiaphragmCostal ? costal_attachment : crural_attachment;
    const char* name = part == Muscle::DiaphragmCostal ? "costal" : "crural";
    std::vector<std::size_t> in_part;
    std::vector<std::array<int, 4>> part_tets;
    for (std::size_t i = 0; i < elems.size(); ++i)
      if (model.muscle[static_cast<std::size_t>(elems[i])] == part && !apposition(m.tet_label[static_cast<std::size_t>(elems[i])]))
        in_part.push_back(i), part_tets.push_back(tets[i]);
    if (in_part.empty()) continue;
    std::map<int, double> fixed;
    bool has_tendon = false, has_rim = false;
    for (const auto& q : part_tets)
      for (int v : q) {
        const bool tendon = ctx.touches(v, [](int l) { return l == schema::kCentralTendon; });
        const bool rim = (ctx.touches(v, inserts_on) && ctx.touches(v, below)) || ctx.touches(v, apposition);
        if (tendon && !rim) fixed[v] = 0, has_tendon = true;
        else if (rim && !tendon) fixed[v] = 1, has_rim = true;
      }
    if (!has_tendon || !has_rim) {
      model.notes.push_back(fmt::format("diaphragm, {} part: no {} found; its fibres come from its neighbours or the fallback", name,
                                        has_tendon ? "insertion" : "central tendon"));
      continue;
    }
    const auto u = mechanics::solve_harmonic(m.points, part_tets, fixed);
    for (std::size_t j = 0; j < in_part.size(); ++j) {
      const Eigen::Vector3d g = mechanics::harmonic_gradient(u, m.points, part_tets[j]);
      if (g.norm() > 1e-9) model.fibre[static_cast<std::size_t>(elems[in_part[j]])] = g.normalized(), done[in_part[j]] = 1;
    }
  }
  // The fibre lies in the sheet: near the insertion, where the rim's fixed nodes sit on one face
  // of a sheet two elements thick, the field's gradient tilts across the sheet; it loses that
  // part (as the intercostals' fibres do).
  const auto normal = sheet_normals(ctx, elems, tets);
  for (std::size_t i = 0; i < elems.size(); ++i) {
    if (!done[i] || !(normal[i].norm() > 0.5) || apposition(m.tet_label[static_cast<std::size_t>(elems[i])])) continue;
    Eigen::Vector3d& f = model.fibre[static_cast<std::size_t>(elems[i])];
    const Eigen::Vector3d n = normal[i].normalized();
    const Eigen::Vector3d in_sheet = f - f.dot(n) * n;
    if (in_sheet.norm() > 1e-3) f = in_sheet.normalized();
  }
  // an element whose nodes are all fixed to one value (all on the tendon, or all on the rim)
  // has no gradient: it takes the mean fibre of the elements it shares a node with
  std::map<int, Eigen::Vector3d> at_node;
  for (int round = 0; round < 3; ++round) {
    at_node.clear();
    for (std::size_t i = 0; i < elems.size(); ++i)
      if (done[i])
        for (int v : tets[i])  // Eigen vectors are not zeroed by default: start each sum at zero
          at_node.try_emplace(v, Eigen::Vector3d::Zero()).first->second += model.fibre[static_cast<std::size_t>(elems[i])];
    for (std::size_t i = 0; i < elems.size(); ++i) {
      if (done[i]) continue;
      Eigen::Vector3d f = Eigen::Vector3d::Zero();
      for (int v : tets[i])
        if (const auto it = at_node.find(v); it != at_node.end()) f += it->second;
      if (f.norm() > 1e-9) model.fibre[static_cast<std::size_t>(elems[i])] = f.normalized(), done[i] = 2;
    }
  }
  // pieces of the sheet with no fixed node at all: the crura run craniocaudally, the costal part
  // away from the tendon
  std::size_t guessed = 0;
  for (std::size_t i = 0; i < elems.size(); ++i) {
    if (done[i]) continue;
    const std::size_t t = static_cast<std::size_t>(elems[i]);
    model.fibre[t] = model.muscle[t] == Muscle::DiaphragmCrural ? Eigen::Vector3d(0, 0, 1) : ctx.axis.outward(ctx.centroid[t]);
    ++guessed;
  }
  if (guessed) model.notes.push_back("diaphragm: " + std::to_string(guessed) + " elements in pieces with no tendon or attachment; fibres set craniocaudal (crura) or radial");
}

}  // namespace pneuma::fibres
