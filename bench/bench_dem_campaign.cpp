// Projected DEM time of the paper's campaign (6 eta x 5 configurations x 19 theta = 570
// runs at N0 = 400) from a stratified subset: every eta, theta in {0, 30, 60, 90},
// configuration 0, each run to failure with the settings before 2026-12-16 (`fixed`: the
// paper's fixed increment, the build-order sweep) and with today's defaults (`default`: the
// adaptive increment, the law's sweep streams),
// both on one thread, as a campaign runs them (`-j 2` runs two at once). The projection
// weights each eta's mean wall time by its 5 x 19 runs. Prints every run and the two
// projections (one core; a `-j 2` campaign takes about half).
// Arguments: [N0 (400)] [law (plateau)] [etas (6)].
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "cellbreak/dem/brazilian_test.hpp"
#include "cellbreak/meshes/sample_generator.hpp"

int main(int argc, char** argv) {
  using namespace cellbreak;
  const int n0 = argc > 1 ? std::atoi(argv[1]) : 400;
  const dem::BondLaw law =
      dem::bond_law_from_string(argc > 2 ? argv[2] : "plateau", "bench_dem_campaign: law");
  const int etas = argc > 3 ? std::atoi(argv[3]) : 6;
  std::printf("on a shared machine compare the ratios, not the seconds\n");
  double projected[2] = {0.0, 0.0};
  for (int eta = 1; eta <= etas; ++eta) {
    double sum[2] = {0.0, 0.0};
    int runs = 0;
    for (const double theta : {0.0, 30.0, 60.0, 90.0}) {
      meshes::GeneratorParameters p;
      p.eta = eta;
      p.theta_deg = theta;
      p.n_reference = n0;
      const meshes::Sample sample = meshes::generate_sample(p);
      for (int mode = 0; mode < 2; ++mode) {
        dem::BrazilianSettings s = dem::settings_from_sample(sample);
        s.simulation.law = law;
        s.write_files = false;
        if (mode == 0) {  // fixed
          s.max_load_increment = 0.0;
          s.simulation.sweep_streams = 1;
        }
        dem::BrazilianRunInfo info;
        const auto t0 = std::chrono::steady_clock::now();
        const meshes::Result r = dem::run_brazilian_test(sample, "generated", s, "", &info);
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        sum[mode] += seconds;
        std::printf(
            "eta = %d, theta = %2.0f, %-5s: %7.2f s, %6lld steps, %6.1f it/step, %3lld capped, "
            "sigma_c/Cn = %.4f\n",
            eta, theta, mode == 0 ? "fixed" : "default", seconds,
            static_cast<long long>(info.steps), info.mean_iterations,
            static_cast<long long>(info.unconverged_steps), r.peak.sigma_c_over_cn);
        std::fflush(stdout);
      }
      ++runs;
    }
    for (int mode = 0; mode < 2; ++mode) projected[mode] += sum[mode] / runs * 5 * 19;
  }
  const double scale = 6.0 / etas;  // when fewer than 6 eta were run
  std::printf(
      "projected DEM time of the 570-run campaign on one core (N0 = %d%s): fixed %.2f h, "
      "default %.2f h (%.2fx)\n",
      n0, etas < 6 ? ", fewer eta run: scaled" : "", scale * projected[0] / 3600,
      scale * projected[1] / 3600, projected[0] / projected[1]);
  return 0;
}
