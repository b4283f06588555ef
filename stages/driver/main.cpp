// pneuma: the make-like driver. Reads pipeline.yaml, expands it into jobs, and runs the stale
// ones in dependency order (see README "The driver").
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "catalog.h"
#include "core/error.h"
#include "core/log.h"
#include "core/paths.h"
#include "core/version.h"
#include "driver/executor.h"
#include "driver/job_graph.h"
#include "driver/lock.h"
#include "driver/pipeline.h"

namespace fs = std::filesystem;
using namespace pneuma;
using namespace pneuma::driver;

namespace {

struct Common {
  std::string file = "pipeline.yaml";
  std::string only_case;
  std::vector<std::string> targets;
};

fs::path stage_dir() {
  if (const char* dir = std::getenv("PNEUMA_STAGE_DIR"); dir && *dir) return dir;
  return executable_dir();
}

int cmd_run(const Common& c, RunOptions opt) {
  const Pipeline p = load_pipeline(c.file);
  const JobGraph g = build_job_graph(p);
  const auto selected = select_jobs(p, g, c.targets, c.only_case);
  for (const auto& f : opt.force) {
    const bool known = find_stage(f) || p.find_step(f) ||
                       std::any_of(g.jobs.begin(), g.jobs.end(), [&](const Job& j) { return j.key == f || j.id == f; });
    if (!known) throw UsageError(fmt::format("--force {}: no such stage, step or job", f));
  }
  opt.stage_dir = stage_dir();
  if (!opt.dry_run) check_stage_executables(g, selected, opt.stage_dir);
  if (opt.dry_run) return run_jobs(g, selected, opt).exit_code() == 0 ? kExitOk : kExitFailure;
  OutputRootLock lock(p.output_root);
  return run_jobs(g, selected, opt).exit_code();
}

int cmd_status(const Common& c) {
  const Pipeline p = load_pipeline(c.file);
  const JobGraph g = build_job_graph(p);
  const auto selected = select_jobs(p, g, c.targets, c.only_case);
  std::size_t width = 0;
  for (std::size_t i : selected) width = std::max(width, g.jobs[i].id.size());
  int stale = 0;
  for (const auto& s : job_statuses(g, selected, {})) {
    stale += s.stale;
    std::cout << fmt::format("{:<{}}  {:<5}  {}\n", g.jobs[s.job].id, width, s.stale ? "stale" : "fresh", s.reason);
  }
  std::cout << fmt::format("{} jobs: {} fresh, {} stale\n", selected.size(), selected.size() - stale, stale);
  return kExitOk;
}

int cmd_clean(const Common& c) {
  const Pipeline p = load_pipeline(c.file);
  if (!c.only_case.empty() && !p.find_case(c.only_case))
    throw UsageError(fmt::format("--case {}: no such case in {}", c.only_case, c.file));
  OutputRootLock lock(p.output_root);
  for (const auto& cs : p.cases) {
    if (!c.only_case.empty() && cs.name != c.only_case) continue;
    const fs::path dir = p.output_root / cs.name;
    if (!path_is_within(p.output_root, dir)) continue;
    std::error_code ec;
    const auto removed = fs::remove_all(dir, ec);
    if (ec) throw Error(fmt::format("{}: cannot remove: {}", dir.string(), ec.message()));
    log::info("removed {} ({} files)", display_path(dir, p.base_dir).string(), removed);
  }
  return kExitOk;
}

int cmd_stages() {
  for (const StageSpec* s : stage_catalog())
    std::cout << fmt::format("{:<14} version {:<4} {}\n", s->executable(), s->version, s->summary);
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  log::set_program("pneuma");
  CLI::App app{fmt::format("pneuma {}: runs the Pneuma pipeline described in pipeline.yaml", kPneumaVersion), "pneuma"};
  app.set_version_flag("--version", std::string(kPneumaVersion));
  app.require_subcommand(1);
  app.footer("Exit codes: 0 all done, 1 a job failed, 2 bad usage or configuration (or the output root is locked).");

  Common common;
  RunOptions opt;
  std::vector<std::string> force;
  auto add_common = [&](CLI::App* sub, bool with_targets) {
    sub->add_option("-f,--file", common.file, "pipeline file")->capture_default_str();
    sub->add_option("--case", common.only_case, "only this case");
    if (with_targets) sub->add_option("targets", common.targets, "targets, steps or jobs (default: the pipeline's default)");
  };
  CLI::App* run = app.add_subcommand("run", "run the stale jobs the targets need");
  add_common(run, true);
  run->add_option("-j,--jobs", opt.parallel_jobs, "jobs to run at once")->check(CLI::Range(1, 64))->capture_default_str();
  run->add_flag("-n,--dry-run", opt.dry_run, "print what would run, run nothing");
  run->add_flag("--explain", opt.explain, "print why each job runs or is up to date");
  run->add_flag("-k,--keep-going", opt.keep_going, "after a failure, go on with jobs that do not depend on it");
  // One name an occurrence, so `--force a b` does not swallow the target b.
  run->add_option("--force", force, "run the jobs of this stage or step even if fresh (repeatable: --force a --force b)")->expected(1)->allow_extra_args(false)->take_all();
  CLI::App* status = app.add_subcommand("status", "list each job as fresh or stale, with the reason");
  add_common(status, true);
  CLI::App* clean = app.add_subcommand("clean", "remove the output folders of the pipeline's cases");
  add_common(clean, false);
  app.add_subcommand("stages", "list Pneuma's stages and their versions");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitUsage;
  }
  try {
    if (run->parsed()) {
      opt.force.insert(force.begin(), force.end());
      return cmd_run(common, opt);
    }
    if (status->parsed()) return cmd_status(common);
    if (clean->parsed()) return cmd_clean(common);
    return cmd_stages();
  } catch (const Error& e) {
    log::error("{}", e.what());
    return e.exit_code();
  } catch (const std::exception& e) {
    log::error("internal error: {}", e.what());
    return kExitFailure;
  }
}
