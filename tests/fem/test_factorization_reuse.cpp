// --reuse-factorization: the tangent kept between assemblies and updated only where a point's
// tangent changed, its factorisation kept until then (docs/fem.md, "Reuse of the
// factorisation"). The updates are exact on the assembly grid, so the run with reuse repeats
// the run without it bit for bit, while factoring far less often than once per load step.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include "../meshes/generated_samples.hpp"
#include "cellbreak/fem/fem_runs.hpp"

namespace cellbreak::fem {
namespace {

namespace fs = std::filesystem;

std::string text_of(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The eta = 1, N0 = 100 test sample through the peak and the ruptures after it
// (--steps-to-peak 160, as the MPI test): curve.csv identical character for character (every
// column, 17 significant digits) with and without reuse, the same Fc and Newton iterations.
TEST(FactorizationReuse, RepeatsTheRunWithoutReuseBitForBitThroughThePeak) {
  const auto& sample = testing::generated_sample(100, 1.0);
  const fs::path root =
      fs::temp_directory_path() / ("cellbreak_fem_test_reuse_" + std::to_string(::getpid()));
  fs::remove_all(root);
  meshes::Result result[2];
  for (int on = 0; on < 2; ++on) {
    FemParameters p;
    p.steps_to_peak = 160;
    p.output_every = 0;
    p.reuse_factorization = on ? "on" : "off";
    result[on] = run_brazilian(sample, p, root / p.reuse_factorization, "generated");
  }
  const auto& off = result[0];
  const auto& on = result[1];
  ASSERT_EQ(off.stop_reason, meshes::StopReason::kFailed);
  ASSERT_TRUE(off.peak.found);
  const std::string curve = text_of(root / "off" / "curve.csv");
  EXPECT_GT(std::count(curve.begin(), curve.end(), '\n'), 100);
  EXPECT_EQ(text_of(root / "on" / "curve.csv"), curve);
  EXPECT_EQ(on.peak.force, off.peak.force);
  EXPECT_EQ(on.peak.step, off.peak.step);
  EXPECT_EQ(on.solver_settings.at("reuse_factorization").get<std::string>(), "on");

  const auto& s_off = off.solver_statistics;
  const auto& s_on = on.solver_statistics;
  const long steps = s_on.at("load_steps").get<long>();
  const long newton = s_on.at("newton_iterations").get<long>();
  EXPECT_EQ(newton, s_off.at("newton_iterations").get<long>());
  EXPECT_EQ(s_on.at("linear_solves").get<long>(), s_off.at("linear_solves").get<long>());
  const double per_step = static_cast<double>(s_on.at("factorizations").get<long>()) / steps;
  std::printf(
      "reuse: %ld steps, %ld Newton iterations; factorizations %ld -> %ld (%.3f per step), full "
      "tangent assemblies %ld -> %ld, tangent updates %ld\n",
      steps, newton, s_off.at("factorizations").get<long>(), s_on.at("factorizations").get<long>(),
      per_step, s_off.at("tangent_assemblies").get<long>(),
      s_on.at("tangent_assemblies").get<long>(), s_on.at("tangent_updates").get<long>());
  // Without reuse every Newton iteration factors (the cut attempts' iterations too, which
  // newton_iterations does not count).
  EXPECT_GE(s_off.at("factorizations").get<long>(), newton);
  // With reuse the tangent is assembled whole once (the platens' set-up), and a
  // factorisation only follows a change of the matrix.
  const long updates = s_on.at("tangent_updates").get<long>();
  EXPECT_EQ(s_on.at("tangent_assemblies").get<long>(), 1);
  EXPECT_LE(s_on.at("factorizations").get<long>(), updates + 1);
  if (!HasFailure()) fs::remove_all(root);
  // Under IMPL-EX the matrix changes only when an interface point breaks open or closes
  // again, or a boundary point touches or leaves a platen (its friction spring follows a
  // step later); on this run that gives 0.574 factorisations per step (251 in 437), against
  // 1.75 without reuse (766: every Newton iteration, cut attempts included).
  EXPECT_LT(per_step, 0.65);
}

}  // namespace
}  // namespace cellbreak::fem
