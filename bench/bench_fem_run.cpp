// Wall time of full FEM Brazilian runs (targets with the factorisation reused: N0 = 100
// <= 3 s, N0 = 400 <= 25 s at eta = 1) for eta = 1 and 4, each run with
// --reuse-factorization off and on in the same process: DoFs, load steps, Newton
// iterations, tangent assemblies and factorisations per step, assembly vs linear-solve
// time, where the run stopped and Fc (the same with and without reuse); then the step
// control's E/Cn sweep on N0 = 100, eta = 1 (E/Cn 5e3 ... 5e6: steps to the peak, total,
// rejected, cut). A main() that prints figures (not run by ctest).
// Usage: bench_fem_run [N0 ...]   (default: 100 400; N0 0: the E/Cn sweep only)
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "cellbreak/fem/fem_runs.hpp"
#include "cellbreak/meshes/sample_generator.hpp"

int main(int argc, char** argv) {
  std::vector<int> sizes;
  for (int i = 1; i < argc; ++i) sizes.push_back(std::atoi(argv[i]));
  if (sizes.empty()) sizes = {100, 400};
  const cellbreak::fem::MpiSession mpi;
  for (const int n0 : sizes)
    for (const double eta : {1.0, 4.0})
      for (const char* reuse : {"off", "on"}) {
        if (n0 <= 0) continue;
        cellbreak::meshes::GeneratorParameters g;
        g.n_reference = n0;
        g.eta = eta;
        const auto sample = cellbreak::meshes::generate_sample(g);
        cellbreak::fem::FemParameters p;
        p.reuse_factorization = reuse;
        const auto start = std::chrono::steady_clock::now();
        const auto r = cellbreak::fem::run_brazilian(sample, p, {}, "generated");
        const double wall =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const auto& s = r.solver_statistics;
        const int steps = s.at("load_steps").get<int>();
        const auto per_step = [&](const char* key) {
          return static_cast<double>(s.at(key).get<long>()) / steps;
        };
        if (mpi.rank() == 0)
          std::printf(
              "N0 %d eta %.0f reuse %-3s cells %zu: wall %.1f s, dofs %d, load steps %d, "
              "Newton/step %.2f, factorizations/step %.3f, tangent assemblies/step %.3f, "
              "tangent updates/step %.3f, assembly %.1f s, linear solve %.1f s (%ld solves), "
              "stop %s, Fc %.10g N, sigma_c/Cn %.3f\n",
              n0, eta, reuse, sample.cells.size(), wall, s.at("dofs").get<int>(), steps,
              per_step("newton_iterations"), per_step("factorizations"),
              per_step("tangent_assemblies"), per_step("tangent_updates"),
              r.timings.at("assembly_seconds").get<double>(),
              r.timings.at("solve_seconds").get<double>(), s.at("linear_solves").get<long>(),
              cellbreak::meshes::to_string(r.stop_reason), r.peak.force, r.peak.sigma_c_over_cn);
      }
  // The step control against the grains' stiffness: the step count to the peak should not
  // grow with E/Cn (docs/fem.md "Platens and control").
  cellbreak::meshes::GeneratorParameters g;
  g.n_reference = 100;
  g.eta = 1.0;
  auto sample = cellbreak::meshes::generate_sample(g);
  for (const double e_over_cn : {5e3, 5e4, 5e5, 5e6}) {
    sample.material.young = e_over_cn * sample.material.cn;
    const cellbreak::fem::FemParameters p;
    const auto start = std::chrono::steady_clock::now();
    const auto r = cellbreak::fem::run_brazilian(sample, p, {}, "generated");
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const auto& s = r.solver_statistics;
    if (mpi.rank() == 0)
      std::printf(
          "E/Cn %.0e (N0 100 eta 1): peak step %d, load steps %d, rejected %d, cuts %d, "
          "criterion %s, sigma_c/Cn %.3f, Fc %.5g N, IMPL-EX error to the peak max %.3f mean "
          "%.3f (of F_estimate/n), wall %.1f s\n",
          e_over_cn, r.peak.step, s.at("load_steps").get<int>(), s.at("rejected_steps").get<int>(),
          s.at("step_cuts").get<int>(), cellbreak::meshes::to_string(r.peak.criterion),
          r.peak.sigma_c_over_cn, r.peak.force,
          s.at("implex_error").at("to_peak_max_over_force_target").get<double>(),
          s.at("implex_error").at("to_peak_mean_over_force_target").get<double>(), wall);
  }
  return 0;
}
