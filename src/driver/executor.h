#pragma once
// Runs the stale jobs of a selection in dependency order, up to N at a time; each job's
// stdout and stderr go to its log file in the case folder. A failed job stops its dependents;
// without keep_going no new job starts after a failure.
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "driver/job_graph.h"

namespace pneuma::driver {

struct RunOptions {
  int parallel_jobs = 1;
  bool dry_run = false;
  bool explain = false;
  bool keep_going = false;
  std::set<std::string> force;  // stage or step names whose jobs run regardless
  std::filesystem::path stage_dir;  // where the pneuma-<stage> executables are
};

struct RunSummary {
  int ran = 0, fresh = 0, failed = 0, skipped = 0;
  int exit_code() const { return failed > 0 || skipped > 0 ? 1 : 0; }
};

RunSummary run_jobs(const JobGraph& graph, const std::vector<std::size_t>& selected, const RunOptions& options);

// One line per job: fresh, or stale with the reason (status and --dry-run share this).
struct JobStatus {
  std::size_t job;
  bool stale;
  std::string reason;
};
std::vector<JobStatus> job_statuses(const JobGraph& graph, const std::vector<std::size_t>& selected,
                                    const std::set<std::string>& force);

// Checks that every stage executable the selection needs exists (UsageError otherwise).
void check_stage_executables(const JobGraph& graph, const std::vector<std::size_t>& selected,
                             const std::filesystem::path& stage_dir);

}  // namespace pneuma::driver
