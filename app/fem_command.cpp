// `cellbreak fem sample.json -o DIR`: the Brazilian test of a sample by the cohesive-zone
// FEM model (fem/): DIR/result.json, DIR/curve.csv, DIR/vtk/fem.pvd. Runs under mpirun too.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "cellbreak/fem/fem_runs.hpp"
#include "cellbreak/meshes/result.hpp"
#include "cellbreak/meshes/sample_io.hpp"
#include "commands.hpp"

namespace cellbreak::app {

namespace {

struct FemOptions {
  std::string sample;
  std::string output = "fem";
  fem::FemParameters parameters;
};

}  // namespace

void add_fem_command(CLI::App& app, int& status) {
  auto options = std::make_shared<FemOptions>();
  fem::FemParameters& p = options->parameters;
  CLI::App* cmd = app.add_subcommand(
      "fem", "Brazilian test by the deal.II cohesive-zone model: result.json, curve.csv, vtk/");
  cmd->add_option("sample", options->sample, "sample.json (from `cellbreak sample`)")->required();
  cmd->add_option("-o,--output", options->output, "Output directory")->capture_default_str();
  cmd->add_option("--refine", p.refine, "Global refinements of the quad mesh")
      ->capture_default_str();
  cmd->add_option("--degree", p.degree, "Polynomial degree p of FE_Q(p): 1 or 2")
      ->capture_default_str();
  cmd->add_option("--alpha", p.alpha, "Penalty factor: K = alpha E / dcl")->capture_default_str();
  cmd->add_option("--drop", p.drop_fraction,
                  "Dissipation of the law's final linear drop, in units of Gc/2")
      ->capture_default_str();
  cmd->add_option("--viscosity", p.viscosity,
                  "Viscous regularisation: traction viscosity*K*(jump increment per step)")
      ->capture_default_str();
  cmd->add_option("--solver", p.solver, "Linear solver: mumps or cg-amg")->capture_default_str();
  cmd->add_option("--integration", p.integration,
                  "Interface law: implex (extrapolated in the step) or implicit")
      ->capture_default_str();
  cmd->add_option("--steps-to-peak", p.steps_to_peak, "Nominal load steps up to the peak")
      ->capture_default_str();
  cmd->add_option("--max-steps", p.max_steps, "Load-step budget")->capture_default_str();
  cmd->add_option("--max-cuts", p.max_cuts, "Successive step halvings before giving up")
      ->capture_default_str();
  cmd->add_option("--max-newton", p.max_newton, "Newton iterations per attempt")
      ->capture_default_str();
  cmd->add_option("--newton-tolerance", p.newton_tolerance, "Residual tolerance / (Cn d)")
      ->capture_default_str();
  cmd->add_option("--stop-fraction", p.stop_fraction,
                  "Failure: the force fell below this fraction of its maximum")
      ->capture_default_str();
  cmd->add_option("--split-fraction", p.split_fraction,
                  "Failure: two cohesive fragments of at least this fraction of the disk area")
      ->capture_default_str();
  cmd->add_option("--steps-after-failure", p.steps_after_failure,
                  "Load steps run after failure (crack pattern), then stop")
      ->capture_default_str();
  cmd->add_option("--output-every", p.output_every,
                  "VTK output every this many steps (0: peak and end)")
      ->capture_default_str();
  cmd->callback([options, &status]() {
    fem::validate(options->parameters);  // before MPI starts: bad options fail fast
    const meshes::Sample sample = meshes::read_sample(options->sample);
    const fem::MpiSession mpi;
    const meshes::Result result =
        fem::run_brazilian(sample, options->parameters, options->output, options->sample);
    if (mpi.rank() == 0)
      std::printf("fem: %s, Fc = %.6g N, sigma_c/Cn = %.4f at step %d; %s\n",
                  meshes::to_string(result.stop_reason), result.peak.force,
                  result.peak.sigma_c_over_cn, result.peak.step,
                  (std::filesystem::path(options->output) / "result.json").c_str());
    if (meshes::is_solver_failure(result.stop_reason)) {
      const bool newton = result.stop_reason == meshes::StopReason::kNewtonFailed;
      std::fprintf(stderr, "cellbreak: fem: %s: %s; the result holds the last converged state\n",
                   options->sample.c_str(),
                   newton ? "Newton failed at the smallest load step"
                          : "a non-finite number in the solution");
      status = 3;
    }
  });
}

}  // namespace cellbreak::app
