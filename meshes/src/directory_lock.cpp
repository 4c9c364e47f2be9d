#include "cellbreak/meshes/directory_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <string>
#include <system_error>
#include <utility>

namespace cellbreak {

struct DirectoryLockAccess {
  static DirectoryLock make(int fd, std::filesystem::path file) {
    DirectoryLock lock;
    lock.fd_ = fd;
    lock.file_ = std::move(file);
    return lock;
  }
};

namespace {

std::string owner_text(int fd) {
  char buffer[128] = {};
  const ssize_t n = ::pread(fd, buffer, sizeof(buffer) - 1, 0);
  std::string text(buffer, n > 0 ? static_cast<std::size_t>(n) : 0);
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  return text;
}

}  // namespace

DirectoryLock::DirectoryLock(DirectoryLock&& other) noexcept
    : fd_(std::exchange(other.fd_, -1)), file_(std::move(other.file_)) {}

DirectoryLock& DirectoryLock::operator=(DirectoryLock&& other) noexcept {
  if (this != &other) {
    release();
    fd_ = std::exchange(other.fd_, -1);
    file_ = std::move(other.file_);
  }
  return *this;
}

DirectoryLock::~DirectoryLock() {
  release();
}

void DirectoryLock::release() {
  if (fd_ < 0) return;
  // Unlinked while still locked: a run that opened the file meanwhile finds, once it has the
  // lock, that its file is no longer the one at the path, and opens again (try_lock_directory).
  ::unlink(file_.c_str());
  ::close(fd_);
  fd_ = -1;
}

LockAttempt try_lock_directory(const std::filesystem::path& dir, const std::string& name,
                               const std::string& what) {
  const std::filesystem::path file = dir / name;
  for (;;) {
    // O_CLOEXEC: a child process (gnuplot, a campaign's solver) must not inherit the lock.
    const int fd = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) throw std::system_error(errno, std::generic_category(), file.string());
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int error = errno;
      LockAttempt busy;
      busy.owner = owner_text(fd);
      ::close(fd);
      if (error == EWOULDBLOCK) return busy;
      throw std::system_error(error, std::generic_category(), file.string());
    }
    // The previous owner may have unlinked the file between our open and our lock.
    struct stat held {
    }, at_path{};
    if (::fstat(fd, &held) != 0 || ::stat(file.c_str(), &at_path) != 0 ||
        held.st_ino != at_path.st_ino || held.st_dev != at_path.st_dev) {
      ::close(fd);
      continue;
    }
    // The owner text is for messages only: a full disk that refuses it does not matter.
    const std::string text = std::to_string(::getpid()) + " " + what + "\n";
    if (::ftruncate(fd, 0) == 0) {
      [[maybe_unused]] const ssize_t n = ::pwrite(fd, text.data(), text.size(), 0);
    }
    LockAttempt taken;
    taken.lock = DirectoryLockAccess::make(fd, file);
    return taken;
  }
}

bool directory_locked(const std::filesystem::path& dir, const std::string& name,
                      std::string* owner) {
  const std::filesystem::path file = dir / name;
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  const bool locked = ::flock(fd, LOCK_SH | LOCK_NB) != 0 && errno == EWOULDBLOCK;
  if (locked && owner != nullptr) *owner = owner_text(fd);
  ::close(fd);  // a shared lock taken here is dropped at once
  return locked;
}

}  // namespace cellbreak
