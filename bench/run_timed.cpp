// Runs a command several times; reports the median wall time and the peak resident memory
// (of the child, from wait4), as a line and optionally as JSON.
//   usage: bench_run_timed --name NAME [--repeats R] [--goal SECONDS] [--json FILE] -- COMMAND ARGS...
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include <fmt/format.h>

int main(int argc, char** argv) {
  std::string name = "command", json;
  int repeats = 3;
  double goal = 0;
  int i = 1;
  for (; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--") {
      ++i;
      break;
    }
    if (i + 1 >= argc) break;
    if (a == "--name") name = argv[++i];
    else if (a == "--repeats") repeats = std::atoi(argv[++i]);
    else if (a == "--goal") goal = std::atof(argv[++i]);
    else if (a == "--json") json = argv[++i];
  }
  if (i >= argc) {
    std::fprintf(stderr, "usage: bench_run_timed --name NAME [--repeats R] [--goal S] [--json FILE] -- COMMAND ARGS...\n");
    return 2;
  }
  std::vector<double> times;
  long peak_kb = 0;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    const pid_t pid = ::fork();
    if (pid == 0) {
      std::FILE* null = std::fopen("/dev/null", "w");
      ::dup2(fileno(null), 2);
      ::execv(argv[i], argv + i);
      ::_exit(127);
    }
    int status = 0;
    struct rusage ru {};
    ::wait4(pid, &status, 0, &ru);
    times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    peak_kb = std::max(peak_kb, ru.ru_maxrss);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
      std::fprintf(stderr, "bench %s: the command failed\n", name.c_str());
      return 1;
    }
  }
  std::sort(times.begin(), times.end());
  const double median = times[times.size() / 2];
  std::printf("%s: median %.2f s (min %.2f, max %.2f, %d runs), peak memory %.0f MiB%s\n", name.c_str(), median, times.front(),
              times.back(), repeats, peak_kb / 1024.0,
              goal > 0 ? fmt::format("; goal {:.0f} s, ratio {:.2f}", goal, median / goal).c_str() : "");
  if (!json.empty())
    std::ofstream(json) << fmt::format(
        "{{\"benchmark\": \"{}\", \"repeats\": {}, \"median_s\": {:.3f}, \"min_s\": {:.3f}, \"max_s\": {:.3f}, \"peak_mib\": {:.1f}, "
        "\"goal_s\": {}, \"ratio_to_goal\": {:.3f}}}\n",
        name, repeats, median, times.front(), times.back(), peak_kb / 1024.0, goal, goal > 0 ? median / goal : 0.0);
  return 0;
}
