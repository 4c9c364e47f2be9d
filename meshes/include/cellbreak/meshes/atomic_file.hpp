// Output files are written whole or not at all: write_file_atomically() writes to
// "<path>.tmp.<pid>" in the same directory and renames it over <path>, so a run killed
// mid-write never leaves a half file (rename is atomic on POSIX file systems). A write that
// fails (a full disk, an unwritable directory, a path that is a directory) removes its
// temporary file and throws WriteError naming the path and the system's reason, whatever
// stage failed (the caller's writer included): never a half file, never a stale .tmp.
//
// Fault injection (tests only): with the environment variable CELLBREAK_FAIL_WRITES set to
// a non-empty text, every atomic write whose target path contains that text fails as a
// full disk does (ENOSPC) after its temporary file was created, so a test can fill the
// disk at a chosen file (e.g. "cells_0005.vtp") without a small file system.
#pragma once

#include <filesystem>
#include <functional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace cellbreak {

// A file that could not be written: its path and the system's reason, as one line
// "cannot write PATH: REASON".
class WriteError : public std::runtime_error {
 public:
  WriteError(const std::filesystem::path& path, const std::string& reason);
  const std::filesystem::path& path() const { return path_; }
  const std::string& reason() const { return reason_; }

 private:
  std::filesystem::path path_;
  std::string reason_;
};

// Calls `write` with a stream on memory, then writes that to the temporary file and
// renames it to `path`. Throws WriteError if the file cannot be written; an exception
// from `write` propagates and nothing is written.
void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(std::ostream&)>& write);
void write_file_atomically(const std::filesystem::path& path, std::string_view contents);

// The temporary name used for `path` by this process (for writers that insist on a file
// name, e.g. gnuplot): write there, then call commit_temporary(path), which renames it
// (or removes it and throws WriteError).
std::filesystem::path temporary_path_for(const std::filesystem::path& path);
void commit_temporary(const std::filesystem::path& path);

}  // namespace cellbreak
