// Tests for core/dir_lock.cpp.
// One writer per directory: a lock another process holds is refused with its pid, host and command; one
// process may hold a directory twice and directories inside one another; a directory inside one another
// process holds is refused; a killed holder leaves no lock; a holder removes its .lock file when it ends.
#include "core/dir_lock.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include "core/error.h"
#include "support/lock_holder.h"
#include "support/run_cli.h"
#include "support/scratch_dir.h"

namespace snakebot {
namespace {

namespace fs = std::filesystem;
using test::LockHolder;
using test::ScratchDir;

// The message of the UserError that locking `dir` throws, or nullopt when it is locked.
std::optional<std::string> refusal(const std::string& dir) {
  try {
    const DirLock lock(dir);
    return std::nullopt;
  } catch (const UserError& e) {
    return std::string(e.what());
  }
}

std::string host_name() {
  char host[256] = "";
  ::gethostname(host, sizeof host);
  return host;
}

TEST(DirLock, CreatesAMissingDirectoryHoldsItsLockFileAndRemovesTheFileWhenItEnds) {
  ScratchDir scratch("dir_lock_create");
  const fs::path dir = scratch.path() / "new" / "run";
  {
    const DirLock lock(dir.string());
    EXPECT_EQ(lock.path(), fs::canonical(dir).string());
    const std::string text = test::slurp(dir / ".lock");
    EXPECT_NE(text.find("pid " + std::to_string(::getpid()) + "\n"), std::string::npos) << text;
    EXPECT_NE(text.find("host " + host_name() + "\n"), std::string::npos) << text;
    EXPECT_NE(text.find("command "), std::string::npos) << text;
  }
  EXPECT_TRUE(fs::is_directory(dir));
  EXPECT_TRUE(fs::is_empty(dir));  // the lock file went with the lock
}

TEST(DirLock, ADirectoryThisProcessHoldsIsHeldAgainWithoutWaitingAndKeptUntilTheLastLetsGo) {
  ScratchDir scratch("dir_lock_shared");
  const std::string dir = scratch / "run";
  std::optional<DirLock> outer(std::in_place, dir);
  {
    const DirLock inner(dir + "/./");  // another spelling of the same directory
    EXPECT_EQ(inner.path(), outer->path());
  }
  EXPECT_TRUE(fs::exists(dir + "/.lock"));  // still held by `outer`
  outer.reset();
  EXPECT_FALSE(fs::exists(dir + "/.lock"));
}

TEST(DirLock, OneProcessHoldsDirectoriesInsideOneAnother) {
  ScratchDir scratch("dir_lock_nested");
  const DirLock paper(scratch / "paper");
  const DirLock section(scratch / "paper/sidewinding");
  const DirLock run(scratch / "paper/sidewinding/runs/run_01");
  EXPECT_TRUE(fs::exists(scratch / "paper/sidewinding/runs/run_01/.lock"));
}

TEST(DirLock, AnotherProcessIsRefusedAtOnceWithTheHoldersPidHostAndCommand) {
  ScratchDir scratch("dir_lock_other");
  const std::string dir = scratch / "run";
  const LockHolder holder(dir);
  ASSERT_TRUE(holder.held());
  const std::optional<std::string> e = refusal(dir);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->rfind(dir + ": in use by pid " + std::to_string(holder.pid()) + " on " + host_name() + " since ", 0), 0u)
      << *e;
  EXPECT_NE(e->find("snakebot_tests"), std::string::npos) << *e;  // the holder's command line
  EXPECT_NE(e->find("one writer per directory"), std::string::npos) << *e;
  EXPECT_EQ(e->find('\n'), std::string::npos);
  EXPECT_TRUE(fs::exists(dir + "/.lock"));  // the holder's file, left as it was
}

TEST(DirLock, ADirectoryInsideOneAnotherProcessHoldsIsRefusedAndNotLeftBehind) {
  ScratchDir scratch("dir_lock_inside");
  const LockHolder holder(scratch / "campaign");
  ASSERT_TRUE(holder.held());
  const std::string inner = scratch / "campaign/sidewinding/runs/run_01";
  const std::optional<std::string> e = refusal(inner);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->rfind(inner + ": inside " + fs::canonical(scratch / "campaign").string() + ", in use by pid " +
                         std::to_string(holder.pid()),
                     0),
            0u)
      << *e;
  EXPECT_FALSE(fs::exists(scratch / "campaign/sidewinding"));  // the directories the attempt made are gone
}

TEST(DirLock, AKilledHolderLeavesNoLock) {
  ScratchDir scratch("dir_lock_killed");
  const std::string dir = scratch / "run";
  LockHolder holder(dir);
  ASSERT_TRUE(holder.held());
  holder.kill();
  EXPECT_TRUE(fs::exists(dir + "/.lock"));  // the file stays; the lock went with the process
  const DirLock lock(dir);
  EXPECT_NE(test::slurp(dir + "/.lock").find("pid " + std::to_string(::getpid()) + "\n"), std::string::npos);
}

TEST(DirLock, AFileWhereTheDirectoryShouldBeCannotBeWritten) {
  ScratchDir scratch("dir_lock_file");
  std::ofstream(scratch / "a_file") << "not a directory\n";
  for (const std::string& dir : {scratch / "a_file", scratch / "a_file/run"}) {
    const std::optional<std::string> e = refusal(dir);
    ASSERT_TRUE(e) << dir;
    EXPECT_EQ(e->rfind(dir + ": cannot write: ", 0), 0u) << *e;
  }
}

TEST(DirLock, OnlyTheLockFileIsTheLockFile) {
  EXPECT_TRUE(is_lock_file(".lock"));
  for (const char* name : {"lock", ".lock.tmp.12", "x.lock", "", ".locks"}) EXPECT_FALSE(is_lock_file(name)) << name;
}

}  // namespace
}  // namespace snakebot
