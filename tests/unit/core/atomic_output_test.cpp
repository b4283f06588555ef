#include "core/atomic_output.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <set>

#include <gtest/gtest.h>

#include "test_support.h"

using namespace pneuma;
namespace fs = std::filesystem;

TEST(AtomicOutput, CommitReplacesAndDiscardKeepsTheOldFile) {
  test::TempDir dir;
  const fs::path target = dir / "out.txt";
  test::write_text(target, "good old output");
  {
    AtomicOutput out(target);
    std::ofstream(out.temp_path()) << "half written";
    // destroyed without commit: as if the stage failed
  }
  EXPECT_EQ(test::read_text(target), "good old output");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 1) << "temporary left behind";
  {
    AtomicOutput out(target);
    std::ofstream(out.temp_path()) << "new output";
    out.commit();
  }
  EXPECT_EQ(test::read_text(target), "new output");
}

TEST(AtomicOutput, CrashBeforeCommitLeavesNoFinalFile) {
  test::TempDir dir;
  const fs::path target = dir / "sub/result.bin";
  const pid_t pid = ::fork();
  if (pid == 0) {
    AtomicOutput out(target);
    std::ofstream(out.temp_path()) << "partial";
    ::kill(::getpid(), SIGKILL);  // no destructor runs: a real crash
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_FALSE(fs::exists(target));
  bool temp_found = false;
  for (const auto& e : fs::directory_iterator(dir / "sub"))
    temp_found |= temp_owner_pid(e.path().filename().string(), "result.bin").has_value();
  EXPECT_TRUE(temp_found) << "the crash should leave only a hidden temporary";
}

TEST(AtomicOutput, DirectoryOutputReplacesTheWholeTree) {
  test::TempDir dir;
  const fs::path target = dir / "phases";
  test::write_text(target / "old.txt", "old");
  {
    AtomicOutput out(target, AtomicOutput::Kind::Directory);
    test::write_text(out.temp_path() / "new.txt", "new");
    EXPECT_TRUE(fs::exists(target / "old.txt"));
    out.commit();
  }
  EXPECT_FALSE(fs::exists(target / "old.txt"));
  EXPECT_EQ(test::read_text(target / "new.txt"), "new");
}

TEST(AtomicOutput, CommitWithoutContentFails) {
  test::TempDir dir;
  AtomicOutput out(dir / "never.txt");
  EXPECT_THROW(out.commit(), std::exception);
}

TEST(AtomicOutput, WriteFileAtomic) {
  test::TempDir dir;
  write_file_atomic(dir / "a/b.txt", "hello");
  EXPECT_EQ(read_file(dir / "a/b.txt"), "hello");
}

TEST(AtomicOutput, TemporariesAreKnownByTheirFinalName) {
  EXPECT_EQ(temp_owner_pid(".tmp-12.mesh.vtu", "mesh.vtu"), 12);
  EXPECT_EQ(temp_owner_pid(".tmp-12..tmp-12.mesh.vtu", "mesh.vtu"), 12) << "a stage's atomic write into its own temporary";
  EXPECT_EQ(temp_owner_pid(".tmp-7.mesh.vtu.meta.json", "mesh.vtu"), 7) << "the provenance sidecar";
  EXPECT_EQ(temp_owner_pid(".old-9.phases", "phases"), 9) << "a directory output's previous tree set aside";
  EXPECT_FALSE(temp_owner_pid("mesh.vtu", "mesh.vtu"));
  EXPECT_FALSE(temp_owner_pid(".tmp-12.surfaces.vtp", "mesh.vtu"));
  EXPECT_FALSE(temp_owner_pid(".tmp-x1.mesh.vtu", "mesh.vtu"));
  EXPECT_FALSE(temp_owner_pid(".tmp-.mesh.vtu", "mesh.vtu"));
  EXPECT_FALSE(temp_owner_pid(".tmp-12..tmp-x.mesh.vtu", "mesh.vtu"));
}

TEST(AtomicOutput, LeftoversOfDeadProcessesAreRemovedAndLiveOnesKept) {
  test::TempDir dir;
  const pid_t dead = ::fork();
  if (dead == 0) ::_exit(0);
  ::waitpid(dead, nullptr, 0);
  const std::string d = std::to_string(dead), live = std::to_string(::getppid());
  for (const std::string& name : {".tmp-" + d + ".mesh.vtu", ".tmp-" + d + "..tmp-" + d + ".mesh.vtu",
                                 ".tmp-" + d + ".mesh.vtu.meta.json", ".tmp-" + live + ".mesh.vtu",
                                 ".tmp-" + d + ".surfaces.vtp", std::string("mesh.vtu")})
    test::write_text(dir / name, "x");
  test::write_text(dir / (".old-" + d + ".mesh.vtu") / "a.txt", "x");
  remove_stale_temporaries(dir / "mesh.vtu");
  std::set<std::string> left;
  for (const auto& e : fs::directory_iterator(dir.path())) left.insert(e.path().filename().string());
  EXPECT_EQ(left, (std::set<std::string>{".tmp-" + live + ".mesh.vtu", ".tmp-" + d + ".surfaces.vtp", std::string("mesh.vtu")}))
      << "the dead process's temporaries of mesh.vtu go; another output's and a running process's stay";
}

// A stage killed with its driver is a zombie until init reaps it, which some container inits
// never do promptly; kill(pid, 0) still succeeds on it. Its temporaries are stale all the same.
TEST(AtomicOutput, LeftoversOfAZombieAreRemoved) {
  test::TempDir dir;
  const pid_t zombie = ::fork();
  if (zombie == 0) ::_exit(0);
  for (int i = 0; i < 200; ++i) {  // until it has exited (a zombie of this process: not waited for)
    std::ifstream stat("/proc/" + std::to_string(zombie) + "/stat");
    std::string line;
    std::getline(stat, line);
    if (line.find(") Z") != std::string::npos) break;
    ::usleep(5000);
  }
  ASSERT_EQ(::kill(zombie, 0), 0) << "the child should still be a zombie";
  const std::string name = ".tmp-" + std::to_string(zombie) + "..tmp-" + std::to_string(zombie) + ".mesh.vtu";
  test::write_text(dir / name, "x");
  remove_stale_temporaries(dir / "mesh.vtu");
  EXPECT_FALSE(fs::exists(dir / name));
  ::waitpid(zombie, nullptr, 0);
}
