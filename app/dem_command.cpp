// `cellbreak dem sample.json -o DIR`: the Contact Dynamics Brazilian test of one sample.
// Every solver parameter can be set here; the values used are recorded in result.json.
// Bad input (invalid sample, non-positive time step or tolerance, ...) is reported before
// any output is written.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <string>

#include "cellbreak/dem/bond_law.hpp"
#include "cellbreak/dem/brazilian_test.hpp"
#include "cellbreak/dem/local_problem_dump.hpp"
#include "cellbreak/meshes/error.hpp"
#include "cellbreak/meshes/sample_io.hpp"
#include "commands.hpp"

namespace cellbreak::app {

namespace {

struct DemOptions {
  std::string sample;
  std::string output = "dem";
  std::optional<std::string> law;
  std::optional<double> time_step, load_increment, max_load_increment, platen_friction, mu;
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
  int threads = 1;
  int sweep_parts = 1;
  std::string solve_file;
  bool quiet = false;
};

// --solve-local-problem FILE: the dump solved again from its warm start; the solution is
// compared with the dump's own and the NLGS throughput measured on repeated solves.
void solve_dump(const DemOptions& o, int& status) {
  if (o.threads < 1 || o.threads > 64) {
    throw InputError("cellbreak dem: --threads: must lie in [1, 64]");
  }
  std::ifstream in(o.solve_file);
  if (!in) throw InputError(o.solve_file + ": cannot be read");
  const dem::LocalProblem problem = dem::read_local_problem(in, o.solve_file);
  dem::SweepPool pool(o.threads);
  dem::LocalProblem solved = problem;
  const dem::NlgsStats stats = dem::solve_local_problem(solved, &pool);
  double max_change = 0.0, max_r = 0.0;
  int regimes_differ = 0;
  for (std::size_t k = 0; k < problem.solution.size(); ++k) {
    const auto& d = problem.solution[k];
    const dem::Interaction& q = solved.records[k];
    max_change = std::max(max_change, std::hypot(q.r_n - d.r_n, q.r_t - d.r_t));
    max_r = std::max(max_r, std::hypot(d.r_n, d.r_t));
    regimes_differ += q.regime != d.regime;
  }
  // Throughput: repeat the solve on fresh copies (copying not timed) for >= 0.2 s of CPU.
  std::int64_t solves = 0;
  double cpu = 0.0, wall = 0.0;
  int repeats = 0;
  do {
    dem::LocalProblem copy = problem;
    const std::clock_t c0 = std::clock();
    const auto t0 = std::chrono::steady_clock::now();
    solves += dem::solve_local_problem(copy, &pool).local_solves;
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    cpu += static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    ++repeats;
  } while (cpu < 0.2 && repeats < 100000);
  std::printf(
      "%s (step %d, %zu bodies, %zu points, %zu parts, %d threads): %d iterations, residual "
      "%.3g, %s; %.1f M local solves per CPU second (%.1f M per wall second, %d solves)\n",
      o.solve_file.c_str(), problem.step, problem.bodies.size(), problem.records.size(),
      problem.part_end.size(), o.threads, stats.iterations, stats.residual,
      stats.converged ? "converged" : "iteration cap reached",
      1e-6 * static_cast<double>(solves) / cpu, 1e-6 * static_cast<double>(solves) / wall, repeats);
  if (problem.solution.empty()) {
    std::printf("the dump has no solution block\n");
  } else {
    std::printf(
        "dump's solution: %d iterations, residual %.3g; largest impulse difference %.3g "
        "(%.3g of the largest impulse), %d regimes differ\n",
        problem.solution_stats.iterations, problem.solution_stats.residual, max_change,
        max_r > 0.0 ? max_change / max_r : 0.0, regimes_differ);
  }
  status = 0;
}

void run(const DemOptions& o, int& status) {
  if (!o.solve_file.empty()) {
    solve_dump(o, status);
    return;
  }
  if (o.sample.empty()) throw InputError("cellbreak dem: sample: a sample file is required");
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
  if (o.max_load_increment) s.max_load_increment = *o.max_load_increment;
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
  s.simulation.threads = o.threads;
  s.simulation.sweep_parts = o.sweep_parts;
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
  cmd->add_option("sample", o->sample,
                  "Sample file (sample.json); required unless --solve-local-problem");
  cmd->add_option("-o,--output", o->output, "Output directory")->capture_default_str();
  cmd->add_option("--law", o->law, "Bond law: plateau or mohr-brittle (default: the sample's)");
  cmd->add_option("--time-step", o->time_step, "Time step h, s (default: the sample's)");
  cmd->add_option("--load-increment", o->load_increment,
                  "Platen force increment per step, in units of Cn*d (default: the sample's)");
  cmd->add_option("--max-load-increment", o->max_load_increment,
                  "Largest increment per step, Cn*d, while the response is rigid and "
                  "proportional, e.g. 1e-2 (default 0: fixed --load-increment)");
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
  cmd->add_option("--threads", o->threads,
                  "Threads sweeping the NLGS parts, in [1, 64] (results do not depend on it)")
      ->capture_default_str();
  cmd->add_option("--sweep-parts", o->sweep_parts,
                  "Independent parts (strips) of the NLGS sweep, in [1, 64]")
      ->capture_default_str();
  cmd->add_option("--solve-local-problem", o->solve_file,
                  "Solve a --dump-local-problem FILE again with the same NLGS from its warm "
                  "start; print iterations, residual and local solves per second");
  cmd->add_flag("-q,--quiet", o->quiet, "No summary line");
  cmd->callback([o, &status]() { run(*o, status); });
}

}  // namespace cellbreak::app
