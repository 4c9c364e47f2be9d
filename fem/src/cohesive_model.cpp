// The model of the load path, in deal.II's step-8 rhythm: setup_system (discretisation,
// grain boundaries, the global system), assemble_system (bulk, interfaces, platens),
// solve (the linear solve inside Newton), output_results (solution_output.cpp); the load
// step itself is newton(). The terms live in their own files (docs/fem.md, "Code map"); the
// model's state is cohesive_model_impl.hpp, its read-only queries cohesive_model_state.cpp.
#include "cohesive_model.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "cohesive_model_impl.hpp"

namespace cellbreak::fem {

using namespace dealii;

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

RootSolver::Method solver_method(const std::string& name) {
  return name == "cg-amg" ? RootSolver::Method::kCgAmg : RootSolver::Method::kMumps;
}

// The stiffness per unit thickness that sets the scales (assembly grid, grounding, the
// constrained rows): E for elastic grains (K dcl = alpha E), K dcl for rigid ones.
double modulus_of(const ModelSetup& setup) {
  if (setup.parameters.grains != "rigid") return setup.material.young;
  return interface_law_for(setup.material, setup.parameters, setup.cell_size).stiffness *
         setup.cell_size;
}

}  // namespace

CohesiveModel::Impl::Impl(const ModelSetup& setup)
    : parameters(setup.parameters),
      material(setup.material),
      bonds(setup.bonds),
      implex(setup.parameters.integration != "implicit"),
      corrected(setup.parameters.integration == "implex-corrected"),
      reuse(setup.parameters.reuse_factorization == "on"),
      rigid(setup.parameters.grains == "rigid"),
      modulus(modulus_of(setup)),
      discretisation(setup.mesh, setup.parameters.degree, setup.single_grain),
      bulk(discretisation, plane_stress_tensor(material.young, material.poisson),
           grid_quantum(rigid ? modulus : parameters.alpha * material.young)),  // K dcl
      system(discretisation.dof_handler, solver_method(setup.parameters.solver), comm) {
  if (rigid && setup.single_grain)
    throw std::logic_error("fem: rigid grains need interfaces (not a single grain)");
  grid.stiffness = grid_quantum(rigid ? modulus : parameters.alpha * material.young);
  grounding = 1e-9 * modulus;
  if (rigid) {
    rigid_grains =
        std::make_unique<RigidGrains>(discretisation, setup.cell_size, system.dof_order());
    if (setup.parameters.rigid_assembly == "reduced")
      reduced = std::make_unique<ReducedSystem>(*rigid_grains, comm);
    else
      system.use_rigid_grains(rigid_grains.get());
  }
  strength = setup.force_strength > 0.0 ? setup.force_strength : material.cn;
  force_scale = strength * setup.cell_size;
  setup_system(setup);
}

void CohesiveModel::Impl::setup_system(const ModelSetup& setup) {
  GrainBoundaries boundaries = find_grain_boundaries(discretisation, setup.bonds,
                                                     parameters.interface_points == "bond-ends"
                                                         ? InterfaceWeights::kBondEnds
                                                         : InterfaceWeights::kQuadrature);
  extremes = boundary_extremes(boundaries.outer);
  const InterfaceLaw law = interface_law_for(material, parameters, setup.cell_size);
  const bool symmetric_tangent = parameters.solver == "cg-amg";
  interfaces = std::make_unique<InterfaceTerms>(
      std::move(boundaries.pairs), std::move(boundaries.points), law, implex, symmetric_tangent);
  platens = std::make_unique<PlatenContact>(std::move(boundaries.outer),
                                            std::move(boundaries.outer_weight), extremes.top,
                                            extremes.bottom, law.stiffness, symmetric_tangent);
  if (reduced) {
    rigid_interface = rigid_interface_points(discretisation, *rigid_grains, interfaces->pairs());
    rigid_platen = rigid_platen_points(discretisation, *rigid_grains, platens->faces());
  }
  u.reinit(discretisation.dof_handler.n_dofs());
  u_committed.reinit(discretisation.dof_handler.n_dofs());
  rebuild_system();
}

void CohesiveModel::Impl::rebuild_system() {
  system.rebuild(interfaces->pairs());
  if (reduced) reduced->rebuild(interfaces->pairs(), system.constraints());
}

// With reuse the tangent is assembled whole once (and after a rebuild), then only updated
// where an interface or platen point's tangent changed; under IMPL-EX that is when a point
// breaks or changes contact regime, so most iterations and steps keep the factorisation.
void CohesiveModel::Impl::assemble_system(bool with_matrix) {
  using Tangent = LinearSystem::Tangent;
  const auto start = Clock::now();
  grid.force = grid_quantum(force_scale);
  const Tangent mode = !with_matrix ? Tangent::kKeep : reuse ? Tangent::kUpdate : Tangent::kFull;
  const double ratio = last_step_size > 0.0 ? step_size / last_step_size : 0.0;
  if (reduced) {
    assemble_reduced(mode, ratio);
  } else {
    system.begin_assembly(mode);
    if (!rigid) bulk.assemble(discretisation, u, grid, system);
    interfaces->assemble(discretisation, u, ratio, grid, system);
    if (platen_loading) platens->assemble(discretisation, u, lambda, ratio, implex, grid, system);
    system.finish_assembly(on_grid(grounding, grid.stiffness));
    statistics.tangent_assemblies = system.full_assemblies();
    statistics.tangent_updates = system.tangent_updates();
  }
  ++statistics.residual_assemblies;
  statistics.assembly_seconds += seconds_since(start);
}

// Rigid grains' reduced path: the same terms on the grains' unknowns, taken from u (which is
// P x, or a held grain's translation).
void CohesiveModel::Impl::assemble_reduced(LinearSystem::Tangent mode, double ratio) {
  const std::vector<double> x = restrict_to_grains(*rigid_grains, u, system.dof_order());
  reduced->begin_assembly(mode);
  interfaces->assemble(rigid_interface, x, ratio, grid, *reduced);
  if (platen_loading) platens->assemble(rigid_platen, x, lambda, ratio, implex, grid, *reduced);
  reduced->finish_assembly(on_grid(grounding, grid.stiffness), grid.stiffness);
  statistics.tangent_assemblies = reduced->full_assemblies();
  statistics.tangent_updates = reduced->tangent_updates();
}

void CohesiveModel::Impl::solve(const Vector<double>& rhs, Vector<double>& solution) {
  const auto start = Clock::now();
  if (reduced) {
    statistics.linear_iterations += reduced->solve(rhs, solution, modulus);
    statistics.factorizations = reduced->factorizations();
  } else {
    statistics.linear_iterations += system.solve(rhs, solution, modulus);
    statistics.factorizations = system.factorizations();
  }
  ++statistics.linear_solves;
  statistics.solve_seconds += seconds_since(start);
}

void CohesiveModel::Impl::apply_edge_values() {
  for (const auto d : fixed_dofs) u[d] = 0.0;
  for (const auto& [d, component] : driven_dofs)
    u[d] = lambda * (component == 0 ? direction.x : direction.y);
}

// Newton-Raphson with a backtracking line search: the law's kinks (elastic/plateau/drop,
// contact open/closed, stick/slip) can make full steps cycle between two active sets; a
// step that raises the residual norm is halved (up to four times) before the next solve.
// Lateral control borders the system with the constraint on the lateral expansion.
// accept_start: the starting iterate may already be the solution (the corrector starts from
// a converged state); otherwise at least one solve is made. The residual has a round-off
// floor that grows with the stiffness (E/Cn = 5e6: about 5e-4 N/m, the default tolerance
// 1e-9 Cn d; docs/fem.md "Known limits"): an iterate within kFloorFactor tolerances whose
// last solve did not halve the residual has stagnated on it and is accepted.
NewtonReport CohesiveModel::Impl::newton(bool lateral, double expansion, int max_solves,
                                         bool accept_start) {
  constexpr double kFloorFactor = 10.0;
  NewtonReport report;
  Vector<double> step;
  Vector<double> b;
  double step_lambda = 0.0;
  double previous = std::numeric_limits<double>::max();  // the residual the last solve met
  double fraction = 1.0;
  int halvings = 0;
  int solves = 0;
  const auto left = extremes.left_dof, right = extremes.right_dof;
  for (int it = 0; it < 4 * parameters.max_newton; ++it) {
    assemble_system(true);
    if (track_switches) interfaces->count_regime_switches(corrector_signatures, corrector_switches);
    report.residual = residual_norm();
    report.iterations = solves;
    if (!std::isfinite(report.residual)) {
      invalidate_tangent();  // it may hold non-finite entries: assemble it whole next
      return report;
    }
    const double gap = lateral ? u[right] - u[left] + control_weight * lambda - expansion : 0.0;
    const bool stagnated =
        solves > 0 && report.residual > 0.5 * previous &&
        report.residual <= kFloorFactor * parameters.newton_tolerance * force_scale;
    if ((solves > 0 || accept_start) && (residual_ok(report.residual) || stagnated) &&
        std::abs(gap) <= 1e-9 * std::abs(expansion) + 1e-300) {
      report.converged = true;
      if (!residual_ok(report.residual)) ++statistics.newton_floor_accepts;
      return report;
    }
    if (solves > 0 && report.residual > previous && halvings < 4) {
      fraction *= 0.5;  // back up half of the last (partial) step
      u.add(-fraction, step);
      lambda -= fraction * step_lambda;
      ++halvings;
      continue;
    }
    if (solves == max_solves) break;
    previous = report.residual;
    halvings = 0;
    fraction = 1.0;
    Vector<double> rhs(residual());
    rhs *= -1.0;
    solve(rhs, step);
    step_lambda = 0.0;
    if (lateral) {
      solve(residual_lambda(), b);
      const double cb = b[right] - b[left] - control_weight;
      if (cb == 0.0 || !std::isfinite(cb)) return report;
      step_lambda = (step[right] - step[left] + gap) / cb;
      step.add(-step_lambda, b);
    }
    u += step;
    lambda += step_lambda;
    ++solves;
  }
  return report;
}

// One load step. implex-corrected: the IMPL-EX Newton (constant tangent, no switching) is
// the predictor; from its converged state Newton continues on the implicit return mapping of
// the points intact at the step's start, with its consistent tangent (the reuse sees the
// changed point tangents and refactors). The predictor is close to the implicit solution,
// so few points switch; a corrector that does not converge within corrector_iterations, even
// after its cycling points were left on IMPL-EX, leaves the predictor's state as the trial,
// reported, for the caller to cut or keep.
constexpr int kCorrectorRetries = 2;

NewtonReport CohesiveModel::Impl::load_step(bool lateral, double expansion) {
  interfaces->set_implicit_intact(false);
  measure_from_predictor = false;
  NewtonReport report = newton(lateral, expansion, parameters.max_newton, false);
  if (!corrected || !report.converged) return report;
  predictor_measure = interfaces->step_measure();
  measure_from_predictor = true;
  const Vector<double> u_predictor = u;
  const double lambda_predictor = lambda;
  ++statistics.corrector_runs;
  interfaces->set_implicit_intact(true);
  corrector_signatures.clear();
  track_switches = true;
  NewtonReport corrector = newton(lateral, expansion, parameters.corrector_iterations, true);
  statistics.corrector_solves += corrector.iterations;
  report.iterations += corrector.iterations;
  // A corrector that has not converged is cycling between regimes at a few points (a corner
  // of the caps, plateau and drop): the points whose regime changed more than once leave the
  // implicit set (IMPL-EX, counted in the integration error) and the corrector starts again
  // from the predictor, at most twice.
  for (int round = 0; corrector_retry && round < kCorrectorRetries && !corrector.converged;
       ++round) {
    const std::size_t demoted = interfaces->demote_switching_points(corrector_switches);
    if (demoted == 0) break;
    ++statistics.corrector_retries;
    statistics.corrector_demoted_points += static_cast<long>(demoted);
    u = u_predictor;
    lambda = lambda_predictor;
    corrector_signatures.clear();
    corrector = newton(lateral, expansion, parameters.corrector_iterations, true);
    statistics.corrector_solves += corrector.iterations;
    report.iterations += corrector.iterations;
  }
  track_switches = false;
  report.corrector_iterations = corrector.iterations;
  if (corrector.converged) {
    report.residual = corrector.residual;
    return report;
  }
  ++statistics.corrector_failures;
  report.corrector_failed = true;
  u = u_predictor;
  lambda = lambda_predictor;
  interfaces->set_implicit_intact(false);
  assemble_system(false);  // the predictor's trial state again
  return report;
}

// ---------------------------------------------------------------------------------------

CohesiveModel::CohesiveModel(const ModelSetup& setup) : impl_(std::make_unique<Impl>(setup)) {}

CohesiveModel::~CohesiveModel() = default;

void CohesiveModel::use_platens(double friction) {
  auto& m = *impl_;
  m.platen_loading = true;
  m.platens->set_friction(friction);
  m.fixed_dofs.clear();
  m.driven_dofs.clear();
  m.system.constraints().clear();
  m.system.constraints().close();
  m.force_scale = m.strength * m.platens->height();
  m.rebuild_system();
}

void CohesiveModel::use_edges(double y_fixed, double y_driven, meshes::Vec2 direction) {
  auto& m = *impl_;
  m.platen_loading = false;
  m.direction = direction;
  m.fixed_dofs.clear();
  m.driven_dofs.clear();
  auto& constraints = m.system.constraints();
  constraints.clear();
  const double tolerance = 1e-9 * std::max(std::abs(y_fixed), std::abs(y_driven));
  const auto& fe = m.discretisation.fe;
  std::vector<types::global_dof_index> face_dofs(fe.n_dofs_per_face());
  std::vector<types::material_id> fixed_grains, driven_grains;
  for (const auto& face : m.platens->faces()) {
    const auto f = face.cell->face(face.face);
    const double y0 = f->vertex(0)[1], y1 = f->vertex(1)[1];
    const bool fixed = std::abs(y0 - y_fixed) < tolerance && std::abs(y1 - y_fixed) < tolerance;
    const bool driven = std::abs(y0 - y_driven) < tolerance && std::abs(y1 - y_driven) < tolerance;
    if (!fixed && !driven) continue;
    if (m.rigid) {  // the whole grain follows its edge
      (fixed ? fixed_grains : driven_grains).push_back(face.cell->material_id());
      continue;
    }
    f->get_dof_indices(face_dofs);
    for (unsigned int i = 0; i < face_dofs.size(); ++i) {
      const auto d = face_dofs[i];
      if (constraints.is_constrained(d)) continue;
      constraints.add_line(d);
      if (fixed)
        m.fixed_dofs.push_back(d);
      else
        m.driven_dofs.emplace_back(d, fe.face_system_to_component_index(i).first);
    }
  }
  if (m.rigid) {
    const auto in = [](const std::vector<types::material_id>& list, types::material_id g) {
      return std::find(list.begin(), list.end(), g) != list.end();
    };
    std::vector<types::global_dof_index> cell_dofs(fe.n_dofs_per_cell());
    for (const auto& cell : m.discretisation.dof_handler.active_cell_iterators()) {
      const bool fixed = in(fixed_grains, cell->material_id());
      if (!fixed && !in(driven_grains, cell->material_id())) continue;
      cell->get_dof_indices(cell_dofs);
      for (unsigned int i = 0; i < cell_dofs.size(); ++i) {
        const auto d = cell_dofs[i];
        if (constraints.is_constrained(d)) continue;
        constraints.add_line(d);
        if (fixed)
          m.fixed_dofs.push_back(d);
        else
          m.driven_dofs.emplace_back(d, fe.system_to_component_index(i).first);
      }
    }
  }
  constraints.close();
  m.rebuild_system();
}

void CohesiveModel::set_edge_direction(meshes::Vec2 direction) {
  impl_->direction = direction;
}

void CohesiveModel::set_step_size(double size) {
  impl_->step_size = size;
}

void CohesiveModel::allow_corrector_retry(bool on) {
  impl_->corrector_retry = on;
}

NewtonReport CohesiveModel::solve_displacement(double lambda) {
  auto& m = *impl_;
  m.lambda = lambda;
  if (!m.platen_loading) m.apply_edge_values();
  return m.load_step(false, 0.0);
}

NewtonReport CohesiveModel::solve_lateral(double target, double weight) {
  impl_->control_weight = weight;
  return impl_->load_step(true, target);
}

double CohesiveModel::control_value(double weight) const {
  return lateral_expansion() + weight * impl_->lambda;
}

void CohesiveModel::commit() {
  auto& m = *impl_;
  m.u_committed = m.u;
  m.lambda_committed = m.lambda;
  m.last_step_size = m.step_size;
  m.interfaces->commit(m.viscous);
  m.platens->commit(m.platen_friction);
}

void CohesiveModel::revert() {
  auto& m = *impl_;
  m.u = m.u_committed;
  m.lambda = m.lambda_committed;
  m.interfaces->set_implicit_intact(false);
  m.measure_from_predictor = false;
  m.assemble_system(false);
}

ModelSnapshot CohesiveModel::snapshot() const {
  const auto& m = *impl_;
  ModelSnapshot s;
  s.u.assign(m.u_committed.begin(), m.u_committed.end());
  s.lambda = m.lambda_committed;
  s.interface = m.interfaces->committed();
  s.interface_previous = m.interfaces->previous();
  s.step_size = m.last_step_size;
  s.platen_slip = m.platens->slips();
  s.viscous = m.viscous;
  s.platen_friction = m.platen_friction;
  return s;
}

void CohesiveModel::restore(const ModelSnapshot& s) {
  auto& m = *impl_;
  std::copy(s.u.begin(), s.u.end(), m.u_committed.begin());
  m.lambda_committed = s.lambda;
  m.interfaces->restore(s.interface, s.interface_previous);
  m.last_step_size = s.step_size;
  // No extrapolation for the restored state itself: its interface tractions are then the
  // implicit ones, K (jump - p), consistent with the restored plastic openings.
  m.step_size = 0.0;
  m.platens->restore_slips(s.platen_slip);
  m.viscous = s.viscous;
  m.platen_friction = s.platen_friction;
  revert();
}

// After a corrector the trial is implicit: IMPL-EX's error is the predictor's.
InterfaceStepMeasure CohesiveModel::interface_step_measure() const {
  const auto& m = *impl_;
  InterfaceStepMeasure measure = m.interfaces->step_measure();
  if (m.measure_from_predictor) {
    measure.implex_error = m.predictor_measure.implex_error;
    measure.implex_error_max = m.predictor_measure.implex_error_max;
  }
  return measure;
}

}  // namespace cellbreak::fem
