// The parallel NLGS sweep: the sweep parts are independent, so the thread count never
// changes a result. A run to failure on the eta = 1, N0 = 100 sample split into 3
// parts gives byte-identical result.json and curve.csv with 1 and 2 threads (2 threads on 3
// parts: one thread takes two parts, the uneven case). Not 3 threads: on the 2-core test
// machine a third spinning thread oversubscribes the cores and made this the slowest test.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cellbreak/dem/brazilian_run.hpp"
#include "cellbreak/meshes/sample_generator.hpp"
#include "file_text.hpp"

namespace cellbreak::dem {
namespace {

namespace fs = std::filesystem;

TEST(ParallelSweep, ThreadCountDoesNotChangeResultOrCurve) {
  meshes::GeneratorParameters p;
  p.eta = 1.0;
  p.n_reference = 100;
  const meshes::Sample sample = meshes::generate_sample(p);
  const fs::path base = fs::temp_directory_path() / "cellbreak_dem_parallel_sweep_test";
  fs::remove_all(base);
  for (const int parts : {3}) {
    std::string first_result, first_curve;
    for (const int threads : {1, 2}) {
      BrazilianSettings s = settings_from_sample(sample);
      s.simulation.law = BondLaw::kMohrBrittle;  // a short run through ruptures
      s.simulation.time_step = 1e-7;
      s.load_increment = 4e-4;
      s.simulation.sweep_parts = parts;
      s.simulation.threads = threads;
      s.output_every = 0;
      const fs::path dir = base / std::to_string(parts) / std::to_string(threads);
      const meshes::Result r = run_brazilian_test(sample, "generated", s, dir);
      ASSERT_TRUE(r.peak.found);
      const std::string result = testing::file_text(dir / "result.json");
      const std::string curve = testing::file_text(dir / "curve.csv");
      ASSERT_FALSE(result.empty());
      ASSERT_GT(curve.size(), 1000u);
      if (threads == 1) {
        first_result = result;
        first_curve = curve;
      } else {
        EXPECT_EQ(result, first_result) << parts << " parts, " << threads << " threads";
        EXPECT_EQ(curve, first_curve) << parts << " parts, " << threads << " threads";
      }
    }
  }
  fs::remove_all(base);
}

}  // namespace
}  // namespace cellbreak::dem
