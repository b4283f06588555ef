// Benchmark: a no-op `pneuma run` over a generated pipeline of many jobs with every output
// fresh. Reports the median wall time of repeated runs and its ratio to the goal (0.2 s).
//   usage: bench_driver_noop [--jobs N] [--repeats R] [--json FILE]
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <fmt/format.h>

namespace fs = std::filesystem;

namespace {

int run_quiet(const std::vector<std::string>& args, const fs::path& cwd) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (::chdir(cwd.c_str()) != 0) ::_exit(126);
    std::FILE* null = std::fopen("/dev/null", "w");
    ::dup2(fileno(null), 1);
    ::dup2(fileno(null), 2);
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

int main(int argc, char** argv) {
  int jobs = 120, repeats = 21;
  std::string json_file;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--jobs") jobs = std::atoi(argv[i + 1]);
    else if (a == "--repeats") repeats = std::atoi(argv[i + 1]);
    else if (a == "--json") json_file = argv[i + 1];
  }
  const fs::path bin = fs::read_symlink("/proc/self/exe").parent_path();
  const fs::path work = fs::temp_directory_path() / fmt::format("pneuma-bench-noop-{}", ::getpid());
  fs::create_directories(work);
  {
    // 4 cases; per case a chain of steps, each reading a seed and its predecessor's output.
    const int cases = 4;
    const int steps = (jobs + cases - 1) / cases;
    std::ofstream seed(work / "seed.txt");
    seed << std::string(100000, 's');
    std::ofstream y(work / "pipeline.yaml");
    y << "cases:\n";
    for (int c = 0; c < cases; ++c) y << fmt::format("  case{}: {{seed: seed.txt}}\n", c);
    y << "steps:\n";
    for (int s = 0; s < steps; ++s) {
      y << fmt::format("  step{}:\n    stage: selftest\n    outputs: {{result: s{}.txt}}\n", s, s);
      y << fmt::format("    params: {{message: \"step {} \"}}\n", s);
      if (s == 0) y << "    inputs: {source: \"${case.seed}\"}\n";
      else y << fmt::format("    inputs: {{source: [\"${{case.seed}}\", \"${{step{}.result}}\"]}}\n", s - 1);
    }
    jobs = cases * steps;
  }
  const std::string pneuma = (bin / "pneuma").string();
  if (run_quiet({pneuma, "run", "-j", "2"}, work) != 0) {
    std::fprintf(stderr, "bench: the initial run failed (see %s)\n", work.c_str());
    return 1;
  }
  // Let every file age past the driver's 2 s "racy fingerprint" window, as in real use,
  // then one run to refresh the fingerprints.
  ::sleep(3);
  run_quiet({pneuma, "run"}, work);

  std::vector<double> times;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    const int code = run_quiet({pneuma, "run", "-j", "2"}, work);
    times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    if (code != 0) {
      std::fprintf(stderr, "bench: a no-op run failed\n");
      return 1;
    }
  }
  std::sort(times.begin(), times.end());
  const double median = times[times.size() / 2];
  const double goal = 0.2;
  const std::string report = fmt::format(
      "{{\"benchmark\": \"driver_noop\", \"jobs\": {}, \"repeats\": {}, \"median_s\": {:.4f}, \"min_s\": {:.4f}, "
      "\"max_s\": {:.4f}, \"goal_s\": {}, \"ratio_to_goal\": {:.3f}}}",
      jobs, repeats, median, times.front(), times.back(), goal, median / goal);
  std::printf("driver no-op run, %d jobs fresh: median %.1f ms (min %.1f, max %.1f) over %d runs; goal %.0f ms; ratio %.2f\n",
              jobs, 1000 * median, 1000 * times.front(), 1000 * times.back(), repeats, 1000 * goal, median / goal);
  if (!json_file.empty()) std::ofstream(json_file) << report << "\n";
  fs::remove_all(work);
  return 0;
}
