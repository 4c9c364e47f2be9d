// The owner of an output directory: one run at a time writes into a directory. A run
// takes DIR/NAME (an owner file) with an exclusive flock(2) held for its whole life; a
// second run finds the lock taken and is refused. The kernel drops the lock when its
// process ends, however it ends, so the lock of a killed run is never stale: the file it
// leaves holds only the text "pid method" of the last owner, for the refusal message,
// and the next run takes it over. The owner file is removed when the lock is released.
// Local file systems (and NFS with flock emulation) honour flock between processes.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace cellbreak {

// The owner file of a dem or fem run directory.
inline constexpr const char* kRunOwnerFile = ".cellbreak-owner";

class DirectoryLock {
 public:
  DirectoryLock() = default;
  DirectoryLock(const DirectoryLock&) = delete;
  DirectoryLock& operator=(const DirectoryLock&) = delete;
  DirectoryLock(DirectoryLock&& other) noexcept;
  DirectoryLock& operator=(DirectoryLock&& other) noexcept;
  ~DirectoryLock();

  bool held() const { return fd_ >= 0; }
  // Removes the owner file and drops the lock (the destructor does it too).
  void release();

 private:
  friend struct DirectoryLockAccess;
  int fd_ = -1;
  std::filesystem::path file_;
};

// The outcome of trying to take a lock.
struct LockAttempt {
  DirectoryLock lock;  // held when taken
  std::string owner;   // when not taken: the owner file's "pid method", or empty
};

// Takes `dir`/`name` for `what` (e.g. "dem"), without waiting; `dir` must exist. Throws
// std::system_error when the owner file cannot be created (an unwritable directory).
LockAttempt try_lock_directory(const std::filesystem::path& dir, const std::string& name,
                               const std::string& what);

// Whether a live process holds `dir`/`name` (its owner text in `owner`), without creating
// anything: the check of a dry run.
bool directory_locked(const std::filesystem::path& dir, const std::string& name,
                      std::string* owner = nullptr);

}  // namespace cellbreak
