#pragma once
// Whether a job must run, and why (ninja's rules, on content hashes): it never completed;
// its stage's version changed; its parameters changed; its list of inputs changed; an output
// is missing; an input's content changed; an output was changed outside the pipeline.
#include <string>

#include "driver/job_graph.h"
#include "driver/state.h"

namespace pneuma::driver {

struct Decision {
  bool stale = false;
  std::string reason;  // for --explain and status
};

// May refresh trusted fingerprints in `state` (content unchanged, stat changed).
Decision decide_staleness(const Job& job, CaseState& state, const std::filesystem::path& base_dir);

}  // namespace pneuma::driver
