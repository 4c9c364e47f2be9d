// Wall and CPU time of FEM Brazilian runs with rigid grains (--grains rigid, the corrected
// integration its CLI default; target N0 = 400 in <= 5 s), eta = 1, at 160 steps to the
// estimated peak (the quick campaign's) and 320 (the default): load steps, Newton
// iterations, factorisations and assemblies per step, the corrector's runs, solves and
// failures, assembly vs linear-solve time, Fc. A main() that prints figures (not run by
// ctest). Usage: bench_fem_rigid [reduced|projected] [N0 ...] (default: reduced, 100 400;
// projected is the reference path, docs/fem.md "Rigid grains")
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

#include "cellbreak/fem/fem_runs.hpp"
#include "cellbreak/meshes/sample_generator.hpp"

int main(int argc, char** argv) {
  std::vector<int> sizes;
  std::string assembly = "reduced";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "reduced" || a == "projected")
      assembly = a;
    else
      sizes.push_back(std::atoi(argv[i]));
  }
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
      p.rigid_assembly = assembly;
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
      const auto per_step = [&](const char* key) {
        return static_cast<double>(s.at(key).get<long>()) / steps;
      };
      const auto& c = s.at("corrector");
      if (mpi.rank() == 0)
        std::printf(
            "rigid grains (%s) N0 %d n %d cells %zu: wall %.1f s, cpu %.1f s, load steps %d, "
            "Newton/step %.2f, factorizations/step %.2f, assemblies/step %.2f, solves/step "
            "%.2f, corrector runs %ld solves %ld failures %ld, assembly %.1f s, linear solve "
            "%.1f s, stop %s, sigma_c/Cn %.4f\n",
            assembly.c_str(), n0, n, sample.cells.size(), wall, cpu_seconds, steps,
            per_step("newton_iterations"), per_step("factorizations"),
            per_step("residual_assemblies"), per_step("linear_solves"), c.at("runs").get<long>(),
            c.at("solves").get<long>(), c.at("failures").get<long>(),
            r.timings.at("assembly_seconds").get<double>(),
            r.timings.at("solve_seconds").get<double>(),
            cellbreak::meshes::to_string(r.stop_reason), r.peak.sigma_c_over_cn);
    }
  return 0;
}
