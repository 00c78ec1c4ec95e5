#include "io/atomic_file.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

namespace platebif {
namespace {

namespace fs = std::filesystem;

std::string Read(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

class AtomicFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    directory_ = fs::temp_directory_path() / ("platebif_atomic_" + std::to_string(getpid()) + "_" +
                                              ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(directory_);
    fs::create_directories(directory_);
    target_ = (directory_ / "out").string();
  }
  void TearDown() override { fs::remove_all(directory_); }

  // One result: "result" holds `text` (and, as every result, the marker).
  bool WriteResult(const std::string& text, bool force, std::string* error) const {
    StagingDirectory staging(target_);
    if (!staging.Open(force, error)) return false;
    std::ofstream(fs::path(staging.path()) / "result") << text;
    return staging.Commit(error);
  }

  // In a child process: a --force replace by "new" that SIGKILLs itself
  // just before Commit's step `step`. True if it was killed.
  bool KilledReplace(int step, bool exchange) const {
    const pid_t child = fork();
    if (child == 0) {
      StagingDirectory staging(target_);
      std::string error;
      if (!staging.Open(true, &error)) _exit(3);
      std::ofstream(fs::path(staging.path()) / "result") << "new";
      staging.KillBeforeStepForTesting(step);
      if (!exchange) staging.DisableExchangeForTesting();
      _exit(staging.Commit(&error) ? 0 : 4);
    }
    int status = 0;
    waitpid(child, &status, 0);
    return WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL;
  }

  int Entries() const {
    int count = 0;
    for ([[maybe_unused]] const fs::directory_entry& entry : fs::directory_iterator(directory_)) ++count;
    return count;
  }

  fs::path directory_;
  std::string target_;
};

TEST_F(AtomicFileTest, ForceRefusesARegularFileAndLeavesItAlone) {
  std::ofstream(target_) << "my thesis";
  StagingDirectory staging(target_);
  std::string error;
  EXPECT_FALSE(staging.Open(true, &error));
  EXPECT_TRUE(staging.refused()) << "a usage error, not a system failure";
  EXPECT_EQ(error, target_ +
                       " is a file, not an output directory of platebif; platebif replaces only an output "
                       "directory it wrote (one holding .platebif-output): give another output "
                       "directory, or move " +
                       target_ + " away yourself");
  EXPECT_EQ(Read(target_), "my thesis");
  EXPECT_EQ(Entries(), 1) << "no staging directory is left";
}

TEST_F(AtomicFileTest, ForceRefusesAForeignDirectoryAndALink) {
  fs::create_directories(fs::path(target_) / "chapters");
  std::ofstream(fs::path(target_) / "chapters" / "one.tex") << "text";
  std::string error;
  EXPECT_FALSE(WriteResult("new", true, &error));
  EXPECT_NE(error.find(target_ + " is a directory platebif did not write (it has no .platebif-output)"),
            std::string::npos)
      << error;
  EXPECT_EQ(Read(fs::path(target_) / "chapters" / "one.tex"), "text");
  const std::string link = (directory_ / "link").string();
  fs::create_directory_symlink(target_, link);
  StagingDirectory through_link(link);
  EXPECT_FALSE(through_link.Open(true, &error));
  EXPECT_TRUE(through_link.refused());
  EXPECT_NE(error.find(link + " is a symbolic link"), std::string::npos) << error;
}

TEST_F(AtomicFileTest, ForceReplacesItsOwnResultAndAnEmptyDirectory) {
  fs::create_directory(target_);
  std::string error;
  ASSERT_TRUE(WriteResult("first", true, &error)) << error;
  EXPECT_TRUE(fs::exists(fs::path(target_) / kOutputMarker));
  EXPECT_FALSE(WriteResult("second", false, &error));
  EXPECT_EQ(error, "output directory " + target_ + " exists; pass --force to replace it");
  ASSERT_TRUE(WriteResult("second", true, &error)) << error;
  EXPECT_EQ(Read(fs::path(target_) / "result"), "second");
  EXPECT_EQ(Entries(), 1) << "the old result is removed once the new one is in place";
}

// SIGKILL just before each step of the replace, by exchange and by two
// renames: the target holds the old or the new result whole, or (between the
// two renames) is absent with both hidden; the next run then makes the newer
// complete one the target (the new result, marker written) and never deletes
// a copy while no target exists. A later replace leaves nothing hidden behind.
TEST_F(AtomicFileTest, KillAtEveryStepOfAReplaceLosesNothing) {
  for (const bool exchange : {true, false}) {
    for (int step = 1; step <= 4; ++step) {
      SCOPED_TRACE((exchange ? "exchange, step " : "two renames, step ") + std::to_string(step));
      fs::remove_all(directory_);
      fs::create_directories(directory_);
      std::string error;
      ASSERT_TRUE(WriteResult("old", false, &error)) << error;
      const bool killed = KilledReplace(step, exchange);
      if (exchange && step == 3) {
        EXPECT_FALSE(killed) << "an exchange has no step 3";
        EXPECT_EQ(Read(fs::path(target_) / "result"), "new");
        continue;
      }
      ASSERT_TRUE(killed);
      const std::string expected = step >= 3 ? "new" : "old";
      if (exchange || step != 3) {
        EXPECT_EQ(Read(fs::path(target_) / "result"), expected) << "visible at once";
        EXPECT_TRUE(fs::exists(fs::path(target_) / kOutputMarker));
      } else {
        EXPECT_FALSE(fs::exists(target_)) << "between the two renames";
        EXPECT_EQ(Entries(), 2) << "the old result moved aside and the new one, both kept";
      }
      StagingDirectory next(target_);
      EXPECT_FALSE(next.Open(false, &error));
      EXPECT_TRUE(next.refused());
      EXPECT_EQ(Read(fs::path(target_) / "result"), expected) << "after the next run's recovery";
      if (!exchange && step == 3) {
        EXPECT_NE(error.find("(recovered: an earlier replace of it was killed)"), std::string::npos) << error;
      }
      ASSERT_TRUE(WriteResult("newer", true, &error)) << error;
      EXPECT_EQ(Read(fs::path(target_) / "result"), "newer");
      EXPECT_EQ(Entries(), 1) << "nothing hidden is left";
    }
  }
}

TEST_F(AtomicFileTest, AKilledFirstWriteWithItsMarkerIsRecoveredAndOneWithoutIsRemoved) {
  // Killed after the marker (a complete result), before the rename: kept.
  const pid_t first = fork();
  if (first == 0) {
    StagingDirectory staging(target_);
    std::string error;
    if (!staging.Open(false, &error)) _exit(3);
    std::ofstream(fs::path(staging.path()) / "result") << "complete";
    staging.KillBeforeStepForTesting(2);
    _exit(staging.Commit(&error) ? 0 : 4);
  }
  waitpid(first, nullptr, 0);
  ASSERT_FALSE(fs::exists(target_));
  std::string error;
  StagingDirectory next(target_);
  EXPECT_FALSE(next.Open(false, &error));
  EXPECT_EQ(Read(fs::path(target_) / "result"), "complete");
  // Killed before the marker: incomplete, removed by the next run.
  fs::remove_all(target_);
  const pid_t second = fork();
  if (second == 0) {
    StagingDirectory staging(target_);
    if (!staging.Open(false, &error)) _exit(3);
    std::ofstream(fs::path(staging.path()) / "result") << "half";
    staging.KillBeforeStepForTesting(1);
    _exit(staging.Commit(&error) ? 0 : 4);
  }
  waitpid(second, nullptr, 0);
  EXPECT_EQ(Entries(), 1) << "the staging directory of the killed run";
  ASSERT_TRUE(WriteResult("fresh", false, &error)) << error;
  EXPECT_EQ(Read(fs::path(target_) / "result"), "fresh");
  EXPECT_EQ(Entries(), 1);
}

TEST_F(AtomicFileTest, AnOldCopyHiddenByAnEarlierVersionIsRecoveredNotDeleted) {
  // Earlier versions moved the old result to ".NAME.partial-PID-old" (no marker)
  // and, killed before the second rename, left it as the only copy.
  const pid_t dead = fork();
  if (dead == 0) _exit(0);
  waitpid(dead, nullptr, 0);
  const fs::path hidden = directory_ / (".out.partial-" + std::to_string(dead) + "-old");
  fs::create_directories(hidden);
  std::ofstream(hidden / "result") << "the only copy";
  std::string error;
  EXPECT_FALSE(WriteResult("new", false, &error)) << "no --force: the recovered result is kept";
  EXPECT_EQ(Read(fs::path(target_) / "result"), "the only copy");
  EXPECT_FALSE(fs::exists(hidden));
}

TEST_F(AtomicFileTest, AHiddenCopyIsKeptWhileAForeignDirectoryHoldsItsPlace) {
  std::string error;
  ASSERT_TRUE(WriteResult("old", false, &error)) << error;
  ASSERT_TRUE(KilledReplace(3, false)) << "killed between the two renames";
  fs::create_directories(fs::path(target_) / "notes");  // the user's own directory in its place
  std::ofstream(fs::path(target_) / "notes" / "a.txt") << "mine";
  EXPECT_FALSE(WriteResult("new", true, &error));
  EXPECT_NE(error.find("is a directory platebif did not write"), std::string::npos) << error;
  EXPECT_EQ(Entries(), 3) << "the user's directory and both hidden results, none deleted";
}

TEST_F(AtomicFileTest, DirectoryIdentityChangesWithAReplace) {
  std::string error;
  ASSERT_TRUE(WriteResult("one", false, &error)) << error;
  DirectoryIdentity before, after;
  ASSERT_TRUE(IdentifyDirectory(target_, &before));
  ASSERT_TRUE(WriteResult("two", true, &error)) << error;
  ASSERT_TRUE(IdentifyDirectory(target_, &after));
  EXPECT_FALSE(before == after);
  EXPECT_FALSE(IdentifyDirectory((directory_ / "absent").string(), &after));
}

}  // namespace
}  // namespace platebif
