#include "root_direct_solver.hpp"

#include <deal.II/base/mpi.h>
#include <petscmat.h>

#include <stdexcept>
#include <string>

namespace cellbreak::fem {

using namespace dealii;

std::vector<types::global_dof_index> partition_independent_order(const DoFHandler<2>& dof_handler) {
  const auto invalid = numbers::invalid_dof_index;
  std::vector<types::global_dof_index> seen(dof_handler.n_dofs(), invalid);
  std::vector<types::global_dof_index> order;
  order.reserve(dof_handler.n_dofs());
  std::vector<types::global_dof_index> dofs(dof_handler.get_fe().n_dofs_per_cell());
  for (const auto& cell : dof_handler.active_cell_iterators()) {
    cell->get_dof_indices(dofs);
    for (const auto d : dofs)
      if (seen[d] == invalid) {
        seen[d] = order.size();
        order.push_back(d);
      }
  }
  return order;
}

RootDirectSolver::RootDirectSolver(std::vector<types::global_dof_index> order, MPI_Comm comm)
    : dof_at_(std::move(order)),
      canonical_(dof_at_.size(), numbers::invalid_dof_index),
      comm_(comm),
      root_(Utilities::MPI::this_mpi_process(comm) == 0) {
  for (std::size_t c = 0; c < dof_at_.size(); ++c) canonical_[dof_at_[c]] = c;
}

void RootDirectSolver::reinit(const DynamicSparsityPattern& pattern) {
  mumps_.reset();  // a new matrix object: a new factorisation
  stale_ = true;
  if (!root_) return;
  DynamicSparsityPattern renumbered(pattern.n_rows());
  for (auto entry = pattern.begin(); entry != pattern.end(); ++entry)
    renumbered.add(canonical_[entry->row()], canonical_[entry->column()]);
  matrix_.reinit(renumbered);
}

void RootDirectSolver::gather(const PETScWrappers::MPI::SparseMatrix& tangent,
                              const AffineConstraints<double>& constraints,
                              double constrained_diagonal) {
  const PetscInt n = static_cast<PetscInt>(dof_at_.size());
  IS rows = nullptr;
  ISCreateStride(PETSC_COMM_SELF, root_ ? n : 0, 0, 1, &rows);
  Mat* whole = nullptr;
  const PetscInt count = root_ ? 1 : 0;
  const PetscErrorCode error = MatCreateSubMatrices(static_cast<Mat>(tangent), count, &rows, &rows,
                                                    MAT_INITIAL_MATRIX, &whole);
  ISDestroy(&rows);
  if (error != 0) throw std::runtime_error("fem: PETSc could not gather the tangent on rank 0");
  if (root_) {
    std::vector<types::global_dof_index> columns;
    std::vector<PetscScalar> values;
    for (PetscInt r = 0; r < n; ++r) {
      PetscInt length = 0;
      const PetscInt* cols = nullptr;
      const PetscScalar* vals = nullptr;
      MatGetRow(whole[0], r, &length, &cols, &vals);
      columns.resize(static_cast<std::size_t>(length));
      values.assign(vals, vals + length);
      for (PetscInt j = 0; j < length; ++j)
        columns[static_cast<std::size_t>(j)] = canonical_[static_cast<std::size_t>(cols[j])];
      MatRestoreRow(whole[0], r, &length, &cols, &vals);
      matrix_.set(canonical_[static_cast<std::size_t>(r)], columns, values, false);
    }
    matrix_.compress(VectorOperation::insert);
    for (PetscInt r = 0; r < n; ++r)
      if (constraints.is_constrained(static_cast<types::global_dof_index>(r))) {
        const auto c = canonical_[static_cast<std::size_t>(r)];
        matrix_.set(c, c, constrained_diagonal);
      }
    matrix_.compress(VectorOperation::insert);
  }
  MatDestroySubMatrices(count, &whole);
  stale_ = false;
}

// PETSc refactors only when the matrix changed, so the second (bordering) solve of a Newton
// iteration reuses the factorisation. A failure on rank 0 is broadcast so that no rank waits.
void RootDirectSolver::solve(const PETScWrappers::MPI::SparseMatrix& tangent,
                             const AffineConstraints<double>& constraints,
                             double constrained_diagonal, const Vector<double>& rhs,
                             Vector<double>& solution) {
  if (stale_) gather(tangent, constraints, constrained_diagonal);
  const auto n = static_cast<types::global_dof_index>(dof_at_.size());
  std::vector<double> x_canonical(n, 0.0);
  int failed = 0;
  std::string message;
  if (root_) {
    try {
      if (!mumps_)
        mumps_ = std::make_unique<PETScWrappers::SparseDirectMUMPS>(control_, PETSC_COMM_SELF);
      PETScWrappers::MPI::Vector b(PETSC_COMM_SELF, n, n);
      PETScWrappers::MPI::Vector x(PETSC_COMM_SELF, n, n);
      for (types::global_dof_index c = 0; c < n; ++c) b(c) = rhs[dof_at_[c]];
      b.compress(VectorOperation::insert);
      mumps_->solve(matrix_, x, b);
      for (types::global_dof_index c = 0; c < n; ++c) x_canonical[c] = x(c);
    } catch (const std::exception& e) {
      failed = 1;
      message = e.what();
    }
  }
  MPI_Bcast(&failed, 1, MPI_INT, 0, comm_);
  if (failed != 0) {
    const auto newline = message.find('\n');
    throw std::runtime_error("fem: MUMPS failed on the tangent" +
                             (message.empty() ? std::string() : ": " + message.substr(0, newline)));
  }
  MPI_Bcast(x_canonical.data(), static_cast<int>(n), MPI_DOUBLE, 0, comm_);
  solution.reinit(n);
  for (types::global_dof_index c = 0; c < n; ++c) solution[dof_at_[c]] = x_canonical[c];
}

}  // namespace cellbreak::fem
