// The state of the cohesive model behind CohesiveModel's pimpl (private to fem/): the
// discretisation, the terms, the linear system, the loading and the committed and trial
// states. Shared by the model's load path (cohesive_model.cpp) and its read-only queries and
// outputs (cohesive_model_state.cpp).
#pragma once

#include <deal.II/base/mpi.h>
#include <deal.II/lac/vector.h>

#include <cmath>
#include <memory>
#include <utility>
#include <vector>

#include "assembly_grid.hpp"
#include "bulk_elasticity.hpp"
#include "cohesive_model.hpp"
#include "discretisation.hpp"
#include "face_pairs.hpp"
#include "interface_assembler.hpp"
#include "linear_system.hpp"
#include "platen_contact.hpp"
#include "reduced_system.hpp"
#include "rigid_grains.hpp"
#include "rigid_points.hpp"

namespace cellbreak::fem {

using dealii::Vector;
using dealii::types::global_dof_index;

struct CohesiveModel::Impl {
  explicit Impl(const ModelSetup& setup);

  void setup_system(const ModelSetup& setup);
  void rebuild_system();  // after the constraints changed
  void assemble_system(bool with_matrix);
  void assemble_reduced(LinearSystem::Tangent mode, double ratio);
  void solve(const Vector<double>& rhs, Vector<double>& solution);
  // The system Newton works on: the reduced one (rigid grains' reduced path) or the global.
  const Vector<double>& residual() const {
    return reduced ? reduced->residual() : system.residual();
  }
  const Vector<double>& residual_lambda() const {
    return reduced ? reduced->residual_lambda() : system.residual_lambda();
  }
  double residual_norm() const {
    return reduced ? reduced->residual_norm() : system.residual_norm();
  }
  void invalidate_tangent() {
    system.invalidate_tangent();
    if (reduced) reduced->invalidate_tangent();
  }
  NewtonReport newton(bool lateral, double expansion, int max_solves, bool accept_start);
  NewtonReport load_step(bool lateral, double expansion);
  void apply_edge_values();
  bool residual_ok(double norm) const {
    return std::isfinite(norm) && norm <= parameters.newton_tolerance * force_scale;
  }

  MPI_Comm comm = MPI_COMM_WORLD;
  FemParameters parameters;
  meshes::Material material;
  std::vector<meshes::Bond> bonds;
  double strength = 1.0;     // Pa, for the force scale
  double force_scale = 1.0;  // N: Newton converges when |residual| <= tolerance * force_scale
  double grounding = 0.0;    // tiny diagonal added to the tangent only (floating fragments)
  bool implex = true;
  bool corrected = false;  // implex-corrected: an implicit corrector after the IMPL-EX Newton
  InterfaceStepMeasure predictor_measure;  // the IMPL-EX predictor's, when corrected
  bool measure_from_predictor = false;
  // The corrector's cycling points: while track_switches, every Newton assembly counts the
  // implicit points' regime changes (InterfaceTerms::count_regime_switches).
  bool track_switches = false;
  bool corrector_retry = true;
  std::vector<int> corrector_signatures;
  std::vector<int> corrector_switches;
  bool reuse = true;     // keep the tangent and its factorisation while the matrix is unchanged
  bool rigid = false;    // rigid grains: no bulk, the system projected on the rigid motions
  double modulus = 0.0;  // modulus_of(): E or K dcl

  Discretisation discretisation;
  std::unique_ptr<RigidGrains> rigid_grains;
  // Rigid grains' reduced path (--rigid-assembly reduced): the points in the grains' motions
  // and the system on the grains' unknowns; null on the projected path and for elastic grains.
  std::unique_ptr<ReducedSystem> reduced;
  RigidInterfacePoints rigid_interface;
  RigidPlatenPoints rigid_platen;
  BulkElasticity bulk;
  std::unique_ptr<InterfaceTerms> interfaces;
  std::unique_ptr<PlatenContact> platens;  // also holds the outer faces for edge loading
  BoundaryExtremes extremes;
  LinearSystem system;
  AssemblyGrid grid;

  // Loading: platens, or fixed and driven edges (constraints).
  bool platen_loading = true;
  std::vector<global_dof_index> fixed_dofs;
  std::vector<std::pair<global_dof_index, unsigned int>> driven_dofs;
  meshes::Vec2 direction;

  // State: current iterate / trial, and committed.
  Vector<double> u;
  Vector<double> u_committed;
  double lambda = 0.0;
  double lambda_committed = 0.0;
  double control_weight = 0.0;  // control: lateral expansion + control_weight * lambda
  double step_size = 0.0;       // this step's pseudo-time increment
  double last_step_size = 0.0;  // the last committed step's
  double viscous = 0.0;
  double platen_friction = 0.0;
  SolverStatistics statistics;
};

}  // namespace cellbreak::fem
