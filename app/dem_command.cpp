// `cellbreak dem sample.json -o DIR`: the Contact Dynamics Brazilian test of one sample.
// Every solver parameter can be set here; the values used are recorded in result.json.
// Bad input (invalid sample, non-positive time step or tolerance, ...) is reported before
// any output is written.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "cellbreak/dem/bond_law.hpp"
#include "cellbreak/dem/brazilian_test.hpp"
#include "cellbreak/meshes/error.hpp"
#include "cellbreak/meshes/sample_io.hpp"
#include "commands.hpp"

namespace cellbreak::app {

namespace {

struct DemOptions {
  std::string sample;
  std::string output = "dem";
  std::optional<std::string> law;
  std::optional<double> time_step, load_increment, platen_friction, mu;
  double theta = 0.5;
  double tolerance = 1e-5;
  int max_iterations = 2000;
  double alert_distance = 0.0;
  double parallel_sine = 1e-2;
  double viability_gap = 0.0;
  bool unscaled_warm_start = false;
  double platen_mass = 0.0;
  double equilibrium_tolerance = 0.02;
  int lost_equilibrium_steps = 10;
  double split_fraction = 0.1;
  int steps_after_failure = 200;
  double travel_fraction = 0.01;
  std::int64_t max_steps = 1000000;
  int output_every = 2000;
  int dump_step = -1;
  bool quiet = false;
};

void run(const DemOptions& o, int& status) {
  meshes::Sample sample = meshes::read_sample(o.sample);
  if (o.platen_friction) sample.loading.platen_friction = *o.platen_friction;
  if (o.mu) sample.material.mu = *o.mu;
  if (o.law) {
    dem::bond_law_from_string(*o.law, "cellbreak dem: --law");
    sample.material.law = *o.law;
  }
  if (sample.loading.platen_friction < 0.0 || sample.material.mu < 0.0) {
    throw InputError("cellbreak dem: friction coefficients must be >= 0");
  }
  dem::BrazilianSettings s = dem::settings_from_sample(sample);
  if (o.time_step) s.simulation.time_step = *o.time_step;
  if (o.load_increment) s.load_increment = *o.load_increment;
  s.simulation.theta = o.theta;
  s.simulation.nlgs.tolerance = o.tolerance;
  s.simulation.nlgs.max_iterations = o.max_iterations;
  s.simulation.alert_distance = o.alert_distance;
  s.simulation.parallel_sine = o.parallel_sine;
  s.simulation.viability_gap = o.viability_gap;
  s.simulation.scale_warm_start = !o.unscaled_warm_start;
  s.simulation.platen_mass = o.platen_mass;
  s.equilibrium_tolerance = o.equilibrium_tolerance;
  s.lost_equilibrium_steps = o.lost_equilibrium_steps;
  s.failure.split_fraction = o.split_fraction;
  s.failure.steps_after_failure = o.steps_after_failure;
  s.travel_fraction = o.travel_fraction;
  s.max_steps = o.max_steps;
  s.output_every = o.output_every;
  s.dump_local_problem_step = o.dump_step;
  dem::validate_settings(s, "cellbreak dem");

  dem::BrazilianRunInfo info;
  const meshes::Result r = dem::run_brazilian_test(sample, o.sample, s, o.output, &info);
  if (!o.quiet) {
    std::printf(
        "dem (%s): Fc = %.6g N, sigma_c/Cn = %.4f, peak at step %d, failure: %s at step %d; "
        "%lld steps, %.1f mean iterations, %lld unconverged; stop: %s\n",
        r.law.c_str(), r.peak.force, r.peak.sigma_c_over_cn, r.peak.step,
        meshes::to_string(r.peak.criterion), r.peak.failure_step,
        static_cast<long long>(info.steps), info.mean_iterations,
        static_cast<long long>(info.unconverged_steps), meshes::to_string(r.stop_reason));
  }
  status = 0;
  if (meshes::is_solver_failure(r.stop_reason)) {
    std::fprintf(stderr,
                 "cellbreak: dem: %s: a non-finite number in the solution; the result "
                 "holds the last state that counted\n",
                 o.sample.c_str());
    status = 3;
  }
}

}  // namespace

void add_dem_command(CLI::App& app, int& status) {
  auto o = std::make_shared<DemOptions>();
  CLI::App* cmd = app.add_subcommand(
      "dem", "Contact Dynamics Brazilian test of a sample: result.json, curve.csv, vtk/dem.pvd");
  cmd->add_option("sample", o->sample, "Sample file (sample.json)")->required();
  cmd->add_option("-o,--output", o->output, "Output directory")->capture_default_str();
  cmd->add_option("--law", o->law, "Bond law: plateau or mohr-brittle (default: the sample's)");
  cmd->add_option("--time-step", o->time_step, "Time step h, s (default: the sample's)");
  cmd->add_option("--load-increment", o->load_increment,
                  "Platen force increment per step, in units of Cn*d (default: the sample's)");
  cmd->add_option("--platen-friction", o->platen_friction,
                  "Cell-platen friction (default: sample)");
  cmd->add_option("--mu", o->mu, "Friction after rupture (default: sample)");
  cmd->add_option("--theta", o->theta, "Moreau-Jean theta, in [0.5, 1]")->capture_default_str();
  cmd->add_option("--tolerance", o->tolerance,
                  "NLGS tolerance on the quadratic-mean relative impulse change")
      ->capture_default_str();
  cmd->add_option("--max-iterations", o->max_iterations, "NLGS iteration cap per step")
      ->capture_default_str();
  cmd->add_option("--alert-distance", o->alert_distance,
                  "Contact detection alert distance, m (0: 1e-3 d)")
      ->capture_default_str();
  cmd->add_option("--parallel-sine", o->parallel_sine,
                  "Edges closer than this sine of angle form edge-edge contacts")
      ->capture_default_str();
  cmd->add_option("--viability-gap", o->viability_gap,
                  "Contacts take part when their predicted gap is below this, m (0: 1e-3 alert)")
      ->capture_default_str();
  cmd->add_flag("--unscaled-warm-start", o->unscaled_warm_start,
                "Warm start from the last step's impulses as they are (default: scaled by the "
                "load ratio)");
  cmd->add_option("--platen-mass", o->platen_mass, "Top platen mass, kg/m (0: the cells' mass)")
      ->capture_default_str();
  cmd->add_option("--equilibrium-tolerance", o->equilibrium_tolerance,
                  "Equilibrium: bottom reaction equals the applied force within this fraction")
      ->capture_default_str();
  cmd->add_option("--lost-equilibrium-steps", o->lost_equilibrium_steps,
                  "Failure: this many consecutive converged steps out of equilibrium")
      ->capture_default_str();
  cmd->add_option("--split-fraction", o->split_fraction,
                  "Failure: two cohesive fragments of at least this fraction of the disk area")
      ->capture_default_str();
  cmd->add_option("--steps-after-failure", o->steps_after_failure,
                  "Steps run after failure (crack pattern), then stop")
      ->capture_default_str();
  cmd->add_option(
         "--travel-fraction", o->travel_fraction,
         "Failure (or stop, after failure) when the platen has travelled this fraction of d")
      ->capture_default_str();
  cmd->add_option("--max-steps", o->max_steps, "Step budget")->capture_default_str();
  cmd->add_option("--output-every", o->output_every, "VTK frame every k steps (0: peak only)")
      ->capture_default_str();
  cmd->add_option("--dump-local-problem", o->dump_step,
                  "Write the local problem of step STEP to DIR/local_problem_STEP.txt");
  cmd->add_flag("-q,--quiet", o->quiet, "No summary line");
  cmd->callback([o, &status]() { run(*o, status); });
}

}  // namespace cellbreak::app
