// MPI and PETSc for the process lifetime (fem_runs.hpp).
#include <deal.II/base/mpi.h>
#include <petscsys.h>

#include "cellbreak/fem/fem_runs.hpp"

namespace cellbreak::fem {

using namespace dealii;

struct MpiSession::Impl {
  int argc = 1;
  char name[16] = "cellbreak";
  char* argv_storage[2] = {name, nullptr};
  char** argv = argv_storage;
  // One thread: the machines are shared and MPI gives the parallelism.
  Utilities::MPI::MPI_InitFinalize mpi{argc, argv, 1};
};

MpiSession::MpiSession() : impl_(std::make_unique<Impl>()) {
  // PETSc's default handler prints its own "[0]PETSC ERROR:" lines for every error; the
  // error still reaches deal.II as ExcPETScError, which `cellbreak fem` reports as one line.
  PetscPushErrorHandler(PetscIgnoreErrorHandler, nullptr);
}
MpiSession::~MpiSession() = default;
int MpiSession::rank() const {
  return static_cast<int>(Utilities::MPI::this_mpi_process(MPI_COMM_WORLD));
}
int MpiSession::size() const {
  return static_cast<int>(Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD));
}

}  // namespace cellbreak::fem
