// End-to-end tests of the driver `pneuma` with the diagnostic stage pneuma-selftest.
#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include <gtest/gtest.h>

#include "test_support.h"

namespace fs = std::filesystem;
using pneuma::test::ProcessResult;
using pneuma::test::read_text;
using pneuma::test::run_process;
using pneuma::test::TempDir;
using pneuma::test::write_text;

namespace {

class Driver : public ::testing::Test {
 protected:
  TempDir dir;
  ProcessResult pneuma(std::vector<std::string> args) {
    args.insert(args.begin(), (pneuma::test::bin_dir() / "pneuma").string());
    return run_process(args, dir.path());
  }
  void pipeline(const std::string& yaml) { write_text(dir / "pipeline.yaml", yaml); }
  std::string out(const std::string& rel) { return read_text(dir / "out" / rel); }
};

const char* kChain = R"(cases:
  c: {seed: seed.txt}
steps:
  up:
    stage: selftest
    inputs: {source: "${case.seed}"}
    outputs: {result: up.txt}
    params: {message: "up:"}
  down:
    stage: selftest
    inputs: {source: "${up.result}"}
    outputs: {result: down.txt}
    params: {message: "down:"}
)";

}  // namespace

TEST_F(Driver, RunsInOrderThenNoOpSecondRun) {
  write_text(dir / "seed.txt", "S");
  pipeline(kChain);
  ProcessResult r = pneuma({"run"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(out("c/down.txt"), "down:up:S");
  EXPECT_TRUE(fs::exists(dir / "out/c/down.txt.meta.json"));
  EXPECT_TRUE(fs::exists(dir / "out/c/logs/up.log"));
  r = pneuma({"run", "--explain"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("0 ran, 2 up to date"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("fresh c/up: up to date"), std::string::npos) << r.output;
}

TEST_F(Driver, EachStalenessReasonIsDetectedAndExplained) {
  write_text(dir / "seed.txt", "S");
  pipeline(kChain);
  ASSERT_EQ(pneuma({"run"}).exit_code, 0);

  // input content changed (same size, so only the hash can tell)
  write_text(dir / "seed.txt", "T");
  ProcessResult r = pneuma({"run", "--explain"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("run c/up: input seed.txt changed"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("run c/down: input out/c/up.txt changed"), std::string::npos) << r.output;
  EXPECT_EQ(out("c/down.txt"), "down:up:T");

  // parameter changed: only that job and what its new output feeds
  std::string yaml = kChain;
  yaml.replace(yaml.find("down:\"}"), 7, "DOWN:\"}");
  pipeline(yaml);
  r = pneuma({"run", "--explain"});
  EXPECT_NE(r.output.find("fresh c/up"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("run c/down: parameters changed: message: \"down:\" -> \"DOWN:\""), std::string::npos) << r.output;

  // output missing
  fs::remove(dir / "out/c/up.txt");
  r = pneuma({"run", "--explain"});
  EXPECT_NE(r.output.find("run c/up: output out/c/up.txt is missing"), std::string::npos) << r.output;
  // early cut-off: up was rebuilt with identical content, so down stays fresh
  EXPECT_NE(r.output.find("fresh c/down"), std::string::npos) << r.output;

  // output edited by hand
  write_text(dir / "out/c/down.txt", "tampered");
  r = pneuma({"run", "--explain"});
  EXPECT_NE(r.output.find("run c/down: output out/c/down.txt was changed outside the pipeline"), std::string::npos)
      << r.output;

  // stage version changed: the record says an older version produced the output
  const fs::path state = dir / "out/c/.pneuma/state.json";
  std::string s = read_text(state);
  for (auto pos = s.find("\"stage_version\": \"1\""); pos != std::string::npos; pos = s.find("\"stage_version\": \"1\""))
    s.replace(pos, 20, "\"stage_version\": \"0\"");
  write_text(state, s);
  r = pneuma({"status"});
  EXPECT_NE(r.output.find("stage 'selftest' version changed: 0 -> 1"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("upstream job"), std::string::npos) << r.output;

  // --force
  ASSERT_EQ(pneuma({"run"}).exit_code, 0);
  r = pneuma({"run", "--explain", "--force", "down"});
  EXPECT_NE(r.output.find("run c/down: forced"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("1 ran, 1 up to date"), std::string::npos) << r.output;
}

TEST_F(Driver, DryRunAndStatusRunNothing) {
  write_text(dir / "seed.txt", "S");
  pipeline(kChain);
  ProcessResult r = pneuma({"run", "-n"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("would run c/up: never completed"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("would run c/down: upstream job c/up will run first"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out/c/up.txt"));
  r = pneuma({"status"});
  EXPECT_NE(r.output.find("2 jobs: 0 fresh, 2 stale"), std::string::npos) << r.output;
  ASSERT_EQ(pneuma({"run"}).exit_code, 0);
  r = pneuma({"status"});
  EXPECT_NE(r.output.find("2 jobs: 2 fresh, 0 stale"), std::string::npos) << r.output;
  ASSERT_EQ(pneuma({"clean"}).exit_code, 0);
  EXPECT_FALSE(fs::exists(dir / "out/c"));
}

TEST_F(Driver, TwoIndependentJobsRunAtOnceWithJ2) {
  // Each job waits for the other's marker: they can only both finish if they run together.
  pipeline(R"(cases: {c: {}}
steps:
  a: {stage: selftest, outputs: {result: a.txt}, params: {rendezvous: [out/c/a.mark, out/c/b.mark]}}
  b: {stage: selftest, outputs: {result: b.txt}, params: {rendezvous: [out/c/b.mark, out/c/a.mark]}}
)");
  fs::create_directories(dir / "out/c");
  ProcessResult r = pneuma({"run", "-j", "2"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("2 ran"), std::string::npos) << r.output;
}

TEST_F(Driver, FailureStopsDependentsAndKeepGoingRunsIndependentJobs) {
  pipeline(R"(cases: {c: {}}
steps:
  bad: {stage: selftest, outputs: {result: bad.txt}, params: {fail: true}}
  after_bad: {stage: selftest, inputs: {source: "${bad.result}"}, outputs: {result: after.txt}}
  other: {stage: selftest, outputs: {result: other.txt}}
)");
  ProcessResult r = pneuma({"run"});
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("FAILED c/bad (exit code 1); log: out/c/logs/bad.log"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("failing as asked"), std::string::npos) << "the log tail is shown\n" << r.output;
  EXPECT_NE(r.output.find("skipped c/after_bad: it needs c/bad"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out/c/bad.txt")) << "a failed stage commits nothing";
  EXPECT_FALSE(fs::exists(dir / "out/c/other.txt")) << "without -k nothing starts after a failure";

  r = pneuma({"run", "-k"});
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_TRUE(fs::exists(dir / "out/c/other.txt")) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out/c/after.txt"));
}

TEST_F(Driver, CrashedStageLeavesNoOutputAndRerunsNextTime) {
  pipeline("cases: {c: {}}\nsteps:\n  s: {stage: selftest, outputs: {result: s.txt}, params: {crash: true}}\n");
  ProcessResult r = pneuma({"run"});
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("killed by signal 9"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out/c/s.txt"));
  pipeline("cases: {c: {}}\nsteps:\n  s: {stage: selftest, outputs: {result: s.txt}}\n");
  r = pneuma({"run"});
  EXPECT_EQ(r.exit_code, 0) << r.output;
  for (const auto& e : fs::directory_iterator(dir / "out/c"))
    EXPECT_NE(e.path().filename().string().rfind(".tmp-", 0), 0u) << "stale temporary " << e.path();
}

TEST_F(Driver, KilledDriverResumesOnlyTheInterruptedJob) {
  pipeline(R"(cases: {c: {}}
steps:
  quick: {stage: selftest, outputs: {result: quick.txt}}
  slow: {stage: selftest, inputs: {source: "${quick.result}"}, outputs: {result: slow.txt}, params: {sleep_ms: 3000}}
)");
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::chdir(dir.path().c_str());
    const int null_fd = ::open("/dev/null", O_WRONLY);
    ::dup2(null_fd, 1);
    ::dup2(null_fd, 2);
    const std::string exe = (pneuma::test::bin_dir() / "pneuma").string();
    ::execl(exe.c_str(), exe.c_str(), "run", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Wait until the slow job is running, then kill the driver.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (!fs::exists(dir / "out/c/logs/slow.log") && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_TRUE(fs::exists(dir / "out/c/logs/slow.log"));
  ::kill(pid, SIGKILL);
  ::waitpid(pid, nullptr, 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // the stage dies with its driver
  EXPECT_FALSE(fs::exists(dir / "out/c/slow.txt"));

  ProcessResult r = pneuma({"run", "--explain"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("fresh c/quick"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("run c/slow: never completed"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(dir / "out/c/slow.txt"));
}

TEST_F(Driver, SecondDriverOnTheSameOutputRootIsRefused) {
  pipeline("cases: {c: {}}\nsteps:\n  s: {stage: selftest, outputs: {result: s.txt}}\n");
  fs::create_directories(dir / "out");
  const int fd = ::open((dir / "out/.pneuma.lock").c_str(), O_RDWR | O_CREAT, 0644);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
  ProcessResult r = pneuma({"run"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("another pneuma driver"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out/c/s.txt"));
  ::close(fd);
  EXPECT_EQ(pneuma({"run"}).exit_code, 0);
}

TEST_F(Driver, ConfigurationErrorsExit2AndRunNothing) {
  pipeline("cases: {c: {}}\nsteps:\n  s: {stage: selftest, outputs: {result: ../../escape.txt}}\n");
  ProcessResult r = pneuma({"run"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("pipeline.yaml:3:42:"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out"));

  pipeline("cases: {c: {}}\nsteps:\n  s: {stage: bash, outputs: {result: x}}\n");
  r = pneuma({"run"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("unknown stage 'bash'"), std::string::npos) << r.output;

  pipeline("cases: {c: {}}\nsteps:\n  s: {stage: selftest, outputs: {result: x}\n");
  r = pneuma({"run"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("pipeline.yaml:"), std::string::npos) << r.output;

  EXPECT_EQ(pneuma({"run", "-f", "missing.yaml"}).exit_code, 2);
  EXPECT_EQ(pneuma({"run", "--bogus"}).exit_code, 2);
  pipeline("cases: {c: {}}\nsteps:\n  s: {stage: selftest, outputs: {result: x}}\n");
  EXPECT_EQ(pneuma({"run", "nothing"}).exit_code, 2);
}
