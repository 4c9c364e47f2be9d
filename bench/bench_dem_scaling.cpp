// Scaling of one DEM step with the cell count: N0 = 400, 1 600 and 6 400 (eta = 1), the
// disk loaded from zero at the default increment (1e-4 Cn d per step). Prints, per N0,
// the time per step (median of blocks of steps), the NLGS iterations per step, the time
// per local solve, the steps at the iteration cap and the memory the run added (resident
// set growth). Detection and the sweep are O(N): the NLGS time per local solve and the rest
// of the step per cell should stay within 1.5x (the iterations per step grow with N: Gauss-
// Seidel carries the load about one cell per sweep). Optional arguments: the number of steps
// measured (default 300, after 100 warm-up steps) and the largest N0.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "cellbreak/dem/simulation.hpp"
#include "cellbreak/meshes/sample_generator.hpp"

namespace {

long resident_kb() {
  std::ifstream in("/proc/self/status");
  std::string key;
  while (in >> key) {
    if (key == "VmRSS:") {
      long kb = 0;
      in >> kb;
      return kb;
    }
  }
  return 0;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  using namespace cellbreak;
  const int measured = argc > 1 ? std::max(10, std::atoi(argv[1])) : 300;
  const int largest = argc > 2 ? std::atoi(argv[2]) : 6400;
  double first_per_cell = 0.0, first_per_solve = 0.0;
  double first_sweep_per_solve = 0.0, first_other_per_cell = 0.0;
  for (const int n0 : {400, 1600, 6400}) {
    if (n0 > largest) continue;
    meshes::GeneratorParameters p;
    p.eta = 1.0;
    p.n_reference = n0;
    const meshes::Sample sample = meshes::generate_sample(p);
    const long rss0 = resident_kb();
    dem::SimulationSettings s;
    s.time_step = sample.loading.time_step;
    s.law = dem::BondLaw::kPlateau;
    dem::Simulation sim(sample, s);
    const double df = 1e-4 * sample.material.cn * sample.diameter;
    sim.add_load({.body = sim.bodies().top_platen(), .fy1 = -df / s.time_step});
    for (int k = 0; k < 100; ++k) sim.step();
    const int block = 10;
    std::vector<double> per_step;
    std::int64_t iterations = 0, solves = 0, capped = 0;
    double total = 0.0, nlgs = 0.0, other = 0.0;
    for (int b = 0; b < measured / block; ++b) {
      const auto t0 = std::chrono::steady_clock::now();
      for (int k = 0; k < block; ++k) {
        const dem::StepReport r = sim.step();
        iterations += r.nlgs.iterations;
        solves += r.nlgs.local_solves;
        capped += !r.nlgs.converged;
        nlgs += r.nlgs_seconds;
        other += r.other_seconds;
      }
      const double dt =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      per_step.push_back(dt / block);
      total += dt;
    }
    const int steps = block * (measured / block);
    const double step_time = median(per_step);
    const double per_solve = total / static_cast<double>(solves);
    const double per_cell = step_time / static_cast<double>(sample.cells.size());
    const double sweep_per_solve = nlgs / static_cast<double>(solves);
    const double other_per_cell = other / steps / static_cast<double>(sample.cells.size());
    if (first_per_cell == 0.0) {
      first_per_cell = per_cell;
      first_per_solve = per_solve;
      first_sweep_per_solve = sweep_per_solve;
      first_other_per_cell = other_per_cell;
    }
    std::printf(
        "N0 = %d (%zu cells, %zu bonds, %zu records): %.3f ms per step (median of %d blocks of "
        "%d), %.2f us per step per cell (%.2fx N0 = 400), %.1f iterations per step, %.1f ns "
        "per local solve incl. detection (%.2fx), %lld capped steps, +%ld kB resident\n",
        n0, sample.cells.size(), sample.bonds.size(), sim.interactions().size(), 1e3 * step_time,
        static_cast<int>(per_step.size()), block, 1e6 * per_cell, per_cell / first_per_cell,
        static_cast<double>(iterations) / steps, 1e9 * per_solve, per_solve / first_per_solve,
        static_cast<long long>(capped), resident_kb() - rss0);
    std::printf(
        "  of which the NLGS: %.1f ns per local solve (%.2fx N0 = 400); the rest of the step "
        "(detection, records, laws, energies): %.3f us per cell (%.2fx)\n",
        1e9 * sweep_per_solve, sweep_per_solve / first_sweep_per_solve, 1e6 * other_per_cell,
        other_per_cell / first_other_per_cell);
    std::fflush(stdout);
  }
  return 0;
}
