// The NLGS sweep and the conjugate move are compiled for the x86-64 baseline and for AVX2, and
// a run uses the AVX2 copies where the CPU has them. Both copies must give the same bits: runs
// to failure on the eta = 1, N0 = 100 sample (the plateau law with the conjugate sweeps, the
// mohr-brittle law with the Anderson mixing; two parts on two threads and one part) give
// byte-identical result.json and curve.csv, all printed to 17 digits, with either copy.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cellbreak/dem/brazilian_run.hpp"
#include "cellbreak/meshes/sample_generator.hpp"
#include "file_text.hpp"

namespace cellbreak::dem {
namespace {

namespace fs = std::filesystem;

TEST(InstructionSets, BaselineAndAvx2CopiesGiveTheSameBits) {
#if defined(__x86_64__) && defined(__GNUC__)
  if (!__builtin_cpu_supports("avx2")) GTEST_SKIP() << "this CPU has no AVX2: one copy only";
#else
  GTEST_SKIP() << "not x86-64: one copy only";
#endif
  meshes::GeneratorParameters p;
  p.eta = 1.0;
  p.n_reference = 100;
  const meshes::Sample sample = meshes::generate_sample(p);
  const fs::path base = fs::temp_directory_path() / "cellbreak_dem_instruction_sets_test";
  fs::remove_all(base);
  for (const BondLaw law : {BondLaw::kPlateau, BondLaw::kMohrBrittle}) {
    for (const int parts : {1, 2}) {
      std::string results[2], curves[2];
      for (const bool baseline : {false, true}) {
        BrazilianSettings s = settings_from_sample(sample);
        s.simulation.law = law;
        s.load_increment = 4e-4;  // a short run
        s.simulation.sweep_parts = parts;
        s.simulation.threads = parts;
        s.simulation.nlgs.baseline_instructions = baseline;
        s.failure.steps_after_failure = 0;
        s.output_every = 0;
        const std::string name = std::string(to_string(law)) + "_" + std::to_string(parts) +
                                 (baseline ? "_baseline" : "_avx2");
        const fs::path dir = base / name;
        const meshes::Result r = run_brazilian_test(sample, "generated", s, dir);
        ASSERT_TRUE(r.peak.found) << name;
        results[baseline] = testing::file_text(dir / "result.json");
        curves[baseline] = testing::file_text(dir / "curve.csv");
        ASSERT_FALSE(results[baseline].empty()) << name;
        ASSERT_GT(curves[baseline].size(), 1000u) << name;
      }
      // Not EXPECT_EQ: a difference would print both files whole.
      EXPECT_TRUE(results[0] == results[1]) << to_string(law) << ", " << parts << " parts";
      EXPECT_TRUE(curves[0] == curves[1]) << to_string(law) << ", " << parts << " parts";
    }
  }
  fs::remove_all(base);
}

}  // namespace
}  // namespace cellbreak::dem
