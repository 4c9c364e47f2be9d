// `cellbreak fem sample.json -o DIR`: the Brazilian test of a sample by the cohesive-zone
// FEM model (fem/): DIR/result.json, DIR/curve.csv, DIR/vtk/fem.pvd. Runs under mpirun too.
// Options are bound to fem::FemParameters (its defaults) and carry their ranges; the
// options, the sample and the output directory are checked before MPI starts. Exit 3 when
// Newton failed at the smallest step or the state became non-finite.
#include <cstdlib>
#include <memory>
#include <string>

#include "cellbreak/fem/fem_parameters.hpp"
#include "cellbreak/meshes/quantity_range.hpp"
#include "cellbreak/meshes/sample_io.hpp"
#include "commands.hpp"
#include "fem_module.hpp"
#include "numeric_option.hpp"
#include "run_directory.hpp"

namespace cellbreak::app {

namespace {

using meshes::QuantityRange;

constexpr QuantityRange kRefine{.lo = 0.0, .hi = 6.0, .integer = true};
constexpr QuantityRange kDegree{.lo = 1.0, .hi = 2.0, .integer = true};
constexpr QuantityRange kAlpha{1.0, 1e6};
constexpr QuantityRange kInterfaceStiffness{0.0, 1e30};
constexpr QuantityRange kDrop{0.0, 1.0};
constexpr QuantityRange kViscosity{0.0, 100.0};
constexpr QuantityRange kStepsToPeak{.lo = 2.0, .hi = 1e6, .integer = true};
constexpr QuantityRange kStepGrowth{1.0, 10.0};
constexpr QuantityRange kStepReject{1.0, 100.0};
constexpr QuantityRange kImplexTolerance{0.0, 1e6};
constexpr QuantityRange kIntegrationBound{.lo = 0.0, .hi = 1e6, .lo_open = true};
constexpr QuantityRange kMaxSteps{.lo = 1.0, .hi = 1e7, .integer = true};
constexpr QuantityRange kMaxCuts{.lo = 0.0, .hi = 40.0, .integer = true};
constexpr QuantityRange kMaxNewton{.lo = 1.0, .hi = 1000.0, .integer = true};
constexpr QuantityRange kCorrectorIterations{.lo = 1.0, .hi = 100.0, .integer = true};
constexpr QuantityRange kNewtonTolerance{1e-11, 1.0};
constexpr QuantityRange kStopFraction{0.01, 0.99};
constexpr QuantityRange kSplitFraction{0.001, 0.5};
constexpr QuantityRange kStepsAfterFailure{.lo = 0.0, .hi = 1e7, .integer = true};
constexpr QuantityRange kOutputEvery{.lo = 0.0, .hi = 1e7, .integer = true};

struct FemOptions {
  std::string sample;
  std::string output = "fem";
  fem::FemParameters parameters;
  bool overwrite = false;
  bool dry_run = false;
};

// The MPI rank from the launcher's environment (MPI is not started yet when the output
// directory is claimed): only rank 0 clears and checks it.
bool first_rank() {
  for (const char* name : {"OMPI_COMM_WORLD_RANK", "PMIX_RANK", "PMI_RANK"}) {
    if (const char* v = std::getenv(name)) return std::string(v) == "0";
  }
  return true;
}

// The model: mesh, grains, interface law and its integration, linear solver.
void add_model_options(CLI::App* cmd, fem::FemParameters& p) {
  add_quantity(cmd, "--refine", p.refine, "Global refinements of the quad mesh", kRefine)
      ->capture_default_str();
  add_quantity(cmd, "--degree", p.degree, "Polynomial degree p of FE_Q(p)", kDegree)
      ->capture_default_str();
  add_quantity(cmd, "--alpha", p.alpha, "Penalty factor: K = alpha E / dcl", kAlpha)
      ->capture_default_str();
  cmd->add_option("--grains", p.grains,
                  "Grains: elastic (plane stress, E of the sample) or rigid (a rigid motion each: "
                  "the limit E/Cn -> infinity)")
      ->capture_default_str();
  cmd->add_option("--rigid-assembly", p.rigid_assembly,
                  "Rigid grains: reduced (the terms assembled on the grains' unknowns) or "
                  "projected (in the full dof space, then projected: the reference)")
      ->capture_default_str();
  add_quantity(cmd, "--interface-stiffness", p.interface_stiffness,
               "Interface penalty K in Pa/m (0: alpha E / dcl with elastic grains, 1e4 Cn^2/Gc "
               "with rigid grains)",
               kInterfaceStiffness)
      ->capture_default_str();
  add_quantity(cmd, "--drop", p.drop_fraction,
               "Dissipation of the law's final linear drop, in units of Gc/2", kDrop)
      ->capture_default_str();
  add_quantity(cmd, "--viscosity", p.viscosity,
               "Viscous regularisation: traction viscosity*K*(jump increment per step)", kViscosity)
      ->capture_default_str();
  cmd->add_option("--solver", p.solver, "Linear solver: mumps or cg-amg")->capture_default_str();
  cmd->add_option("--integration", p.integration,
                  "Interface law: implex (extrapolated in the step), implex-corrected (IMPL-EX "
                  "predictor, implicit corrector; the default with --grains rigid) or implicit")
      ->capture_default_str();
  cmd->add_option("--interface-points", p.interface_points,
                  "Interface point weights: lobatto (a cohesive zone along each edge) or "
                  "bond-ends (the DEM's bond: lc/2 at each end of the shared edge)")
      ->capture_default_str();
  add_quantity(cmd, "--corrector-iterations", p.corrector_iterations,
               "implex-corrected: Newton iterations of the implicit corrector before a cut",
               kCorrectorIterations)
      ->capture_default_str();
  cmd->add_option("--reuse-factorization", p.reuse_factorization,
                  "Keep the tangent's factorisation until the tangent changes: on or off")
      ->capture_default_str();
}

// The load-step control and Newton.
void add_step_options(CLI::App* cmd, fem::FemParameters& p) {
  add_quantity(cmd, "--steps-to-peak", p.steps_to_peak,
               "Step resolution n: per step a force change <= F_estimate/n, a dissipation <= "
               "Gc d/n (and with --implex-tolerance t an IMPL-EX error <= t F_estimate/n)",
               kStepsToPeak)
      ->capture_default_str();
  add_quantity(cmd, "--step-growth", p.step_growth,
               "Largest growth of the load increment from one step to the next", kStepGrowth)
      ->capture_default_str();
  add_quantity(cmd, "--step-reject", p.step_reject,
               "A step whose worst indicator exceeds this times its target is redone smaller",
               kStepReject)
      ->capture_default_str();
  add_quantity(cmd, "--implex-tolerance", p.implex_tolerance,
               "IMPL-EX error per step (length-weighted) <= this times F_estimate/n (0: no bound)",
               kImplexTolerance)
      ->capture_default_str();
  add_quantity(cmd, "--integration-bound", p.integration_bound,
               "Bound on the run's integration error (the law's defect relative to the force, "
               "worst step up to the peak); above it the run says so",
               kIntegrationBound)
      ->capture_default_str();
  cmd->add_option("--integration-control", p.integration_control,
                  "Redo smaller a step that could be the peak whose integration defect exceeds "
                  "half the bound: auto (on with rigid grains and implex-corrected), on or off")
      ->capture_default_str();
  add_quantity(cmd, "--max-steps", p.max_steps, "Load-step budget", kMaxSteps)
      ->capture_default_str();
  add_quantity(cmd, "--stall-steps", p.stall_steps,
               "With the integration control on: stop (integration-stalled) after this many "
               "candidate peaks in a row kept over the integration bound",
               kMaxSteps)
      ->capture_default_str();
  add_quantity(cmd, "--max-cuts", p.max_cuts, "Successive step halvings before giving up", kMaxCuts)
      ->capture_default_str();
  add_quantity(cmd, "--max-newton", p.max_newton, "Newton iterations per attempt", kMaxNewton)
      ->capture_default_str();
  add_quantity(cmd, "--newton-tolerance", p.newton_tolerance, "Residual tolerance / (Cn d)",
               kNewtonTolerance)
      ->capture_default_str();
}

// The failure criterion, what runs after it, and the VTK output.
void add_failure_and_output_options(CLI::App* cmd, fem::FemParameters& p) {
  add_quantity(cmd, "--split-fraction", p.split_fraction,
               "Failure: two cohesive fragments of at least this fraction of the disk area",
               kSplitFraction)
      ->capture_default_str();
  add_quantity(cmd, "--steps-after-failure", p.steps_after_failure,
               "Load steps run after failure (crack pattern), then stop", kStepsAfterFailure)
      ->capture_default_str();
  add_quantity(cmd, "--stop-fraction", p.stop_fraction,
               "Failure: the force fell below this fraction of its maximum", kStopFraction)
      ->capture_default_str();
  add_quantity(cmd, "--output-every", p.output_every,
               "VTK output every this many steps (0: peak and end)", kOutputEvery)
      ->capture_default_str();
}

}  // namespace

void add_fem_command(CLI::App& app, int& status) {
  auto options = std::make_shared<FemOptions>();
  fem::FemParameters& p = options->parameters;
  CLI::App* cmd = app.add_subcommand(
      "fem", "Brazilian test by the deal.II cohesive-zone model: result.json, curve.csv, vtk/");
  cmd->add_option("sample", options->sample, "sample.json (from `cellbreak sample`)")->required();
  cmd->add_option("-o,--output", options->output, "Output directory")->capture_default_str();
  add_model_options(cmd, p);
  add_step_options(cmd, p);
  add_failure_and_output_options(cmd, p);
  cmd->add_flag("--overwrite", options->overwrite,
                "Replace the result of another run in the output directory");
  cmd->add_flag("--dry-run", options->dry_run,
                "Check the sample, every option and the output directory, then exit (0 or 2) "
                "without running or writing anything");
  cmd->callback([options, &status, cmd]() {
    // Rigid grains take the corrected integration unless told otherwise: IMPL-EX's overshoot
    // is K times a step's jump increment, and with rigid grains every increment is a jump
    // (the test sample: 0.84 of the corrected strength; docs/fem.md "Rigid grains").
    if (options->parameters.grains == "rigid" && cmd->count("--integration") == 0)
      options->parameters.integration = "implex-corrected";
    fem::validate(options->parameters);  // before MPI starts: bad options fail fast
    const meshes::Sample sample = meshes::read_sample(options->sample);
    // Held until the run ends: no other run writes into the directory meanwhile.
    const RunDirectoryClaim claim = first_rank()
                                        ? claim_run_directory(options->output, "fem", sample,
                                                              options->overwrite, options->dry_run)
                                        : RunDirectoryClaim{};
    if (options->dry_run) {
      status = 0;
      return;
    }
    // The FEM (deal.II, PETSc, MPI) is loaded only now, for a run.
    status = load_fem_module().run(sample, options->parameters, options->output, options->sample);
  });
}

}  // namespace cellbreak::app
