// What `cellbreak limit` writes (docs/limit.md): result.json in the "cellbreak-limit" format
// (meshes/limit_result.hpp) and the collapse mechanism as ParaView files, the interfaces .vtp
// in the arrays both methods write (state 1 where a bond point moves in the mechanism, i.e. is
// at a cap; f_n, f_t the LP's statically admissible forces per unit length; w/Gc 0), one segment
// per bond point (from its vertex to the edge's middle), with vtk/limit.pvd beside it.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "cellbreak/limit/limit_load.hpp"
#include "cellbreak/meshes/limit_result.hpp"
#include "cellbreak/meshes/sample.hpp"

namespace cellbreak::limit {

// Where the contact set came from, for the record.
struct ContactOrigin {
  std::string source = "initial";  // or "result"
  double gap = 0.0;
  std::string result;  // the result.json given with --contacts
};

meshes::LimitResult make_limit_result(const meshes::Sample& sample, const std::string& sample_path,
                                      const LimitProblem& problem, const LimitSolution& solution,
                                      const ContactOrigin& origin);

// result.json, vtk/interfaces_0000.vtp and vtk/limit.pvd in `dir` (which must exist).
void write_limit_files(const meshes::Sample& sample, const LimitSolution& solution,
                       meshes::LimitResult result, const std::filesystem::path& dir);

}  // namespace cellbreak::limit
