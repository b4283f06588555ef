#include "core/atomic_output.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>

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
