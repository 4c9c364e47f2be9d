// Sparsity, assembly bookkeeping, gathers and the residual norm of the global system.
#include "linear_system.hpp"

#include <deal.II/lac/dynamic_sparsity_pattern.h>

#include <algorithm>
#include <cmath>

namespace cellbreak::fem {

using namespace dealii;

LinearSystem::LinearSystem(const DoFHandler<2>& dof_handler, RootSolver::Method method,
                           MPI_Comm comm)
    : dof_handler_(dof_handler),
      comm_(comm),
      owned_(dof_handler.locally_owned_dofs()),
      dof_order_(partition_independent_order(dof_handler)),
      solver_(method, dof_order_, comm) {
  IndexSet ghosts = complete_index_set(dof_handler.n_dofs());
  ghosts.subtract_set(owned_);
  constraints_.clear();
  constraints_.close();
  residual_.reinit(owned_, comm_);
  residual_lambda_.reinit(owned_, comm_);
  residual_full_.reinit(dof_handler.n_dofs());
  residual_lambda_full_.reinit(dof_handler.n_dofs());
  ghosted_.reinit(owned_, ghosts, comm_);
  all_dofs_.resize(dof_handler.n_dofs());
  for (std::size_t i = 0; i < all_dofs_.size(); ++i) all_dofs_[i] = i;
}

void LinearSystem::rebuild(const std::vector<FacePair>& pairs) {
  DynamicSparsityPattern pattern(dof_handler_.n_dofs());
  const unsigned int n = dof_handler_.get_fe().n_dofs_per_cell();
  std::vector<types::global_dof_index> dofs(n);
  std::vector<types::global_dof_index> both(2 * n);
  for (const auto& cell : dof_handler_.active_cell_iterators()) {
    cell->get_dof_indices(dofs);
    constraints_.add_entries_local_to_global(dofs, pattern, false);
  }
  for (const auto& pair : pairs) {
    pair.cell0->get_dof_indices(dofs);
    std::copy(dofs.begin(), dofs.end(), both.begin());
    pair.cell1->get_dof_indices(dofs);
    std::copy(dofs.begin(), dofs.end(), both.begin() + n);
    constraints_.add_entries_local_to_global(both, pattern, false);
  }
  matrix_.reinit(owned_, owned_, pattern, comm_);
  solver_.reinit(pattern);
  tangent_valid_ = false;
}

void LinearSystem::begin_assembly(Tangent mode) {
  mode_ = mode == Tangent::kUpdate && !tangent_valid_ ? Tangent::kFull : mode;
  changed_ = false;
  if (mode_ == Tangent::kFull) {
    matrix_ = 0.0;
    tangent_valid_ = false;  // until finish_assembly
  }
  residual_ = 0.0;
  residual_lambda_ = 0.0;
}

void LinearSystem::add_tangent(const FullMatrix<double>& k,
                               const std::vector<types::global_dof_index>& dofs) {
  constraints_.distribute_local_to_global(k, dofs, matrix_);
}

void LinearSystem::add(const FullMatrix<double>& k, const Vector<double>& r,
                       const std::vector<types::global_dof_index>& dofs) {
  if (with_matrix())
    constraints_.distribute_local_to_global(k, r, dofs, matrix_, residual_);
  else
    constraints_.distribute_local_to_global(r, dofs, residual_);
}

void LinearSystem::add(const Vector<double>& r, const std::vector<types::global_dof_index>& dofs) {
  constraints_.distribute_local_to_global(r, dofs, residual_);
}

void LinearSystem::add_lambda(const Vector<double>& r,
                              const std::vector<types::global_dof_index>& dofs) {
  constraints_.distribute_local_to_global(r, dofs, residual_lambda_);
}

// Constrained rows: deal.II adds a diagonal entry of its own with each local matrix, which
// an update changes too; the gather on rank 0 overwrites those rows' diagonal anyway.
void LinearSystem::finish_assembly(double grounding) {
  if (mode_ == Tangent::kFull) {
    for (const auto i : owned_) matrix_.add(i, i, grounding);
    matrix_.compress(VectorOperation::add);
    solver_.tangent_changed();
    tangent_valid_ = true;
    ++full_assemblies_;
  } else if (mode_ == Tangent::kUpdate && changed_) {
    matrix_.compress(VectorOperation::add);
    solver_.tangent_changed();
    ++tangent_updates_;
  }
  residual_.compress(VectorOperation::add);
  residual_lambda_.compress(VectorOperation::add);
  gather(residual_, residual_full_);
  gather(residual_lambda_, residual_lambda_full_);
}

// Every entry on every rank (twice per assembly: the ghosted buffer and its scatter are made
// once).
void LinearSystem::gather(const PETScWrappers::MPI::Vector& v, Vector<double>& full) {
  ghosted_ = v;
  ghosted_.update_ghost_values();
  full.reinit(dof_handler_.n_dofs());
  ghosted_.extract_subvector_to(all_dofs_.begin(), all_dofs_.end(), full.begin());
}

double LinearSystem::residual_norm() const {
  double sum = 0.0;
  if (rigid_ != nullptr) {
    for (const double r : project(*rigid_, residual_full_, dof_order_)) sum += r * r;
    return std::sqrt(sum);
  }
  for (const auto d : dof_order_) sum += residual_full_[d] * residual_full_[d];
  return std::sqrt(sum);
}

long LinearSystem::solve(const Vector<double>& rhs, Vector<double>& solution,
                         double constrained_diagonal) {
  const long iterations = solver_.solve(matrix_, constraints_, constrained_diagonal, rhs, solution);
  constraints_.set_zero(solution);
  return iterations;
}

}  // namespace cellbreak::fem
