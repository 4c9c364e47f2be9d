// Generation time of one N0 = 400 sample (calibration of the stretch and of N included),
// for eta = 1 and eta = 6, one core. Target (issue 2): < 1 s each. The counters print
// what was generated: N, the stretch s, the measured eta and B / B0.
#include <benchmark/benchmark.h>

#include "cellbreak/meshes/sample_generator.hpp"

namespace {

void generate(benchmark::State& state) {
  cellbreak::meshes::GeneratorParameters p;
  p.n_reference = 400;
  p.eta = static_cast<double>(state.range(0));
  cellbreak::meshes::Sample sample;
  for (auto _ : state) {
    sample = cellbreak::meshes::generate_sample(p);
    benchmark::DoNotOptimize(sample.vertices.data());
  }
  const auto& g = sample.generation;
  state.counters["N"] = g.n_cells;
  state.counters["s"] = g.stretch;
  state.counters["eta_measured"] = g.eta_measured;
  state.counters["B_over_B0"] = g.total_bond_length / g.reference_bond_length;
}

BENCHMARK(generate)
    ->ArgName("eta")
    ->Arg(1)
    ->Arg(6)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

}  // namespace

BENCHMARK_MAIN();
