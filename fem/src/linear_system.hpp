// The global system of a Newton iteration (private to fem/): the distributed tangent, the
// residual and its derivative in the load parameter (dF/dlambda), both also gathered whole
// on every rank, the constraints (fixed and driven edges), the sparsity of cells plus
// interface pairs, and the partition-independent linear solve (root_solver.hpp). The
// tangent is kept between assemblies: a full assembly, or an update that adds only the
// (new - old) local matrices of the terms whose tangent changed (exact on the assembly
// grid), and the solver refactors only after the matrix changed (docs/fem.md, "Reuse of the
// factorisation").
#pragma once

#include <deal.II/base/index_set.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/petsc_sparse_matrix.h>
#include <deal.II/lac/petsc_vector.h>
#include <deal.II/lac/vector.h>

#include <memory>
#include <string>
#include <vector>

#include "face_pairs.hpp"
#include "rigid_grains.hpp"
#include "root_solver.hpp"

namespace cellbreak::fem {

// The assembly grid of this system (assembly_grid.hpp): the quanta local contributions are
// rounded to before they are added.
struct AssemblyGrid {
  double force = 1.0;      // residuals, N
  double stiffness = 1.0;  // tangent, N/m (also dF/dlambda, N per m of platen displacement)
};

class LinearSystem {
 public:
  LinearSystem(const dealii::DoFHandler<2>& dof_handler, RootSolver::Method method, MPI_Comm comm);

  // Rigid grains (rigid_grains.hpp): the solves are made on the projected system and the
  // residual norm is that of P^T r. Call before rebuild(); `rigid` outlives the system.
  void use_rigid_grains(const RigidGrains* rigid) {
    rigid_ = rigid;
    solver_.use_rigid_grains(rigid);
  }

  dealii::AffineConstraints<double>& constraints() { return constraints_; }
  const dealii::AffineConstraints<double>& constraints() const { return constraints_; }
  // After the constraints changed: the sparsity (every cell's block plus, for each face
  // pair, the coupling of its two cells, which deal.II does not know about) and the matrix.
  void rebuild(const std::vector<FacePair>& pairs);

  // What an assembly does to the tangent: nothing (residuals only), a full assembly (zero,
  // add every local matrix), or an update of the matrix kept from the last assemblies
  // (add_tangent of the changes only).
  enum class Tangent { kKeep, kFull, kUpdate };
  // An assembly: zero the residuals (and the tangent if kFull), add the (rounded) local
  // contributions, finish.
  void begin_assembly(Tangent mode);
  // Full local matrices go into the tangent (kFull); with kUpdate the terms add changes.
  bool with_matrix() const { return mode_ == Tangent::kFull; }
  bool updates_matrix() const { return mode_ == Tangent::kUpdate; }
  // The matrix holds an assembled tangent that an update may start from (false after
  // rebuild(), invalidate_tangent(), and before the first full assembly).
  bool tangent_valid() const { return tangent_valid_; }
  void invalidate_tangent() { tangent_valid_ = false; }
  // kUpdate: a change of the tangent (a local matrix difference on the grid, matrix only).
  void add_tangent(const dealii::FullMatrix<double>& k,
                   const std::vector<dealii::types::global_dof_index>& dofs);
  // kUpdate: some term's tangent changed. Called alike on every rank (the interface and
  // platen states are replicated), so that every rank takes part in the compress.
  void note_tangent_change() { changed_ = true; }
  void add(const dealii::FullMatrix<double>& k, const dealii::Vector<double>& r,
           const std::vector<dealii::types::global_dof_index>& dofs);
  void add(const dealii::Vector<double>& r,
           const std::vector<dealii::types::global_dof_index>& dofs);
  void add_lambda(const dealii::Vector<double>& r,
                  const std::vector<dealii::types::global_dof_index>& dofs);
  // `grounding` (on the grid) is added to the tangent's diagonal only (floating fragments).
  void finish_assembly(double grounding);

  const dealii::Vector<double>& residual() const { return residual_full_; }
  const dealii::Vector<double>& residual_lambda() const { return residual_lambda_full_; }
  // In the partition-independent order, so that every rank count takes the same decisions.
  // Rigid grains: the norm of P^T r (the equilibrium of each grain's forces and moment).
  double residual_norm() const;

  // The partition-independent dof order (root_solver.hpp).
  const std::vector<dealii::types::global_dof_index>& dof_order() const { return dof_order_; }
  long full_assemblies() const { return full_assemblies_; }
  long tangent_updates() const { return tangent_updates_; }  // kUpdate assemblies with a change
  long factorizations() const { return solver_.factorizations(); }

  // Collective: solution = tangent^-1 rhs, full vectors; constrained entries set to zero.
  // Rows of constrained dofs get `constrained_diagonal`. Returns the CG iterations (0 direct).
  long solve(const dealii::Vector<double>& rhs, dealii::Vector<double>& solution,
             double constrained_diagonal);

 private:
  void gather(const dealii::PETScWrappers::MPI::Vector& v, dealii::Vector<double>& full);

  const dealii::DoFHandler<2>& dof_handler_;
  MPI_Comm comm_;
  dealii::IndexSet owned_;
  dealii::AffineConstraints<double> constraints_;
  dealii::PETScWrappers::MPI::SparseMatrix matrix_;
  dealii::PETScWrappers::MPI::Vector residual_;
  dealii::PETScWrappers::MPI::Vector residual_lambda_;
  dealii::Vector<double> residual_full_;  // replicated on every rank, deal.II numbering
  dealii::Vector<double> residual_lambda_full_;
  dealii::PETScWrappers::MPI::Vector ghosted_;              // gather(): owned + all others
  std::vector<dealii::types::global_dof_index> all_dofs_;   // 0 .. n_dofs - 1
  std::vector<dealii::types::global_dof_index> dof_order_;  // partition-independent
  RootSolver solver_;
  const RigidGrains* rigid_ = nullptr;
  Tangent mode_ = Tangent::kKeep;
  bool changed_ = false;
  bool tangent_valid_ = false;
  long full_assemblies_ = 0;
  long tangent_updates_ = 0;
};

}  // namespace cellbreak::fem
