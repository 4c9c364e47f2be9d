// The owner lock of an output directory (directory_lock.hpp): one holder at a time, a
// dry-run probe that sees it without creating anything, the lock of a process that died
// without releasing is not stale (the next run takes it), and release removes the file.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "cellbreak/meshes/directory_lock.hpp"

namespace cellbreak {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("cellbreak_lock_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

TEST(DirectoryLock, SecondTakerIsRefusedAndSeesTheOwner) {
  const fs::path d = scratch("second");
  EXPECT_FALSE(directory_locked(d, kRunOwnerFile));
  EXPECT_FALSE(fs::exists(d / kRunOwnerFile));  // the probe creates nothing
  LockAttempt first = try_lock_directory(d, kRunOwnerFile, "fem");
  ASSERT_TRUE(first.lock.held());
  // flock locks belong to the open file: a second open, even in this process, is refused.
  const LockAttempt second = try_lock_directory(d, kRunOwnerFile, "dem");
  EXPECT_FALSE(second.lock.held());
  EXPECT_EQ(second.owner, std::to_string(::getpid()) + " fem");
  std::string owner;
  EXPECT_TRUE(directory_locked(d, kRunOwnerFile, &owner));
  EXPECT_EQ(owner, std::to_string(::getpid()) + " fem");
  first.lock.release();
  EXPECT_FALSE(fs::exists(d / kRunOwnerFile));
  EXPECT_TRUE(try_lock_directory(d, kRunOwnerFile, "dem").lock.held());
  fs::remove_all(d);
}

TEST(DirectoryLock, LockOfADeadProcessIsTakenOver) {
  const fs::path d = scratch("dead");
  const pid_t child = ::fork();
  if (child == 0) {
    LockAttempt a = try_lock_directory(d, kRunOwnerFile, "dem");
    ::_exit(a.lock.held() ? 0 : 1);  // no destructor runs: the file stays, as after a kill
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  ASSERT_TRUE(fs::exists(d / kRunOwnerFile));
  EXPECT_FALSE(directory_locked(d, kRunOwnerFile));
  const LockAttempt again = try_lock_directory(d, kRunOwnerFile, "fem");
  EXPECT_TRUE(again.lock.held());
  fs::remove_all(d);
}

TEST(DirectoryLock, UnwritableDirectoryThrows) {
  const fs::path d = scratch("unwritable");
  EXPECT_THROW(try_lock_directory(d / "missing", kRunOwnerFile, "dem"), std::system_error);
  fs::remove_all(d);
}

}  // namespace
}  // namespace cellbreak
