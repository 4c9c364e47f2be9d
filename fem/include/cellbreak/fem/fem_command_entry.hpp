// The entry points of `cellbreak fem`, exported by the FEM module (libcellbreak_fem_module.so,
// beside the executable). The executable loads the module only when `cellbreak fem` runs, so
// every other subcommand starts without loading deal.II, PETSc, MPI and their ~200 shared
// libraries (about 0.5 s per process: a campaign starts two processes per DEM run, the test
// suite a thousand). Plain C++ types only: no deal.II in this header.
#pragma once

#include <string>

#include "cellbreak/fem/fem_parameters.hpp"
#include "cellbreak/meshes/sample.hpp"

namespace cellbreak::fem {

struct FemCommandEntry {
  // The options were checked (fem::validate, in the executable) before the module loads.
  // The Brazilian test under MPI (the session opens and closes inside): the result files in
  // `output`, the summary line on rank 0; returns the exit status (0, or 3 when Newton failed
  // at the smallest step or the state became non-finite).
  int (*run)(const meshes::Sample& sample, const FemParameters& parameters,
             const std::string& output, const std::string& sample_path);
};

}  // namespace cellbreak::fem

// The module's one exported symbol.
extern "C" const cellbreak::fem::FemCommandEntry* cellbreak_fem_command_entry();
