#include "cellbreak/dem/brazilian_test.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <vector>

#include "cellbreak/dem/adaptive_load.hpp"
#include "cellbreak/dem/frame.hpp"
#include "cellbreak/dem/vtk_frames.hpp"
#include "cellbreak/meshes/atomic_file.hpp"
#include "cellbreak/meshes/error.hpp"
#include "cellbreak/meshes/failure_monitor.hpp"
#include "cellbreak/meshes/result_io.hpp"
#include "cellbreak/meshes/vtk_output.hpp"

namespace cellbreak::dem {

namespace fs = std::filesystem;

BrazilianSettings settings_from_sample(const meshes::Sample& sample) {
  BrazilianSettings s;
  s.simulation.law = bond_law_from_string(sample.material.law, "sample: material.law");
  s.simulation.time_step = sample.loading.time_step;
  s.load_increment = sample.loading.load_increment;
  return s;
}

void validate_settings(const BrazilianSettings& s, const std::string& source) {
  auto positive = [&](double v, const char* name) {
    if (!(v > 0.0) || !std::isfinite(v)) {
      throw InputError(fmt::format("{}: {} must be positive and finite (got {})", source, name, v));
    }
  };
  positive(s.simulation.time_step, "time step");
  positive(s.simulation.nlgs.tolerance, "NLGS tolerance");
  positive(s.load_increment, "load increment");
  if (!(s.max_load_increment >= 0.0) || !std::isfinite(s.max_load_increment)) {
    throw InputError(fmt::format("{}: max load increment must be >= 0 and finite (got {})", source,
                                 s.max_load_increment));
  }
  positive(s.max_plastic_load_increment, "max plastic load increment");
  if (s.max_load_increment > 0.0 && s.max_load_increment < s.load_increment) {
    throw InputError(fmt::format("{}: max load increment must be >= the load increment {} (got {})",
                                 source, s.load_increment, s.max_load_increment));
  }
  if (s.quiet_iterations < 1) throw InputError(source + ": quiet iterations must be >= 1");
  if (s.simulation.threads > s.simulation.sweep_parts) {
    // The threads sweep the independent parts; more threads than parts would sit idle.
    throw InputError(fmt::format(
        "{}: threads ({}) exceed the sweep parts ({}): give --sweep-parts at least the thread "
        "count (the parts set the sweep order, the threads do not)",
        source, s.simulation.threads, s.simulation.sweep_parts));
  }
  positive(s.equilibrium_tolerance, "equilibrium tolerance");
  positive(s.travel_fraction, "travel fraction");
  if (!(s.simulation.theta >= 0.5 && s.simulation.theta <= 1.0)) {
    throw InputError(
        fmt::format("{}: theta must lie in [0.5, 1] (got {})", source, s.simulation.theta));
  }
  if (s.simulation.nlgs.max_iterations < 1) {
    throw InputError(source + ": max iterations must be at least 1");
  }
  if (s.simulation.nlgs.anderson_depth < 0 || s.simulation.nlgs.anderson_depth > 16) {
    throw InputError(fmt::format("{}: Anderson depth must lie in [0, 16] (got {})", source,
                                 s.simulation.nlgs.anderson_depth));
  }
  if (s.simulation.nlgs.anderson_start < 1) {
    throw InputError(source + ": Anderson start must be at least 1");
  }
  if (s.max_steps < 1) throw InputError(source + ": max steps must be at least 1");
  if (s.simulation.sweep_parts < 1 || s.simulation.sweep_parts > 64) {
    throw InputError(fmt::format("{}: sweep parts must lie in [1, 64] (got {})", source,
                                 s.simulation.sweep_parts));
  }
  if (s.simulation.sweep_streams < 0 || s.simulation.sweep_streams > 64) {
    throw InputError(fmt::format("{}: sweep streams must lie in [0, 64] (got {})", source,
                                 s.simulation.sweep_streams));
  }
  if (s.simulation.threads < 1 || s.simulation.threads > 64) {
    throw InputError(
        fmt::format("{}: threads must lie in [1, 64] (got {})", source, s.simulation.threads));
  }
  if (s.lost_equilibrium_steps < 1) {
    throw InputError(source + ": lost-equilibrium steps must be at least 1");
  }
  if (s.hold_steps < 0) throw InputError(source + ": hold steps must be >= 0");
  meshes::validate_failure_settings(s.failure, source);
  if (s.output_every < 0) throw InputError(source + ": output-every must be >= 0");
  if (s.simulation.alert_distance < 0.0 || s.simulation.platen_mass < 0.0 ||
      s.simulation.viability_gap < 0.0 ||
      !(s.simulation.parallel_sine > 0.0 && s.simulation.parallel_sine < 1.0)) {
    throw InputError(
        source +
        ": alert distance, viability gap and platen mass must be >= 0, parallel sine in (0, 1)");
  }
}

nlohmann::json settings_to_json(const BrazilianSettings& s) {
  nlohmann::json j = nlohmann::json::object();
  j["law"] = to_string(s.simulation.law);
  j["time_step"] = s.simulation.time_step;
  j["theta"] = s.simulation.theta;
  j["load_increment"] = s.load_increment;
  j["max_load_increment"] = s.max_load_increment;
  j["max_plastic_load_increment"] = s.max_plastic_load_increment;
  j["quiet_iterations"] = s.quiet_iterations;
  j["nlgs_tolerance"] = s.simulation.nlgs.tolerance;
  j["nlgs_max_iterations"] = s.simulation.nlgs.max_iterations;
  j["nlgs_acceleration"] = to_string(acceleration_for(s.simulation));  // the law's resolved
  j["nlgs_anderson_depth"] = s.simulation.nlgs.anderson_depth;
  j["nlgs_anderson_start"] = s.simulation.nlgs.anderson_start;
  j["alert_distance"] = s.simulation.alert_distance;
  j["parallel_sine"] = s.simulation.parallel_sine;
  j["viability_gap"] = s.simulation.viability_gap;
  j["scale_warm_start"] = s.simulation.scale_warm_start;
  j["sweep_parts"] = s.simulation.sweep_parts;           // not threads: results do not depend on it
  j["sweep_streams"] = sweep_streams_for(s.simulation);  // the law's default resolved
  j["platen_mass"] = s.simulation.platen_mass;
  j["equilibrium_tolerance"] = s.equilibrium_tolerance;
  j["lost_equilibrium_steps"] = s.lost_equilibrium_steps;
  j["hold_steps"] = s.hold_steps;
  j["split_fraction"] = s.failure.split_fraction;
  j["steps_after_failure"] = s.failure.steps_after_failure;
  j["travel_fraction"] = s.travel_fraction;
  j["max_steps"] = s.max_steps;
  j["output_every"] = s.output_every;
  j["dump_local_problem_step"] = s.dump_local_problem_step;
  return j;
}

namespace {

meshes::Energies to_energies(const EnergyTotals& e) {
  meshes::Energies out;
  out.platen_work = e.external_work;
  out.kinetic = e.kinetic;
  out.bond_dissipation = e.bond;
  out.friction_dissipation = e.friction;
  out.impact_loss = e.impact;
  return out;
}

struct FrameWriter {
  fs::path vtk_dir;
  const meshes::Sample& sample;
  const Bodies& bodies;
  std::vector<meshes::PvdEntry> entries;
  int count = 0;

  void write(const Frame& f) {
    const std::string tag = fmt::format("{:04d}", count++);
    const std::string names[3] = {"cells_" + tag + ".vtp", "bonds_" + tag + ".vtp",
                                  "interfaces_" + tag + ".vtp"};
    write_cells_vtp(f, bodies, vtk_dir / names[0]);
    write_bonds_vtp(f, sample, vtk_dir / names[1]);
    write_interfaces(f, sample, vtk_dir / names[2]);
    for (int part = 0; part < 3; ++part) entries.push_back({f.time, names[part], part});
  }
};

}  // namespace

namespace {

// The step's numbers that every output depends on are finite (a solver never writes NaN).
bool step_is_finite(const Simulation& sim, const StepReport& report, double displacement) {
  const EnergyTotals& e = sim.energies();
  double sum = report.bottom_force + report.top_force + report.nlgs.residual + displacement +
               e.external_work + e.kinetic + e.bond + e.friction + e.impact;
  const Bodies& b = sim.bodies();
  for (int i = 0; i < b.size(); ++i) sum += b.x[i] + b.y[i] + b.vx[i] + b.vy[i] + b.omega[i];
  return std::isfinite(sum);
}

constexpr const char* kCurveHeader =
    "step,time,platen_displacement,applied_force,top_force,bottom_force,broken_bonds,"
    "platen_work,kinetic,bond_dissipation,friction_dissipation,impact_loss,iterations,"
    "residual,fragments\n";

std::string curve_row(const Simulation& sim, const StepReport& report, std::int64_t step,
                      double displacement, double load, const meshes::FailureMonitor& failure) {
  const EnergyTotals& e = sim.energies();
  return fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", step, sim.time(),
                     displacement, load, report.top_force, report.bottom_force,
                     sim.broken_bond_count(), e.external_work, e.kinetic, e.bond, e.friction,
                     e.impact, report.nlgs.iterations, report.nlgs.residual,
                     failure.fragments().fragments().size());
}

// The DEM's side of the failure criterion: a step is in equilibrium when the bottom
// reaction equals the applied force within the tolerance. After lost_equilibrium_steps
// consecutive converged steps out of it (an unconverged step's reaction is not trusted
// either way: it neither starts nor ends such a run) the load is held: if as many
// converged steps in a row regain equilibrium within hold_steps, the flow was contained
// and loading resumes; otherwise (or when the platen has travelled its limit) equilibrium
// is lost for good. Without the hold a local mechanism that locks again after a few
// hundred steps ends the run as if the disk had collapsed (docs/dem.md, "Failure").
class EquilibriumWatch {
 public:
  EquilibriumWatch(const meshes::Sample& sample, const BrazilianSettings& settings)
      : settings_(settings), cohesive_(sample.bonds.size(), 1) {}

  bool holding() const { return holding_; }
  std::int64_t holds() const { return holds_; }
  std::int64_t held_steps() const { return held_steps_; }

  meshes::StepVerdict observe(meshes::FailureMonitor& failure, const Simulation& sim,
                              const StepReport& report, int step, double load, bool travelled) {
    const bool equilibrium =
        std::abs(report.bottom_force - load) <= settings_.equilibrium_tolerance * load;
    if (report.nlgs.converged) {
      lost_run_ = equilibrium ? 0 : lost_run_ + 1;
      regained_run_ = equilibrium ? regained_run_ + 1 : 0;
    }
    // After failure (a loss reported here fails the run at once) nothing is held: the
    // monitor only counts the steps after failure.
    bool lost = false;
    if (failure.failed()) {
      holding_ = false;
    } else if (holding_) {
      ++held_steps_;
      ++hold_length_;
      if (regained_run_ >= settings_.lost_equilibrium_steps) {
        holding_ = false;
      } else if (hold_length_ >= settings_.hold_steps) {
        lost = true;
      }
    } else if (lost_run_ >= settings_.lost_equilibrium_steps) {
      if (settings_.hold_steps > 0) {
        holding_ = true;
        hold_length_ = 0;
        regained_run_ = 0;
        ++holds_;
      } else {
        lost = true;
      }
    }
    for (std::size_t k = 0; k < cohesive_.size(); ++k) {
      cohesive_[k] = sim.bond_broken(static_cast<int>(k)) ? 0 : 1;
    }
    return failure.observe({.step = step,
                            .cohesive = &cohesive_,
                            .equilibrium_lost = lost || travelled,
                            .counts_for_strength = equilibrium,
                            // The force the sample carried: within the tolerance the applied force
                            // can run ahead of the reaction while a mechanism has started to flow
                            // (a plastic plateau), and Fc would then exceed the collapse load by up
                            // to the tolerance (docs/verification-ladder.md, the chord rung).
                            .strength_force = std::min(load, report.bottom_force),
                            .carried_force = report.bottom_force});
  }

 private:
  const BrazilianSettings& settings_;
  std::vector<char> cohesive_;
  int lost_run_ = 0;      // consecutive converged steps out of equilibrium
  int regained_run_ = 0;  // consecutive converged steps in equilibrium
  bool holding_ = false;
  int hold_length_ = 0;  // steps of the current hold
  std::int64_t holds_ = 0;
  std::int64_t held_steps_ = 0;
};

// NLGS figures over the run.
struct SolverTally {
  std::int64_t iterations = 0, unconverged = 0, local_solves = 0, mixes = 0, restarts = 0;
  std::int64_t first_unconverged = -1;
  int max_iterations = 0;
  double max_residual = 0.0;

  void add(const StepReport& report, std::int64_t step) {
    iterations += report.nlgs.iterations;
    local_solves += report.nlgs.local_solves;
    mixes += report.nlgs.mixed_iterations;
    restarts += report.nlgs.conjugate_restarts;
    max_iterations = std::max(max_iterations, report.nlgs.iterations);
    max_residual = std::max(max_residual, report.nlgs.residual);
    if (!report.nlgs.converged && unconverged++ == 0) first_unconverged = step;
  }
};

// Per bond (sample order) at the frame `peak`; broke_at_load from the force carried (applied
// force or bottom reaction, the smaller, as for Fc) at the step at which the bond lost its
// last point.
std::vector<meshes::BondResult> bond_results(const meshes::Sample& sample, const Frame& peak,
                                             const std::vector<double>& step_carried) {
  std::vector<meshes::BondResult> bonds;
  for (std::size_t k = 0; k < sample.bonds.size(); ++k) {
    const BondFrame& b = peak.bonds[k];
    const int i = sample.bonds[k].cell_i, j = sample.bonds[k].cell_j;
    meshes::BondResult br;
    br.cell_i = i;
    br.cell_j = j;
    br.state = b.state;
    br.force = b.force;
    br.branch = {peak.x[j] - peak.x[i], peak.y[j] - peak.y[i]};
    br.length = sample.bonds[k].length;
    br.w = b.w;
    br.f_n = b.f_n;
    br.f_t = b.f_t;
    if (b.broke_step >= 0) {
      br.broke_at_load = step_carried.at(static_cast<std::size_t>(b.broke_step));
      br.break_mode = to_string(b.mode);
    }
    bonds.push_back(br);
  }
  return bonds;
}

nlohmann::json statistics_json(std::int64_t steps, const SolverTally& t,
                               const AdaptiveLoad& control, const Frame& peak, const Frame& last) {
  nlohmann::json stats = nlohmann::json::object();
  stats["steps"] = steps;
  stats["total_iterations"] = t.iterations;
  stats["mean_iterations"] = steps > 0 ? static_cast<double>(t.iterations) / steps : 0.0;
  stats["max_iterations_in_a_step"] = t.max_iterations;
  stats["unconverged_steps"] = t.unconverged;
  stats["coarse_steps"] = control.coarse_steps();
  stats["redone_steps"] = control.redone_steps();
  stats["max_final_residual"] = t.max_residual;
  stats["local_solves"] = t.local_solves;
  stats["anderson_mixes"] = t.mixes;
  stats["conjugate_restarts"] = t.restarts;
  stats["broken_bonds_at_peak"] = peak.broken_bonds;
  stats["broken_bonds_at_end"] = last.broken_bonds;
  return stats;
}

void fill_info(BrazilianRunInfo& info, const Simulation& sim, std::int64_t steps,
               const SolverTally& t, const AdaptiveLoad& control, const Frame& last) {
  info.steps = steps;
  info.local_solves = t.local_solves;
  info.mean_iterations = steps > 0 ? static_cast<double>(t.iterations) / steps : 0.0;
  info.unconverged_steps = t.unconverged;
  info.coarse_steps = control.coarse_steps();
  info.redone_steps = control.redone_steps();
  info.first_unconverged_step = t.first_unconverged;
  info.broken_at_end.clear();
  info.w_at_end.clear();
  for (std::size_t k = 0; k < last.bonds.size(); ++k) {
    if (sim.bond_broken(static_cast<int>(k))) info.broken_at_end.push_back(static_cast<int>(k));
    info.w_at_end.push_back(last.bonds[k].w);
  }
}

}  // namespace

meshes::Result run_brazilian_test(const meshes::Sample& sample, const std::string& sample_path,
                                  const BrazilianSettings& settings_in, const fs::path& out_dir,
                                  BrazilianRunInfo* info) {
  validate_settings(settings_in, "dem settings");
  Simulation sim(sample, settings_in.simulation);
  BrazilianSettings settings = settings_in;
  settings.simulation = sim.settings();  // with the defaults resolved
  if (settings.max_load_increment == 0.0) settings.max_load_increment = settings.load_increment;
  settings.max_plastic_load_increment = std::clamp(
      settings.max_plastic_load_increment, settings.load_increment, settings.max_load_increment);
  const double theta = settings.simulation.theta;
  const double d = sample.diameter;
  const double df = settings.load_increment * sample.material.cn * d;
  const int top = sim.bodies().top_platen();
  // Force control: the platen load is set before each step (constant during the step,
  // the force at t + theta h), its increment chosen by AdaptiveLoad.
  sim.add_load({.body = top});
  AdaptiveLoad control(df, settings.max_load_increment * sample.material.cn * d,
                       settings.max_plastic_load_increment * sample.material.cn * d,
                       settings.quiet_iterations);
  std::vector<double> step_load;     // the applied force of every step taken
  std::vector<double> step_carried;  // min(applied force, bottom reaction) of every step
  const double top_y0 = sim.bodies().y[top];

  if (settings.write_files) fs::create_directories(out_dir / "vtk");
  FrameWriter frames{out_dir / "vtk", sample, sim.bodies(), {}, 0};

  std::ostringstream curve;
  curve << kCurveHeader;
  meshes::FailureMonitor failure(sample, settings.failure);
  EquilibriumWatch equilibrium(sample, settings);
  Frame peak;
  bool have_peak = false;
  meshes::StopReason stop_reason = meshes::StopReason::kMaxSteps;
  SolverTally tally;
  StepReport report;
  std::int64_t step = 0;
  while (step < settings.max_steps) {
    std::ostringstream dump;
    const bool dumping = settings.write_files && step == settings.dump_local_problem_step;
    if (dumping) control.use_fine();  // a dumped step is never redone
    std::optional<SimulationSnapshot> before;
    if (control.coarse()) before = sim.snapshot();
    control.hold(equilibrium.holding());
    const double load = control.force_entering(theta);
    sim.set_load(0, {.body = top, .fy0 = -load});
    report = sim.step(dumping ? &dump : nullptr);
    const LoadStepOutcome outcome{.report = report,
                                  .bond_points_off_stick = sim.bond_points_off_stick(),
                                  .in_equilibrium = std::abs(report.bottom_force - load) <=
                                                    settings.equilibrium_tolerance * load};
    if (!control.accept(outcome)) {
      sim.restore(*before);  // the coarse increment broke its regime's rule: redo it finely
      continue;
    }
    step_load.push_back(load);
    step_carried.push_back(std::min(load, report.bottom_force));
    if (dumping) {
      write_file_atomically(out_dir / fmt::format("local_problem_{}.txt", step), dump.str());
    }
    const double displacement = top_y0 - sim.bodies().y[top];
    if (!step_is_finite(sim, report, displacement)) {
      stop_reason = meshes::StopReason::kNonFinite;
      break;
    }
    tally.add(report, step);

    const bool travelled = displacement >= settings.travel_fraction * d;
    const meshes::StepVerdict verdict =
        equilibrium.observe(failure, sim, report, static_cast<int>(step), load, travelled);
    const std::vector<int>& fragment_of_cell = failure.fragments().fragment_of_cell();

    curve << curve_row(sim, report, step, displacement, load, failure);
    if (verdict.new_peak) {
      peak = make_frame(sim, report, load, displacement, fragment_of_cell);
      have_peak = true;
    }
    ++step;
    const bool periodic = settings.output_every > 0 && step % settings.output_every == 0;
    if (settings.write_files && (periodic || verdict.failed_now)) {
      frames.write(make_frame(sim, report, load, displacement, fragment_of_cell));
    }
    if (verdict.stop) {
      stop_reason = meshes::StopReason::kFailed;
      break;
    }
    if (travelled && failure.failed() && !verdict.failed_now) {
      stop_reason = meshes::StopReason::kPlatenTravel;
      break;
    }
  }
  const Frame last =
      make_frame(sim, report, step_load.empty() ? 0.0 : step_load.back(),
                 top_y0 - sim.bodies().y[top], failure.fragments().fragment_of_cell());
  if (!have_peak) peak = last;

  meshes::Result r;
  r.method = "dem";
  r.law = to_string(settings.simulation.law);
  r.solver_settings = settings_to_json(settings);
  r.solver_statistics = statistics_json(step, tally, control, peak, last);
  r.solver_statistics["equilibrium_holds"] = equilibrium.holds();
  r.solver_statistics["held_steps"] = equilibrium.held_steps();
  r.stop_reason = stop_reason;
  r.sample = meshes::summarise_sample(sample, sample_path);
  // Fc is the largest force carried (applied force or bottom reaction, the smaller) by a step
  // in equilibrium before the failure step; without a
  // failure (the budget ran out) it is a lower bound and found is false.
  failure.fill(r.peak);
  r.peak.time = peak.time;
  r.peak.platen_displacement = peak.displacement;
  r.peak.step = peak.step;
  meshes::fill_peak_stresses(r.peak, d, sample.material.cn);
  r.energies = to_energies(last.energies);
  r.energies_at_peak = to_energies(peak.energies);
  r.bonds = bond_results(sample, peak, step_carried);
  r.platen_contacts = peak.platen_contacts;
  r.curve_csv = "curve.csv";
  r.pvd = "vtk/dem.pvd";
  if (settings.write_files) {
    frames.write(peak);
    std::stable_sort(
        frames.entries.begin(), frames.entries.end(),
        [](const meshes::PvdEntry& a, const meshes::PvdEntry& b) { return a.time < b.time; });
    meshes::write_pvd(frames.entries, out_dir / "vtk" / "dem.pvd");
    write_file_atomically(out_dir / "curve.csv", curve.str());
    meshes::write_result(r, out_dir / "result.json");
  }
  if (info != nullptr) fill_info(*info, sim, step, tally, control, last);
  return r;
}

}  // namespace cellbreak::dem
