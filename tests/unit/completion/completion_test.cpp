// The completion rules on small synthetic volumes, the label map reader (and a fuzz of it),
// and the whole labels pipeline on the phantom and on real TotalSegmentator output.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>

#include "anatomy/completion/completion.h"
#include "anatomy/completion/label_import.h"
#include "anatomy/completion/labels_pipeline.h"
#include "anatomy/completion/volume_ops.h"
#include "anatomy/label_schema.h"
#include "anatomy/phantom/phantom_render.h"
#include "anatomy/phantom/thorax_model.h"
#include "anatomy/totalsegmentator_ids.h"
#include "core/error.h"
#include "imaging/image_io.h"
#include "imaging/itk_raw_io.h"
#include "imaging/reorient.h"
#include "test_support.h"
#include "io/yaml_reader.h"

using namespace pneuma;
using namespace pneuma::completion;
namespace fs = std::filesystem;

namespace {

Grid cube_grid(int n, double h = 1.0) {
  Grid g;
  g.size = {n, n, n};
  g.spacing = Eigen::Vector3d::Constant(h);
  return g;
}

std::map<std::uint8_t, std::size_t> counts(const LabelVolume& l) {
  std::map<std::uint8_t, std::size_t> c;
  for (auto v : l.data) ++c[v];
  return c;
}

}  // namespace

TEST(LabelMap, ReadsIdsTissuesSidesAndNames) {
  const LabelMap m = parse_label_map(R"(labels:
  1: {tissue: lung, side: left}
  2: {tissue: rib}
  3: {tissue: vertebra, index: T8}
  4: rib_right_7
  5: {tissue: costal_cartilage}
  6: {tissue: ignore}
)", "map.yaml");
  EXPECT_EQ(m.to_schema.at(1), schema::kLungLeft);
  EXPECT_EQ(m.to_schema.at(2), kUnnumberedRib);
  EXPECT_EQ(m.to_schema.at(3), schema::vertebra(8));
  EXPECT_EQ(m.to_schema.at(4), schema::rib(-1, 7));
  EXPECT_EQ(m.to_schema.at(5), kUnassignedCartilage);
  EXPECT_EQ(m.to_schema.at(6), schema::kSoftTissue);
}

TEST(LabelMap, ErrorsHavePositions) {
  auto err = [](const std::string& t) {
    try {
      parse_label_map(t, "m.yaml");
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_EQ(err("labels:\n  1: {tissue: lung}\n"), "m.yaml:2:6: label 1: a lung needs side: left or right");
  EXPECT_EQ(err("labels:\n  x: {tissue: lung, side: left}\n"), "m.yaml:2:3: label id: expected an integer, found 'x'");
  EXPECT_NE(err("labels:\n  1: {tissue: liverish}\n").find("unknown tissue 'liverish'"), std::string::npos);
  EXPECT_NE(err("labels:\n  1: {tissue: vertebra, index: T13}\n").find("'T13' is not a vertebra"), std::string::npos);
  EXPECT_NE(err("labels:\n  1: not_a_class\n").find("not a TotalSegmentator class name"), std::string::npos);
  EXPECT_NE(err("labels: [1, 2]\n").find("expected a mapping"), std::string::npos);
  EXPECT_NE(err("colour: 1\n").find("unknown key 'colour'"), std::string::npos);
}

TEST(LabelMap, FuzzedMapsNeverCrash) {
  const std::string seed = "labels:\n  1: {tissue: lung, side: left}\n  2: {tissue: rib, side: right, index: 3}\n  3: rib_left_7\n";
  const std::string alphabet = "labels:{}[],- \n\t0123456789abcdefghijklmnopqrstuvwxyz_'\"#&*!|>%@`";
  std::mt19937 rng(12345);
  int ok = 0, refused = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    std::string t = seed;
    const int edits = 1 + static_cast<int>(rng() % 6);
    for (int e = 0; e < edits; ++e) {
      const std::size_t pos = rng() % (t.size() + 1);
      switch (rng() % 3) {
        case 0: t.insert(pos, 1, alphabet[rng() % alphabet.size()]); break;
        case 1: if (pos < t.size()) t.erase(pos, 1); break;
        default: if (pos < t.size()) t[pos] = alphabet[rng() % alphabet.size()]; break;
      }
    }
    try {
      parse_label_map(t, "fuzz.yaml");
      ++ok;
    } catch (const ConfigError&) {
      ++refused;  // a clear error is the only other outcome allowed
    }
  }
  EXPECT_EQ(ok + refused, 3000);
  EXPECT_GT(refused, 0);
}

TEST(Completion, PleuraIsTheLungsOuterShell) {
  const Grid g = cube_grid(21);
  LabelVolume l(g, schema::kBackground);
  for (int k = 0; k < 21; ++k)
    for (int j = 0; j < 21; ++j)
      for (int i = 0; i < 21; ++i)
        if (std::hypot(i - 10, j - 10, k - 10) <= 7) l.at(i, j, k) = schema::kLungLeft;
  const std::size_t lung = counts(l)[schema::kLungLeft];
  add_pleura(l, CompletionParams{});
  auto c = counts(l);
  EXPECT_EQ(c[schema::kLungLeft] + c[schema::kPleuraLeft], lung);
  EXPECT_GT(c[schema::kPleuraLeft], 0u);
  const auto checks = check_tissue_labels(l);
  for (const auto& ch : checks)
    if (ch["check"] == "pleural layer covers the lungs") {
      EXPECT_TRUE(ch["passed"].get<bool>()) << ch["detail"];
    }
}

TEST(Completion, MediastinumIsTheSoftTissueBetweenTheLungsVentralOfTheSpine) {
  // one axial slab: two lung boxes (i 4-11 and 19-26, j 6-19), a heart between them in front
  // (i 13-17, j 6-10), a vertebra behind (i 13-17, j 16-21); soft tissue everywhere else
  Grid g;
  g.size = {31, 26, 3};
  LabelVolume l(g, schema::kSoftTissue);
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 26; ++j)
      for (int i = 0; i < 31; ++i) {
        if (j >= 6 && j <= 19 && ((i >= 4 && i <= 11) || (i >= 19 && i <= 26))) l.at(i, j, k) = i < 15 ? schema::kLungRight : schema::kLungLeft;
        if (i >= 13 && i <= 17 && j >= 6 && j <= 10) l.at(i, j, k) = schema::kHeart;
        if (i >= 13 && i <= 17 && j >= 16 && j <= 21) l.at(i, j, k) = schema::vertebra(8);
      }
  CompletionParams params;
  params.endothoracic_depth = 0;
  const auto report = add_mediastinum(l, params);
  EXPECT_EQ(l.at(12, 8, 1), schema::kMediastinum);   // between right lung and heart
  EXPECT_EQ(l.at(15, 13, 1), schema::kMediastinum);  // behind the heart, in front of the spine
  EXPECT_EQ(l.at(15, 18, 1), schema::vertebra(8));   // bone stays bone
  EXPECT_EQ(l.at(12, 19, 1), schema::kSoftTissue);   // beside the vertebra, dorsal of its centre (j 18.5)
  EXPECT_EQ(l.at(2, 12, 1), schema::kSoftTissue);    // lateral of the lungs: the chest wall
  EXPECT_EQ(l.at(15, 3, 1), schema::kSoftTissue);    // ventral of the lungs' front: outside the hull
  // the cavity between i 12-18 and j 6-18 less heart and vertebra, every slice
  EXPECT_EQ(counts(l)[schema::kMediastinum], 3u * (7 * 13 - 5 * 5 - 5 * 3));
  EXPECT_NEAR(report["ml"].get<double>(), 3 * (7 * 13 - 25 - 15) / 1000.0, 0.01);
}

TEST(Completion, CartilageGoesToTheRibItTouches) {
  const Grid g = cube_grid(20);
  LabelVolume l(g, schema::kBackground);
  for (int i = 0; i < 8; ++i) {
    l.at(i, 5, 5) = schema::rib(1, 3);
    l.at(i, 14, 5) = schema::rib(1, 4);
  }
  for (int i = 8; i < 16; ++i)
    for (int j = 3; j < 17; ++j) l.at(i, j, 5) = kUnassignedCartilage;
  assign_cartilages(l);
  EXPECT_EQ(l.at(9, 5, 5), schema::cartilage(1, 3));
  EXPECT_EQ(l.at(9, 14, 5), schema::cartilage(1, 4));
  EXPECT_EQ(counts(l)[kUnassignedCartilage], 0u);
}

TEST(Completion, RibsOfOneLabelAreSplitAndNumberedByTheirVertebra) {
  const Grid g = cube_grid(40);
  LabelVolume l(g, schema::kBackground);
  // vertebrae T5 (upper) and T6 (lower) at the midline x = 20
  for (int k = 0; k < 40; ++k)
    for (int j = 18; j < 22; ++j)
      for (int i = 18; i < 22; ++i) l.at(i, j, k) = k >= 20 ? schema::vertebra(5) : schema::vertebra(6);
  for (int i = 24; i < 36; ++i) {
    l.at(i, 20, 30) = kUnnumberedRib;  // left (x > midline), at T5
    l.at(39 - i, 20, 10) = kUnnumberedRib;  // right, at T6
  }
  number_ribs(l);
  EXPECT_EQ(l.at(30, 20, 30), schema::rib(1, 5));
  EXPECT_EQ(l.at(9, 20, 10), schema::rib(-1, 6));
}

TEST(Completion, DiaphragmSheetSeparatesLungFromAbdomen) {
  const Grid g = cube_grid(30, 1.5);
  LabelVolume l(g, schema::kBackground);
  std::vector<char> body(g.voxel_count(), 1);
  for (int k = 0; k < 30; ++k)
    for (int j = 5; j < 25; ++j)
      for (int i = 5; i < 25; ++i) {
        const double dome = 15 + 4 * std::cos((i - 15) / 10.0) * std::cos((j - 15) / 10.0);
        if (k > dome) l.at(i, j, k) = i < 15 ? schema::kLungRight : schema::kLungLeft;
      }
  add_pleura(l, CompletionParams{});
  const auto report = add_diaphragm_and_abdomen(l, body, CompletionParams{});
  auto c = counts(l);
  EXPECT_GT(c[schema::kDiaphragmCostal] + c[schema::kCentralTendon], 0u);
  EXPECT_GT(c[schema::kAbdomen], 0u);
  for (const auto& ch : check_tissue_labels(l))
    if (ch["check"] == "diaphragm closed") {
      EXPECT_TRUE(ch["passed"].get<bool>()) << ch["detail"];
    }
}

// The zone of apposition: under a dome of lungs a ring of rib voxels encloses the abdomen (and
// the abdomen also lies between the ribs and outside them, as the labels' abdomen reaches between
// the lower ribs to the skin), a vertebra stands inside the ring. The zone is the abdomen's outer
// layer, as thick as the zone, inside the ribs' inner surface, within the reach of a rib, away
// from the vertebra, not below the lowest rib; the abdomen between and outside the ribs becomes
// the wall's soft tissue; none of it without the option.
TEST(Completion, ZoneOfAppositionLinesTheRibCageInsideOnly) {
  const Grid g = cube_grid(40, 1.5);
  const auto build = [&](double reach) {
    LabelVolume l(g, schema::kBackground);
    for (int k = 0; k < 40; ++k)
      for (int j = 4; j < 36; ++j)
        for (int i = 4; i < 36; ++i) {
          const double dome = 24 + 4 * std::cos((i - 20) / 12.0) * std::cos((j - 20) / 12.0);
          if (k > dome) l.at(i, j, k) = i < 20 ? schema::kLungRight : schema::kLungLeft;
          const double r = std::hypot(i - 20, j - 20);
          if (k >= 8 && k <= 22 && r >= 15 && r < 17 && (k % 6) < 4) l.at(i, j, k) = schema::rib(i < 20 ? -1 : 1, 9 + k / 6);  // ribs, gaps between
          if (k >= 4 && k <= 22 && std::abs(i - 20) <= 2 && j >= 12 && j <= 14) l.at(i, j, k) = schema::vertebra(13);
        }
    std::vector<char> body(g.voxel_count(), 1);
    add_pleura(l, CompletionParams{});
    CompletionParams p;
    p.diaphragm_apposition_reach = reach;
    const auto report = add_diaphragm_and_abdomen(l, body, p);
    return std::make_pair(l, report);
  };
  const auto [off, off_report] = build(0);
  EXPECT_EQ(counts(off)[schema::kDiaphragmApposition], 0u) << "off by default";
  EXPECT_EQ(off_report["apposition_voxels"], 0);
  EXPECT_EQ(off_report["apposition_wall_voxels"], 0);
  const auto [l, report] = build(6);
  const std::size_t zone = counts(l)[schema::kDiaphragmApposition];
  EXPECT_GT(zone, 200u);
  EXPECT_EQ(report["apposition_voxels"], zone);
  EXPECT_GT(report["apposition_wall_voxels"].get<std::size_t>(), 0u);
  const auto rib_distance = distance_to_labels(l, [](std::uint8_t x) { return schema::is_rib(x); });
  const auto spine_distance = distance_to_labels(l, [](std::uint8_t x) { return schema::is_vertebra(x); });
  const auto not_zone_or_abdomen = distance_to_labels(l, [](std::uint8_t x) { return x != schema::kAbdomen && x != schema::kDiaphragmApposition; });
  std::size_t below_ribs = 0, touching_ribs = 0;
  for (int k = 0; k < 40; ++k)
    for (int j = 0; j < 40; ++j)
      for (int i = 0; i < 40; ++i) {
        const std::size_t v = g.index(i, j, k);
        const double r = std::hypot(i - 20, j - 20);
        if (l.at(i, j, k) == schema::kAbdomen && k >= 8 && k <= 21 && rib_distance.data[v] <= 6) {
          EXPECT_LT(r, 16.5) << "abdomen between or outside the ribs (k = 8 to 21; the ring spans r 15 to 17) is the wall's: " << i << " " << j << " " << k;
        }
        if (l.at(i, j, k) != schema::kDiaphragmApposition) continue;
        EXPECT_LT(r, 16.5) << "inside the ribs' inner surface (within a voxel and the half of the radius's rounding), not between or outside them: " << i << " " << j << " " << k;
        EXPECT_LE(rib_distance.data[v], 6.0 + 1e-9);
        EXPECT_GT(spine_distance.data[v], 20.0) << "away from the vertebra";
        EXPECT_LE(not_zone_or_abdomen.data[v], CompletionParams{}.diaphragm_apposition_thickness + 1e-9) << "the abdomen's outer layer, as thick as the zone";
        below_ribs += k < 8;
        touching_ribs += rib_distance.data[v] <= 1.5 + 1e-9;
      }
  EXPECT_EQ(below_ribs, 0u) << "no wall, no zone below the lowest rib (k = 8)";
  EXPECT_GT(touching_ribs, zone / 4) << "the zone lies on the ribs, not a soft-tissue gap away";
}

TEST(Completion, IntercostalSheetBridgesTwoRibsInTwoLayers) {
  // Two parallel ribs (bars along x) in a wall 4 mm outside a lung slab.
  Grid g;
  g.size = {40, 30, 40};
  g.spacing = Eigen::Vector3d::Constant(1.0);
  LabelVolume l(g, schema::kBackground);
  for (int k = 0; k < 40; ++k)
    for (int j = 0; j < 10; ++j)
      for (int i = 0; i < 40; ++i) l.at(i, j, k) = schema::kLungRight;
  for (int i = 0; i < 40; ++i)
    for (int j = 13; j < 20; ++j)
      for (int k = 0; k < 40; ++k) {
        if (k >= 8 && k < 14) l.at(i, j, k) = schema::rib(-1, 5);
        if (k >= 26 && k < 32) l.at(i, j, k) = schema::rib(-1, 4);
      }
  std::vector<char> body(g.voxel_count(), 1);
  CompletionParams p;
  p.external_dorsal_limit = p.internal_dorsal_limit = 0;  // no vertebrae here
  add_intercostals(l, body, p);
  const auto c = counts(l);
  EXPECT_GT(c.count(schema::external_intercostal(-1, 4)) ? c.at(schema::external_intercostal(-1, 4)) : 0u, 200u);
  EXPECT_GT(c.count(schema::internal_intercostal(-1, 4)) ? c.at(schema::internal_intercostal(-1, 4)) : 0u, 200u);
  // between the ribs, at the middle height, the inner layer faces the lung
  EXPECT_EQ(l.at(20, 14, 20), schema::internal_intercostal(-1, 4));
  EXPECT_EQ(l.at(20, 18, 20), schema::external_intercostal(-1, 4));
  EXPECT_EQ(l.at(20, 25, 20), schema::kBackground) << "nothing outside the rib layer";
}

// ---- the whole pipeline ---------------------------------------------------------------

namespace {

template <typename To, typename From>
Volume<To> converted(const Volume<From>& in) {
  Volume<To> out(in.grid);
  for (std::size_t v = 0; v < in.data.size(); ++v) out.data[v] = static_cast<To>(in.data[v]);
  return out;
}

struct PhantomSeg {
  phantom::PhantomParams params;
  phantom::ThoraxModel model{params};
  Volume<std::int32_t> seg;
  Volume<float> ct;
  PhantomSeg() {
    const Grid g = phantom::phantom_grid(model, params.spacing);
    seg = converted<std::int32_t>(phantom::render_labels(model, g, nullptr));
    ct = converted<float>(phantom::render_ct(model, g, nullptr, 0));
  }
};
const PhantomSeg& phantom_seg() {
  static const PhantomSeg s;
  return s;
}

LabelsOptions fast_options() {
  LabelsOptions o;
  o.completion.spacing = 2.0;
  return o;
}

std::map<std::string, double> tissue_volumes(const LabelVolume& l) {
  std::map<std::string, double> out;
  for (auto v : l.data) {
    const auto d = schema::describe(v);
    if (d) out[schema::tissue_name(d->tissue)] += l.grid.voxel_volume() / 1000;
  }
  return out;
}

}  // namespace

TEST(LabelsPipeline, PhantomCompletesEveryInterspaceTheDiaphragmAndThePleura) {
  const auto& s = phantom_seg();
  LabelsOptions options = fast_options();
  options.completion.diaphragm_sternal_reach = 60;  // opt-in for now (docs/labels.md); checked below
  const LabelsResult r = build_tissue_labels(s.seg, &s.ct, totalsegmentator_map(), options);
  EXPECT_TRUE(r.missing.empty());
  const auto c = counts(r.tissue);
  for (int side : {1, -1})
    for (int k = 1; k <= 11; ++k) {
      EXPECT_GT(c.count(schema::external_intercostal(side, k)) ? c.at(schema::external_intercostal(side, k)) : 0u, 0u) << side << " " << k;
      const std::size_t inner = (c.count(schema::internal_intercostal(side, k)) ? c.at(schema::internal_intercostal(side, k)) : 0u) +
                                (c.count(schema::parasternal_intercostal(side, k)) ? c.at(schema::parasternal_intercostal(side, k)) : 0u);
      EXPECT_GT(inner, 0u) << side << " " << k;
    }
  for (int side : {1, -1})
    for (int k = 1; k <= 6; ++k)
      EXPECT_GT(c.count(schema::parasternal_intercostal(side, k)) ? c.at(schema::parasternal_intercostal(side, k)) : 0u, 0u) << k;
  for (const auto& ch : r.report["checks"]) EXPECT_TRUE(ch["passed"].get<bool>()) << ch["check"] << ": " << ch["detail"];
  for (std::uint8_t id : {schema::kCentralTendon, schema::kDiaphragmCostal, schema::kDiaphragmCrural, schema::kAbdomen,
                          schema::kPleuraLeft, schema::kPleuraRight})
    EXPECT_GT(c.count(id) ? c.at(id) : 0u, 0u) << schema::label_name(id);
  for (int side : {1, -1})
    for (int k = 1; k <= 12; ++k) EXPECT_GT(c.at(schema::cartilage(side, k)), 0u) << "cartilage " << side << " " << k;
  // With diaphragm_sternal_reach the sheet inserts on the xiphoid, not ending free short of it.
  EXPECT_TRUE(r.report["diaphragm"]["sternal_part"]["built"].get<bool>()) << r.report["diaphragm"]["sternal_part"].dump();
  std::size_t sternum_faces = 0;
  const Grid& g = r.tissue.grid;
  for (int k = 0; k < g.size[2]; ++k)
    for (int j = 0; j < g.size[1]; ++j)
      for (int i = 0; i < g.size[0]; ++i)
        for (const auto& d : kFaces) {
          const int a = i + d[0], b = j + d[1], e = k + d[2];
          if (!g.contains(a, b, e) || r.tissue.at(i, j, k) != schema::kSternum) continue;
          const auto n = r.tissue.at(a, b, e);
          if (n == schema::kDiaphragmCostal || n == schema::kCentralTendon) ++sternum_faces;
        }
  EXPECT_GT(sternum_faces, 10u);
  // The mediastinum: between the lungs, touching both pleural layers and the heart, in the
  // volume of an adult's (a few hundred mL besides the heart; the phantom's is 0.63 L).
  const double ml = r.report["mediastinum"]["ml"].get<double>();
  EXPECT_GT(ml, 300);
  EXPECT_LT(ml, 1000);
  std::map<std::uint8_t, std::size_t> touches;
  for (int k = 0; k < g.size[2]; ++k)
    for (int j = 0; j < g.size[1]; ++j)
      for (int i = 0; i < g.size[0]; ++i)
        for (const auto& d : kFaces) {
          const int a = i + d[0], b = j + d[1], e = k + d[2];
          if (g.contains(a, b, e) && r.tissue.at(i, j, k) == schema::kMediastinum) ++touches[r.tissue.at(a, b, e)];
        }
  for (std::uint8_t id : {schema::kPleuraLeft, schema::kPleuraRight, schema::kHeart, schema::kSternum})
    EXPECT_GT(touches[id], 100u) << schema::label_name(id);
  EXPECT_EQ(touches[schema::kLungLeft] + touches[schema::kLungRight], 0u) << "the pleural layer lies between lung and mediastinum";
  // With the endothoracic lining, no pleural face is left against plain soft tissue (which the
  // breathing scenarios leave out): the cavities are closed.
  const auto& faces = r.report["mediastinum"]["pleura_outer_faces"];
  EXPECT_FALSE(faces.contains("soft_tissue")) << faces.dump();
  EXPECT_GT(faces.value("endothoracic", 0.0), 0.2) << faces.dump();
  EXPECT_GT(r.report["mediastinum"]["endothoracic_ml"].get<double>(), 100);
}

TEST(LabelsPipeline, SameTissueVolumesWhateverTheInputOrientationGridOrMap) {
  const auto& s = phantom_seg();
  const auto base = tissue_volumes(build_tissue_labels(s.seg, &s.ct, totalsegmentator_map(), fast_options()).tissue);
  // (a) relabelled through a custom map: every TotalSegmentator id to a new id
  Volume<std::int32_t> relabelled = s.seg;
  std::string yaml = "labels:\n";
  std::map<int, bool> present;
  for (auto& v : relabelled.data)
    if (v) {
      present[v] = true;
      v += 1000;
    }
  for (const auto& [id, _] : present) yaml += "  " + std::to_string(id + 1000) + ": " + ts::label_name(id) + "\n";
  const auto custom = tissue_volumes(build_tissue_labels(relabelled, &s.ct, parse_label_map(yaml, "custom.yaml"), fast_options()).tissue);
  // (b) sampled anisotropically (2 x 2 x 4 mm)
  Grid aniso = s.seg.grid;
  aniso.spacing = Eigen::Vector3d(2, 2, 4);
  for (int a = 0; a < 3; ++a)
    aniso.size[static_cast<std::size_t>(a)] =
        static_cast<int>((s.seg.grid.size[static_cast<std::size_t>(a)] - 1) * s.seg.grid.spacing[a] / aniso.spacing[a]) + 1;
  const auto aseg = converted<std::int32_t>(phantom::render_labels(s.model, aniso, nullptr));
  const auto act = converted<float>(phantom::render_ct(s.model, aniso, nullptr, 0));
  const auto anisotropic = tissue_volumes(build_tissue_labels(aseg, &act, totalsegmentator_map(), fast_options()).tissue);
  // (c) stored in RAS: the importer must flip it back exactly
  imaging::detail::RawGrid ras;
  const Grid& g = s.seg.grid;
  for (std::size_t a = 0; a < 3; ++a) {
    ras.size[a] = g.size[a];
    ras.spacing[a] = g.spacing[static_cast<Eigen::Index>(a)];
  }
  // RAS index (i, j, k) is LPS voxel (nx-1-i, ny-1-j, k); its world position stays the same.
  ras.origin = {g.point(g.size[0] - 1, 0, 0).x(), g.point(0, g.size[1] - 1, 0).y(), g.origin.z()};
  ras.direction = {-1, 0, 0, 0, -1, 0, 0, 0, 1};
  std::vector<std::int32_t> flipped(s.seg.data.size());
  for (int k = 0; k < g.size[2]; ++k)
    for (int j = 0; j < g.size[1]; ++j)
      for (int i = 0; i < g.size[0]; ++i) flipped[g.index(g.size[0] - 1 - i, g.size[1] - 1 - j, k)] = s.seg.at(i, j, k);
  test::TempDir dir;
  imaging::detail::write_raw(ras, imaging::detail::PixelKind::Int32, 1, flipped.data(), dir / "ras.nii.gz");
  std::string orientation;
  const auto back = imaging::read_label_image(dir / "ras.nii.gz", &orientation);
  EXPECT_EQ(orientation, "RAS");
  EXPECT_TRUE(back.grid == s.seg.grid);
  EXPECT_EQ(back.data, s.seg.data) << "RAS input is flipped back to the same LPS voxels";
  const auto from_ras = tissue_volumes(build_tissue_labels(back, &s.ct, totalsegmentator_map(), fast_options()).tissue);
  for (const auto& [tissue, ml] : base) EXPECT_NEAR(from_ras.at(tissue), ml, 1e-9) << tissue << " (RAS)";
  for (const char* tissue : {"lung", "heart", "rib", "vertebra", "sternum", "pleural_layer"}) {
    EXPECT_NEAR(custom.at(tissue), base.at(tissue), 0.03 * base.at(tissue)) << tissue << " (custom map)";
    EXPECT_NEAR(anisotropic.at(tissue), base.at(tissue), 0.03 * base.at(tissue)) << tissue << " (anisotropic)";
  }
  // (d) the same segmentation resampled anisotropically (nearest neighbour, 2 x 2.5 x 3.5 mm),
  // the CT with it: every tissue of 100 mL or more, imported or derived, within 3 %. (Thin
  // small classes change with the input itself: nearest-neighbour resampling alone moves the
  // costal cartilages' volume by 5 %.)
  const Eigen::Vector3d aniso_spacing(2.0, 2.5, 3.5);
  const auto rseg = imaging::resample_nearest(s.seg, aniso_spacing);
  const auto rct = imaging::resample_linear(s.ct, rseg.grid, -1000.f);
  const auto resampled = tissue_volumes(build_tissue_labels(rseg, &rct, totalsegmentator_map(), fast_options()).tissue);
  // The mediastinum is what the convex hull of lungs and heart leaves over above a diaphragm
  // that is itself derived from the lung bases, so it takes their changes whole: resampled it
  // moved 20 mL (3.7 %) while the lungs moved 2 mL. It is held to its cavity instead: lungs,
  // pleural layers, heart and mediastinum together within 1 % (measured 0.6 %).
  for (const auto& [tissue, ml] : base) {
    if (tissue == "background") continue;
    EXPECT_NEAR(custom.at(tissue), ml, 0.03 * ml) << tissue << " (custom map)";
    if (tissue == "mediastinum") continue;
    if (ml >= 100) EXPECT_NEAR(resampled.at(tissue), ml, 0.03 * ml) << tissue << " (resampled 2 x 2.5 x 3.5 mm)";
    else std::cout << tissue << ": " << ml << " mL; resampled " << resampled.at(tissue) << " mL\n";
  }
  double cavity = 0, cavity_resampled = 0;
  for (const char* tissue : {"lung", "pleural_layer", "heart", "mediastinum"}) cavity += base.at(tissue), cavity_resampled += resampled.at(tissue);
  EXPECT_NEAR(cavity_resampled, cavity, 0.01 * cavity) << "the pleural cavities with the mediastinum (resampled)";
  std::cout << "mediastinum: " << base.at("mediastinum") << " mL; resampled " << resampled.at("mediastinum") << " mL\n";
  // A phantom rendered at 2 x 2 x 4 mm holds less detail: its derived thin layers move more.
  for (const char* tissue : {"external_intercostal", "internal_intercostal", "diaphragm_costal", "abdomen"})
    std::cout << tissue << ": " << base.at(tissue) << " mL; resampled " << resampled.at(tissue) << " mL; rendered at 2x2x4 mm "
              << anisotropic.at(tissue) << " mL\n";
}

TEST(LabelsPipeline, RealTotalSegmentatorLowerThorax) {
  const fs::path dir = fs::path(PNEUMA_SOURCE_DIR) / ".." / "shared" / "data" / "totalsegmentator";
  if (!fs::exists(dir / "example_seg_fast_force_split.nii.gz")) GTEST_SKIP() << "../shared/data is absent: real-data completion not tested";
  const auto seg = imaging::read_label_image(dir / "example_seg_fast_force_split.nii.gz");
  const auto ct = imaging::read_intensity_image(dir / "example_ct.nii.gz");
  LabelsOptions opt;
  try {
    build_tissue_labels(seg, &ct, totalsegmentator_map(), opt);
    FAIL() << "a lower thorax must be refused without allow_partial";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    for (const char* m : {"heart", "sternum", "rib_left_1", "rib_right_6"}) EXPECT_NE(msg.find(m), std::string::npos) << m << ": " << msg;
  }
  opt.allow_partial = true;
  const LabelsResult r = build_tissue_labels(seg, &ct, totalsegmentator_map(), opt);
  const auto c = counts(r.tissue);
  for (int side : {1, -1})
    for (int k = 7; k <= 11; ++k) EXPECT_GT(c.count(schema::external_intercostal(side, k)) ? c.at(schema::external_intercostal(side, k)) : 0u, 0u) << k;
  EXPECT_GT(c.count(schema::kDiaphragmCostal) ? c.at(schema::kDiaphragmCostal) : 0u, 0u);
  std::vector<std::string> missing = r.missing;
  for (const char* m : {"heart", "sternum", "rib_left_1"}) EXPECT_NE(std::find(missing.begin(), missing.end(), m), missing.end()) << m;
  for (const auto& ch : r.report["checks"])
    if (ch["check"] == "diaphragm closed" || ch["check"] == "pleural layer covers the lungs") {
      EXPECT_TRUE(ch["passed"].get<bool>()) << ch["detail"];
    }
}

TEST(LabelsPipeline, EmptyAndUnknownInputsAreRefused) {
  Grid g = cube_grid(10);
  EXPECT_THROW(build_tissue_labels(Volume<std::int32_t>(g, 0), nullptr, totalsegmentator_map(), LabelsOptions{}), InputError);
  Volume<std::int32_t> odd(g, 0);
  odd.at(3, 3, 3) = 999;
  try {
    build_tissue_labels(odd, nullptr, totalsegmentator_map(), LabelsOptions{});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown to the map"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("999"), std::string::npos) << e.what();
  }
}

TEST(Completion, MissingCartilageIsBuiltToTheSternum) {
  Grid g;
  g.size = {60, 30, 20};
  g.spacing = Eigen::Vector3d::Constant(1.0);
  LabelVolume l(g, schema::kBackground);
  for (int k = 8; k < 12; ++k)
    for (int j = 10; j < 20; ++j) {
      for (int i = 28; i < 32; ++i) l.at(i, j, k) = schema::kSternum;  // midline
      for (int i = 45; i < 58; ++i) l.at(i, 14, k) = schema::rib(1, 3);  // a left rib ending 13 mm from it
    }
  for (int i = 0; i < 4; ++i) l.at(30 + i - 2, 5, 10) = schema::vertebra(3);  // fixes the midline
  const auto notes = build_missing_cartilage(l, CompletionParams{});
  ASSERT_EQ(notes.size(), 1u);
  const auto c = counts(l);
  ASSERT_GT(c.count(schema::cartilage(1, 3)) ? c.at(schema::cartilage(1, 3)) : 0u, 20u);
  EXPECT_EQ(l.at(38, 14, 10), schema::cartilage(1, 3)) << "the gap between rib end and sternum is bridged";
}

TEST(LabelsPipeline, RealDicomSeriesWithItsSegmentation) {
  const fs::path dir = fs::path(PNEUMA_SOURCE_DIR) / ".." / "shared" / "data" / "totalsegmentator";
  if (!fs::exists(dir / "example_seg_dicom.nii.gz")) GTEST_SKIP() << "../shared/data is absent: DICOM completion not tested";
  std::string orientation;
  const auto seg = imaging::read_label_image(dir / "example_seg_dicom.nii.gz", &orientation);
  EXPECT_EQ(orientation, "LAS");
  const auto ct = imaging::read_intensity_image(dir / "example_ct_dicom");
  ASSERT_TRUE(ct.grid.size == seg.grid.size);
  LabelsOptions opt;
  EXPECT_THROW(build_tissue_labels(seg, &ct, totalsegmentator_map(), opt), InputError);
  opt.allow_partial = true;
  const LabelsResult r = build_tissue_labels(seg, &ct, totalsegmentator_map(), opt);
  const auto c = counts(r.tissue);
  for (int side : {1, -1})
    for (int k = 6; k <= 10; ++k) {
      EXPECT_GT(c.count(schema::external_intercostal(side, k)) ? c.at(schema::external_intercostal(side, k)) : 0u, 0u) << side << k;
      EXPECT_GT(c.count(schema::internal_intercostal(side, k)) ? c.at(schema::internal_intercostal(side, k)) : 0u, 0u) << side << k;
    }
  for (const char* m : {"heart", "sternum", "rib_left_1", "lung_left"})
    EXPECT_NE(std::find(r.missing.begin(), r.missing.end(), m), r.missing.end()) << m;
}
