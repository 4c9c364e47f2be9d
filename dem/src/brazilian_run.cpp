#include "cellbreak/dem/brazilian_run.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <vector>

#include "cellbreak/dem/adaptive_load.hpp"
#include "cellbreak/meshes/atomic_file.hpp"
#include "cellbreak/meshes/error.hpp"
#include "cellbreak/meshes/failure_monitor.hpp"
#include "cellbreak/meshes/result_io.hpp"
#include "cellbreak/meshes/vtk_output.hpp"
#include "equilibrium_watch.hpp"
#include "frame.hpp"
#include "vtk_frames.hpp"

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

// The settings as the run uses them: the simulation's defaults resolved (sweep streams,
// acceleration), a fixed increment as its own cap, the plastic cap between the fine increment
// and the largest one.
BrazilianSettings resolved(BrazilianSettings s, const SimulationSettings& simulation) {
  s.simulation = simulation;
  if (s.max_load_increment == 0.0) s.max_load_increment = s.load_increment;
  s.max_plastic_load_increment =
      std::clamp(s.max_plastic_load_increment, s.load_increment, s.max_load_increment);
  return s;
}

// One Brazilian run, in the order of run(): the simulation and the load control set up
// (constructor), load steps to failure, the result, the files. Force control: the platen load
// is set before each step (constant during the step, the force at t + theta h), its increment
// chosen by AdaptiveLoad, none while the EquilibriumWatch holds the load. The state at Fc (the
// peak frame) is captured in one place, capture_peak().
class BrazilianRun {
 public:
  BrazilianRun(const meshes::Sample& sample, const std::string& sample_path,
               const BrazilianSettings& settings, const fs::path& out_dir)
      : sample_(sample),
        sample_path_(sample_path),
        out_dir_(out_dir),
        sim_(sample, settings.simulation),
        settings_(resolved(settings, sim_.settings())),
        top_(sim_.bodies().top_platen()),
        control_(force(settings_.load_increment), force(settings_.max_load_increment),
                 force(settings_.max_plastic_load_increment), settings_.quiet_iterations),
        frames_{out_dir / "vtk", sample, sim_.bodies(), {}, 0},
        failure_(sample, settings_.failure),
        equilibrium_(sample, settings_) {
    sim_.add_load({.body = top_});
    top_y0_ = sim_.bodies().y[top_];
  }
  // The watch and the frame writer hold references into this object.
  BrazilianRun(const BrazilianRun&) = delete;
  BrazilianRun& operator=(const BrazilianRun&) = delete;

  meshes::Result run(BrazilianRunInfo* info) {
    if (settings_.write_files) fs::create_directories(out_dir_ / "vtk");
    load_to_failure();
    const Frame last = make_frame(sim_, report_, step_load_.empty() ? 0.0 : step_load_.back(),
                                  displacement(), failure_.fragments().fragment_of_cell());
    if (!have_peak_) peak_ = last;
    const meshes::Result result = make_result(last);
    if (settings_.write_files) write_files(result);
    if (info != nullptr) fill_info(*info, sim_, step_, tally_, control_, last);
    return result;
  }

 private:
  // A load in units of Cn d, in N (per unit thickness).
  double force(double in_cn_d) const { return in_cn_d * sample_.material.cn * sample_.diameter; }
  double displacement() const { return top_y0_ - sim_.bodies().y[top_]; }

  void load_to_failure() {
    curve_ << kCurveHeader;
    while (step_ < settings_.max_steps) {
      const std::optional<double> load = load_step();
      if (!load) continue;  // redone with the fine increment
      if (!record_step(*load)) break;
    }
  }

  // One step under the next load; the load if the step is kept, nothing if the coarse
  // increment broke its regime's rule and the step was undone (AdaptiveLoad).
  std::optional<double> load_step() {
    std::ostringstream dump;
    const bool dumping = settings_.write_files && step_ == settings_.dump_local_problem_step;
    if (dumping) control_.use_fine();  // a dumped step is never redone
    std::optional<SimulationSnapshot> before;
    if (control_.coarse()) before = sim_.snapshot();
    control_.hold(equilibrium_.holding());
    const double load = control_.force_entering(settings_.simulation.theta);
    sim_.set_load(0, {.body = top_, .fy0 = -load});
    report_ = sim_.step(dumping ? &dump : nullptr);
    const LoadStepOutcome outcome{.report = report_,
                                  .bond_points_off_stick = sim_.bond_points_off_stick(),
                                  .in_equilibrium = equilibrium_.in_equilibrium(report_, load)};
    if (!control_.accept(outcome)) {
      sim_.restore(*before);
      return std::nullopt;
    }
    if (dumping) {
      write_file_atomically(out_dir_ / fmt::format("local_problem_{}.txt", step_), dump.str());
    }
    return load;
  }

  // The kept step's records (curve row, peak, frames, failure verdict); false when the run
  // stops here.
  bool record_step(double load) {
    step_load_.push_back(load);
    step_carried_.push_back(std::min(load, report_.bottom_force));
    const double moved = displacement();
    if (!step_is_finite(sim_, report_, moved)) {
      stop_reason_ = meshes::StopReason::kNonFinite;
      return false;
    }
    tally_.add(report_, step_);
    const bool travelled = moved >= settings_.travel_fraction * sample_.diameter;
    const meshes::StepVerdict verdict =
        equilibrium_.observe(failure_, sim_, report_, static_cast<int>(step_), load, travelled);
    const std::vector<int>& fragment_of_cell = failure_.fragments().fragment_of_cell();
    curve_ << curve_row(sim_, report_, step_, moved, load, failure_);
    if (verdict.new_peak) capture_peak(load, moved, fragment_of_cell);
    // The first loss of equilibrium (the first hold, or failure before any): Fc so far is what
    // the run would report without the hold, whose path is the same up to this step.
    if (first_loss_step_ < 0 && (equilibrium_.holds() > 0 || verdict.failed_now)) {
      first_loss_step_ = step_;
      first_loss_force_ = failure_.peak_force();
    }
    ++step_;
    const bool periodic = settings_.output_every > 0 && step_ % settings_.output_every == 0;
    if (settings_.write_files && (periodic || verdict.failed_now)) {
      frames_.write(make_frame(sim_, report_, load, moved, fragment_of_cell));
    }
    if (verdict.stop) {
      stop_reason_ = meshes::StopReason::kFailed;
      return false;
    }
    if (travelled && failure_.failed() && !verdict.failed_now) {
      stop_reason_ = meshes::StopReason::kPlatenTravel;
      return false;
    }
    return true;
  }

  // {step, force, sigma_c_over_cn} of the first loss of equilibrium.
  nlohmann::json first_loss_json() const {
    meshes::PeakResult at;
    at.force = first_loss_force_;
    meshes::fill_peak_stresses(at, sample_.diameter, sample_.material.cn);
    return {{"step", first_loss_step_},
            {"force", first_loss_force_},
            {"sigma_c_over_cn", at.sigma_c_over_cn}};
  }

  // The state at the new largest carried force (Fc so far): the frame that result.json
  // describes (bonds, energies at the peak) and that is written as the peak's VTK frame.
  void capture_peak(double load, double moved, const std::vector<int>& fragment_of_cell) {
    peak_ = make_frame(sim_, report_, load, moved, fragment_of_cell);
    have_peak_ = true;
  }

  meshes::Result make_result(const Frame& last) const {
    meshes::Result r;
    r.method = "dem";
    r.law = to_string(settings_.simulation.law);
    r.solver_settings = settings_to_json(settings_);
    r.solver_statistics = statistics_json(step_, tally_, control_, peak_, last);
    r.solver_statistics["equilibrium_holds"] = equilibrium_.holds();
    r.solver_statistics["held_steps"] = equilibrium_.held_steps();
    if (first_loss_step_ >= 0) r.solver_statistics["first_loss"] = first_loss_json();
    r.stop_reason = stop_reason_;
    r.sample = meshes::summarise_sample(sample_, sample_path_);
    // Fc is the largest force carried (applied force or bottom reaction, the smaller) by a step
    // in equilibrium before the failure step; without a failure (the budget ran out) it is a
    // lower bound and found is false.
    failure_.fill(r.peak);
    r.peak.time = peak_.time;
    r.peak.platen_displacement = peak_.displacement;
    r.peak.step = peak_.step;
    meshes::fill_peak_stresses(r.peak, sample_.diameter, sample_.material.cn);
    r.energies = to_energies(last.energies);
    r.energies_at_peak = to_energies(peak_.energies);
    r.bonds = bond_results(sample_, peak_, step_carried_);
    r.platen_contacts = peak_.platen_contacts;  // for its limit load (docs/limit.md)
    r.curve_csv = "curve.csv";
    r.pvd = "vtk/dem.pvd";
    return r;
  }

  void write_files(const meshes::Result& r) {
    frames_.write(peak_);
    std::stable_sort(
        frames_.entries.begin(), frames_.entries.end(),
        [](const meshes::PvdEntry& a, const meshes::PvdEntry& b) { return a.time < b.time; });
    meshes::write_pvd(frames_.entries, out_dir_ / "vtk" / "dem.pvd");
    write_file_atomically(out_dir_ / "curve.csv", curve_.str());
    meshes::write_result(r, out_dir_ / "result.json");
  }

  const meshes::Sample& sample_;
  const std::string& sample_path_;
  fs::path out_dir_;
  Simulation sim_;
  const BrazilianSettings settings_;  // resolved
  int top_;
  double top_y0_ = 0.0;
  AdaptiveLoad control_;
  FrameWriter frames_;
  meshes::FailureMonitor failure_;
  EquilibriumWatch equilibrium_;
  // What the steps leave.
  std::ostringstream curve_;
  std::vector<double> step_load_;     // the applied force of every step taken
  std::vector<double> step_carried_;  // min(applied force, bottom reaction) of every step
  Frame peak_;
  bool have_peak_ = false;
  std::int64_t first_loss_step_ = -1;  // the step of the first loss of equilibrium
  double first_loss_force_ = 0.0;      // Fc so far at it
  meshes::StopReason stop_reason_ = meshes::StopReason::kMaxSteps;
  SolverTally tally_;
  StepReport report_;
  std::int64_t step_ = 0;
};

}  // namespace

meshes::Result run_brazilian_test(const meshes::Sample& sample, const std::string& sample_path,
                                  const BrazilianSettings& settings, const fs::path& out_dir,
                                  BrazilianRunInfo* info) {
  validate_settings(settings, "dem settings");
  BrazilianRun run(sample, sample_path, settings, out_dir);
  return run.run(info);
}

}  // namespace cellbreak::dem
