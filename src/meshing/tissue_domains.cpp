#include "meshing/tissue_domains.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <set>

#include "anatomy/label_schema.h"
#include "meshing/mesh_topology.h"

namespace pneuma::meshing {

int MeshingDomains::domain_of(int label) const {
  for (const auto& [lung, pleura] : pleura_of_lung)
    if (pleura == label) return lung;
  for (const auto& [domain, layers] : sheets)
    if (std::find(layers.begin(), layers.end(), label) != layers.end()) return domain;
  return label;
}

bool kept_in_one_piece(int id) {
  const auto d = schema::describe(static_cast<std::uint8_t>(id));
  using T = schema::Tissue;
  return d && (d->tissue == T::Rib || d->tissue == T::Pleura || d->tissue == T::ExternalIntercostal ||
               d->tissue == T::InternalIntercostal || d->tissue == T::ParasternalIntercostal);
}

MeshingDomains thorax_meshing_domains(const LabelVolume& tissue) {
  MeshingDomains d{tissue, {}, {}};
  std::array<bool, 256> present{};
  for (auto l : tissue.data) present[l] = true;
  std::array<std::uint8_t, 256> to_domain{};
  for (int i = 0; i < 256; ++i) to_domain[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(i);
  for (int side : {+1, -1}) {
    const auto lung = schema::lung(side), pleura = schema::pleura(side);
    if (present[pleura] && present[lung]) {
      to_domain[pleura] = lung;
      d.pleura_of_lung[lung] = pleura;
    }
    for (int k = 1; k <= 11; ++k) {
      std::vector<int> layers;
      for (auto id : {schema::external_intercostal(side, k), schema::internal_intercostal(side, k),
                      schema::parasternal_intercostal(side, k)})
        if (present[id]) layers.push_back(id);
      if (layers.size() < 2) continue;
      for (int id : layers) to_domain[static_cast<std::size_t>(id)] = static_cast<std::uint8_t>(layers.front());
      d.sheets[layers.front()] = layers;
    }
  }
  for (auto& l : d.image.data) l = to_domain[l];
  for (int id = 1; id < 256; ++id) {
    if (!present[static_cast<std::size_t>(id)]) continue;
    if (kept_in_one_piece(id)) d.one_piece.insert(id);
  }
  return d;
}

namespace {

// The layer of the voxel nearest to p among `layers`, searching up to two voxels away.
int layer_at(const LabelVolume& tissue, const Eigen::Vector3d& p, const std::vector<int>& layers) {
  const Grid& g = tissue.grid;
  const Eigen::Vector3d ijk = (p - g.origin).cwiseQuotient(g.spacing);
  const int ci = static_cast<int>(std::lround(ijk.x())), cj = static_cast<int>(std::lround(ijk.y())),
            ck = static_cast<int>(std::lround(ijk.z()));
  int best = -1;
  double best_d = 1e300;
  for (int r = 0; r <= 2 && best < 0; ++r)
    for (int k = ck - r; k <= ck + r; ++k)
      for (int j = cj - r; j <= cj + r; ++j)
        for (int i = ci - r; i <= ci + r; ++i) {
          if (i < 0 || j < 0 || k < 0 || i >= g.size[0] || j >= g.size[1] || k >= g.size[2]) continue;
          const int l = tissue.at(i, j, k);
          if (std::find(layers.begin(), layers.end(), l) == layers.end()) continue;
          const double dist = (g.point(i, j, k) - p).squaredNorm();
          if (dist < best_d) best_d = dist, best = l;
        }
  return best;
}

Eigen::Vector3d centroid(const TetMesh& m, std::size_t t) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (int v : m.tets[t]) c += m.points[static_cast<std::size_t>(v)];
  return c / 4;
}

// Every island of a label in `labels` but its largest joins the neighbouring label it shares
// most faces with (one of preferred[its label] first, when it touches one).
std::size_t join_islands(TetMesh& m, const std::vector<std::array<int, 4>>& nb, const std::set<int>& labels,
                         const std::map<int, std::set<int>>& preferred, std::map<int, std::size_t>& joined) {
  int count = 0;
  const std::vector<int> comp = label_components(m, nb, &count);
  std::vector<double> volume(static_cast<std::size_t>(count), 0);
  std::vector<int> label(static_cast<std::size_t>(count), 0);
  for (std::size_t t = 0; t < m.tets.size(); ++t) {
    volume[static_cast<std::size_t>(comp[t])] += tet_volume(m, static_cast<int>(t));
    label[static_cast<std::size_t>(comp[t])] = m.tet_label[t];
  }
  std::map<int, int> largest;  // label -> its largest component
  for (int c = 0; c < count; ++c) {
    const int l = label[static_cast<std::size_t>(c)];
    if (!labels.count(l)) continue;
    const auto it = largest.find(l);
    if (it == largest.end() || volume[static_cast<std::size_t>(c)] > volume[static_cast<std::size_t>(it->second)]) largest[l] = c;
  }
  std::map<int, std::map<int, int>> contact;  // island -> neighbour label -> shared faces
  for (std::size_t t = 0; t < m.tets.size(); ++t) {
    const int c = comp[t];
    const int l = m.tet_label[t];
    const auto it = largest.find(l);
    if (it == largest.end() || it->second == c) continue;
    contact[c];
    for (int o : nb[t])
      if (o >= 0 && m.tet_label[static_cast<std::size_t>(o)] != l) ++contact[c][m.tet_label[static_cast<std::size_t>(o)]];
  }
  std::map<int, int> new_label;
  for (const auto& [c, by_label] : contact) {
    int best = -1, most = 0;
    bool best_preferred = false;
    const auto pit = preferred.find(label[static_cast<std::size_t>(c)]);
    for (const auto& [l, n] : by_label) {
      const bool pref = pit != preferred.end() && pit->second.count(l) > 0;
      if ((pref && !best_preferred) || (pref == best_preferred && n > most)) best = l, most = n, best_preferred = pref;
    }
    if (best >= 0) new_label[c] = best;
  }
  for (std::size_t t = 0; t < m.tets.size(); ++t) {
    const auto it = new_label.find(comp[t]);
    if (it != new_label.end()) m.tet_label[t] = it->second;
  }
  for (const auto& [c, l] : new_label) ++joined[label[static_cast<std::size_t>(c)]];
  return new_label.size();
}

}  // namespace

AssignmentReport assign_tissue_labels(TetMesh& m, const LabelVolume& tissue, const MeshingDomains& d) {
  AssignmentReport r;
  auto nb = face_neighbours(m);
  // pleural layer: lung tetrahedra with an edge on the lung's boundary. Every boundary face is
  // then in the layer, and the layer is face-connected around each boundary edge; tetrahedra
  // touching the boundary at one vertex only stay lung, which keeps the layer one element thick.
  if (!d.pleura_of_lung.empty()) {
    std::set<std::pair<int, int>> boundary_edges;
    for (std::size_t t = 0; t < m.tets.size(); ++t) {
      if (!d.pleura_of_lung.count(m.tet_label[t])) continue;
      for (int f = 0; f < 4; ++f) {
        const int o = nb[t][static_cast<std::size_t>(f)];
        if (o >= 0 && m.tet_label[static_cast<std::size_t>(o)] == m.tet_label[t]) continue;
        const auto tri = outward_face(m.tets[t], f);
        for (int e = 0; e < 3; ++e) boundary_edges.emplace(std::minmax(tri[static_cast<std::size_t>(e)], tri[static_cast<std::size_t>((e + 1) % 3)]));
      }
    }
    std::vector<std::size_t> to_pleura;
    for (std::size_t t = 0; t < m.tets.size(); ++t) {
      if (!d.pleura_of_lung.count(m.tet_label[t])) continue;
      const auto& q = m.tets[t];
      bool hit = false;
      for (int i = 0; i < 4 && !hit; ++i)
        for (int j = i + 1; j < 4 && !hit; ++j)
          hit = boundary_edges.count(std::minmax(q[static_cast<std::size_t>(i)], q[static_cast<std::size_t>(j)])) > 0;
      if (hit) to_pleura.push_back(t);
    }
    for (std::size_t t : to_pleura) m.tet_label[t] = d.pleura_of_lung.at(m.tet_label[t]);
  }
  // interspace sheets: the layer of the voxels at each centroid
  for (std::size_t t = 0; t < m.tets.size(); ++t) {
    const auto it = d.sheets.find(m.tet_label[t]);
    if (it == d.sheets.end()) continue;
    const int l = layer_at(tissue, centroid(m, t), it->second);
    if (l >= 0) m.tet_label[t] = l;
  }
  // one piece each: the layers of a sheet (islands join the sheet's other layer first), then
  // every label the anatomy keeps whole
  std::set<int> sheet_layers;
  std::map<int, std::set<int>> same_sheet;
  for (const auto& [domain, layers] : d.sheets)
    for (int l : layers) {
      sheet_layers.insert(l);
      same_sheet[l] = std::set<int>(layers.begin(), layers.end());
    }
  for (int round = 0; round < 4 && !sheet_layers.empty(); ++round)
    if (join_islands(m, nb, sheet_layers, same_sheet, r.islands_joined) == 0) break;
  // and the lungs, whose small pockets cut off by the pleural layer join it
  std::set<int> whole = d.one_piece;
  for (const auto& [lung, pleura] : d.pleura_of_lung) whole.insert(lung);
  for (int round = 0; round < 4 && !whole.empty(); ++round)
    if (join_islands(m, nb, whole, {}, r.islands_joined) == 0) break;
  std::set<int> meshed(m.tet_label.begin(), m.tet_label.end());
  for (const auto& [domain, layers] : d.sheets)
    for (int l : layers)
      if (!meshed.count(l)) r.layers_lost.push_back(l);
  rebuild_interface_triangles(m, nb);
  return r;
}

}  // namespace pneuma::meshing
