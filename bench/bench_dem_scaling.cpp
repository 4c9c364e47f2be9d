// Scaling of one DEM step with the cell count: N0 = 400, 1 600 and 6 400 (eta = 1), the
// disk loaded from zero at the default increment (1e-4 Cn d per step). Prints, per N0,
// the time per step (median of blocks of steps), the NLGS iterations per step, the time
// per local solve, the steps at the iteration cap and the memory the run added (resident
// set growth). Detection and the sweep are O(N): the NLGS time per local solve and the rest
// of the step per cell should stay within 1.5x (the iterations per step grow with N: Gauss-
// Seidel carries the load about one cell per sweep). The sizes take turns block by block,
// so that a machine whose speed drifts during the run slows all of them alike; each block
// follows one untimed step of its own simulation, which brings its data back into the caches
// the other sizes' blocks took. The ratios are of medians over the blocks. Optional
// arguments: the number of steps measured per size (default 300, after 100 warm-up steps)
// and the largest N0.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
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

// One size of the study: its simulation and what its blocks measured.
struct Size {
  int n0 = 0;
  cellbreak::meshes::Sample sample;
  std::unique_ptr<cellbreak::dem::Simulation> sim;
  long added_kb = 0;
  std::vector<double> step_time, nlgs_per_solve, other_per_cell;  // one entry per block
  std::int64_t iterations = 0, solves = 0, capped = 0, steps = 0;
};

}  // namespace

int main(int argc, char** argv) {
  using namespace cellbreak;
  const int measured = argc > 1 ? std::max(10, std::atoi(argv[1])) : 300;
  const int largest = argc > 2 ? std::atoi(argv[2]) : 6400;
  std::vector<Size> sizes;
  sizes.reserve(3);
  for (const int n0 : {400, 1600, 6400}) {
    if (n0 > largest) continue;
    Size& z = sizes.emplace_back();
    z.n0 = n0;
    meshes::GeneratorParameters p;
    p.eta = 1.0;
    p.n_reference = n0;
    z.sample = meshes::generate_sample(p);
    const long rss0 = resident_kb();
    dem::SimulationSettings s;
    s.time_step = z.sample.loading.time_step;
    s.law = dem::BondLaw::kPlateau;
    z.sim = std::make_unique<dem::Simulation>(z.sample, s);
    const double df = 1e-4 * z.sample.material.cn * z.sample.diameter;
    z.sim->add_load({.body = z.sim->bodies().top_platen(), .fy1 = -df / s.time_step});
    for (int k = 0; k < 100; ++k) z.sim->step();
    z.added_kb = resident_kb() - rss0;
  }
  const int block = 10;
  for (int b = 0; b < measured / block; ++b) {
    for (Size& z : sizes) {
      z.sim->step();  // untimed: the caches back to this size
      const double cells = static_cast<double>(z.sample.cells.size());
      std::int64_t solves = 0;
      double nlgs = 0.0, other = 0.0;
      const auto t0 = std::chrono::steady_clock::now();
      for (int k = 0; k < block; ++k) {
        const dem::StepReport r = z.sim->step();
        z.iterations += r.nlgs.iterations;
        solves += r.nlgs.local_solves;
        z.capped += !r.nlgs.converged;
        nlgs += r.nlgs_seconds;
        other += r.other_seconds;
      }
      const double dt =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      z.solves += solves;
      z.steps += block;
      z.step_time.push_back(dt / block);
      z.nlgs_per_solve.push_back(solves > 0 ? nlgs / static_cast<double>(solves) : 0.0);
      z.other_per_cell.push_back(other / block / cells);
    }
  }
  if (sizes.empty() || sizes.front().steps == 0) return 0;
  const Size& first = sizes.front();
  const double first_per_cell =
      median(first.step_time) / static_cast<double>(first.sample.cells.size());
  const double first_sweep = median(first.nlgs_per_solve);
  const double first_other = median(first.other_per_cell);
  for (const Size& z : sizes) {
    const double step_time = median(z.step_time);
    const double per_cell = step_time / static_cast<double>(z.sample.cells.size());
    const double sweep = median(z.nlgs_per_solve);
    const double other = median(z.other_per_cell);
    std::printf(
        "N0 = %d (%zu cells, %zu bonds, %zu records): %.3f ms per step (median of %zu blocks of "
        "%d), %.2f us per step per cell (%.2fx N0 = 400), %.1f iterations per step, %lld "
        "capped steps, +%ld kB resident\n",
        z.n0, z.sample.cells.size(), z.sample.bonds.size(), z.sim->interactions().size(),
        1e3 * step_time, z.step_time.size(), block, 1e6 * per_cell, per_cell / first_per_cell,
        static_cast<double>(z.iterations) / static_cast<double>(z.steps),
        static_cast<long long>(z.capped), z.added_kb);
    std::printf(
        "  of which the NLGS: %.1f ns per local solve (%.2fx N0 = 400); the rest of the step "
        "(detection, records, laws, energies): %.3f us per cell (%.2fx)\n",
        1e9 * sweep, sweep / first_sweep, 1e6 * other, other / first_other);
  }
  return 0;
}
