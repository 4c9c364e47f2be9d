// `cellbreak dem sample.json -o DIR`: the Contact Dynamics Brazilian test of one sample.
// Every solver option is bound to the field of dem::BrazilianSettings it sets, so each
// default exists once (in the settings structs; the sample's own law, time step, load
// increment and frictions unless overridden). Every number carries its range; the derived
// quantities (force increment, platen travel per step) are checked before the run, and
// bad input is reported before any output is written. Exit 3 when the solver stopped on
// a non-finite state.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <memory>
#include <numbers>
#include <optional>
#include <string>

#include <fmt/format.h>

#include "cellbreak/dem/bond_law.hpp"
#include "cellbreak/dem/brazilian_run.hpp"
#include "cellbreak/dem/local_problem_dump.hpp"
#include "cellbreak/meshes/error.hpp"
#include "cellbreak/meshes/quantity_range.hpp"
#include "cellbreak/meshes/sample_io.hpp"
#include "commands.hpp"
#include "numeric_option.hpp"
#include "run_directory.hpp"

namespace cellbreak::app {

namespace {

using meshes::QuantityRange;

// Ranges of the DEM's own settings (the sample's quantities are in quantity_range.hpp).
constexpr QuantityRange kThetaMethod{0.5, 1.0};
constexpr QuantityRange kTolerance{1e-14, 1.0};
constexpr QuantityRange kIterations{.lo = 1.0, .hi = 1e6, .integer = true};
constexpr QuantityRange kAndersonDepth{.lo = 0.0, .hi = 16.0, .integer = true};
constexpr QuantityRange kAlertDistance{.lo = 1e-9, .hi = 1.0, .or_zero = true};  // m; 0: auto
constexpr QuantityRange kParallelSine{1e-6, 0.5};
constexpr QuantityRange kViabilityGap{.lo = 1e-15, .hi = 1e-2, .or_zero = true};  // m; 0: auto
constexpr QuantityRange kPlatenMass{.lo = 1e-9, .hi = 1e9, .or_zero = true};      // kg/m; 0: auto
constexpr QuantityRange kEquilibriumTolerance{1e-6, 1.0};
constexpr QuantityRange kLostEquilibriumSteps{.lo = 1.0, .hi = 1e6, .integer = true};
constexpr QuantityRange kHoldSteps{.lo = 0.0, .hi = 1e9, .integer = true};
constexpr QuantityRange kSplitFraction{0.001, 0.5};
constexpr QuantityRange kStepsAfterFailure{.lo = 0.0, .hi = 1e7, .integer = true};
constexpr QuantityRange kTravelFraction{1e-6, 1.0};
constexpr QuantityRange kSteps{.lo = 1.0, .hi = 1e9, .integer = true};
constexpr QuantityRange kOutputEvery{.lo = 0.0, .hi = 1e9, .integer = true};
constexpr QuantityRange kStep{.lo = 0.0, .hi = 1e9, .integer = true};
constexpr QuantityRange kThreads{.lo = 1.0, .hi = 64.0, .integer = true};
constexpr QuantityRange kSweepStreams{.lo = 0.0, .hi = 64.0, .integer = true};
constexpr QuantityRange kMaxLoadIncrement{.lo = 1e-9, .hi = 1.0, .or_zero = true};  // 0: fixed
constexpr QuantityRange kPlasticLoadIncrement{1e-9, 1.0};

struct DemOptions {
  std::string sample;
  std::string output = "dem";
  dem::BrazilianSettings settings;  // the defaults of every solver option
  // Defaults taken from the sample unless given.
  std::optional<std::string> law, acceleration;
  bool anderson_options = false;  // --anderson-depth or --anderson-start given
  std::optional<double> time_step, load_increment, platen_friction, mu;
  std::optional<std::int64_t> dump_step;
  std::optional<int> sweep_parts;  // default: one part per thread
  std::string solve_file;          // --solve-local-problem
  bool overwrite = false;
  bool dry_run = false;
  bool quiet = false;
};

// The numbers the run derives from the sample and the settings, all finite before it
// starts: the force increment per step and the platen's free travel in one step under it
// (a time step so large that the platen would cross a tenth of the disk in one step
// cannot resolve the test).
void check_derived(const meshes::Sample& sample, const dem::BrazilianSettings& s) {
  const double d = sample.diameter;
  const double h = s.simulation.time_step;
  const double df = s.load_increment * sample.material.cn * d;
  const double cells_mass = sample.material.density * std::numbers::pi * 0.25 * d * d;
  const double platen_mass = s.simulation.platen_mass > 0.0 ? s.simulation.platen_mass : cells_mass;
  const double travel = h * h * df / platen_mass;
  if (!std::isfinite(df) || !(df > 0.0) || !std::isfinite(df / h)) {
    throw InputError(fmt::format(
        "cellbreak dem: load increment: the force increment load_increment * Cn * d = {} N is "
        "not a positive finite number",
        df));
  }
  if (!std::isfinite(cells_mass) || !(cells_mass > 0.0) || !std::isfinite(travel)) {
    throw InputError("cellbreak dem: the sample's mass (density * disk area) is not finite");
  }
  if (travel > 0.1 * d) {
    throw InputError(fmt::format(
        "--time-step: the platen would travel {:.3g} d in one step under one load increment "
        "(h^2 dF / m must stay below 0.1 d): time step or load increment too large for this "
        "sample",
        travel / d));
  }
}

// The quasi-static validity of the settings (docs/dem.md, *Validity of the settings*): the
// run must follow a bond's opening to rupture and the load's approach to the strength in
// steps, or its peak is a number of the time discretisation, not a strength. Both bounds
// are a priori (the sample and the settings only), so a run that breaks them is refused
// before anything is written. `h_source`, `increment_source`: the option or the sample
// field the value came from.
constexpr double kMinStepsToOpen = 10.0;        // steps for a bond to open to rupture
constexpr double kMaxLoadIncrementFine = 1e-3;  // Cn d per step: >= 1 000 steps to Cn d

void check_quasi_static(const meshes::Sample& sample, const dem::BrazilianSettings& s,
                        const std::string& h_source, const std::string& increment_source) {
  const double d = sample.diameter;
  const meshes::Material& m = sample.material;
  double bond_length = 0.0;
  for (const meshes::Bond& b : sample.bonds) bond_length += b.length;
  if (sample.bonds.empty() || sample.cells.empty()) return;  // nothing to resolve
  bond_length /= static_cast<double>(sample.bonds.size());
  const double cell_mass =
      m.density * std::numbers::pi * 0.25 * d * d / static_cast<double>(sample.cells.size());
  // A cell pulled by one bond's cap force Cn l in free flight opens delta_c = Gc / Cn in
  // n = sqrt(2 delta_c m / (Cn l)) / h steps.
  const double delta_c = 2.0 * m.gamma / m.cn;
  const double open_time = std::sqrt(2.0 * delta_c * cell_mass / (m.cn * bond_length));
  const double h = s.simulation.time_step;
  if (std::isfinite(open_time) && open_time / h < kMinStepsToOpen) {
    throw InputError(fmt::format(
        "{}: h = {:.3g} s resolves a bond's opening to rupture (Gc/Cn = {:.3g} m under its "
        "cap force, a mean cell in free flight) in {:.3g} steps, fewer than {:g}: the run "
        "would not be quasi-static; h <= {:.3g} s for this sample",
        h_source, h, delta_c, open_time / h, kMinStepsToOpen, open_time / kMinStepsToOpen));
  }
  if (s.load_increment > kMaxLoadIncrementFine) {
    throw InputError(fmt::format(
        "{}: {:.3g} Cn d per step brings the load to Cn d in {:.3g} steps, fewer than {:g}: "
        "the peak would not be resolved (at most {:g}; --max-load-increment sets the coarse "
        "steps of quiet loading)",
        increment_source, s.load_increment, 1.0 / s.load_increment, 1.0 / kMaxLoadIncrementFine,
        kMaxLoadIncrementFine));
  }
}

// The mixing's settings act with the Anderson acceleration only: given with another, they
// would be ignored without a word.
void check_anderson_options(const DemOptions& o, dem::NlgsAcceleration acceleration) {
  if (o.anderson_options && acceleration != dem::NlgsAcceleration::kAnderson) {
    throw InputError(fmt::format(
        "--anderson-depth, --anderson-start: they apply with --acceleration anderson only (the "
        "acceleration is {})",
        dem::to_string(acceleration)));
  }
}

// --solve-local-problem FILE: the dump solved again from its warm start; the solution is
// compared with the dump's own and the NLGS throughput measured on repeated solves.
void solve_dump(const DemOptions& o, int& status) {
  std::ifstream in(o.solve_file);
  if (!in) throw InputError(o.solve_file + ": cannot be read");
  dem::LocalProblem problem = dem::read_local_problem(in, o.solve_file);
  if (o.acceleration) {  // the dump solved with another acceleration than its own
    problem.nlgs.acceleration =
        dem::nlgs_acceleration_from_string(*o.acceleration, "--acceleration");
    if (o.anderson_options) {
      problem.nlgs.anderson_depth = o.settings.simulation.nlgs.anderson_depth;
      problem.nlgs.anderson_start = o.settings.simulation.nlgs.anderson_start;
    }
  }
  check_anderson_options(o, problem.nlgs.acceleration);
  dem::SweepPool pool(o.settings.simulation.threads);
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
      "%s (step %d, %d bodies, %zu points, %zu parts, %d threads): %d iterations, residual "
      "%.3g, %s; %.1f M local solves per CPU second (%.1f M per wall second, %d solves)\n",
      o.solve_file.c_str(), problem.step, problem.n_bodies, problem.records.size(),
      problem.part_end.size(), o.settings.simulation.threads, stats.iterations, stats.residual,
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
    dem::bond_law_from_string(*o.law, "--law");
    sample.material.law = *o.law;
  }
  dem::BrazilianSettings s = o.settings;
  if (o.acceleration) {
    s.simulation.acceleration =
        dem::nlgs_acceleration_from_string(*o.acceleration, "--acceleration");
  }
  const dem::BrazilianSettings from_sample = dem::settings_from_sample(sample);
  s.simulation.law = from_sample.simulation.law;
  check_anderson_options(o, dem::acceleration_for(s.simulation));
  s.simulation.time_step = o.time_step.value_or(from_sample.simulation.time_step);
  s.load_increment = o.load_increment.value_or(from_sample.load_increment);
  s.dump_local_problem_step = o.dump_step ? static_cast<int>(*o.dump_step) : -1;
  // The threads sweep the parts: without --sweep-parts each thread gets one, and the parts
  // (which set the sweep order) are recorded as always.
  s.simulation.sweep_parts = o.sweep_parts.value_or(s.simulation.threads);
  dem::validate_settings(s, "cellbreak dem");
  check_derived(sample, s);
  check_quasi_static(
      sample, s, o.time_step ? std::string("--time-step") : o.sample + ": loading.time_step",
      o.load_increment ? std::string("--load-increment") : o.sample + ": loading.load_increment");
  // Held until the run ends: no other run writes into the directory meanwhile.
  const RunDirectoryClaim claim =
      claim_run_directory(o.output, "dem", sample, o.overwrite, o.dry_run);
  if (o.dry_run) {
    status = 0;
    return;
  }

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
  status = meshes::is_solver_failure(r.stop_reason) ? 3 : 0;
  if (status == 3) {
    std::fprintf(stderr,
                 "cellbreak: dem: %s: the solver stopped on %s; the result holds the last "
                 "state that counted\n",
                 o.sample.c_str(), meshes::to_string(r.stop_reason));
  }
}

// The law, the time step and the loading (default: the sample's).
void add_loading_options(CLI::App* cmd, DemOptions* o) {
  namespace r = meshes::ranges;
  dem::BrazilianSettings& s = o->settings;
  cmd->add_option("--law", o->law, "Bond law: plateau or mohr-brittle (default: the sample's)");
  add_quantity(cmd, "--time-step", o->time_step, "Time step h, s (default: the sample's)",
               r::time_step);
  add_quantity(cmd, "--load-increment", o->load_increment,
               "Platen force increment per step, in units of Cn*d (default: the sample's)",
               r::load_increment);
  add_quantity(cmd, "--max-load-increment", s.max_load_increment,
               "Largest increment per step, Cn*d, while the response is rigid and proportional "
               "(0: fixed --load-increment)",
               kMaxLoadIncrement)
      ->capture_default_str();
  add_quantity(cmd, "--max-plastic-load-increment", s.max_plastic_load_increment,
               "Largest increment per step, Cn*d, while bond points flow at a cap and the steps "
               "stay calm (no rupture, in equilibrium); at most --max-load-increment",
               kPlasticLoadIncrement)
      ->capture_default_str();
  add_quantity(cmd, "--platen-friction", o->platen_friction,
               "Cell-platen friction (default: the sample's)", r::friction);
  add_quantity(cmd, "--mu", o->mu, "Friction after rupture (default: the sample's)", r::friction);
}

// The time integration, the NLGS and the contact detection.
void add_solver_options(CLI::App* cmd, DemOptions* o) {
  dem::BrazilianSettings& s = o->settings;
  add_quantity(cmd, "--theta-method", s.simulation.theta,
               "Moreau-Jean theta of the time integration", kThetaMethod)
      ->capture_default_str();
  add_quantity(cmd, "--tolerance", s.simulation.nlgs.tolerance,
               "NLGS tolerance on the quadratic-mean relative impulse change", kTolerance)
      ->capture_default_str();
  add_quantity(cmd, "--max-iterations", s.simulation.nlgs.max_iterations,
               "NLGS iteration cap per step", kIterations)
      ->capture_default_str();
  cmd->add_option("--acceleration", o->acceleration,
                  "Between two NLGS sweeps: conjugate (the impulses move on along the last "
                  "direction), anderson (mixing of past iterates) or none (default: the law's, "
                  "conjugate for plateau, anderson for mohr-brittle)");
  add_quantity(cmd, "--anderson-depth", s.simulation.nlgs.anderson_depth,
               "With --acceleration anderson: NLGS iterates (one every fifth sweep) mixed in a "
               "step that has not converged after --anderson-start sweeps (0: plain sweeps)",
               kAndersonDepth)
      ->capture_default_str()
      ->each([o](const std::string&) { o->anderson_options = true; });
  add_quantity(cmd, "--anderson-start", s.simulation.nlgs.anderson_start,
               "With --acceleration anderson: plain NLGS sweeps of a step before the mixing "
               "starts",
               kIterations)
      ->capture_default_str()
      ->each([o](const std::string&) { o->anderson_options = true; });
  add_quantity(cmd, "--alert-distance", s.simulation.alert_distance,
               "Contact detection alert distance, m (0: 1e-3 d)", kAlertDistance)
      ->capture_default_str();
  add_quantity(cmd, "--parallel-sine", s.simulation.parallel_sine,
               "Edges closer than this sine of angle form edge-edge contacts", kParallelSine)
      ->capture_default_str();
  add_quantity(cmd, "--viability-gap", s.simulation.viability_gap,
               "Contacts take part when their predicted gap is below this, m (0: 1e-3 alert)",
               kViabilityGap)
      ->capture_default_str();
  cmd->add_flag(
      "--unscaled-warm-start", [&s](std::int64_t) { s.simulation.scale_warm_start = false; },
      "Warm start from the last step's impulses as they are (default: scaled by the load "
      "ratio)");
  add_quantity(cmd, "--platen-mass", s.simulation.platen_mass,
               "Top platen mass, kg/m (0: the cells' mass)", kPlatenMass)
      ->capture_default_str();
}

// When the run fails and stops.
void add_failure_options(CLI::App* cmd, DemOptions* o) {
  dem::BrazilianSettings& s = o->settings;
  add_quantity(cmd, "--equilibrium-tolerance", s.equilibrium_tolerance,
               "Equilibrium: bottom reaction equals the applied force within this fraction",
               kEquilibriumTolerance)
      ->capture_default_str();
  add_quantity(cmd, "--lost-equilibrium-steps", s.lost_equilibrium_steps,
               "Failure: this many consecutive converged steps out of equilibrium",
               kLostEquilibriumSteps)
      ->capture_default_str();
  add_quantity(cmd, "--hold-steps", s.hold_steps,
               "Failure: after a loss of equilibrium hold the load this many steps at most; "
               "equilibrium regained: loading resumes (0: no hold)",
               kHoldSteps)
      ->capture_default_str();
  add_quantity(cmd, "--split-fraction", s.failure.split_fraction,
               "Failure: two cohesive fragments of at least this fraction of the disk area",
               kSplitFraction)
      ->capture_default_str();
  add_quantity(cmd, "--steps-after-failure", s.failure.steps_after_failure,
               "Steps run after failure (crack pattern), then stop", kStepsAfterFailure)
      ->capture_default_str();
  add_quantity(cmd, "--travel-fraction", s.travel_fraction,
               "Failure (or stop, after failure) when the platen has travelled this fraction of d",
               kTravelFraction)
      ->capture_default_str();
  add_quantity(cmd, "--max-steps", s.max_steps, "Step budget", kSteps)->capture_default_str();
}

// The sweep's parts and threads, the output files, the dump, the run directory.
void add_sweep_and_output_options(CLI::App* cmd, DemOptions* o) {
  dem::BrazilianSettings& s = o->settings;
  add_quantity(cmd, "--output-every", s.output_every, "VTK frame every k steps (0: peak only)",
               kOutputEvery)
      ->capture_default_str();
  add_quantity(cmd, "--dump-local-problem", o->dump_step,
               "Write the local problem of step STEP to DIR/local_problem_STEP.txt", kStep);
  add_quantity(cmd, "--threads", s.simulation.threads,
               "Threads sweeping the NLGS parts (given the parts, results do not depend on it)",
               kThreads)
      ->capture_default_str();
  add_quantity(cmd, "--sweep-parts", o->sweep_parts,
               "Independent parts (strips) of the NLGS sweep, at least --threads (default: "
               "--threads; the parts set the sweep order)",
               kThreads);
  add_quantity(cmd, "--sweep-streams", s.simulation.sweep_streams,
               "Runs of records taken in turn within each part (sets the sweep order; 1: the "
               "build order; 0: the law's default, plateau 4, mohr-brittle 1)",
               kSweepStreams)
      ->capture_default_str();
  cmd->add_option("--solve-local-problem", o->solve_file,
                  "Solve a --dump-local-problem FILE again with the same NLGS from its warm "
                  "start; print iterations, residual and local solves per second");
  cmd->add_flag("--overwrite", o->overwrite,
                "Replace the result of another run in the output directory");
  cmd->add_flag("--dry-run", o->dry_run,
                "Check the sample, every option and the output directory, then exit (0 or 2) "
                "without running or writing anything");
  cmd->add_flag("-q,--quiet", o->quiet, "No summary line");
}

}  // namespace

void add_dem_command(CLI::App& app, int& status) {
  auto o = std::make_shared<DemOptions>();
  CLI::App* cmd = app.add_subcommand(
      "dem", "Contact Dynamics Brazilian test of a sample: result.json, curve.csv, vtk/dem.pvd");
  cmd->add_option("sample", o->sample,
                  "Sample file (sample.json); required unless --solve-local-problem");
  cmd->add_option("-o,--output", o->output, "Output directory")->capture_default_str();
  add_loading_options(cmd, o.get());
  add_solver_options(cmd, o.get());
  add_failure_options(cmd, o.get());
  add_sweep_and_output_options(cmd, o.get());
  cmd->callback([o, &status]() { run(*o, status); });
}

}  // namespace cellbreak::app
