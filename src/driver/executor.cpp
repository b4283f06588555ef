#include "driver/executor.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <deque>
#include <fstream>
#include <map>
#include <memory>
#include <thread>

#include <fmt/format.h>

#include "core/atomic_output.h"
#include "core/error.h"
#include "core/log.h"
#include "core/paths.h"
#include "core/progress.h"
#include "driver/staleness.h"
#include "io/params.h"

namespace pneuma::driver {
namespace fs = std::filesystem;

namespace {

volatile std::sig_atomic_t g_interrupted = 0;
extern "C" void on_interrupt(int) { g_interrupted = 1; }

using Clock = std::chrono::steady_clock;

bool is_forced(const Job& job, const std::set<std::string>& force) {
  return force.count(job.stage->name) || force.count(job.step_name) || force.count(job.key) || force.count(job.id);
}

// Per-case state, loaded once.
class StateCache {
 public:
  CaseState& get(const Job& job) {
    auto it = states_.find(job.case_name);
    if (it == states_.end()) it = states_.emplace(job.case_name, CaseState::load(job.case_dir)).first;
    return it->second;
  }
  void save_dirty() {
    for (auto& [name, s] : states_)
      if (s.dirty()) s.save();
  }

 private:
  std::map<std::string, CaseState> states_;
};

// What the user sees: a redrawn status line on a terminal, plain lines otherwise.
class Reporter {
 public:
  explicit Reporter(std::size_t total) : total_(total), tty_(stderr_is_terminal()) {}
  void line(const std::string& text) {
    clear_status();
    std::fprintf(stderr, "%s\n", text.c_str());
    if (!finished_all_) draw_status();
  }
  void set_running(std::vector<std::string> running, std::size_t finished) {
    running_ = std::move(running);
    finished_ = finished;
    draw_status();
  }
  void tick() {
    if (tty_ && Clock::now() - last_ > std::chrono::milliseconds(250)) draw_status();
  }
  void done() {
    clear_status();
    finished_all_ = true;
  }
  double elapsed() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

 private:
  void clear_status() {
    if (tty_ && shown_) std::fputs("\r\033[K", stderr);
    shown_ = false;
  }
  void draw_status() {
    if (!tty_) return;
    std::string names;
    for (const auto& r : running_) names += (names.empty() ? "" : ", ") + r;
    const std::string text = fmt::format("[{}/{}] {} {}{}", finished_, total_, format_duration(elapsed()),
                                         running_.empty() ? "" : "running: ", names);
    std::fprintf(stderr, "\r\033[K%s", text.substr(0, 160).c_str());
    std::fflush(stderr);
    shown_ = true;
    last_ = Clock::now();
  }
  std::size_t total_;
  bool tty_;
  bool shown_ = false;
  bool finished_all_ = false;
  std::size_t finished_ = 0;
  std::vector<std::string> running_;
  Clock::time_point start_ = Clock::now();
  Clock::time_point last_ = start_;
};

std::string log_tail(const fs::path& log_file, std::size_t lines) {
  std::ifstream in(log_file);
  std::deque<std::string> tail;
  std::string l;
  while (std::getline(in, l)) {
    tail.push_back(l);
    if (tail.size() > lines) tail.pop_front();
  }
  std::string out;
  for (const auto& t : tail) out += "    | " + t + "\n";
  return out;
}

std::vector<std::string> stage_argv(const Job& job, const fs::path& exe, const fs::path& base) {
  std::vector<std::string> argv{exe.string()};
  for (const auto& in : job.inputs) {
    argv.push_back("--" + in.port);
    argv.push_back(display_path(in.path, base).string());
  }
  for (const auto& out : job.outputs) {
    argv.push_back("--" + out.port);
    argv.push_back(display_path(out.path, base).string());
  }
  argv.push_back("--params");
  argv.push_back(display_path(job.params_file, base).string());
  return argv;
}

pid_t spawn_job(const Job& job, const fs::path& stage_dir, const fs::path& base) {
  fs::create_directories(job.log_file.parent_path());
  for (const auto& o : job.outputs) fs::create_directories(o.path.parent_path());
  remove_stale_temporaries(job.params_file);  // a driver killed while writing it
  write_file_atomic(job.params_file, job.params.dump(2) + "\n");

  const std::vector<std::string> args = stage_argv(job, stage_dir / job.stage->executable(), base);
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);

  const int log_fd = ::open(job.log_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (log_fd < 0) throw Error(job.log_file.string() + ": cannot open the job's log file");
  {
    std::string header = "$";
    for (const auto& a : args) header += " " + a;
    header += "\n";
    [[maybe_unused]] const ssize_t w = ::write(log_fd, header.data(), header.size());
  }
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(log_fd);
    throw Error("cannot start a process (fork failed)");
  }
  if (pid == 0) {
    // Child: die with the driver (so a killed driver leaves no stage writing on), log to file.
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(127);
    ::signal(SIGINT, SIG_DFL);
    ::signal(SIGTERM, SIG_DFL);
    const int null_fd = ::open("/dev/null", O_RDONLY);
    if (null_fd >= 0) ::dup2(null_fd, STDIN_FILENO);
    ::dup2(log_fd, STDOUT_FILENO);
    ::dup2(log_fd, STDERR_FILENO);
    if (::chdir(base.c_str()) != 0) ::_exit(127);
    ::execv(argv[0], argv.data());
    const std::string msg = std::string("pneuma: cannot execute ") + argv[0] + "\n";
    [[maybe_unused]] const ssize_t w = ::write(STDERR_FILENO, msg.data(), msg.size());
    ::_exit(127);
  }
  ::close(log_fd);
  return pid;
}

JobRecord record_for(const Job& job, const fs::path& base) {
  JobRecord r;
  r.stage = job.stage->name;
  r.stage_version = job.stage->version;
  r.params_hash = job.params_hash;
  r.params = job.params;
  for (const auto& in : job.inputs) r.inputs.push_back(make_file_record(in.port, in.path, base));
  for (const auto& out : job.outputs) r.outputs.push_back(make_file_record(out.port, out.path, base));
  return r;
}

enum class Status { Waiting, Running, Fresh, Done, Failed, Blocked };

}  // namespace

void check_stage_executables(const JobGraph& g, const std::vector<std::size_t>& selected, const fs::path& stage_dir) {
  std::set<std::string> checked;
  for (std::size_t i : selected) {
    const std::string exe = g.jobs[i].stage->executable();
    if (!checked.insert(exe).second) continue;
    const fs::path path = stage_dir / exe;
    if (::access(path.c_str(), X_OK) != 0)
      throw UsageError(fmt::format("stage executable {} not found in {} (build it, or set PNEUMA_STAGE_DIR)", exe,
                                   stage_dir.string()));
  }
}

std::vector<JobStatus> job_statuses(const JobGraph& g, const std::vector<std::size_t>& selected,
                                    const std::set<std::string>& force) {
  StateCache states;
  std::map<std::size_t, bool> stale;
  std::vector<JobStatus> out;
  for (std::size_t i : selected) {
    const Job& job = g.jobs[i];
    JobStatus s{i, false, {}};
    if (is_forced(job, force)) {
      s = {i, true, "forced (--force)"};
    } else {
      for (std::size_t d : job.deps)
        if (stale[d]) {
          s = {i, true, fmt::format("upstream job {} will run first", g.jobs[d].id)};
          break;
        }
      if (!s.stale) {
        const Decision dcs = decide_staleness(job, states.get(job), g.base_dir);
        s = {i, dcs.stale, dcs.reason};
      }
    }
    stale[i] = s.stale;
    out.push_back(std::move(s));
  }
  return out;
}

RunSummary run_jobs(const JobGraph& g, const std::vector<std::size_t>& selected, const RunOptions& opt) {
  RunSummary summary;
  Reporter report(selected.size());
  if (opt.dry_run) {
    for (const auto& s : job_statuses(g, selected, opt.force)) {
      if (s.stale) {
        ++summary.ran;
        report.line(fmt::format("would run {}: {}", g.jobs[s.job].id, s.reason));
      } else {
        ++summary.fresh;
        if (opt.explain) report.line(fmt::format("fresh {}: {}", g.jobs[s.job].id, s.reason));
      }
    }
    report.line(fmt::format("pneuma: dry run: {} to run, {} up to date", summary.ran, summary.fresh));
    return summary;
  }

  struct sigaction sa {};
  sa.sa_handler = on_interrupt;
  sigemptyset(&sa.sa_mask);
  struct sigaction old_int {}, old_term {};
  sigaction(SIGINT, &sa, &old_int);
  sigaction(SIGTERM, &sa, &old_term);

  StateCache states;
  std::map<std::size_t, Status> status;
  for (std::size_t i : selected) status[i] = Status::Waiting;
  std::map<pid_t, std::pair<std::size_t, Clock::time_point>> running;
  bool stopping = false;
  std::size_t finished = 0;

  auto running_names = [&] {
    std::vector<std::string> names;
    for (const auto& [pid, r] : running) names.push_back(g.jobs[r.first].id);
    return names;
  };

  for (;;) {
    if (g_interrupted && !stopping) {
      stopping = true;
      report.line("pneuma: interrupted: stopping the running jobs");
      for (const auto& [pid, r] : running) ::kill(pid, SIGTERM);
    }
    for (std::size_t i : selected) {
      if (status[i] != Status::Waiting) continue;
      const Job& job = g.jobs[i];
      bool ready = true;
      const Job* failed_dep = nullptr;
      for (std::size_t d : job.deps) {
        const Status ds = status.count(d) ? status[d] : Status::Done;
        if (ds == Status::Failed || ds == Status::Blocked) failed_dep = &g.jobs[d];
        if (ds != Status::Fresh && ds != Status::Done) ready = false;
      }
      if (failed_dep) {
        status[i] = Status::Blocked;
        ++summary.skipped;
        ++finished;
        report.line(fmt::format("skipped {}: it needs {}, which did not complete", job.id, failed_dep->id));
        continue;
      }
      if (!ready || stopping || static_cast<int>(running.size()) >= opt.parallel_jobs) continue;
      Decision dcs;
      if (is_forced(job, opt.force))
        dcs = {true, "forced (--force)"};
      else
        dcs = decide_staleness(job, states.get(job), g.base_dir);
      if (!dcs.stale) {
        status[i] = Status::Fresh;
        ++summary.fresh;
        ++finished;
        if (opt.explain) report.line(fmt::format("fresh {}: {}", job.id, dcs.reason));
        continue;
      }
      if (opt.explain) report.line(fmt::format("run {}: {}", job.id, dcs.reason));
      // Forget the old record first: if this run is killed, the job must run again.
      states.get(job).erase(job.key);
      states.save_dirty();
      const pid_t pid = spawn_job(job, opt.stage_dir, g.base_dir);
      running[pid] = {i, Clock::now()};
      status[i] = Status::Running;
      report.line(fmt::format("      start {}", job.id));
      report.set_running(running_names(), finished);
    }
    if (running.empty()) break;

    int wstatus = 0;
    const pid_t pid = ::waitpid(-1, &wstatus, WNOHANG);
    if (pid == 0 || (pid < 0 && errno == EINTR)) {
      report.tick();
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
      continue;
    }
    if (pid < 0) throw Error("internal: waitpid failed");
    auto it = running.find(pid);
    if (it == running.end()) continue;
    const std::size_t i = it->second.first;
    const double seconds = std::chrono::duration<double>(Clock::now() - it->second.second).count();
    running.erase(it);
    ++finished;
    const Job& job = g.jobs[i];
    const fs::path log_rel = display_path(job.log_file, g.base_dir);
    bool ok = WIFEXITED(wstatus) && WEXITSTATUS(wstatus) == 0;
    std::string why;
    if (ok) {
      for (const auto& o : job.outputs)
        if (!fs::exists(o.path)) {
          ok = false;
          why = fmt::format("exited 0 but did not write {}", display_path(o.path, g.base_dir).string());
        }
    } else if (WIFEXITED(wstatus)) {
      why = fmt::format("exit code {}", WEXITSTATUS(wstatus));
    } else if (WIFSIGNALED(wstatus)) {
      why = fmt::format("killed by signal {} ({})", WTERMSIG(wstatus), strsignal(WTERMSIG(wstatus)));
    }
    if (ok) {
      states.get(job).put(job.key, record_for(job, g.base_dir));
      states.save_dirty();
      status[i] = Status::Done;
      ++summary.ran;
      report.line(fmt::format("[{}/{}] done  {} ({})", finished, selected.size(), job.id, format_duration(seconds)));
    } else {
      status[i] = Status::Failed;
      ++summary.failed;
      report.line(fmt::format("FAILED {} ({}); log: {}\n{}", job.id, why, log_rel.string(), log_tail(job.log_file, 12)));
      if (!opt.keep_going) stopping = true;
    }
    report.set_running(running_names(), finished);
  }
  states.save_dirty();  // fingerprints refreshed while checking fresh jobs
  report.done();
  sigaction(SIGINT, &old_int, nullptr);
  sigaction(SIGTERM, &old_term, nullptr);

  const std::size_t not_started = static_cast<std::size_t>(
      std::count_if(selected.begin(), selected.end(), [&](std::size_t i) { return status[i] == Status::Waiting; }));
  summary.skipped += static_cast<int>(not_started);
  std::string tail;
  if (summary.failed) tail += fmt::format(", {} failed", summary.failed);
  if (summary.skipped) tail += fmt::format(", {} not run", summary.skipped);
  report.line(fmt::format("pneuma: {} ran, {} up to date{} ({})", summary.ran, summary.fresh, tail,
                          format_duration(report.elapsed())));
  if (g_interrupted) {
    g_interrupted = 0;
    throw Error("interrupted; rerun `pneuma run` to finish (completed jobs will not run again)");
  }
  return summary;
}

}  // namespace pneuma::driver
