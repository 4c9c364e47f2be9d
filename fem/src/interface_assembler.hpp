// The interface terms of the model (private to fem/): the bond law at every matched
// quadrature point of the face pairs (implicit or IMPL-EX), its residual and consistent
// tangent, the committed state, and the one aggregation of the point states over a bond or
// one face pair of it (InterfaceTally) from which the bond results, bond states, interface
// segments and totals are all taken.
#pragma once

#include <deal.II/lac/vector.h>

#include <array>
#include <cstddef>
#include <vector>

#include "cellbreak/fem/interface_law.hpp"
#include "cellbreak/meshes/result.hpp"
#include "cellbreak/meshes/sample.hpp"
#include "cellbreak/meshes/vtk_output.hpp"
#include "cohesive_model.hpp"
#include "discretisation.hpp"
#include "face_pairs.hpp"
#include "linear_system.hpp"
#include "reduced_system.hpp"
#include "rigid_points.hpp"

namespace cellbreak::fem {

// Sums over the interface points of a bond (or of one face pair of it), reference lengths.
struct InterfaceTally {
  int points = 0;
  int broken = 0;    // broken points
  int yielding = 0;  // unbroken points with w > 0
  double length = 0.0;
  double w = 0.0;           // integral of w, J/m
  meshes::Vec2 force_on_j;  // force on side 1 (cell_j) by side 0 (cell_i), N
  // Broken when every point is; yielding when any point is broken or has dissipated.
  meshes::BondStateKind state() const;
};

// The tangent of one point as it enters the matrix, d(sigma, tau) / d(jump_n, jump_t) row by
// row (with the symmetric-tangent simplification applied).
using PointTangent = std::array<double, 4>;

class InterfaceTerms {
 public:
  InterfaceTerms(std::vector<FacePair> pairs, InterfacePoints points, const InterfaceLaw& law,
                 bool implex, bool symmetric_tangent);

  const std::vector<FacePair>& pairs() const { return pairs_; }
  // IMPL-EX only, the corrector of --integration implex-corrected: while on, the points that
  // the current trial (the converged predictor) leaves intact and before the drop take the
  // implicit return mapping with its consistent tangent; points in the drop, breaking in the
  // step or broken keep IMPL-EX (traction and friction). The set is fixed when switched on.
  void set_implicit_intact(bool on);
  // The corrector's fallback: per implicit point, how often its regime (mode, which caps are
  // active, plateau or drop) changed between consecutive trial states (`last` holds the
  // previous signatures; empty on the first call); the points that changed leave the implicit
  // set for IMPL-EX.
  void count_regime_switches(std::vector<int>& last, std::vector<int>& switches) const;
  std::size_t demote_switching_points(const std::vector<int>& switches);
  const InterfaceLaw& law() const { return law_; }

  // Every rank evaluates every point at u (the state stays replicated and identical) and adds
  // the pairs whose side-0 cell it owns. ratio: IMPL-EX extrapolation (0: none). With a
  // tangent update (LinearSystem::Tangent::kUpdate) only the pairs whose points' tangents
  // changed since the last assembly with a matrix add to it.
  void assemble(const Discretisation& d, const dealii::Vector<double>& u, double ratio,
                const AssemblyGrid& grid, LinearSystem& system);
  // Rigid grains, the reduced path: the same points, law and local terms on the grains'
  // unknowns x (the points' grains and levers in `rigid`), 6 x 6 per pair.
  void assemble(const RigidInterfacePoints& rigid, const std::vector<double>& x, double ratio,
                const AssemblyGrid& grid, ReducedSystem& system);
  // Accepts the trial state; adds the step's viscous work (J) to `viscous`.
  void commit(double& viscous);
  void restore(const std::vector<InterfacePointState>& committed,
               const std::vector<InterfacePointState>& previous);
  const std::vector<InterfacePointState>& committed() const { return committed_; }
  const std::vector<InterfacePointState>& previous() const { return previous_; }

  // The trial state aggregated per bond (index < n_bonds) or per face pair.
  std::vector<InterfaceTally> tally_by_bond(std::size_t n_bonds) const;
  std::vector<InterfaceTally> tally_by_pair() const;
  InterfaceTotals totals() const;
  // The trial state against the committed one (the step being solved).
  InterfaceStepMeasure step_measure() const;
  // One segment per face pair in current coordinates; f_n, f_t per unit length in the frame
  // of its bond.
  std::vector<meshes::InterfaceSegment> segments(const dealii::Vector<double>& u,
                                                 const std::vector<meshes::Bond>& bonds) const;

 private:
  void evaluate_points(std::size_t p, const std::vector<dealii::Vector<double>>& side0,
                       const std::vector<dealii::Vector<double>>& side1, double ratio);
  PointTangent tangent_of(const InterfaceResponse& response) const;
  // The one loop of both assemblies: Kinematics gives the points' displacements, the jump's
  // shape functions and the unknowns' indices (interface_assembler.cpp), System is
  // LinearSystem or ReducedSystem.
  template <typename Kinematics, typename System>
  void assemble_pairs(Kinematics& kinematics, double ratio, const AssemblyGrid& grid,
                      System& system);
  void add_integration_error(std::size_t k, InterfaceStepMeasure& m) const;
  template <typename GroupOf>
  std::vector<InterfaceTally> tally(std::size_t n_groups, GroupOf group_of) const;

  std::vector<FacePair> pairs_;
  InterfacePoints points_;
  InterfaceLaw law_;
  bool implex_ = true;
  bool implicit_intact_ = false;
  std::vector<char> implicit_point_;  // corrector: the points it integrates implicitly
  // CG needs a symmetric positive tangent: with --solver cg-amg the sliding friction's
  // coupling of the tangential force to the normal jump (non-symmetric) is left out of the
  // Newton matrix; the residual is unchanged, so converged states are too.
  bool symmetric_tangent_ = false;
  std::vector<InterfacePointState> committed_;
  std::vector<InterfacePointState> previous_;  // IMPL-EX: the step before
  std::vector<InterfaceResponse> trial_;
  std::vector<PointTangent> in_matrix_;  // the tangent of each point in the global matrix
};

}  // namespace cellbreak::fem
