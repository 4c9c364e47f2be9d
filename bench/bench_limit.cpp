// The limit-load LP (limit/) on the eta = 1, configuration 0 samples of N0 = 100, 400, 1 600 and
// 6 400 cells with their initial platen contacts and the sample's platen friction: LP size, solve
// time (one core) and simplex iterations. Targets (docs/limit.md): N0 = 400 <= 0.5 s,
// N0 = 6 400 <= 20 s. `bench_limit --mps DIR` writes the four LPs as MPS files instead, to time
// other LP solvers on the identical problems (docs/measurements.md).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <string>

#include "cellbreak/limit/contact_set.hpp"
#include "cellbreak/limit/limit_load.hpp"
#include "cellbreak/meshes/sample_generator.hpp"

namespace {

using namespace cellbreak;

struct Case {
  meshes::Sample sample;
  limit::LimitProblem problem;
};

const Case& case_of(int n0) {
  static std::map<int, Case> cases;
  auto it = cases.find(n0);
  if (it == cases.end()) {
    meshes::GeneratorParameters p;
    p.n_reference = n0;
    Case c;
    c.sample = meshes::generate_sample(p);
    c.problem.contacts = limit::initial_contacts(
        c.sample, limit::kDefaultContactGapOverDiameter * c.sample.diameter);
    c.problem.platen_friction = c.sample.loading.platen_friction;
    it = cases.emplace(n0, std::move(c)).first;
  }
  return it->second;
}

void solve(benchmark::State& state) {
  const Case& c = case_of(static_cast<int>(state.range(0)));
  limit::LimitSolution s;
  for (auto _ : state) {
    s = limit::solve_limit_load(c.sample, c.problem, "bench");
    benchmark::DoNotOptimize(s.load);
  }
  state.counters["cells"] = static_cast<double>(c.sample.cells.size());
  state.counters["rows"] = s.rows;
  state.counters["columns"] = s.columns;
  state.counters["nonzeros"] = s.nonzeros;
  state.counters["iterations"] = s.iterations;
  state.counters["contacts"] = static_cast<double>(c.problem.contacts.size());
  state.counters["optimal"] = s.status == limit::LimitStatus::kOptimal ? 1 : 0;
  state.counters["sigma_c_over_cn"] =
      2.0 * s.load / (3.141592653589793 * c.sample.diameter * c.sample.material.cn);
}

BENCHMARK(solve)
    ->ArgName("N0")
    ->Arg(100)
    ->Arg(400)
    ->Arg(1600)
    ->Arg(6400)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true);

}  // namespace

int main(int argc, char** argv) {
  if (argc == 3 && std::strcmp(argv[1], "--mps") == 0) {
    std::filesystem::create_directories(argv[2]);
    for (const int n0 : {100, 400, 1600, 6400}) {
      const Case& c = case_of(n0);
      const auto path = std::filesystem::path(argv[2]) / ("limit_n" + std::to_string(n0) + ".mps");
      limit::write_limit_lp_mps(c.sample, c.problem, path);
      std::printf("%s\n", path.string().c_str());
    }
    return 0;
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
