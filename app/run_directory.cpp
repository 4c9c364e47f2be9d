#include "run_directory.hpp"

#include <fcntl.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <cerrno>
#include <optional>
#include <system_error>
#include <vector>

#include <fmt/format.h>

#include "cellbreak/meshes/error.hpp"
#include "cellbreak/meshes/json_file.hpp"
#include "cellbreak/meshes/sample_fingerprint.hpp"

namespace cellbreak::app {

namespace fs = std::filesystem;

namespace {

// The files a dem or fem run writes into its directory.
std::vector<fs::path> run_files(const fs::path& dir) {
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name == "result.json" || name == "curve.csv" || name == "vtk" ||
        (name.starts_with("local_problem_") && name.ends_with(".txt")) ||
        name.starts_with("result.json.tmp") || name.starts_with("curve.csv.tmp")) {
      files.push_back(entry.path());
    }
  }
  return files;
}

// Whether result.json in `dir` is a result of `method` on `sample`; `why` says otherwise.
bool same_run(const fs::path& result_path, const std::string& method, const meshes::Sample& sample,
              std::string& why) {
  nlohmann::json doc;
  try {
    doc = meshes::read_json_file(result_path);
  } catch (const std::exception& e) {
    why = "an unreadable result.json";
    return false;
  }
  const auto text = [](const nlohmann::json& j, const char* key) {
    return j.is_object() && j.contains(key) && j[key].is_string() ? j[key].get<std::string>()
                                                                  : std::string();
  };
  const std::string found_method = text(doc, "method");
  if (found_method != method) {
    why = fmt::format("a {} result", found_method.empty() ? "non-cellbreak" : found_method);
    return false;
  }
  // result.json v2 names its sample by fingerprint (geometry and material, bit for bit).
  const nlohmann::json block = doc.contains("sample") ? doc["sample"] : nlohmann::json();
  const bool same = text(block, "fingerprint") == meshes::sample_fingerprint(sample);
  if (!same) why = fmt::format("a {} result of another sample", method);
  return same;
}

std::string shown(const fs::path& p) {
  return p.empty() ? std::string("''") : p.string();
}

// The directories a check creates, removed again unless kept (a refused run leaves nothing).
class CreatedDirectories {
 public:
  CreatedDirectories() = default;
  CreatedDirectories(const CreatedDirectories&) = delete;
  CreatedDirectories& operator=(const CreatedDirectories&) = delete;
  // Only the empty ones: a run that lost the race for the directory must not remove what
  // the winner has started to write.
  ~CreatedDirectories() {
    if (!top_) return;
    std::error_code ec;
    for (fs::path p = dir_; !p.empty(); p = p.parent_path()) {
      if (!fs::remove(p, ec) || p == *top_ || p == p.parent_path()) break;
    }
  }
  // Creates `dir` and its missing parents; returns the error, if any.
  std::error_code create(const fs::path& dir) {
    std::error_code ec;
    fs::path top;
    for (fs::path p = dir; !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
      top = p;
      if (p == p.parent_path()) break;
    }
    fs::create_directories(dir, ec);
    if (!top.empty()) top_ = top;
    dir_ = dir;
    return ec;
  }
  void keep() { top_.reset(); }

 private:
  std::optional<fs::path> top_;
  fs::path dir_;
};

// The path's shape: not empty, not a file where a directory is wanted.
void check_directory_shape(const fs::path& dir, const std::string& option) {
  if (dir.empty()) throw InputError(fmt::format("{}: '': an empty path", option));
  std::error_code ec;
  for (fs::path p = dir; !p.empty(); p = p.parent_path()) {
    if (fs::exists(p, ec)) {
      if (!fs::is_directory(p, ec)) {
        throw InputError(fmt::format("{}: {}: {} is not a directory", option, dir.string(),
                                     p == dir ? std::string("it") : p.string()));
      }
      break;
    }
    if (p == p.parent_path()) break;
  }
}

// A probe file written and removed: a directory that takes it takes the run's files (a disk
// that fills later is a failure during the run, exit 3).
void probe_writable(const fs::path& dir, const std::string& option) {
  const fs::path probe = dir / fmt::format(".cellbreak-write-test.{}", ::getpid());
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  int error = fd < 0 ? errno : 0;
  if (fd >= 0) {
    if (::write(fd, "x", 1) != 1) error = errno != 0 ? errno : ENOSPC;
    if (::close(fd) != 0 && error == 0) error = errno;
    ::unlink(probe.c_str());
  }
  if (error != 0) {
    throw InputError(fmt::format("{}: {}: the output directory is not writable ({})", option,
                                 dir.string(), std::generic_category().message(error)));
  }
}

// The dry run's check of a directory it may not create: its nearest existing ancestor.
void check_writable_without_writing(const fs::path& dir, const std::string& option) {
  std::error_code ec;
  fs::path existing = dir;
  while (!fs::exists(existing, ec) && existing.has_parent_path() &&
         existing != existing.parent_path()) {
    existing = existing.parent_path();
  }
  if (existing.empty() || !fs::exists(existing, ec)) existing = ".";
  if (::access(existing.c_str(), W_OK | X_OK) != 0) {
    throw InputError(fmt::format("{}: {}: the output directory is not writable ({}: {})", option,
                                 dir.string(), existing.string(),
                                 std::generic_category().message(errno)));
  }
  struct statvfs fsinfo {};
  if (::statvfs(existing.c_str(), &fsinfo) == 0) {
    if ((fsinfo.f_flag & ST_RDONLY) != 0) {
      throw InputError(fmt::format("{}: {}: the output directory is on a read-only file system",
                                   option, dir.string()));
    }
    if (fsinfo.f_bavail == 0) {
      throw InputError(fmt::format("{}: {}: no space left on the output directory's device", option,
                                   dir.string()));
    }
  }
}

}  // namespace

void check_output_directory(const fs::path& dir, const std::string& option, bool dry_run) {
  check_directory_shape(dir, option);
  if (dry_run) {
    check_writable_without_writing(dir, option);
    return;
  }
  CreatedDirectories created;
  if (const std::error_code ec = created.create(dir)) {
    throw InputError(fmt::format("{}: {}: cannot create the output directory ({})", option,
                                 dir.string(), ec.message()));
  }
  probe_writable(dir, option);
  created.keep();
}

void check_output_file(const fs::path& file, const std::string& option, bool dry_run) {
  if (file.empty()) throw InputError(fmt::format("{}: '': an empty file name", option));
  std::error_code ec;
  if (fs::is_directory(file, ec)) {
    throw InputError(fmt::format("{}: {}: is a directory, not a file", option, file.string()));
  }
  if (file.filename().empty()) {
    throw InputError(fmt::format("{}: {}: names a directory, not a file", option, file.string()));
  }
  const fs::path parent = file.has_parent_path() ? file.parent_path() : fs::path(".");
  check_output_directory(parent, option, dry_run);
}

RunDirectoryClaim claim_run_directory(const fs::path& dir, const std::string& method,
                                      const meshes::Sample& sample, bool overwrite, bool dry_run) {
  const std::string option = "-o";
  check_directory_shape(dir, option);
  std::error_code ec;
  // In this order: on a refusal the lock is dropped (its file removed) before the
  // directories this claim created are removed if empty.
  CreatedDirectories created;
  RunDirectoryClaim claim;
  const auto busy = [&](const std::string& owner) {
    return InputError(fmt::format(
        "-o: {}: in use by another run ({}); wait for it to end or choose another directory",
        shown(dir), owner.empty() ? std::string("owner unknown") : "pid " + owner));
  };
  if (dry_run) {
    std::string owner;
    if (fs::is_directory(dir, ec) && directory_locked(dir, kRunOwnerFile, &owner)) {
      throw busy(owner);
    }
  } else {
    if (const std::error_code e = created.create(dir)) {
      throw InputError(fmt::format("-o: {}: cannot create the output directory ({})", dir.string(),
                                   e.message()));
    }
    LockAttempt attempt;
    try {
      attempt = try_lock_directory(dir, kRunOwnerFile, method);
    } catch (const std::system_error& e) {
      throw InputError(fmt::format("-o: {}: the output directory is not writable ({})",
                                   dir.string(), e.code().message()));
    }
    if (!attempt.lock.held()) throw busy(attempt.owner);
    claim.lock = std::move(attempt.lock);
  }
  const std::vector<fs::path> files =
      fs::exists(dir, ec) ? run_files(dir) : std::vector<fs::path>{};
  if (!files.empty() && !overwrite) {
    std::string why;
    const fs::path result = dir / "result.json";
    if (!fs::exists(result, ec)) {
      why = "the files of an unfinished run (no result.json)";
    } else if (same_run(result, method, sample, why)) {
      why.clear();
    }
    if (!why.empty()) {
      throw InputError(fmt::format(
          "-o: {}: holds {}; choose another directory or pass --overwrite to replace it",
          dir.string(), why));
    }
  }
  if (dry_run) {
    check_writable_without_writing(dir, option);
    return claim;
  }
  probe_writable(dir, option);
  for (const fs::path& f : files) {
    fs::remove_all(f, ec);
    if (ec) {
      throw InputError(fmt::format("-o: {}: cannot remove the earlier run's {} ({})", dir.string(),
                                   f.filename().string(), ec.message()));
    }
  }
  created.keep();
  return claim;
}

}  // namespace cellbreak::app
