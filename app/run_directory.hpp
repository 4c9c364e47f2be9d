// A run directory (`cellbreak dem|fem SAMPLE -o DIR`) is owned by one run: one method on
// one sample. Before a run starts, claim_run_directory() checks DIR and
//  - accepts a missing or empty directory, or one holding none of a run's files
//    (result.json, curve.csv, vtk/, local_problem_*.txt): other files are left alone;
//  - accepts a directory holding a result of the same method and sample (a re-run) and
//    removes that run's files, so no frame of the earlier run survives beside the new;
//  - refuses (InputError on -o, exit 2) a directory holding a result of another sample or
//    method, or the files of an unfinished run, unless `overwrite`, which removes the
//    run files first.
// It then checks that DIR can be created and written (an unwritable -o is bad input).
// With `dry_run`, nothing is removed or created.
#pragma once

#include <filesystem>
#include <string>

#include "cellbreak/meshes/sample.hpp"

namespace cellbreak::app {

void claim_run_directory(const std::filesystem::path& dir, const std::string& method,
                         const meshes::Sample& sample, bool overwrite, bool dry_run);

// Creates `dir` if needed and checks a file can be written there; InputError on -o.
void require_writable_directory(const std::filesystem::path& dir);

}  // namespace cellbreak::app
