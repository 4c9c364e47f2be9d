// --integration implex-corrected (docs/fem.md "Integration of the law in a load step"): the
// IMPL-EX Newton as predictor, then Newton on the implicit return mapping from its converged
// state, so the equilibrium committed is the implicit one where the points yield. On the
// eta = 1, N0 = 100 test sample at E/Cn = 5e5 the disk strength is then step-converged
// (IMPL-EX alone: sigma_c/Cn 0.825 / 0.789 / 1.407 at n = 160 / 320 / 640), and the
// ladder's chord rung meets its hand value without bounding IMPL-EX's error.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "../meshes/generated_samples.hpp"
#include "../support/ladder_fem.hpp"
#include "../support/ladder_samples.hpp"
#include "cellbreak/fem/fem_runs.hpp"

namespace cellbreak::fem {
namespace {

meshes::Result corrected_run(meshes::Sample sample, double e_over_cn, int steps_to_peak) {
  sample.material.young = e_over_cn * sample.material.cn;
  FemParameters p;
  p.integration = "implex-corrected";
  p.steps_to_peak = steps_to_peak;
  p.output_every = 0;
  return run_brazilian(sample, p, {}, "generated");
}

void print(const char* what, const meshes::Result& r) {
  const auto& s = r.solver_statistics;
  const auto& c = s.at("corrector");
  std::printf(
      "[ figures  ] %s: %s, sigma_c/Cn = %.4f at step %d of %d; corrector runs %ld, solves "
      "%ld, failures %ld, cuts %d, IMPL-EX steps kept %d\n",
      what, meshes::to_string(r.stop_reason), r.peak.sigma_c_over_cn, r.peak.step,
      s.at("load_steps").get<int>(), c.at("runs").get<long>(), c.at("solves").get<long>(),
      c.at("failures").get<long>(), c.at("step_cuts").get<int>(),
      c.at("implex_steps_kept").get<int>());
}

// sigma_c/Cn with implex-corrected at E/Cn = 5e5, measured (docs/measurements.md,
// 2026-12-16 "FEM implicit corrector"): 1.4080 / 1.4059 / 1.4043 at n = 160 / 320 / 640
// (spread 0.26 %; IMPL-EX alone: 0.825 / 0.789 / 1.407). The n = 320 and 640 runs take 5 to
// 15 min on the shared 2-core machine, so the test runs n = 160 (634 steps) against the
// 640-step figure: 1 % is four times the measured spread and fails IMPL-EX's early failures
// (-41 % at n = 160) by far.
constexpr double kFineStrength = 1.4043;  // n = 640
constexpr double kSpread = 0.01;

TEST(ImplexCorrected, DiskStrengthAtHighStiffnessIsStepConverged) {
  const meshes::Result r = corrected_run(testing::generated_sample(100, 1.0), 5e5, 160);
  print("E/Cn 5e5, n = 160", r);
  EXPECT_EQ(r.stop_reason, meshes::StopReason::kFailed);
  EXPECT_NE(r.peak.criterion, meshes::FailureCriterion::kNone);
  EXPECT_LE(r.solver_statistics.at("load_steps").get<int>(), 1500);
  EXPECT_EQ(r.solver_settings.at("integration").get<std::string>(), "implex-corrected");
  EXPECT_NEAR(r.peak.sigma_c_over_cn / kFineStrength, 1.0, kSpread);
}

// The plateau is the hand value and the implicit corrector removes IMPL-EX's overshoot at
// first full yield: measured Fc = 1.000000 (5/3) Ct d at 320 steps to the estimated peak
// (IMPL-EX unbounded: +5.7 %; with --implex-tolerance 1: +1.24 %). 0.1 % leaves room for the
// Newton tolerance and the step at which the plateau is reached, and fails any overshoot of
// IMPL-EX's size.
constexpr double kChordTolerance = 1e-3;
TEST(ImplexCorrected, LadderChordMeetsItsHandValueWithoutAnImplexBound) {
  const meshes::Sample s = testing::diamond_chord_sample();
  const double hand = testing::diamond_chord_strength(s);  // 5/3 Ct d
  FemParameters p;
  p.integration = "implex-corrected";
  p.steps_to_peak = 320;
  p.output_every = 0;
  const meshes::Result r = testing::fem_brazilian_rung(s, 5e5, p);
  print("ladder chord, E/Cn 5e5, n = 320", r);
  std::printf("[ figures  ] ladder chord: Fc = %.6f x (5/3) Ct d\n", r.peak.force / hand);
  EXPECT_NEAR(r.peak.force / hand, 1.0, kChordTolerance);
}

}  // namespace
}  // namespace cellbreak::fem
