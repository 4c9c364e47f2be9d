// Wall time of full DEM Brazilian tests to failure with the default settings (time step
// and load increment from the sample, NLGS tolerance 1e-5): N0 = 100 (target < 10 s) and
// N0 = 400 (target < 60 s), eta = 1 and eta = 4. Prints steps, mean NLGS iterations per
// step, unconverged steps and the strength. Optional argument: the largest N0 to run.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>

#include "cellbreak/dem/brazilian_test.hpp"
#include "cellbreak/meshes/sample_generator.hpp"

int main(int argc, char** argv) {
  using namespace cellbreak;
  const int largest = argc > 1 ? std::atoi(argv[1]) : 400;
  for (const int n0 : {100, 400}) {
    if (n0 > largest) continue;
    for (const double eta : {1.0, 4.0}) {
      meshes::GeneratorParameters p;
      p.eta = eta;
      p.n_reference = n0;
      const meshes::Sample sample = meshes::generate_sample(p);
      dem::BrazilianSettings s = dem::settings_from_sample(sample);
      s.write_files = false;
      dem::BrazilianRunInfo info;
      const auto t0 = std::chrono::steady_clock::now();
      const std::clock_t c0 = std::clock();
      const meshes::Result r = dem::run_brazilian_test(sample, "generated", s, "", &info);
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
      std::printf(
          "N0 = %d, eta = %.0f (%zu cells): %.2f s wall, %.2f s CPU (target %s), %lld steps, %.1f "
          "mean iterations/step, %lld unconverged steps, %.1f M local solves per CPU s, "
          "sigma_c/Cn = %.4f, stop: %s\n",
          n0, eta, sample.cells.size(), seconds, cpu, n0 == 100 ? "< 10 s" : "< 60 s",
          static_cast<long long>(info.steps), info.mean_iterations,
          static_cast<long long>(info.unconverged_steps),
          1e-6 * static_cast<double>(info.local_solves) / cpu, r.peak.sigma_c_over_cn,
          meshes::to_string(r.stop_reason));
      std::fflush(stdout);
    }
  }
  return 0;
}
