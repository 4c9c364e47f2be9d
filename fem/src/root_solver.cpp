#include "root_solver.hpp"

#include <deal.II/base/mpi.h>
#include <petscmat.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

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

RootSolver::RootSolver(Method method, std::vector<types::global_dof_index> order, MPI_Comm comm)
    : method_(method),
      dof_at_(std::move(order)),
      canonical_(dof_at_.size(), numbers::invalid_dof_index),
      comm_(comm),
      root_(Utilities::MPI::this_mpi_process(comm) == 0) {
  for (std::size_t c = 0; c < dof_at_.size(); ++c) canonical_[dof_at_[c]] = c;
}

void RootSolver::reinit(const DynamicSparsityPattern& pattern) {
  mumps_.reset();  // a new matrix object: a new factorisation or hierarchy
  amg_.reset();
  stale_ = true;
  if (!root_) return;
  if (rigid_ != nullptr) {
    const auto& r = *rigid_;
    DynamicSparsityPattern reduced(r.n_reduced());
    for (unsigned int i = 0; i < r.n_reduced(); ++i) reduced.add(i, i);
    for (auto entry = pattern.begin(); entry != pattern.end(); ++entry) {
      const auto a = entry->row(), b = entry->column();
      for (const auto i : {r.translation(a), r.rotation(a)})
        for (const auto j : {r.translation(b), r.rotation(b)}) reduced.add(i, j);
    }
    reduced_pattern_.copy_from(reduced);
    reduced_.reinit(reduced_pattern_);
    matrix_.reinit(reduced);
    return;
  }
  DynamicSparsityPattern renumbered(pattern.n_rows());
  for (auto entry = pattern.begin(); entry != pattern.end(); ++entry)
    renumbered.add(canonical_[entry->row()], canonical_[entry->column()]);
  matrix_.reinit(renumbered);
}

void RootSolver::gather(const PETScWrappers::MPI::SparseMatrix& tangent,
                        const AffineConstraints<double>& constraints, double constrained_diagonal) {
  const PetscInt n = static_cast<PetscInt>(dof_at_.size());
  IS rows = nullptr;
  ISCreateStride(PETSC_COMM_SELF, root_ ? n : 0, 0, 1, &rows);
  Mat* whole = nullptr;
  const PetscInt count = root_ ? 1 : 0;
  const PetscErrorCode error = MatCreateSubMatrices(static_cast<Mat>(tangent), count, &rows, &rows,
                                                    MAT_INITIAL_MATRIX, &whole);
  ISDestroy(&rows);
  if (error != 0) throw std::runtime_error("fem: PETSc could not gather the tangent on rank 0");
  if (root_ && rigid_ != nullptr) project_on_root(whole[0], constraints, constrained_diagonal);
  if (root_ && rigid_ == nullptr) {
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
  amg_.reset();  // one hierarchy per gathered tangent
  stale_ = false;
}

// P^T K P, each row's entries taken in the canonical order of their columns, so that the sums
// (whose products with the levers are not on the assembly grid) do not depend on the
// partition. Entries of constrained dofs are left out; a held grain gets the constrained
// diagonal on its three unknowns.
void RootSolver::project_on_root(Mat whole, const AffineConstraints<double>& constraints,
                                 double constrained_diagonal) {
  const auto& r = *rigid_;
  reduced_ = 0.0;
  held_.assign(r.n_grains, false);
  std::vector<std::pair<types::global_dof_index, double>> row;
  for (types::global_dof_index c = 0; c < dof_at_.size(); ++c) {
    const auto a = dof_at_[c];
    if (constraints.is_constrained(a)) {
      held_[r.grain[a]] = true;
      continue;
    }
    PetscInt length = 0;
    const PetscInt* cols = nullptr;
    const PetscScalar* vals = nullptr;
    MatGetRow(whole, static_cast<PetscInt>(a), &length, &cols, &vals);
    row.clear();
    for (PetscInt j = 0; j < length; ++j) {
      const auto b = static_cast<types::global_dof_index>(cols[j]);
      if (vals[j] != 0.0 && !constraints.is_constrained(b))
        row.emplace_back(canonical_[b], vals[j]);
    }
    MatRestoreRow(whole, static_cast<PetscInt>(a), &length, &cols, &vals);
    std::sort(row.begin(), row.end());
    const auto ta = r.translation(a), ra = r.rotation(a);
    const double la = r.lever[a];
    for (const auto& [cb, k] : row) {
      const auto b = dof_at_[cb];
      const auto tb = r.translation(b), rb = r.rotation(b);
      const double kb = k * r.lever[b];
      reduced_.add(ta, tb, k);
      reduced_.add(ta, rb, kb);
      reduced_.add(ra, tb, la * k);
      reduced_.add(ra, rb, la * kb);
    }
  }
  for (unsigned int g = 0; g < r.n_grains; ++g)
    if (held_[g])
      for (unsigned int i = 3 * g; i < 3 * g + 3; ++i) {
        for (auto e = reduced_.begin(i); e != reduced_.end(i); ++e) e->value() = 0.0;
        reduced_.set(i, i, constrained_diagonal);
      }
  std::vector<types::global_dof_index> columns;
  std::vector<double> values;
  for (unsigned int i = 0; i < r.n_reduced(); ++i) {
    columns.clear();
    values.clear();
    for (auto e = reduced_.begin(i); e != reduced_.end(i); ++e) {
      columns.push_back(e->column());
      values.push_back(e->value());
    }
    matrix_.set(i, columns, values, false);
  }
  matrix_.compress(VectorOperation::insert);
}

// MUMPS: PETSc refactors only when the matrix changed (a gather), so every solve between two
// gathers reuses the factorisation. CG: relative to the first residual in PETSc's
// (preconditioned) norm; an absolute tolerance in force units would be compared with the
// preconditioned residual, which is a displacement. Newton absorbs the inexact solve.
long RootSolver::solve_on_root(const PETScWrappers::MPI::Vector& b, PETScWrappers::MPI::Vector& x) {
  if (method_ == Method::kMumps) {
    if (!mumps_)
      mumps_ = std::make_unique<PETScWrappers::SparseDirectMUMPS>(control_, PETSC_COMM_SELF);
    mumps_->solve(matrix_, x, b);
    return 0;
  }
  if (!amg_) {
    PETScWrappers::PreconditionBoomerAMG::AdditionalData data;
    data.symmetric_operator = true;
    amg_ = std::make_unique<PETScWrappers::PreconditionBoomerAMG>(matrix_, data);
  }
  ReductionControl control(5000, 1e-300, 1e-8);
  PETScWrappers::SolverCG cg(control, PETSC_COMM_SELF);
  try {
    cg.solve(matrix_, x, b, *amg_);
  } catch (const SolverControl::NoConvergence& e) {
    // deal.II's message spans a screen; the CLI reports input and solver errors in one line.
    throw std::runtime_error("CG + BoomerAMG did not converge in " + std::to_string(e.last_step) +
                             " iterations (residual " + std::to_string(e.last_residual) +
                             "); use --solver mumps");
  }
  return static_cast<long>(control.last_step());
}

// A failure on rank 0 is broadcast (with its message) so that no rank waits. Rigid grains:
// the right-hand side projected (P^T b, a held grain's unknowns zero), the solution expanded.
long RootSolver::solve(const PETScWrappers::MPI::SparseMatrix& tangent,
                       const AffineConstraints<double>& constraints, double constrained_diagonal,
                       const Vector<double>& rhs, Vector<double>& solution) {
  if (stale_) {
    gather(tangent, constraints, constrained_diagonal);
    ++factorizations_;
  }
  const auto n = static_cast<types::global_dof_index>(dof_at_.size());
  const auto m = rigid_ != nullptr ? static_cast<types::global_dof_index>(rigid_->n_reduced()) : n;
  std::vector<double> x_values(m, 0.0);
  long status[2] = {0, 0};  // failed, iterations
  std::string message;
  if (root_) {
    try {
      std::vector<double> b_values(m, 0.0);
      if (rigid_ != nullptr) {
        b_values = project(*rigid_, rhs, dof_at_);
        for (unsigned int g = 0; g < rigid_->n_grains; ++g)
          if (held_[g]) std::fill_n(b_values.begin() + 3 * g, 3, 0.0);
      } else {
        for (types::global_dof_index c = 0; c < n; ++c) b_values[c] = rhs[dof_at_[c]];
      }
      PETScWrappers::MPI::Vector b(PETSC_COMM_SELF, m, m);
      PETScWrappers::MPI::Vector x(PETSC_COMM_SELF, m, m);
      for (types::global_dof_index c = 0; c < m; ++c) b(c) = b_values[c];
      b.compress(VectorOperation::insert);
      status[1] = solve_on_root(b, x);
      for (types::global_dof_index c = 0; c < m; ++c) x_values[c] = x(c);
    } catch (const std::exception& e) {
      status[0] = 1;
      message = e.what();
      message = message.substr(0, message.find('\n'));
    }
  }
  MPI_Bcast(status, 2, MPI_LONG, 0, comm_);
  if (status[0] != 0) {
    int length = static_cast<int>(message.size());
    MPI_Bcast(&length, 1, MPI_INT, 0, comm_);
    message.resize(static_cast<std::size_t>(length));
    MPI_Bcast(message.data(), length, MPI_CHAR, 0, comm_);
    if (method_ == Method::kMumps)
      throw std::runtime_error("fem: MUMPS failed on the tangent" +
                               (message.empty() ? std::string() : ": " + message));
    throw std::runtime_error("fem: " + message);
  }
  MPI_Bcast(x_values.data(), static_cast<int>(m), MPI_DOUBLE, 0, comm_);
  solution.reinit(n);
  if (rigid_ != nullptr)
    expand(*rigid_, x_values, solution);
  else
    for (types::global_dof_index c = 0; c < n; ++c) solution[dof_at_[c]] = x_values[c];
  return status[1];
}

}  // namespace cellbreak::fem
