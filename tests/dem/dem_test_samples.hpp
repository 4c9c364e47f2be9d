// Hand-made samples for the DEM tests: squares of side L sharing bit-identical vertices.
// They are not disks (validate_sample would refuse them); the Simulation does not need
// one. Header-only, tests only.
#pragma once

#include <sstream>
#include <string>

#include "cellbreak/dem/simulation.hpp"
#include "cellbreak/meshes/sample.hpp"
#include "cellbreak/meshes/sample_generator.hpp"

namespace cellbreak::dem::testing {

// Settings for hand-loaded cells: no platens, a small time step and a tight NLGS.
inline SimulationSettings free_settings(BondLaw law = BondLaw::kPlateau) {
  SimulationSettings s;
  s.law = law;
  s.time_step = 5e-8;
  s.nlgs.tolerance = 1e-12;
  s.nlgs.max_iterations = 200;
  s.bottom_platen = false;
  s.top_platen = false;
  return s;
}

// Two squares side by side, [0, L] x [0, L] and [L, 2L] x [0, L], with `bonded` one bond
// along x = L (cell 0 -> cell 1, normal +x).
inline meshes::Sample two_squares(double side, bool bonded = true) {
  meshes::Sample s;
  s.diameter = 2 * side;
  s.vertices = {{0, 0}, {side, 0}, {2 * side, 0}, {0, side}, {side, side}, {2 * side, side}};
  s.cells = {{0, 1, 4, 3}, {1, 2, 5, 4}};
  if (bonded) s.bonds = {{0, 1, 1, 4, side, {1.0, 0.0}}};
  return s;
}

// `n` squares stacked along y, [0, L] x [kL, (k+1)L], not bonded.
inline meshes::Sample column(double side, int n) {
  meshes::Sample s;
  s.diameter = side;
  for (int k = 0; k <= n; ++k) {
    s.vertices.push_back({0, k * side});
    s.vertices.push_back({side, k * side});
  }
  for (int k = 0; k < n; ++k) s.cells.push_back({2 * k, 2 * k + 1, 2 * k + 3, 2 * k + 2});
  return s;
}

// The local-problem dump (local_problem_dump.hpp) of a loaded step of the eta = 1, N0 = 100
// disk: bond points yielding, platen contacts, 532 points.
inline std::string dump_of_a_loaded_step(int sweep_parts, BondLaw law = BondLaw::kPlateau) {
  meshes::GeneratorParameters p;
  p.eta = 1.0;
  p.n_reference = 100;
  const meshes::Sample sample = meshes::generate_sample(p);
  SimulationSettings s;
  s.law = law;
  s.time_step = 1e-7;
  s.sweep_parts = sweep_parts;
  Simulation sim(sample, s);
  // 2e-2 Cn d per step: about 0.9 Cn d (sigma ~ 0.6 Cn) after 45 steps.
  const double df = 2e-2 * sample.material.cn * sample.diameter;
  sim.add_load({.body = sim.bodies().top_platen(), .fy1 = -df / s.time_step});
  for (int k = 0; k < 45; ++k) sim.step();
  std::ostringstream dump;
  sim.step(&dump);
  return dump.str();
}

}  // namespace cellbreak::dem::testing
