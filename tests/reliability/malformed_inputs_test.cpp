// The malformed-input corpus (issue 11): every case is made here from good files, by code, and
// run through the stage a user would run. Each must exit non-zero with a message that names the
// file and the problem, never die of a signal, write no output, and leave an existing good
// output as it was.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <cstring>
#include <functional>
#include <set>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../verification/structured_mesh.h"
#include "anatomy/label_schema.h"
#include "imaging/itk_raw_io.h"
#include "io/vtk_mesh_io.h"
#include "test_support.h"

namespace fs = std::filesystem;
using namespace pneuma;
using imaging::detail::PixelKind;
using imaging::detail::RawGrid;
using test::TempDir;

namespace {

const fs::path kSample = fs::path(PNEUMA_SOURCE_DIR) / "sample_data" / "phantom";
constexpr const char* kGood = "a good output from an earlier run\n";

std::string bytes_of(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}
void write_bytes(const fs::path& f, const std::string& b) {
  fs::create_directories(f.parent_path());
  std::ofstream(f, std::ios::binary) << b;
}

RawGrid grid(int n, double spacing = 3) {
  RawGrid g;
  g.size = {n, n, n};
  g.spacing = {spacing, spacing, spacing};
  return g;
}
void raw_image(const fs::path& f, const RawGrid& g, PixelKind kind, int components, double value) {
  const std::size_t n = static_cast<std::size_t>(g.size[0]) * static_cast<std::size_t>(g.size[1]) * static_cast<std::size_t>(g.size[2]) * static_cast<std::size_t>(components);
  if (kind == PixelKind::Float32) {
    std::vector<float> v(n, static_cast<float>(value));
    imaging::detail::write_raw(g, kind, components, v.data(), f);
  } else if (kind == PixelKind::Int16) {
    std::vector<std::int16_t> v(n, static_cast<std::int16_t>(value));
    imaging::detail::write_raw(g, kind, components, v.data(), f);
  } else {
    std::vector<std::uint8_t> v(n, static_cast<std::uint8_t>(value));
    imaging::detail::write_raw(g, kind, components, v.data(), f);
  }
}
// A NIfTI-1 file with a 2D image (ITK's 3D writer cannot make one): header, then 8 x 8 bytes.
void nifti_2d(const fs::path& f) {
  std::string h(352, '\0');
  auto put32 = [&](std::size_t at, std::int32_t v) { std::memcpy(&h[at], &v, 4); };
  auto put16 = [&](std::size_t at, std::int16_t v) { std::memcpy(&h[at], &v, 2); };
  auto putf = [&](std::size_t at, float v) { std::memcpy(&h[at], &v, 4); };
  put32(0, 348);
  put16(40, 2), put16(42, 8), put16(44, 8), put16(46, 1), put16(48, 1), put16(50, 1), put16(52, 1), put16(54, 1);
  put16(70, 2), put16(72, 8);  // uint8
  for (int i = 0; i < 8; ++i) putf(76 + 4 * static_cast<std::size_t>(i), 1.0f);
  putf(108, 352.0f);
  std::memcpy(&h[344], "n+1\0", 4);
  write_bytes(f, h + std::string(64, '\x05'));
}

// A MetaImage with the spacing written as given (ITK's writers refuse or normalise absurd ones).
void metaimage(const fs::path& f, double spacing) {
  const std::string header = "ObjectType = Image\nNDims = 3\nDimSize = 8 8 8\nElementSpacing = " + std::to_string(spacing) + " " + std::to_string(spacing) + " " +
                             std::to_string(spacing) + "\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n";
  write_bytes(f, header + std::string(512, '\x0a'));
}

// The small bone-and-muscle model of tests/pipeline/solve_stage_test.cpp; `invert` flips one
// tetrahedron inside out.
void model(const fs::path& dir, bool invert = false) {
  const auto g = test::structured_mesh(2, 1, 2, [](const Eigen::Vector3d& u) { return Eigen::Vector3d(20 * u.x(), 10 * u.y(), 10 * u.z()); });
  meshing::TetMesh m;
  m.points = g.points;
  m.tets = g.tets;
  io::CellFields f;
  std::vector<int> group;
  std::vector<Eigen::Vector3d> fibre;
  std::vector<double> gamma;
  for (const auto& t : g.tets) {
    double z = 0;
    for (int v : t) z += g.unit[static_cast<std::size_t>(v)].z() / 4;
    const bool muscle = z > 0.5;
    m.tet_label.push_back(muscle ? schema::external_intercostal(1, 5) : schema::rib(1, 5));
    group.push_back(muscle ? 1 : 0);
    fibre.push_back(muscle ? Eigen::Vector3d(1, 0, 0) : Eigen::Vector3d::Zero());
    gamma.push_back(muscle ? 0.5 : 0.0);
  }
  if (invert) std::swap(m.tets[3][1], m.tets[3][2]);
  f.ints = {{"group", group}};
  f.vectors = {{"fibre", fibre}};
  f.scalars = {{"gamma_external_intercostal", gamma}};
  io::write_mesh_vtu(m, dir / "model.vtu", f);
  nlohmann::json lm;
  lm["fixed_end"] = g.nodes_on(0, 0);
  lm["point_a"] = {{"node", g.node(2, 1, 2)}, {"position", {20, 10, 10}}};
  lm["missing"] = nlohmann::json::array();
  test::write_text(dir / "landmarks.json", lm.dump());
}
std::string scenario(const std::string& bone = "{law: neo_hookean, mu: 5.18, lambda: 10.05}", const std::string& support = "fixed_end") {
  return "pneuma_scenario: 1\nname: corpus\nmaterials:\n  bone: " + bone + "\n  intercostal_muscle: {law: hill_muscle}\nsupports:\n  - {set: " + support +
         "}\nmuscles:\n  - {name: external, groups: [external_intercostal], gamma: map, alpha: [[0, 0], [1, 1]]}\ntime: {end: 1, step: 0.5}\n";
}

struct Case {
  std::string name;
  std::string program;
  std::function<std::vector<std::string>(const fs::path&)> setup;  // writes the inputs, returns the input arguments
  std::vector<std::string> says;                                    // all in the message
  std::vector<std::pair<std::string, std::string>> outputs;         // --port, path: pre-filled with a good output
};

std::vector<std::pair<std::string, std::string>> labels_out() { return {{"--tissue", "out/tissue.nii.gz"}, {"--labels", "out/labels.json"}}; }
std::vector<std::pair<std::string, std::string>> solve_out() { return {{"--results", "out/results"}, {"--probes", "out/probes.csv"}, {"--log", "out/log.json"}}; }
std::vector<std::string> seg(const std::string& file) { return {"--segmentation", file}; }

std::vector<Case> corpus() {
  std::vector<Case> c;
  auto labels = [&](std::string name, std::function<void(const fs::path&)> make, std::vector<std::string> says, std::vector<std::string> extra = {}) {
    c.push_back({std::move(name), "pneuma-labels",
                 [make, extra](const fs::path& d) {
                   make(d);
                   std::vector<std::string> a = seg("in.nii.gz");
                   a.insert(a.end(), extra.begin(), extra.end());
                   return a;
                 },
                 std::move(says), labels_out()});
  };
  const std::string good_seg = bytes_of(kSample / "segmentation.nii.gz");
  labels("truncated .nii.gz", [good_seg](const fs::path& d) { write_bytes(d / "in.nii.gz", good_seg.substr(0, good_seg.size() / 2)); }, {"in.nii.gz"});
  labels("corrupt .nii.gz", [good_seg](const fs::path& d) {
    std::string b = good_seg;
    for (std::size_t i = b.size() / 3; i < b.size() / 3 + 256; ++i) b[i] = static_cast<char>(b[i] ^ 0x5A);
    write_bytes(d / "in.nii.gz", b);
  }, {"in.nii.gz"});
  labels("not an image at all", [](const fs::path& d) { write_bytes(d / "in.nii.gz", "this is a text file\n"); }, {"in.nii.gz"});
  labels("missing file", [](const fs::path&) {}, {"in.nii.gz"});
  labels("float image as labels", [](const fs::path& d) { raw_image(d / "in.nii.gz", grid(8), PixelKind::Float32, 1, 1.5); }, {"in.nii.gz", "float"});
  labels("RGB image as labels", [](const fs::path& d) { raw_image(d / "in.nii.gz", grid(8), PixelKind::Float32, 3, 1); }, {"in.nii.gz", "component"});
  c.push_back({"2D image", "pneuma-labels", [](const fs::path& d) { nifti_2d(d / "in.nii"); return seg("in.nii"); }, {"in.nii", "3D"}, labels_out()});
  labels("empty volume (all background)", [](const fs::path& d) { raw_image(d / "in.nii.gz", grid(12), PixelKind::UInt8, 1, 0); }, {"in.nii.gz"});
  c.push_back({"spacing 0", "pneuma-labels", [](const fs::path& d) { metaimage(d / "in.mha", 0); return seg("in.mha"); }, {"in.mha", "spacing"}, labels_out()});
  c.push_back({"negative spacing", "pneuma-labels", [](const fs::path& d) { metaimage(d / "in.mha", -2); return seg("in.mha"); }, {"in.mha", "spacing"}, labels_out()});
  labels("spacing 1e6 mm", [](const fs::path& d) { raw_image(d / "in.nii.gz", grid(8, 1e6), PixelKind::UInt8, 1, 10); }, {"in.nii.gz", "spacing"});
  labels("unknown label ids", [](const fs::path& d) { raw_image(d / "in.nii.gz", grid(12), PixelKind::UInt8, 1, 250); }, {"250"});
  labels("CT on another grid", [good_seg](const fs::path& d) {
    write_bytes(d / "in.nii.gz", good_seg);
    raw_image(d / "ct.nii.gz", grid(20), PixelKind::Int16, 1, -1000);
  }, {"ct.nii.gz", "grid"}, {"--ct", "ct.nii.gz"});
  labels("label map with wrong types", [good_seg](const fs::path& d) {
    write_bytes(d / "in.nii.gz", good_seg);
    test::write_text(d / "map.yaml", "labels:\n  10: {tissue: [lung], side: left}\n");
  }, {"map.yaml:2"}, {"--label_map", "map.yaml"});
  labels("label map naming an unknown tissue", [good_seg](const fs::path& d) {
    write_bytes(d / "in.nii.gz", good_seg);
    test::write_text(d / "map.yaml", "labels:\n  10: {tissue: spleen_of_mars}\n");
  }, {"map.yaml:2", "spleen_of_mars"}, {"--label_map", "map.yaml"});
  labels("parameter of the wrong type", [good_seg](const fs::path& d) { write_bytes(d / "in.nii.gz", good_seg); }, {"spacing"}, {"--set", "spacing=fine"});

  // The mesh stage.
  c.push_back({"mesh: float tissue volume", "pneuma-mesh", [](const fs::path& d) {
                 raw_image(d / "tissue.nii.gz", grid(8), PixelKind::Float32, 1, 4);
                 test::write_text(d / "labels.json", "{\"labels\": []}");
                 return std::vector<std::string>{"--tissue", "tissue.nii.gz", "--labels", "labels.json"};
               },
               {"tissue.nii.gz"}, {{"--mesh", "out/mesh.vtu"}, {"--surfaces", "out/s.vtp"}}});
  c.push_back({"mesh: labels.json that is not JSON", "pneuma-mesh", [](const fs::path& d) {
                 raw_image(d / "tissue.nii.gz", grid(8), PixelKind::UInt8, 1, 4);
                 test::write_text(d / "labels.json", "{labels: [");
                 return std::vector<std::string>{"--tissue", "tissue.nii.gz", "--labels", "labels.json"};
               },
               {"labels.json"}, {{"--mesh", "out/mesh.vtu"}, {"--surfaces", "out/s.vtp"}}});

  // The fibres stage.
  c.push_back({"fibres: mesh with an inverted cell", "pneuma-fibres", [](const fs::path& d) {
                 model(d, true);
                 fs::rename(d / "model.vtu", d / "mesh.vtu");
                 return std::vector<std::string>{"--mesh", "mesh.vtu"};
               },
               {"mesh.vtu", "inverted"}, {{"--model", "out/model.vtu"}, {"--landmarks", "out/landmarks.json"}}});
  c.push_back({"fibres: activation rules of the wrong type", "pneuma-fibres", [](const fs::path& d) {
                 model(d);
                 fs::rename(d / "model.vtu", d / "mesh.vtu");
                 test::write_text(d / "rules.yaml", "pneuma_activation: 1\ngroups: [1, 2]\n");
                 return std::vector<std::string>{"--mesh", "mesh.vtu", "--activation", "rules.yaml"};
               },
               {"rules.yaml:2"}, {{"--model", "out/model.vtu"}, {"--landmarks", "out/landmarks.json"}}});

  // The solve stage.
  auto solve = [&](std::string name, bool invert, std::string scen, std::vector<std::string> says) {
    c.push_back({std::move(name), "pneuma-solve", [invert, scen](const fs::path& d) {
                   model(d, invert);
                   test::write_text(d / "scenario.yaml", scen);
                   return std::vector<std::string>{"--model", "model.vtu", "--landmarks", "landmarks.json", "--scenario", "scenario.yaml"};
                 },
                 std::move(says), solve_out()});
  };
  solve("solve: NaN material parameter", false, scenario("{law: neo_hookean, mu: .nan, lambda: 10.05}"), {"scenario.yaml:4", "mu"});
  solve("solve: negative material parameter", false, scenario("{law: neo_hookean, mu: -5, lambda: 10.05}"), {"scenario.yaml:4", "mu"});
  solve("solve: a missing landmark set", false, scenario("{law: neo_hookean, mu: 5.18, lambda: 10.05}", "no_such_set"), {"no_such_set"});
  solve("solve: model with an inverted cell", true, scenario(), {"model.vtu", "inverted"});
  solve("solve: unknown scenario key", false, scenario() + "colour: blue\n", {"scenario.yaml:11", "colour"});
  c.push_back({"solve: model.vtu that is not VTK", "pneuma-solve", [](const fs::path& d) {
                 model(d);
                 test::write_text(d / "model.vtu", "<not vtk>");
                 test::write_text(d / "scenario.yaml", scenario());
                 return std::vector<std::string>{"--model", "model.vtu", "--landmarks", "landmarks.json", "--scenario", "scenario.yaml"};
               },
               {"model.vtu"}, solve_out()});
  c.push_back({"solve: landmarks.json that is not JSON", "pneuma-solve", [](const fs::path& d) {
                 model(d);
                 test::write_text(d / "landmarks.json", "[1, 2");
                 test::write_text(d / "scenario.yaml", scenario());
                 return std::vector<std::string>{"--model", "model.vtu", "--landmarks", "landmarks.json", "--scenario", "scenario.yaml"};
               },
               {"landmarks.json"}, solve_out()});
  c.push_back({"solve: landmarks.json naming a node the model does not have", "pneuma-solve", [](const fs::path& d) {
                 model(d);
                 auto lm = nlohmann::json::parse(test::read_text(d / "landmarks.json"));
                 lm["fixed_end"].push_back(100000);
                 test::write_text(d / "landmarks.json", lm.dump());
                 test::write_text(d / "scenario.yaml", scenario());
                 return std::vector<std::string>{"--model", "model.vtu", "--landmarks", "landmarks.json", "--scenario", "scenario.yaml"};
               },
               {"landmarks.json", "fixed_end[", "node 100000 is not in model.vtu"}, solve_out()});

  // The driver.
  auto pipeline = [&](std::string name, std::string yaml, std::vector<std::string> says) {
    c.push_back({std::move(name), "pneuma", [yaml](const fs::path& d) {
                   test::write_text(d / "pipeline.yaml", yaml);
                   return std::vector<std::string>{"run", "-f", "pipeline.yaml"};
                 },
                 std::move(says), {}});
  };
  const std::string head = "pneuma: 1\noutput_root: out\ncases:\n  a: {}\nsteps:\n";
  pipeline("pipeline with a cycle", head + "  x:\n    stage: selftest\n    inputs: {source: \"${y.result}\"}\n    outputs: {result: x.txt}\n  y:\n    stage: selftest\n    inputs: {source: \"${x.result}\"}\n    outputs: {result: y.txt}\n", {"pipeline.yaml", "cycle"});
  pipeline("pipeline with a duplicate output", head + "  x:\n    stage: selftest\n    outputs: {result: same.txt}\n  y:\n    stage: selftest\n    outputs: {result: same.txt}\n", {"same.txt"});
  pipeline("pipeline output escaping the output root", head + "  x:\n    stage: selftest\n    outputs: {result: ../../escaped.txt}\n", {"pipeline.yaml", "escaped.txt"});
  pipeline("pipeline.yaml that is not UTF-8", head + "  x:\n    stage: selftest\n    outputs: {result: x.txt}\n    params: {message: M\xFCller}\n",
           {"pipeline.yaml:9:24:", "not UTF-8"});
  pipeline("pipeline naming an unknown stage", head + "  x:\n    stage: rm_rf\n    outputs: {result: x.txt}\n", {"pipeline.yaml:7", "rm_rf"});

  // Measure, register, report.
  c.push_back({"measure: DIR-Lab file with a bad line", "pneuma-measure", [](const fs::path& d) {
                 test::write_text(d / "a.txt", "1 1 1\n2 2 2\n");
                 test::write_text(d / "b.txt", "1 1 1\n2 x 2\n");
                 return std::vector<std::string>{"--pairs", "a.txt", "--pairs", "b.txt", "--set", "dirlab_spacing_mm=[1,1,2.5]"};
               },
               {"b.txt:2"}, {{"--metrics", "out/metrics.json"}}});
  c.push_back({"measure: landmarks.json with a rib of the wrong shape", "pneuma-measure", [](const fs::path& d) {
                 model(d);
                 auto lm = nlohmann::json::parse(test::read_text(d / "landmarks.json"));
                 lm["ribs"] = nlohmann::json::array({{{"side", "left"}, {"index", 5}, {"nodes", "all"}}});
                 test::write_text(d / "landmarks.json", lm.dump());
                 fs::create_directories(d / "results");
                 return std::vector<std::string>{"--model", "model.vtu", "--landmarks", "landmarks.json", "--results", "results"};
               },
               {"landmarks.json", "ribs[0].nodes"}, {{"--metrics", "out/metrics.json"}}});
  c.push_back({"measure: results folder without results.pvd", "pneuma-measure", [](const fs::path& d) {
                 model(d);
                 fs::create_directories(d / "results");
                 return std::vector<std::string>{"--model", "model.vtu", "--landmarks", "landmarks.json", "--results", "results"};
               },
               {"results.pvd"}, {{"--metrics", "out/metrics.json"}}});
  c.push_back({"register: a single phase", "pneuma-register", [](const fs::path& d) {
                 raw_image(d / "4d" / "phase_00.nii.gz", grid(8), PixelKind::Int16, 1, 0);
                 return std::vector<std::string>{"--fourdct", "4d"};
               },
               {"4d", "two phase"}, {{"--fields", "out/fields"}}});
  c.push_back({"register: phases on different grids", "pneuma-register", [](const fs::path& d) {
                 raw_image(d / "4d" / "phase_00.nii.gz", grid(8), PixelKind::Int16, 1, 0);
                 raw_image(d / "4d" / "phase_01.nii.gz", grid(9), PixelKind::Int16, 1, 0);
                 return std::vector<std::string>{"--fourdct", "4d"};
               },
               {"phase_01.nii.gz", "different grids"}, {{"--fields", "out/fields"}}});
  c.push_back({"report: a file that is not a metrics.json", "pneuma-report", [](const fs::path& d) {
                 test::write_text(d / "m.json", "{\"frames\": []}");
                 return std::vector<std::string>{"--metrics", "m.json"};
               },
               {"m.json", "metrics"}, {{"--report", "out/report.html"}}});
  return c;
}

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class MalformedInput : public ::testing::TestWithParam<Case> {};

TEST_P(MalformedInput, IsRefusedClearlyAndWritesNothing) {
  const Case& c = GetParam();
  TempDir dir;
  std::vector<std::string> args = c.setup(dir.path());
  // A good output from an earlier run sits where the stage would write.
  for (const auto& [port, path] : c.outputs) {
    const fs::path p = dir / path;
    if (port == "--results" || port == "--fields") {
      fs::create_directories(p);
      test::write_text(p / "keep.txt", kGood);
    } else {
      test::write_text(p, kGood);
    }
    args.push_back(port);
    args.push_back(path);
  }
  if (c.program == "pneuma") {
    fs::create_directories(dir / "out" / "a");
    test::write_text(dir / "out" / "a" / "x.txt", kGood);
  }
  const test::ProcessResult r = test::run_bin(c.program, args, dir.path());
  EXPECT_EQ(r.signal, 0) << c.name << ": killed by signal " << r.signal << "\n" << r.output;
  EXPECT_NE(r.exit_code, 0) << c.name << ": accepted\n" << r.output;
  EXPECT_NE(r.exit_code, -1) << c.name;
  for (const auto& s : c.says) EXPECT_NE(r.output.find(s), std::string::npos) << c.name << ": the message does not name '" << s << "':\n" << r.output;
  for (const auto& [port, path] : c.outputs) {
    const fs::path p = dir / path;
    if (port == "--results" || port == "--fields") {
      EXPECT_EQ(test::read_text(p / "keep.txt"), kGood) << c.name;
      std::size_t files = 0;
      for ([[maybe_unused]] const auto& e : fs::directory_iterator(p)) ++files;
      EXPECT_EQ(files, 1u) << c.name << ": something was written into " << path;
    } else {
      EXPECT_EQ(test::read_text(p), kGood) << c.name << ": " << path << " was overwritten";
    }
    EXPECT_FALSE(fs::exists(p.string() + ".meta.json")) << c.name;
  }
  if (c.program == "pneuma") EXPECT_EQ(test::read_text(dir / "out" / "a" / "x.txt"), kGood) << c.name;
  // No half-written file anywhere.
  for (const auto& e : fs::recursive_directory_iterator(dir.path()))
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << c.name << ": left " << e.path().filename();
}

INSTANTIATE_TEST_SUITE_P(Corpus, MalformedInput, ::testing::ValuesIn(corpus()), [](const ::testing::TestParamInfo<Case>& info) {
  std::string n;
  for (char ch : info.param.name) n += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
  return n;
});

TEST(MalformedInputCorpus, HasAtLeastThirtyCasesAcrossTheStages) {
  const auto c = corpus();
  EXPECT_GE(c.size(), 30u);
  std::set<std::string> programs;
  for (const auto& x : c) programs.insert(x.program);
  EXPECT_GE(programs.size(), 7u);
}

}  // namespace
