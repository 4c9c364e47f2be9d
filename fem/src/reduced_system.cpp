// The reduced system of rigid grains: its sparsity, assembly by grain, sums over the ranks,
// and the direct solve on rank 0.
#include "reduced_system.hpp"

#include <deal.II/base/mpi.h>

#include <algorithm>
#include <set>
#include <stdexcept>
#include <string>

#include "assembly_grid.hpp"

namespace cellbreak::fem {

using namespace dealii;

ReducedSystem::ReducedSystem(const RigidGrains& rigid, MPI_Comm comm)
    : rigid_(rigid),
      comm_(comm),
      root_(Utilities::MPI::this_mpi_process(comm) == 0),
      parallel_(Utilities::MPI::n_mpi_processes(comm) > 1),
      held_(rigid.n_grains, false),
      residual_(rigid.n_reduced()),
      residual_lambda_(rigid.n_reduced()) {}

void ReducedSystem::rebuild(const std::vector<FacePair>& pairs,
                            const AffineConstraints<double>& constraints) {
  const unsigned int ng = rigid_.n_grains;
  held_.assign(ng, false);
  for (types::global_dof_index d = 0; d < rigid_.grain.size(); ++d)
    if (constraints.is_constrained(d)) held_[rigid_.grain[d]] = true;
  std::vector<std::set<unsigned int>> neighbours(ng);
  for (unsigned int g = 0; g < ng; ++g) neighbours[g].insert(g);
  for (const auto& pair : pairs) {
    const unsigned int a = pair.cell0->material_id(), b = pair.cell1->material_id();
    neighbours[a].insert(b);
    neighbours[b].insert(a);
  }
  row_start_.assign(1, 0);
  column_.clear();
  for (unsigned int g = 0; g < ng; ++g)
    for (unsigned int i = 0; i < 3; ++i) {
      for (const unsigned int h : neighbours[g])
        for (unsigned int j = 0; j < 3; ++j) column_.push_back(3 * h + j);
      row_start_.push_back(column_.size());
    }
  kept_.assign(column_.size(), 0.0);
  delta_.assign(column_.size(), 0.0);
  if (root_) lu_.analyse(row_start_, column_);
  tangent_valid_ = false;
  stale_ = true;
}

std::size_t ReducedSystem::entry(std::size_t row, std::size_t column) const {
  const auto first = column_.begin() + static_cast<std::ptrdiff_t>(row_start_[row]);
  const auto last = column_.begin() + static_cast<std::ptrdiff_t>(row_start_[row + 1]);
  return static_cast<std::size_t>(std::lower_bound(first, last, column) - column_.begin());
}

void ReducedSystem::begin_assembly(Tangent mode) {
  mode_ = mode == Tangent::kUpdate && !tangent_valid_ ? Tangent::kFull : mode;
  changed_ = false;
  if (mode_ == Tangent::kFull) {
    std::fill(kept_.begin(), kept_.end(), 0.0);
    tangent_valid_ = false;  // until finish_assembly
  } else if (mode_ == Tangent::kUpdate) {
    std::fill(delta_.begin(), delta_.end(), 0.0);
  }
  residual_ = 0.0;
  residual_lambda_ = 0.0;
}

// A held grain's rows and columns are left out (its unknowns do not move).
void ReducedSystem::add_matrix(const FullMatrix<double>& k, const Indices& rows,
                               std::vector<double>& values) {
  for (unsigned int i = 0; i < rows.size(); ++i) {
    if (held_[rows[i] / 3]) continue;
    for (unsigned int j = 0; j < rows.size(); ++j)
      if (!held_[rows[j] / 3] && k(i, j) != 0.0) values[entry(rows[i], rows[j])] += k(i, j);
  }
}

void ReducedSystem::add_tangent(const FullMatrix<double>& k, const Indices& rows) {
  add_matrix(k, rows, delta_);
}

void ReducedSystem::add(const FullMatrix<double>& k, const Vector<double>& r, const Indices& rows) {
  if (with_matrix()) add_matrix(k, rows, kept_);
  for (unsigned int i = 0; i < rows.size(); ++i)
    if (!held_[rows[i] / 3]) residual_[rows[i]] += r[i];
}

void ReducedSystem::add_lambda(const Vector<double>& r, const Indices& rows) {
  for (unsigned int i = 0; i < rows.size(); ++i)
    if (!held_[rows[i] / 3]) residual_lambda_[rows[i]] += r[i];
}

// Every rank's sum is exact (grid values), hence the same whatever the order of the ranks.
void ReducedSystem::reduce(double* data, std::size_t n) const {
  if (parallel_) MPI_Allreduce(MPI_IN_PLACE, data, static_cast<int>(n), MPI_DOUBLE, MPI_SUM, comm_);
}

void ReducedSystem::finish_assembly(double grounding, double quantum) {
  if (mode_ == Tangent::kFull) {
    reduce(kept_.data(), kept_.size());
    for (unsigned int g = 0; g < rigid_.n_grains; ++g) {
      if (held_[g]) continue;
      const auto [nx, ny, sx, sy, s2] = rigid_.gram[g];
      const double block[3][3] = {{nx, 0.0, sx}, {0.0, ny, sy}, {sx, sy, s2}};
      for (unsigned int i = 0; i < 3; ++i)
        for (unsigned int j = 0; j < 3; ++j)
          if (block[i][j] != 0.0)
            kept_[entry(3 * g + i, 3 * g + j)] += on_grid(grounding * block[i][j], quantum);
    }
    tangent_valid_ = true;
    stale_ = true;
    ++full_assemblies_;
  } else if (mode_ == Tangent::kUpdate && changed_) {
    reduce(delta_.data(), delta_.size());
    for (std::size_t e = 0; e < kept_.size(); ++e) kept_[e] += delta_[e];  // exact: grid values
    stale_ = true;
    ++tangent_updates_;
  }
  reduce(residual_.data(), residual_.size());
  reduce(residual_lambda_.data(), residual_lambda_.size());
}

void ReducedSystem::factorize(double constrained_diagonal) {
  std::vector<double> values = kept_;
  for (unsigned int g = 0; g < rigid_.n_grains; ++g)
    if (held_[g])
      for (unsigned int i = 3 * g; i < 3 * g + 3; ++i) values[entry(i, i)] = constrained_diagonal;
  lu_.factorize(values);
}

// A failure on rank 0 is broadcast (with its message) so that no rank waits.
long ReducedSystem::solve(const Vector<double>& rhs, Vector<double>& solution,
                          double constrained_diagonal) {
  const unsigned int m = rigid_.n_reduced();
  std::vector<double> x(m, 0.0);
  int failed = 0;
  std::string message;
  if (root_) {
    try {
      if (stale_) {
        factorize(constrained_diagonal);
        ++factorizations_;
      }
      std::vector<double> b(rhs.begin(), rhs.end());
      for (unsigned int g = 0; g < rigid_.n_grains; ++g)
        if (held_[g]) std::fill_n(b.begin() + 3 * g, 3, 0.0);
      lu_.solve(b, x);
    } catch (const std::exception& e) {
      failed = 1;
      message = e.what();
      message = message.substr(0, message.find('\n'));
    }
  }
  if (parallel_) {
    MPI_Bcast(&failed, 1, MPI_INT, 0, comm_);
    if (failed != 0) {
      int length = static_cast<int>(message.size());
      MPI_Bcast(&length, 1, MPI_INT, 0, comm_);
      message.resize(static_cast<std::size_t>(length));
      MPI_Bcast(message.data(), length, MPI_CHAR, 0, comm_);
    }
  }
  if (failed != 0)
    throw std::runtime_error("fem: KLU failed on the rigid grains' tangent" +
                             (message.empty() ? std::string() : ": " + message));
  if (!root_ && stale_) ++factorizations_;
  stale_ = false;
  if (parallel_) MPI_Bcast(x.data(), static_cast<int>(m), MPI_DOUBLE, 0, comm_);
  solution.reinit(rigid_.grain.size());
  expand(rigid_, x, solution);
  return 0;
}

}  // namespace cellbreak::fem
