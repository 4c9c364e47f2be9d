// The DEM side of the verification ladder (docs/verification-ladder.md): a column of three
// square cells loaded by ramped forces and moments on its end cells (tension, or shear
// with end moments), and the Brazilian rungs through dem::run_brazilian_test. Each
// function returns the limit load the run reached, in N. Header-only, used by
// tests/dem/test_ladder.cpp and bench/bench_ladder.cpp.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "cellbreak/dem/brazilian_run.hpp"
#include "cellbreak/dem/simulation.hpp"
#include "cellbreak/meshes/sample.hpp"
#include "ladder_samples.hpp"

namespace cellbreak::testing {

enum class ColumnLoading { kTension, kShear };

// The column under end loads growing from `start` to past the limit at `rate` (N/s): in
// tension cell 2 pulled by +F along y and cell 0 by -F; in shear cell 2 pushed by +F along x,
// cell 0 by -F, and each end cell turned by the moment F L, so that each bond carries the
// shear F and the moment +-F L / 2 (the moment the clamped edges of the FEM column leave
// at the interfaces). Returns the largest force both bonds carried at once (tension: -f_n,
// shear: |f_t|), i.e. the largest load the column transmitted, N.
inline double dem_column_limit(ColumnLoading loading, double side, const meshes::Material& material,
                               double start, double rate) {
  const meshes::Sample sample = dem_column_sample(side, material);
  dem::SimulationSettings settings;
  settings.time_step = 5e-8;
  settings.nlgs.tolerance = 1e-12;
  settings.nlgs.max_iterations = 200;
  settings.bottom_platen = false;
  settings.top_platen = false;
  dem::Simulation sim(sample, settings);
  dem::ExternalLoad bottom{.body = 0}, top{.body = 2};
  if (loading == ColumnLoading::kTension) {
    bottom.fy0 = -start;
    bottom.fy1 = -rate;
    top.fy0 = start;
    top.fy1 = rate;
  } else {
    bottom.fx0 = -start;
    bottom.fx1 = -rate;
    top.fx0 = start;
    top.fx1 = rate;
    bottom.m0 = top.m0 = start * side;
    bottom.m1 = top.m1 = rate * side;
  }
  sim.add_load(bottom);
  sim.add_load(top);
  double limit = 0.0;
  int after = -1;  // steps since a bond broke
  for (int step = 0; step < 200000 && after < 20; ++step) {
    sim.step();
    // bond_forces(): force on cell i by cell j; the bond frame is n = +y, t = (-1, 0)
    const std::vector<meshes::Vec2> f = sim.bond_forces();
    double carried = std::numeric_limits<double>::max();
    for (const meshes::Vec2& fb : f)
      carried = std::min(carried, loading == ColumnLoading::kTension ? fb.y : std::abs(fb.x));
    limit = std::max(limit, carried);
    if (after >= 0 || sim.bond_broken(0) || sim.bond_broken(1)) ++after;
  }
  return limit;
}

// Fc of a Brazilian rung by the DEM's own driver, at the sample's defaults (time step,
// load increment) and the given equilibrium tolerance (default 2 %), nothing written.
inline meshes::Result dem_brazilian_rung(const meshes::Sample& sample,
                                         double equilibrium_tolerance = 0.02) {
  dem::BrazilianSettings settings = dem::settings_from_sample(sample);
  settings.equilibrium_tolerance = equilibrium_tolerance;
  settings.write_files = false;
  return dem::run_brazilian_test(sample, "ladder", settings, "");
}

}  // namespace cellbreak::testing
