// Wall time of full DEM Brazilian tests to failure, N0 = 100 and 400, eta = 1 and 4, each
// run `repeats` times in the same process: `fixed` (the paper's fixed increment and the
// build-order sweep, the first defaults), `adaptive` (the adaptive increment, the
// build-order sweep: the defaults before the sweep streams), `unmixed` (today's defaults with
// plain Gauss-Seidel sweeps), `anderson` (today's defaults with the Anderson mixing instead of
// the conjugate sweeps: the defaults before the conjugate sweeps), `default` (today's defaults: the
// adaptive increment, the law's sweep streams, the conjugate sweeps, one thread) and
// `threads` (the defaults with the sweep
// in 2 parts on `threads` threads), and `to-fail` (`threads` stopped at the failure step,
// without the steps after failure that show the crack: the runs of the baseline
// ended there). Prints steps, NLGS
// iterations per step, steps at the iteration cap (never silent), the strength, the CPU
// time of the process and the ratios to `fixed`. Medians of `repeats` runs per mode.
// Arguments: [largest N0 (400)] [threads (2)] [laws: plateau | mohr-brittle | both (plateau)]
//            [repeats (1)].
// Targets (N0 = 400, --threads 2): eta = 1 <= 8 s, eta = 4 <= 4 s.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

#include "cellbreak/dem/brazilian_run.hpp"
#include "cellbreak/meshes/sample_generator.hpp"

namespace {

struct Timed {
  cellbreak::meshes::Result result;
  cellbreak::dem::BrazilianRunInfo info;
  double seconds = 0.0;      // wall, median over the repeats
  double cpu_seconds = 0.0;  // process CPU (all threads), median over the repeats
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

Timed run(const cellbreak::meshes::Sample& sample, const cellbreak::dem::BrazilianSettings& s,
          int repeats) {
  Timed t;
  std::vector<double> wall, cpu;
  for (int k = 0; k < repeats; ++k) {
    const std::clock_t c0 = std::clock();
    const auto t0 = std::chrono::steady_clock::now();
    t.result = cellbreak::dem::run_brazilian_test(sample, "generated", s, "", &t.info);
    wall.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    cpu.push_back(static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC);
  }
  t.seconds = median(wall);
  t.cpu_seconds = median(cpu);
  return t;
}

void print(const char* what, const Timed& t, const Timed* fixed) {
  std::printf(
      "  %-8s %7.2f s wall %7.2f s CPU, %6lld steps (%lld coarse, %lld redone), %6.1f "
      "iterations/step, %3lld capped steps, sigma_c/Cn = %.4f, stop: %s",
      what, t.seconds, t.cpu_seconds, static_cast<long long>(t.info.steps),
      static_cast<long long>(t.info.coarse_steps), static_cast<long long>(t.info.redone_steps),
      t.info.mean_iterations, static_cast<long long>(t.info.unconverged_steps),
      t.result.peak.sigma_c_over_cn, cellbreak::meshes::to_string(t.result.stop_reason));
  if (fixed != nullptr) {
    std::printf("; %.2fx faster than fixed, sigma_c/Cn %+.2f %%", fixed->seconds / t.seconds,
                100.0 * (t.result.peak.sigma_c_over_cn / fixed->result.peak.sigma_c_over_cn - 1));
  }
  std::printf("\n");
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace cellbreak;
  const int largest = argc > 1 ? std::atoi(argv[1]) : 400;
  const int threads = argc > 2 ? std::atoi(argv[2]) : 2;
  const std::string laws = argc > 3 ? argv[3] : "plateau";
  const int repeats = std::max(1, argc > 4 ? std::atoi(argv[4]) : 1);
  std::vector<dem::BondLaw> law_list;
  if (laws != "mohr-brittle") law_list.push_back(dem::BondLaw::kPlateau);
  if (laws != "plateau") law_list.push_back(dem::BondLaw::kMohrBrittle);
  std::printf("wall times are medians of %d run(s); on a shared machine compare the ratios\n",
              repeats);
  for (const int n0 : {100, 400}) {
    if (n0 > largest) continue;
    for (const double eta : {1.0, 4.0}) {
      meshes::GeneratorParameters p;
      p.eta = eta;
      p.n_reference = n0;
      const meshes::Sample sample = meshes::generate_sample(p);
      for (const dem::BondLaw law : law_list) {
        dem::BrazilianSettings defaults = dem::settings_from_sample(sample);
        defaults.simulation.law = law;
        defaults.write_files = false;
        dem::BrazilianSettings unmixed = defaults;
        unmixed.simulation.acceleration = dem::NlgsAcceleration::kNone;
        dem::BrazilianSettings anderson = defaults;
        anderson.simulation.acceleration = dem::NlgsAcceleration::kAnderson;
        dem::BrazilianSettings adaptive = unmixed;
        adaptive.simulation.sweep_streams = 1;
        dem::BrazilianSettings fixed = adaptive;
        fixed.max_load_increment = 0.0;
        dem::BrazilianSettings threaded = defaults;
        threaded.simulation.sweep_parts = 2;
        threaded.simulation.threads = threads;
        dem::BrazilianSettings to_failure = threaded;
        to_failure.failure.steps_after_failure = 0;
        std::printf("N0 = %d, eta = %.0f (%zu cells), %s:\n", n0, eta, sample.cells.size(),
                    dem::to_string(law));
        const Timed a = run(sample, fixed, repeats);
        print("fixed", a, nullptr);
        const Timed d = run(sample, adaptive, repeats);
        print("adaptive", d, &a);
        const Timed u = run(sample, unmixed, repeats);
        print("unmixed", u, &a);
        const Timed m = run(sample, anderson, repeats);
        print("anderson", m, &a);
        const Timed b = run(sample, defaults, repeats);
        print("default", b, &a);
        const Timed c = run(sample, threaded, repeats);
        print("threads", c, &a);
        const Timed f = run(sample, to_failure, repeats);
        print("to-fail", f, &a);
      }
    }
  }
  return 0;
}
