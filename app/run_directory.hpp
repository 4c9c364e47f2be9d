// The output paths of every subcommand, checked before anything runs (docs/cli.md, *Output
// paths*), and the ownership of a run directory.
//
// A run directory (`cellbreak dem|fem SAMPLE -o DIR`) is owned by one run: one method on
// one sample. claim_run_directory() first takes DIR's owner lock (DirectoryLock: a second
// run of any method into DIR while the first runs is refused, and a killed run leaves no
// lock that counts), then checks DIR and
//  - accepts a missing or empty directory, or one holding none of a run's files
//    (result.json, curve.csv, vtk/, local_problem_*.txt): other files are left alone;
//  - accepts a directory holding a result of the same method and sample (a re-run) and
//    removes that run's files, so no frame of the earlier run survives beside the new;
//  - refuses (InputError on -o, exit 2) a directory holding a result of another sample or
//    method, or the files of an unfinished run, unless `overwrite`, which removes the
//    run files first. `overwrite` never takes a directory from a live run.
// It then checks that DIR can be written. The claim holds the lock until it is destroyed
// (the end of the run, however it ends). On a refusal nothing is left behind: directories
// the check created and its probe file are removed.
// With `dry_run`, the same checks are made and nothing is removed, created or locked.
#pragma once

#include <filesystem>
#include <string>

#include "cellbreak/meshes/directory_lock.hpp"
#include "cellbreak/meshes/sample.hpp"

namespace cellbreak::app {

// Held by a run for its whole life.
struct RunDirectoryClaim {
  DirectoryLock lock;
};

[[nodiscard]] RunDirectoryClaim claim_run_directory(const std::filesystem::path& dir,
                                                    const std::string& method,
                                                    const meshes::Sample& sample, bool overwrite,
                                                    bool dry_run);

// An output directory given by `option` (e.g. "-o", "--csv-dir"): not empty, not a file,
// creatable and writable. Without `dry_run` it is created (and kept); with it, nothing is
// created: its nearest existing ancestor must be a writable directory on a file system
// with space left. InputError naming the option and the path otherwise.
void check_output_directory(const std::filesystem::path& dir, const std::string& option,
                            bool dry_run);

// An output file given by `option`: not empty, not a directory, in a directory that
// check_output_directory() accepts.
void check_output_file(const std::filesystem::path& file, const std::string& option, bool dry_run);

}  // namespace cellbreak::app
