// Wall time of full DEM Brazilian tests to failure, N0 = 100 and 400, eta = 1 and 4, each
// run twice in the same process: with today's solver settings (the defaults: fixed load
// increment, unpartitioned sweep, one thread) and with the fast ones (adaptive increment up
// to 1e-2 Cn d, the sweep in 2 parts on `threads` threads). Prints steps, NLGS iterations
// per step, steps at the iteration cap (never silent), the strength and the A/B ratio.
// Arguments: [largest N0 (400)] [threads (2)] [laws: plateau | mohr-brittle | both (plateau)].
// Targets (N0 = 400, 2 threads): eta = 1 <= 8 s, eta = 4 <= 4 s.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "cellbreak/dem/brazilian_test.hpp"
#include "cellbreak/meshes/sample_generator.hpp"

namespace {

struct Timed {
  cellbreak::meshes::Result result;
  cellbreak::dem::BrazilianRunInfo info;
  double seconds = 0.0;
};

Timed run(const cellbreak::meshes::Sample& sample, const cellbreak::dem::BrazilianSettings& s) {
  Timed t;
  const auto t0 = std::chrono::steady_clock::now();
  t.result = cellbreak::dem::run_brazilian_test(sample, "generated", s, "", &t.info);
  t.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return t;
}

void print(const char* what, const Timed& t) {
  std::printf(
      "  %-6s %7.2f s wall, %6lld steps (%lld coarse, %lld redone), %6.1f iterations/step, "
      "%3lld capped steps, sigma_c/Cn = %.4f, stop: %s\n",
      what, t.seconds, static_cast<long long>(t.info.steps),
      static_cast<long long>(t.info.coarse_steps), static_cast<long long>(t.info.redone_steps),
      t.info.mean_iterations, static_cast<long long>(t.info.unconverged_steps),
      t.result.peak.sigma_c_over_cn, cellbreak::meshes::to_string(t.result.stop_reason));
}

}  // namespace

int main(int argc, char** argv) {
  using namespace cellbreak;
  const int largest = argc > 1 ? std::atoi(argv[1]) : 400;
  const int threads = argc > 2 ? std::atoi(argv[2]) : 2;
  const std::string laws = argc > 3 ? argv[3] : "plateau";
  std::vector<dem::BondLaw> law_list;
  if (laws != "mohr-brittle") law_list.push_back(dem::BondLaw::kPlateau);
  if (laws != "plateau") law_list.push_back(dem::BondLaw::kMohrBrittle);
  std::printf("machine shared with other jobs: compare the A/B ratios, not the seconds\n");
  for (const int n0 : {100, 400}) {
    if (n0 > largest) continue;
    for (const double eta : {1.0, 4.0}) {
      meshes::GeneratorParameters p;
      p.eta = eta;
      p.n_reference = n0;
      const meshes::Sample sample = meshes::generate_sample(p);
      for (const dem::BondLaw law : law_list) {
        dem::BrazilianSettings today = dem::settings_from_sample(sample);
        today.simulation.law = law;
        today.write_files = false;
        today.max_load_increment = today.load_increment;  // fixed increment
        dem::BrazilianSettings fast = dem::settings_from_sample(sample);
        fast.simulation.law = law;
        fast.write_files = false;
        fast.max_load_increment = 1e-2;
        fast.simulation.sweep_parts = 2;
        fast.simulation.threads = threads;
        std::printf("N0 = %d, eta = %.0f (%zu cells), %s:\n", n0, eta, sample.cells.size(),
                    dem::to_string(law));
        const Timed a = run(sample, today);
        print("today", a);
        const Timed b = run(sample, fast);
        print("fast", b);
        std::printf("  ratio %.2fx faster; sigma_c/Cn moved %+.2f %%\n", a.seconds / b.seconds,
                    100.0 * (b.result.peak.sigma_c_over_cn / a.result.peak.sigma_c_over_cn - 1.0));
        std::fflush(stdout);
      }
    }
  }
  return 0;
}
