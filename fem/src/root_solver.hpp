// The linear solve of the tangent, made so that any number of MPI ranks repeats the serial
// run bit for bit: the distributed tangent is gathered whole on rank 0, renumbered in an
// order that does not depend on the partition, solved there on PETSC_COMM_SELF (factored by
// MUMPS, or CG preconditioned by BoomerAMG), and the solution broadcast to every rank.
// Vectors are full (every rank holds every entry) in deal.II's numbering. Why: docs/fem.md,
// "Linear solves and MPI".
#pragma once

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/petsc_precondition.h>
#include <deal.II/lac/petsc_solver.h>
#include <deal.II/lac/petsc_sparse_matrix.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/sparsity_pattern.h>
#include <deal.II/lac/vector.h>

#include <memory>
#include <vector>

#include "rigid_grains.hpp"

namespace cellbreak::fem {

// The dofs in order of first appearance over the active cells in triangulation order: the
// same for every partition of a parallel::shared::Triangulation, whose DoFHandler numbers
// the dofs rank by rank.
std::vector<dealii::types::global_dof_index> partition_independent_order(
    const dealii::DoFHandler<2>& dof_handler);

class RootSolver {
 public:
  enum class Method { kMumps, kCgAmg };
  RootSolver(Method method, std::vector<dealii::types::global_dof_index> order, MPI_Comm comm);

  // Rigid grains: the solves are made on P^T K P (rigid_grains.hpp), the right-hand side
  // projected and the solution expanded; a grain with a constrained dof is held (all its dofs
  // are then constrained, by the model). Call before reinit().
  void use_rigid_grains(const RigidGrains* rigid) { rigid_ = rigid; }
  // A new matrix layout (the pattern of the distributed tangent, deal.II numbering).
  void reinit(const dealii::DynamicSparsityPattern& pattern);
  // The tangent changed: the next solve gathers it again (and factors it, or builds a new
  // AMG hierarchy). Until then every solve reuses the factorisation or hierarchy: the
  // bordering solve of the same iteration, and the next iterations and load steps.
  void tangent_changed() { stale_ = true; }
  // Gathers made for a solve: MUMPS factorisations, or BoomerAMG hierarchies.
  long factorizations() const { return factorizations_; }
  // Collective. Rows of constrained dofs get `constrained_diagonal`: deal.II puts a local
  // average there, which is not on the assembly grid and so would depend on the partition.
  // Returns the CG iterations (0 for MUMPS); throws std::runtime_error on every rank when
  // the solve failed on rank 0.
  long solve(const dealii::PETScWrappers::MPI::SparseMatrix& tangent,
             const dealii::AffineConstraints<double>& constraints, double constrained_diagonal,
             const dealii::Vector<double>& rhs, dealii::Vector<double>& solution);

 private:
  void gather(const dealii::PETScWrappers::MPI::SparseMatrix& tangent,
              const dealii::AffineConstraints<double>& constraints, double constrained_diagonal);
  void project_on_root(Mat whole, const dealii::AffineConstraints<double>& constraints,
                       double constrained_diagonal);
  long solve_on_root(const dealii::PETScWrappers::MPI::Vector& b,
                     dealii::PETScWrappers::MPI::Vector& x);

  Method method_;
  std::vector<dealii::types::global_dof_index> dof_at_;     // canonical index -> dof
  std::vector<dealii::types::global_dof_index> canonical_;  // dof -> canonical index
  MPI_Comm comm_;
  bool root_ = false;
  bool stale_ = true;
  long factorizations_ = 0;
  // rank 0: the tangent, canonical numbering (rigid grains: P^T K P, by grain)
  dealii::PETScWrappers::SparseMatrix matrix_;
  const RigidGrains* rigid_ = nullptr;
  std::vector<bool> held_;                   // rigid grains: by grain
  dealii::SparsityPattern reduced_pattern_;  // rigid grains, rank 0
  dealii::SparseMatrix<double> reduced_;     // rigid grains, rank 0: P^T K P accumulated
  dealii::SolverControl control_{1, 0.0};
  std::unique_ptr<dealii::PETScWrappers::SparseDirectMUMPS> mumps_;    // rank 0
  std::unique_ptr<dealii::PETScWrappers::PreconditionBoomerAMG> amg_;  // rank 0
};

}  // namespace cellbreak::fem
