#pragma once
// The command line of the benchmarks that load a solve-stage model: --model, --landmarks,
// --scenario (required), --json, and the options a benchmark adds (each taking a value).
#include <iostream>
#include <map>
#include <optional>
#include <set>
#include <string>

namespace pneuma::bench {

struct SolveCaseArgs {
  std::string model, landmarks, scenario, json_out;
  std::map<std::string, std::string> extra;  // the benchmark's own options, by name ("--repeats")
};

// nullopt (after saying why on stderr, with `usage`) when an option is unknown or a required one missing
inline std::optional<SolveCaseArgs> parse_solve_case_args(int argc, char** argv, const std::set<std::string>& own_options, const std::string& usage) {
  SolveCaseArgs a;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--model") a.model = v;
    else if (k == "--landmarks") a.landmarks = v;
    else if (k == "--scenario") a.scenario = v;
    else if (k == "--json") a.json_out = v;
    else if (own_options.count(k)) a.extra[k] = v;
    else {
      std::cerr << "unknown option " << k << "\nusage: " << usage << "\n";
      return std::nullopt;
    }
  }
  if (a.model.empty() || a.landmarks.empty() || a.scenario.empty()) {
    std::cerr << "usage: " << usage << "\n";
    return std::nullopt;
  }
  return a;
}

}  // namespace pneuma::bench
