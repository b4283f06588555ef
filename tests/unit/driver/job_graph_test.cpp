#include "driver/job_graph.h"

#include <gtest/gtest.h>

#include "test_support.h"

using namespace pneuma;
using namespace pneuma::driver;

namespace {

struct Fixture {
  test::TempDir dir;
  Fixture() { test::write_text(dir / "a.txt", "A"); }
  Pipeline parse(const std::string& yaml) const { return parse_pipeline(yaml, "pipeline.yaml", dir.path()); }
  std::string graph_error(const std::string& yaml) const {
    try {
      build_job_graph(parse(yaml));
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "(no error)";
  }
};

const char* kChain = R"(cases:
  p1: {seg: a.txt}
  p2: {seg: a.txt}
steps:
  first:
    stage: selftest
    inputs: {source: "${case.seg}"}
    outputs: {result: first.txt}
  second:
    stage: selftest
    matrix: {mode: [x, y]}
    inputs: {source: "${first.result}"}
    outputs: {result: "second/${matrix.mode}.txt"}
    params: {message: "${matrix.mode}"}
  gather:
    stage: selftest
    inputs: {source: "${second.result}"}
    outputs: {result: gather.txt}
targets:
  seconds: [second]
)";

}  // namespace

TEST(JobGraph, ExpandsCasesAndMatrixInTopologicalOrder) {
  Fixture f;
  const Pipeline p = f.parse(kChain);
  const JobGraph g = build_job_graph(p);
  ASSERT_EQ(g.jobs.size(), 8u);  // 2 cases x (1 + 2 + 1)
  std::map<std::string, std::size_t> pos;
  for (std::size_t i = 0; i < g.jobs.size(); ++i) pos[g.jobs[i].id] = i;
  ASSERT_TRUE(pos.count("p1/second[x]"));
  EXPECT_LT(pos["p1/first"], pos["p1/second[y]"]);
  EXPECT_LT(pos["p1/second[y]"], pos["p1/gather"]);
  const Job& gather = g.jobs[pos["p1/gather"]];
  EXPECT_EQ(gather.inputs.size(), 2u) << "a matrix step's output gathers every variant";
  EXPECT_EQ(gather.deps.size(), 2u);
  const Job& sx = g.jobs[pos["p2/second[x]"]];
  EXPECT_EQ(sx.params["message"], "x");
  EXPECT_EQ(sx.outputs[0].path, f.dir.path() / "out/p2/second/x.txt");
  EXPECT_EQ(sx.inputs[0].path, f.dir.path() / "out/p2/first.txt");
}

TEST(JobGraph, SelectionClosesOverDependenciesAndFiltersCases) {
  Fixture f;
  const Pipeline p = f.parse(kChain);
  const JobGraph g = build_job_graph(p);
  auto ids = [&](const std::vector<std::size_t>& sel) {
    std::vector<std::string> out;
    for (std::size_t i : sel) out.push_back(g.jobs[i].id);
    std::sort(out.begin(), out.end());
    return out;
  };
  EXPECT_EQ(ids(select_jobs(p, g, {"seconds"}, "p1")),
            (std::vector<std::string>{"p1/first", "p1/second[x]", "p1/second[y]"}));
  EXPECT_EQ(ids(select_jobs(p, g, {"second[y]"}, "p2")), (std::vector<std::string>{"p2/first", "p2/second[y]"}));
  EXPECT_EQ(select_jobs(p, g, {}, "").size(), 8u);
  EXPECT_THROW(select_jobs(p, g, {"nothing"}, ""), UsageError);
  EXPECT_THROW(select_jobs(p, g, {}, "p3"), UsageError);
}

TEST(JobGraph, CycleIsReportedWithItsJobs) {
  Fixture f;
  const std::string msg = f.graph_error(R"(cases: {c: {}}
steps:
  a: {stage: selftest, inputs: {source: "${b.result}"}, outputs: {result: a.txt}}
  b: {stage: selftest, inputs: {source: "${a.result}"}, outputs: {result: b.txt}}
)");
  EXPECT_NE(msg.find("the steps form a cycle"), std::string::npos) << msg;
  EXPECT_NE(msg.find("c/a"), std::string::npos) << msg;
  EXPECT_NE(msg.find("c/b"), std::string::npos) << msg;
}

TEST(JobGraph, DuplicateOutputMissingInputAndEscapeAreRefused) {
  Fixture f;
  std::string msg = f.graph_error(R"(cases: {c: {}}
steps:
  a: {stage: selftest, outputs: {result: same.txt}}
  b: {stage: selftest, outputs: {result: same.txt}}
)");
  EXPECT_NE(msg.find("pipeline.yaml:4:42: step 'b' output 'result': out/c/same.txt is also written by c/a"), std::string::npos) << msg;

  msg = f.graph_error("cases: {c: {seg: missing.nii.gz}}\nsteps:\n  a: {stage: selftest, inputs: {source: \"${case.seg}\"}, outputs: {result: a.txt}}\n");
  EXPECT_NE(msg.find("missing.nii.gz does not exist and no step writes it"), std::string::npos) << msg;

  msg = f.graph_error("cases: {c: {}}\nsteps:\n  a: {stage: selftest, outputs: {result: ../../etc/x}}\n");
  EXPECT_NE(msg.find("resolves outside the output folder"), std::string::npos) << msg;
  msg = f.graph_error("cases: {c: {}}\nsteps:\n  a: {stage: selftest, outputs: {result: /tmp/x}}\n");
  EXPECT_NE(msg.find("must be a relative path"), std::string::npos) << msg;

  msg = f.graph_error("cases: {c: {}}\nsteps:\n  a: {stage: selftest, inputs: {source: \"${nope.result}\"}, outputs: {result: a.txt}}\n");
  EXPECT_NE(msg.find("names no step"), std::string::npos) << msg;

  msg = f.graph_error("cases: {c: {}}\nsteps:\n  a: {stage: selftest, outputs: {result: a.txt}, params: {sleep_ms: -5}}\n");
  EXPECT_EQ(msg, "pipeline.yaml:3:69: parameter 'sleep_ms': -5 is below the minimum 0");
}

TEST(JobGraph, SymlinkOutOfTheOutputRootIsRefused) {
  Fixture f;
  std::filesystem::create_directories(f.dir / "out/c");
  std::filesystem::create_directories(f.dir / "elsewhere");
  std::filesystem::create_directory_symlink(f.dir / "elsewhere", f.dir / "out/c/link");
  const std::string msg = f.graph_error("cases: {c: {}}\nsteps:\n  a: {stage: selftest, outputs: {result: link/x.txt}}\n");
  EXPECT_NE(msg.find("resolves outside the output folder"), std::string::npos) << msg;
}
