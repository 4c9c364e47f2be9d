// Projected DEM time of the paper's campaign (6 eta x 5 configurations x 19 theta = 570
// runs at N0 = 400) from a stratified subset: every eta, theta in {0, 30, 60, 90},
// configuration 0, each run to failure in up to four modes: `fixed` (the paper's fixed
// increment, the build-order sweep, no hold: the first defaults), `first-loss`
// (the adaptive increment and the law's sweep streams, but the first loss of equilibrium
// fails: the defaults before the hold), `unmixed` (with the hold, but plain Gauss-Seidel:
// the defaults before the Anderson mixing), `anderson` (the Anderson mixing: the defaults
// before the conjugate sweeps) and `default` (today's), each on one thread, as a
// campaign runs them (`-j 2` runs two at once). The projection weights each eta's mean wall time by
// its 5 x 19 runs. Prints every run (with its strength) and the projections (one core; a `-j 2`
// campaign takes about half). Arguments: [N0 (400)] [law (plateau)] [etas (6)] [modes: all | fixed
// | first-loss | unmixed | anderson | default (all)]. One mode per process lets two run side by
// side.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "cellbreak/dem/brazilian_run.hpp"
#include "cellbreak/meshes/sample_generator.hpp"

int main(int argc, char** argv) {
  using namespace cellbreak;
  const int n0 = argc > 1 ? std::atoi(argv[1]) : 400;
  const dem::BondLaw law =
      dem::bond_law_from_string(argc > 2 ? argv[2] : "plateau", "bench_dem_campaign: law");
  const int etas = argc > 3 ? std::atoi(argv[3]) : 6;
  const std::string only = argc > 4 ? argv[4] : "all";
  constexpr int kModes = 5;
  const char* const names[kModes] = {"fixed", "first-loss", "unmixed", "anderson", "default"};
  bool run_mode[kModes] = {false, false, false, false, false};
  bool any = false;
  for (int mode = 0; mode < kModes; ++mode) {
    run_mode[mode] = only == "all" || only == names[mode];
    any = any || run_mode[mode];
  }
  if (!any) {
    std::fprintf(
        stderr,
        "bench_dem_campaign: modes: all, fixed, first-loss, unmixed, anderson or default\n");
    return 2;
  }
  std::printf("on a shared machine compare the ratios, not the seconds\n");
  double projected[kModes] = {0.0, 0.0, 0.0, 0.0, 0.0};
  for (int eta = 1; eta <= etas; ++eta) {
    double sum[kModes] = {0.0, 0.0, 0.0, 0.0, 0.0};
    int runs = 0;
    for (const double theta : {0.0, 30.0, 60.0, 90.0}) {
      meshes::GeneratorParameters p;
      p.eta = eta;
      p.theta_deg = theta;
      p.n_reference = n0;
      const meshes::Sample sample = meshes::generate_sample(p);
      for (int mode = 0; mode < kModes; ++mode) {
        if (!run_mode[mode]) continue;
        dem::BrazilianSettings s = dem::settings_from_sample(sample);
        s.simulation.law = law;
        s.write_files = false;
        if (mode == 0) {  // fixed
          s.max_load_increment = 0.0;
          s.simulation.sweep_streams = 1;
        }
        if (mode < 2) s.hold_steps = 0;
        if (mode < 3) s.simulation.acceleration = dem::NlgsAcceleration::kNone;
        if (mode == 3) s.simulation.acceleration = dem::NlgsAcceleration::kAnderson;
        dem::BrazilianRunInfo info;
        const auto t0 = std::chrono::steady_clock::now();
        const meshes::Result r = dem::run_brazilian_test(sample, "generated", s, "", &info);
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        sum[mode] += seconds;
        std::printf(
            "eta = %d, theta = %2.0f, %-10s: %7.2f s, %6lld steps, %6.1f it/step, %3lld capped, "
            "sigma_c/Cn = %.4f (%s)\n",
            eta, theta, names[mode], seconds, static_cast<long long>(info.steps),
            info.mean_iterations, static_cast<long long>(info.unconverged_steps),
            r.peak.sigma_c_over_cn, meshes::to_string(r.peak.criterion));
        std::fflush(stdout);
      }
      ++runs;
    }
    for (int mode = 0; mode < kModes; ++mode) projected[mode] += sum[mode] / runs * 5 * 19;
  }
  const double scale = 6.0 / etas;  // when fewer than 6 eta were run
  for (int mode = 0; mode < kModes; ++mode)
    if (run_mode[mode])
      std::printf(
          "projected DEM time of the 570-run campaign on one core (N0 = %d%s), %s: %.2f h\n", n0,
          etas < 6 ? ", fewer eta run: scaled" : "", names[mode], scale * projected[mode] / 3600);
  return 0;
}
