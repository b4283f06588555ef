// Interrupted runs (issue 11): a reduced sample pipeline (labels -> mesh -> fibres -> measure on
// the phantom) is killed with SIGKILL at seeded random moments, rerun after each kill, and
// finally run to completion; every output must then have the same bytes as an uninterrupted
// run's, and no temporary file may be left.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <random>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/hash.h"
#include "test_support.h"

namespace fs = std::filesystem;
using namespace pneuma;

namespace {

const fs::path kSample = fs::path(PNEUMA_SOURCE_DIR) / "sample_data" / "phantom";

std::string pipeline_yaml() {
  return "pneuma: 1\noutput_root: out\ncases:\n  sample:\n    segmentation: " + (kSample / "segmentation.nii.gz").string() + "\n    ct: " +
         (kSample / "ct.nii.gz").string() +
         "\nsteps:\n"
         "  labels:\n    stage: labels\n    inputs: {segmentation: \"${case.segmentation}\", ct: \"${case.ct}\"}\n"
         "    outputs: {tissue: labels/tissue.nii.gz, labels: labels/labels.json, report: labels/report.json}\n    params: {spacing: 3}\n"
         "  mesh:\n    stage: mesh\n    inputs: {tissue: \"${labels.tissue}\", labels: \"${labels.labels}\"}\n"
         "    outputs: {mesh: mesh/mesh.vtu, surfaces: mesh/surfaces.vtp, report: mesh/report.json}\n    params: {size_scale: 2, enforce_gates: false}\n"
         "  fibres:\n    stage: fibres\n    inputs: {mesh: \"${mesh.mesh}\", tissue: \"${labels.tissue}\"}\n"
         "    outputs: {model: fibres/model.vtu, landmarks: fibres/landmarks.json}\n";
}

// Reports record how long their stage took and how much memory it used ("time_s",
// "peak_memory_mib"): the fields that may differ run to run.
void drop_run_measurements(nlohmann::json& j) {
  if (j.is_object()) {
    j.erase("time_s");
    j.erase("peak_memory_mib");
    for (auto& [k, v] : j.items()) drop_run_measurements(v);
  } else if (j.is_array()) {
    for (auto& v : j) drop_run_measurements(v);
  }
}

// SHA-256 of every file under out/sample (of JSON reports, without those fields), logs aside
// (they hold times and the kills).
std::map<std::string, std::string> output_hashes(const fs::path& dir) {
  std::map<std::string, std::string> h;
  const fs::path root = dir / "out" / "sample";
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (!e.is_regular_file()) continue;
    const std::string rel = fs::relative(e.path(), root).string();
    if (rel.rfind("logs/", 0) == 0 || rel.rfind(".pneuma/", 0) == 0) continue;
    if (e.path().extension() == ".json" && rel.find("report") != std::string::npos) {
      auto j = nlohmann::json::parse(test::read_text(e.path()));
      drop_run_measurements(j);
      h[rel] = sha256_hex(j.dump());
    } else {
      h[rel] = sha256_file(e.path());
    }
  }
  return h;
}

pid_t start_driver(const fs::path& dir) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (::chdir(dir.c_str()) != 0) ::_exit(126);
    const int null_fd = ::open("/dev/null", O_WRONLY);
    ::dup2(null_fd, 1);
    ::dup2(null_fd, 2);
    const std::string exe = (test::bin_dir() / "pneuma").string();
    ::execl(exe.c_str(), exe.c_str(), "run", "-j", "2", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  return pid;
}

TEST(Interruption, KilledRunsRerunToTheSameBytes) {
  test::TempDir reference, interrupted;
  test::write_text(reference / "pipeline.yaml", pipeline_yaml());
  test::write_text(interrupted / "pipeline.yaml", pipeline_yaml());
  const auto start = std::chrono::steady_clock::now();
  test::ProcessResult r = test::run_bin("pneuma", {"run", "-j", "2"}, reference.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const double whole_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const auto want = output_hashes(reference.path());
  ASSERT_GE(want.size(), 8u);

  // Kill at moments spread over the run (seeded, so a failure can be repeated).
  std::mt19937 random(20261213);
  std::uniform_real_distribution<double> when(0.05, 0.6);  // early enough that most land inside a run
  int kills = 0;
  for (int k = 0; k < 4; ++k) {
    const pid_t pid = start_driver(interrupted.path());
    const double after = when(random) * whole_s;
    std::this_thread::sleep_for(std::chrono::duration<double>(after));
    int status = 0;
    if (::waitpid(pid, &status, WNOHANG) == 0) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      ++kills;
      std::cout << "killed the driver after " << after << " s of a " << whole_s << " s run\n";
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(300));  // its stage dies with it
  }
  EXPECT_GE(kills, 2) << "the kills came too late to interrupt anything";
  r = test::run_bin("pneuma", {"run", "-j", "2"}, interrupted.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto got = output_hashes(interrupted.path());
  EXPECT_EQ(got.size(), want.size());
  for (const auto& [file, hash] : want) {
    ASSERT_TRUE(got.count(file)) << file << " missing after the interrupted runs";
    EXPECT_EQ(got.at(file), hash) << file << " differs from the uninterrupted run's";
  }
  for (const auto& [file, hash] : got) {
    EXPECT_TRUE(want.count(file)) << file << " is left over";
    EXPECT_EQ(fs::path(file).filename().string().find(".tmp-"), std::string::npos) << file;
  }
  // Nothing is stale now.
  r = test::run_bin("pneuma", {"run", "--dry-run"}, interrupted.path());
  EXPECT_NE(r.output.find("0 to run"), std::string::npos) << r.output;
}

}  // namespace
