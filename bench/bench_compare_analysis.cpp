// Cost of the per-run analysis (branch frame, binning, tensors, eq:micro_model) on a
// synthetic result of N bonds with random directions, and of the Weibull MLE on N
// strengths. Figures: time per call from Google Benchmark.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "cellbreak/compare/run_analysis.hpp"
#include "cellbreak/compare/weibull_fit.hpp"

namespace {

cellbreak::meshes::Result synthetic_result(int n_bonds) {
  cellbreak::meshes::Result r;
  r.sample.n_cells = n_bonds / 3;
  r.sample.area = 1.9635e-3;
  r.sample.material.cn = 1e7;
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> angle(0.0, 6.283185307179586);
  for (int b = 0; b < n_bonds; ++b) {
    const double t = angle(rng);
    cellbreak::meshes::BondResult br;
    br.branch = {1e-3 * std::cos(t), 1e-3 * std::sin(t)};
    br.force = {-100 * std::cos(t), -100 * std::sin(t)};
    r.bonds.push_back(br);
  }
  return r;
}

void BM_AnalyseRun(benchmark::State& state) {
  const auto result = synthetic_result(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    benchmark::DoNotOptimize(cellbreak::compare::analyse_run(result, 5.0));
  }
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_AnalyseRun)->Arg(1000)->Arg(10000)->Arg(100000)->Complexity();

void BM_WeibullMle(benchmark::State& state) {
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> s(state.range(0));
  for (auto& v : s) v = std::pow(-std::log(1.0 - u(rng)), 1.0 / 2.5);
  for (auto _ : state) {
    benchmark::DoNotOptimize(cellbreak::compare::weibull_maximum_likelihood(s));
  }
}
BENCHMARK(BM_WeibullMle)->Arg(5)->Arg(100)->Arg(10000);

}  // namespace

BENCHMARK_MAIN();
