// The global system of a Newton iteration with rigid grains on the reduced path (private to
// fem/): the tangent, the residual and dF/dlambda on the grains' three unknowns each
// (rigid_grains.hpp), assembled directly from the interface pairs' 6 x 6 and the platen
// faces' 3 x 3 local contributions, and its direct solve (sparse_lu.hpp, a few thousand
// unknowns).
// It keeps LinearSystem's assembly protocol (a full assembly or an update by the changed
// terms, exact on the assembly grid), so the terms assemble into either with the same code.
// Each rank adds the contributions it owns; the sums are reduced over the ranks, exact (grid
// values), so N ranks hold the serial system bit for bit; rank 0 factors and solves, and
// broadcasts the solution. docs/fem.md, "Rigid grains".
#pragma once

#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/vector.h>
#include <mpi.h>

#include <cstddef>
#include <vector>

#include "face_pairs.hpp"
#include "linear_system.hpp"
#include "rigid_grains.hpp"
#include "sparse_lu.hpp"

namespace cellbreak::fem {

class ReducedSystem {
 public:
  using Tangent = LinearSystem::Tangent;
  using Indices = std::vector<dealii::types::global_dof_index>;

  // `rigid` outlives the system.
  ReducedSystem(const RigidGrains& rigid, MPI_Comm comm);

  // After the constraints changed: the held grains (a grain with a constrained dof: all its
  // dofs are, by the model), the sparsity (every grain's block and each face pair's coupling).
  void rebuild(const std::vector<FacePair>& pairs,
               const dealii::AffineConstraints<double>& constraints);

  // As LinearSystem's (rows are reduced indices, 3 g + 0, 1, 2).
  void begin_assembly(Tangent mode);
  bool with_matrix() const { return mode_ == Tangent::kFull; }
  bool updates_matrix() const { return mode_ == Tangent::kUpdate; }
  void invalidate_tangent() { tangent_valid_ = false; }
  void add_tangent(const dealii::FullMatrix<double>& k, const Indices& rows);
  void note_tangent_change() { changed_ = true; }
  void add(const dealii::FullMatrix<double>& k, const dealii::Vector<double>& r,
           const Indices& rows);
  void add_lambda(const dealii::Vector<double>& r, const Indices& rows);
  // `grounding` (on the grid `quantum`) times each grain's P^T P, rounded to the grid, goes
  // into the tangent only (floating fragments), as the projected path's grounded diagonal.
  void finish_assembly(double grounding, double quantum);

  const dealii::Vector<double>& residual() const { return residual_; }
  const dealii::Vector<double>& residual_lambda() const { return residual_lambda_; }
  double residual_norm() const { return residual_.l2_norm(); }

  long full_assemblies() const { return full_assemblies_; }
  long tangent_updates() const { return tangent_updates_; }
  long factorizations() const { return factorizations_; }

  // Collective: x = tangent^-1 rhs (reduced rhs, a held grain's entries ignored), expanded to
  // every dof in `solution` (a held grain's zero). A held grain's rows get
  // `constrained_diagonal`. Returns 0 (direct); throws std::runtime_error on every rank
  // when the solve failed on rank 0.
  long solve(const dealii::Vector<double>& rhs, dealii::Vector<double>& solution,
             double constrained_diagonal);

 private:
  std::size_t entry(std::size_t row, std::size_t column) const;
  void add_matrix(const dealii::FullMatrix<double>& k, const Indices& rows,
                  std::vector<double>& values);
  void reduce(double* data, std::size_t n) const;
  void factorize(double constrained_diagonal);

  const RigidGrains& rigid_;
  MPI_Comm comm_;
  bool root_ = false;
  bool parallel_ = false;
  std::vector<bool> held_;  // by grain
  // The tangent, compressed rows (reduced indices, columns sorted): kept between assemblies.
  std::vector<std::size_t> row_start_;
  std::vector<unsigned int> column_;
  std::vector<double> kept_;
  std::vector<double> delta_;  // an update's changes
  dealii::Vector<double> residual_;
  dealii::Vector<double> residual_lambda_;
  Tangent mode_ = Tangent::kKeep;
  bool changed_ = false;
  bool tangent_valid_ = false;
  bool stale_ = true;  // the factorisation is not that of the kept tangent
  long full_assemblies_ = 0;
  long tangent_updates_ = 0;
  long factorizations_ = 0;
  SparseLu lu_;  // rank 0
};

}  // namespace cellbreak::fem
