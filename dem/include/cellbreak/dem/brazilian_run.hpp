// The Brazilian test by Contact Dynamics: the top platen pushed down by a force growing
// by load_increment * Cn * d per step (up to max_load_increment while the response is
// rigid and proportional, adaptive_load.hpp). The run fails (meshes/failure_monitor.hpp) at the
// first step where the cohesive bonds have split the disk into two large fragments, or at
// the first sustained loss of equilibrium: the bottom reaction off the applied force by
// more than equilibrium_tolerance over lost_equilibrium_steps consecutive converged steps
// and still off after the load has been held for up to hold_steps more (a contained flow
// regains it at the held load and loading resumes), or the platen past travel_fraction * d. Fc is
// the largest force carried (the applied force or the bottom reaction, the smaller) by a step in
// equilibrium before that step; the run stops steps_after_failure steps later, or when the step
// budget is spent (no failure: Fc is then a lower bound). Writes DIR/result.json, DIR/curve.csv,
// DIR/vtk/{cells,bonds,interfaces}_NNNN.vtp and DIR/vtk/dem.pvd (frames every k steps and at the
// peak) and returns the Result.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cellbreak/dem/simulation.hpp"
#include "cellbreak/meshes/failure_monitor.hpp"
#include "cellbreak/meshes/result.hpp"
#include "cellbreak/meshes/sample.hpp"

namespace cellbreak::dem {

struct BrazilianSettings {
  SimulationSettings simulation;  // time_step and law taken from here
  double load_increment = 1e-4;   // per step, in units of Cn * d: the fine increment
  // The increment may double per step up to this (Cn * d) while the response is rigid and
  // proportional (adaptive_load.hpp); 0 or load_increment: a fixed increment. On by
  // default: the steps fall 4x on the plateau law at an unchanged strength (docs/dem.md,
  // "Peak, failure and stop").
  double max_load_increment = 1e-2;
  // ... and up to this (Cn * d) while some bond points are at a cap and the steps are calm
  // (plastic flow); resolved to lie between load_increment and max_load_increment.
  double max_plastic_load_increment = 4e-4;
  int quiet_iterations = 10;  // "converged in a few iterations" for the adaptive increment
  double equilibrium_tolerance = 0.02;
  int lost_equilibrium_steps = 10;  // consecutive converged steps out of equilibrium
  // After lost_equilibrium_steps out of equilibrium the load is held for up to this many
  // steps: a contained flow (a local mechanism that locks again) regains equilibrium at the
  // held load, and loading resumes; a collapse does not, and equilibrium is lost for good.
  // 0: no hold (the loss is final at once).
  int hold_steps = 5000;
  meshes::FailureSettings failure{.split_fraction = 0.1, .steps_after_failure = 200};
  double travel_fraction = 0.01;  // failure (or stop, after failure) at this platen travel
  std::int64_t max_steps = 1000000;
  int output_every = 2000;  // VTK frame every k steps (0: only the peak)
  int dump_local_problem_step = -1;
  bool write_files = true;  // false: compute the Result only (tests, benchmarks)
};

// Settings from the sample (law, time step, load increment), before CLI overrides.
BrazilianSettings settings_from_sample(const meshes::Sample& sample);
// Throws InputError on a non-positive time step, tolerance, load increment, ...
void validate_settings(const BrazilianSettings& settings, const std::string& source);
nlohmann::json settings_to_json(const BrazilianSettings& settings);

struct BrazilianRunInfo {
  std::int64_t steps = 0;
  std::int64_t local_solves = 0;
  double mean_iterations = 0.0;
  std::int64_t unconverged_steps = 0;
  std::int64_t first_unconverged_step = -1;  // -1: every step converged
  std::int64_t coarse_steps = 0;             // steps taken with an increment above the fine one
  std::int64_t redone_steps = 0;             // coarse steps redone with the fine increment
  std::vector<int> broken_at_end;            // bonds broken when the run stopped, in sample order
  std::vector<double> w_at_end;              // per bond (sample order): mean dissipated work, J/m^2
};

meshes::Result run_brazilian_test(const meshes::Sample& sample, const std::string& sample_path,
                                  const BrazilianSettings& settings,
                                  const std::filesystem::path& out_dir,
                                  BrazilianRunInfo* info = nullptr);

}  // namespace cellbreak::dem
