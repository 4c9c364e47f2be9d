// The cohesive-zone finite-element model (private to fem/): grains with duplicated vertices,
// the geometrically matched face pairs carrying the interface law, rigid platens or edge
// loading, Newton-Raphson on the consistent tangent under displacement or indirect
// (lateral-expansion) control, PETSc linear solves. The deal.II types live behind the pimpl
// (cohesive_model.cpp and the files it composes, docs/fem.md "Code map"); this header is
// plain C++.
#pragma once

#include <array>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "cellbreak/fem/fem_parameters.hpp"
#include "cellbreak/fem/interface_law.hpp"
#include "cellbreak/meshes/platen_contact_set.hpp"
#include "cellbreak/meshes/quad_mesh.hpp"
#include "cellbreak/meshes/result.hpp"
#include "cellbreak/meshes/sample.hpp"
#include "cellbreak/meshes/vtk_output.hpp"

namespace cellbreak::fem {

struct ModelSetup {
  meshes::QuadMesh mesh;
  std::vector<meshes::Bond> bonds;  // cell ids as in mesh.quad_cell
  meshes::Material material;
  double cell_size = 1.0;  // dcl of K = alpha E / dcl
  FemParameters parameters;
  bool single_grain = false;    // merge coincident vertices: no interfaces at all
  double force_strength = 0.0;  // Pa; Newton's force scale is this times a length (0: Cn)
};

struct NewtonReport {
  bool converged = false;
  int iterations = 0;     // linear solves of the step (predictor and corrector)
  double residual = 0.0;  // final residual norm, N
  // --integration implex-corrected, after a converged IMPL-EX predictor: the corrector's
  // solves, and whether it failed (then the trial state is the predictor's, IMPL-EX).
  int corrector_iterations = 0;
  bool corrector_failed = false;
};

struct InterfaceTotals {
  double sigma_mean = 0.0;  // length-weighted means over all interface points
  double tau_mean = 0.0;
  double jump_n_mean = 0.0;
  double jump_t_mean = 0.0;
  double dissipated = 0.0;  // integral of w, J
  double friction = 0.0;    // frictional work at broken interfaces, J
  double elastic = 0.0;     // energy stored in the penalty springs, J
  double max_penetration = 0.0;
  int broken_points = 0;
  int points = 0;
  double length = 0.0;
  int broken_bonds = 0;
  int yielding_bonds = 0;
};

// What the interfaces did over the step being solved (trial state against the committed
// one), for the load-step control (docs/fem.md "Platens and control").
struct InterfaceStepMeasure {
  double max_plastic_increment = 0.0;  // m: largest |dpn| + |dpt| at a point not broken
  double dissipation = 0.0;            // J/m: increment of the integral of w
  // IMPL-EX: integral of |T_extrapolated - T_implicit| (N/m) over the points intact at the
  // start of the step, and its largest pointwise value (Pa). Zero with --integration implicit.
  double implex_error = 0.0;
  double implex_error_max = 0.0;
  int broken_points = 0;  // points broken in this step
  // The integration's own error in the trial kept (docs/fem.md "Integration error"): over
  // every point whose traction in the equilibrium is not the implicit law's (IMPL-EX points,
  // broken points' IMPL-EX friction, the corrector's points left on IMPL-EX), the integral
  // of |T_used - T_law| (N/m) and the work of that difference over the step's jump
  // increment, signed (J/m). Zero where the law is integrated implicitly.
  double integration_defect = 0.0;
  double integration_work = 0.0;
};

struct SolverStatistics {
  long linear_solves = 0;
  long linear_iterations = 0;
  long residual_assemblies = 0;  // every assembly (the residual always)
  long tangent_assemblies = 0;   // full assemblies of the tangent
  long tangent_updates = 0;      // updates of the kept tangent where some point changed
  long factorizations = 0;       // MUMPS factorisations (cg-amg: AMG hierarchies)
  long corrector_runs = 0;       // implex-corrected: correctors started (predictor converged)
  long corrector_solves = 0;     // their linear solves (0 when the predictor was implicit)
  long corrector_failures = 0;   // correctors that did not converge
  long corrector_retries = 0;    // correctors started again with their cycling points on IMPL-EX
  long corrector_demoted_points = 0;  // the points those retries left on IMPL-EX
  long newton_floor_accepts = 0;      // Newton solves accepted on the residual's round-off floor
  double assembly_seconds = 0.0;
  double solve_seconds = 0.0;
};

// The converged state of the model, to come back to (the peak).
struct ModelSnapshot {
  std::vector<double> u;
  double lambda = 0.0;
  std::vector<InterfacePointState> interface;
  std::vector<InterfacePointState> interface_previous;  // IMPL-EX: the step before
  double step_size = 0.0;
  std::vector<double> platen_slip;
  double viscous = 0.0;
  double platen_friction = 0.0;
};

// The model of a sample: its quad mesh (parameters.refine), bonds, material, dcl.
ModelSetup model_setup_for(const meshes::Sample& sample, const FemParameters& parameters);

class CohesiveModel {
 public:
  explicit CohesiveModel(const ModelSetup& setup);
  ~CohesiveModel();
  CohesiveModel(const CohesiveModel&) = delete;
  CohesiveModel& operator=(const CohesiveModel&) = delete;

  // Loading: two rigid platens touching the highest and lowest mesh points (top driven
  // down by lambda, bottom fixed), or the edge y = y_fixed fixed and the edge y = y_driven
  // displaced by lambda * direction.
  void use_platens(double friction);
  void use_edges(double y_fixed, double y_driven, meshes::Vec2 direction);
  void set_edge_direction(meshes::Vec2 direction);
  // Pseudo-time increment of the next load step (IMPL-EX extrapolates the interface state
  // by this over the last committed step's increment; 0: no extrapolation).
  void set_step_size(double size);
  // implex-corrected: whether the next load step may start a cycling corrector again with
  // its cycling points on IMPL-EX (on by default).
  void allow_corrector_retry(bool on);

  // One load step from the committed state; the trial state is kept until commit/revert.
  NewtonReport solve_displacement(double lambda);
  // Platens only: indirect control of lateral expansion + weight * lambda (weight 0: the
  // lateral expansion alone). The weight keeps the control monotonic when a local mechanism
  // under a platen advances the platen with little lateral expansion.
  NewtonReport solve_lateral(double target, double weight);
  double control_value(double weight) const;
  void commit();
  void revert();

  double lambda() const;
  double lateral_expansion() const;             // u_x(right) - u_x(left) on the horizontal diameter
  std::array<double, 2> platen_forces() const;  // {top, bottom}, N, compression > 0
  // The boundary points pressed against a platen in the current state (none without platens).
  std::vector<meshes::PlatenPointForce> platen_touching_points() const;
  InterfaceTotals interface_totals() const;
  // The step being solved (call after a converged solve, before commit or revert).
  InterfaceStepMeasure interface_step_measure() const;
  double bulk_elastic_energy() const;
  double viscous_dissipation() const;  // committed, J
  double platen_friction() const;      // frictional work at the platens, committed, J
  double interface_stiffness() const;
  // The stiffness per unit thickness of the grains' network: E (elastic grains) or K dcl
  // (rigid grains, whose only compliance is the interfaces').
  double stiffness_modulus() const;
  int n_dofs() const;
  bool is_root() const;
  int n_ranks() const;
  const SolverStatistics& statistics() const;

  // Per bond (sample order): force on cell j by cell i integrated over the shared edge, f_n,
  // f_t in the bond's frame (meshes/bond_force.hpp), state, mean w. Branch vectors, cells and
  // lengths are left to the caller.
  std::vector<meshes::BondResult> bond_results(std::size_t n_bonds) const;
  // The states of bond_results without the forces (cheap: no finite-element evaluation).
  std::vector<meshes::BondStateKind> bond_states(std::size_t n_bonds) const;
  // One segment per face pair, current coordinates; f_n, f_t per unit length.
  std::vector<meshes::InterfaceSegment> interface_segments() const;
  std::vector<std::array<double, 3>> stress_at(const std::vector<meshes::Vec2>& points) const;
  // Collective; rank 0 writes. fragment_of_cell (by sample cell id) gives the cell-data array
  // fragment_id; empty: no such array.
  void write_solution_vtu(const std::filesystem::path& path,
                          const std::vector<int>& fragment_of_cell = {}) const;

  ModelSnapshot snapshot() const;
  void restore(const ModelSnapshot& snapshot);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cellbreak::fem
