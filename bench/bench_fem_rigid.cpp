// Wall and CPU time of FEM Brazilian runs with rigid grains (--grains rigid, the corrected
// integration its CLI default; target N0 = 400 in <= 5 s), eta = 1, at 160 steps to the
// estimated peak (the quick campaign's) and 320 (the default): load steps, Newton
// iterations and factorisations per step, assembly vs linear-solve time, Fc. A main() that
// prints figures (not run by ctest). Usage: bench_fem_rigid [N0 ...] (default: 100 400)
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <vector>

#include "cellbreak/fem/fem_runs.hpp"
#include "cellbreak/meshes/sample_generator.hpp"

int main(int argc, char** argv) {
  std::vector<int> sizes;
  for (int i = 1; i < argc; ++i) sizes.push_back(std::atoi(argv[i]));
  if (sizes.empty()) sizes = {100, 400};
  const cellbreak::fem::MpiSession mpi;
  for (const int n0 : sizes)
    for (const int n : {160, 320}) {
      cellbreak::meshes::GeneratorParameters g;
      g.n_reference = n0;
      g.eta = 1.0;
      const auto sample = cellbreak::meshes::generate_sample(g);
      cellbreak::fem::FemParameters p;
      p.grains = "rigid";
      p.integration = "implex-corrected";
      p.steps_to_peak = n;
      p.output_every = 0;
      const auto start = std::chrono::steady_clock::now();
      const std::clock_t cpu = std::clock();
      const auto r = cellbreak::fem::run_brazilian(sample, p, {}, "generated");
      const double wall =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const double cpu_seconds = static_cast<double>(std::clock() - cpu) / CLOCKS_PER_SEC;
      const auto& s = r.solver_statistics;
      const int steps = s.at("load_steps").get<int>();
      if (mpi.rank() == 0)
        std::printf(
            "rigid grains N0 %d n %d cells %zu: wall %.1f s, cpu %.1f s, load steps %d, "
            "Newton/step %.2f, factorizations/step %.2f, assembly %.1f s, linear solve %.1f s, "
            "stop %s, sigma_c/Cn %.4f\n",
            n0, n, sample.cells.size(), wall, cpu_seconds, steps,
            static_cast<double>(s.at("newton_iterations").get<long>()) / steps,
            static_cast<double>(s.at("factorizations").get<long>()) / steps,
            r.timings.at("assembly_seconds").get<double>(),
            r.timings.at("solve_seconds").get<double>(),
            cellbreak::meshes::to_string(r.stop_reason), r.peak.sigma_c_over_cn);
    }
  return 0;
}
