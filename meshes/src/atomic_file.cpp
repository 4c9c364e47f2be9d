#include "cellbreak/meshes/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <system_error>

namespace cellbreak {

namespace fs = std::filesystem;

namespace {

std::string reason_of(int error) {
  return std::generic_category().message(error);
}

// The injected failure of the file header's fault-injection hook, or 0.
int injected_failure(const fs::path& path) {
  const char* match = std::getenv("CELLBREAK_FAIL_WRITES");
  if (match == nullptr || *match == '\0') return 0;
  return path.string().find(match) != std::string::npos ? ENOSPC : 0;
}

// Writes `contents` to `tmp`; returns 0 or the errno of the failure (the file removed).
int write_whole(const fs::path& tmp, std::string_view contents, int inject) {
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return errno;
  int error = inject;
  std::size_t done = 0;
  while (error == 0 && done < contents.size()) {
    const ssize_t n = ::write(fd, contents.data() + done, contents.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      error = n < 0 ? errno : ENOSPC;
      break;
    }
    done += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0 && error == 0) error = errno;
  if (error != 0) ::unlink(tmp.c_str());
  return error;
}

}  // namespace

WriteError::WriteError(const fs::path& path, const std::string& reason)
    : std::runtime_error("cannot write " + path.string() + ": " + reason),
      path_(path),
      reason_(reason) {}

fs::path temporary_path_for(const fs::path& path) {
  // Same directory as the target so that rename() never crosses a file system.
  fs::path tmp = path;
  tmp += ".tmp." + std::to_string(::getpid());
  return tmp;
}

void commit_temporary(const fs::path& path) {
  const fs::path tmp = temporary_path_for(path);
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    const bool is_directory = fs::is_directory(path, ignored);
    throw WriteError(path, is_directory ? std::string("is a directory") : ec.message());
  }
}

void write_file_atomically(const fs::path& path, std::string_view contents) {
  std::error_code ec;
  if (path.empty()) throw WriteError(path, "empty file name");
  if (fs::is_directory(path, ec)) throw WriteError(path, "is a directory");
  if (path.has_parent_path()) {
    fs::create_directories(path.parent_path(), ec);
    if (ec) throw WriteError(path, ec.message());
  }
  const int error = write_whole(temporary_path_for(path), contents, injected_failure(path));
  if (error != 0) throw WriteError(path, reason_of(error));
  commit_temporary(path);
}

void write_file_atomically(const fs::path& path, const std::function<void(std::ostream&)>& write) {
  std::ostringstream out;
  write(out);
  if (!out) throw WriteError(path, "the writer failed");
  write_file_atomically(path, out.view());
}

}  // namespace cellbreak
