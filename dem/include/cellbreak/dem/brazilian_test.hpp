// The Brazilian test by Contact Dynamics: the top platen pushed down by a force growing
// by load_increment * Cn * d per step (up to max_load_increment while the response is
// rigid and proportional, adaptive_load.hpp), the peak (onset of failure) tracked as DESIGN.md
// defines it (the largest applied force while the bottom reaction equals it within 2 %),
// the run stopped when equilibrium is lost for good (reaction < 0.5 Fc after the peak),
// when the platen has travelled a set fraction of d, or when the step budget is spent.
// Writes DIR/result.json, DIR/curve.csv, DIR/vtk/{cells,bonds,interfaces}_NNNN.vtp and
// DIR/vtk/dem.pvd (frames every k steps and at the peak) and returns the Result.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cellbreak/dem/simulation.hpp"
#include "cellbreak/meshes/result.hpp"
#include "cellbreak/meshes/sample.hpp"

namespace cellbreak::dem {

struct BrazilianSettings {
  SimulationSettings simulation;  // time_step and law taken from here
  double load_increment = 1e-4;   // per step, in units of Cn * d: the fine increment
  // The increment may double per step up to this (Cn * d) while the response is rigid and
  // proportional (adaptive_load.hpp); equal to load_increment: a fixed increment.
  double max_load_increment = 1e-2;
  // ... and up to this while some bond points are at a cap (plastic flow), Cn * d.
  double max_plastic_load_increment = 4e-4;
  int quiet_iterations = 10;  // "converged in a few iterations" for the adaptive increment
  double equilibrium_tolerance = 0.02;
  double stop_reaction_fraction = 0.5;
  double travel_fraction = 0.01;  // stop when the platen has moved this fraction of d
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
  std::int64_t coarse_steps = 0;   // steps taken with an increment above the fine one
  std::int64_t redone_steps = 0;   // coarse steps redone with the fine increment
  std::vector<int> broken_at_end;  // bonds broken when the run stopped, in sample order
};

meshes::Result run_brazilian_test(const meshes::Sample& sample, const std::string& sample_path,
                                  const BrazilianSettings& settings,
                                  const std::filesystem::path& out_dir,
                                  BrazilianRunInfo* info = nullptr);

}  // namespace cellbreak::dem
