// Output files are written whole or not at all: write_file_atomically() writes to
// "<path>.tmp.<pid>" in the same directory, flushes, and renames over <path>, so a run
// killed mid-write never leaves a half file (rename is atomic on POSIX file systems).
#pragma once

#include <filesystem>
#include <functional>
#include <ostream>
#include <string_view>

namespace cellbreak {

// Calls `write` with a stream on the temporary file, then renames it to `path`.
// Throws std::runtime_error naming the path if the file cannot be written.
void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(std::ostream&)>& write);
void write_file_atomically(const std::filesystem::path& path, std::string_view contents);

// The temporary name used for `path` by this process (for writers such as VTK's that
// insist on a file name): write there, then call commit_temporary(path).
std::filesystem::path temporary_path_for(const std::filesystem::path& path);
void commit_temporary(const std::filesystem::path& path);

}  // namespace cellbreak
