// NLGS throughput: local solves per second on the bonded eta = 1, N0 = 400 sample, one
// core. The interaction records are those of a real step (the disk loaded to about a
// third of its strength, all bonds intact), copied and swept a fixed number of times.
// Target (issue 3): >= 10 M local solves per second.
#include <chrono>
#include <cstdio>
#include <ctime>
#include <vector>

#include "cellbreak/dem/brazilian_run.hpp"
#include "cellbreak/dem/nlgs.hpp"
#include "cellbreak/dem/simulation.hpp"
#include "cellbreak/meshes/sample_generator.hpp"

int main() {
  using namespace cellbreak;
  meshes::GeneratorParameters p;
  p.eta = 1.0;
  p.n_reference = 400;
  const meshes::Sample sample = meshes::generate_sample(p);
  dem::BrazilianSettings s = dem::settings_from_sample(sample);
  dem::Simulation sim(sample, s.simulation);
  const double df = 1e-3 * sample.material.cn * sample.diameter;  // coarse steps to load up
  sim.add_load({.body = sim.bodies().top_platen(), .fy1 = -df / s.simulation.time_step});
  for (int k = 0; k < 500; ++k) sim.step();

  std::vector<dem::Interaction> records = sim.interactions();
  dem::Bodies bodies = sim.bodies();
  dem::NlgsSettings fixed;
  fixed.tolerance = 1e-300;  // never converged: exactly max_iterations sweeps
  fixed.max_iterations = 2000;
  const auto t0 = std::chrono::steady_clock::now();
  const std::clock_t c0 = std::clock();
  const dem::NlgsStats stats = dem::solve_nlgs(records, bodies, fixed);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  std::printf(
      "NLGS on eta = 1, N0 = 400 (%zu cells, %zu bonds, %zu records): %d sweeps, %lld "
      "local solves in %.3f s wall, %.3f s CPU = %.1f M local solves per CPU second (target >= "
      "10 M/s)\n",
      sample.cells.size(), sample.bonds.size(), records.size(), stats.iterations,
      static_cast<long long>(stats.local_solves), seconds, cpu,
      1e-6 * static_cast<double>(stats.local_solves) / cpu);
  return 0;
}
