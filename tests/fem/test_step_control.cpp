// The load-step control of the Brazilian run (fem/src/step_control.hpp): the decision on one
// step from its indicators, and the run itself at growing E/Cn on the eta = 1, N0 = 100 test
// sample: the failure criterion fires within a step count that does not grow with E/Cn (the
// targets are set by the interfaces: δc/n, Gc d/n), and at the default E/Cn the strength
// stays where the elastic-sized control put it at 640 steps.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "../meshes/generated_samples.hpp"
#include "cellbreak/fem/fem_runs.hpp"
#include "step_control.hpp"

namespace cellbreak::fem {
namespace {

TEST(StepControl, TargetsComeFromTheResolutionAndTheInterfaces) {
  const StepTargets t = step_targets(100, 0.05, 10e6, 100.0, 2.0, 3.0, 4.0, 0.0);
  EXPECT_DOUBLE_EQ(t.target.force, 0.5 * M_PI * 0.05 * 10e6 / 100);
  EXPECT_DOUBLE_EQ(t.target.dissipation, 100.0 * 0.05 / 100);
  EXPECT_DOUBLE_EQ(t.target.implex_error, 4.0 * t.target.force);
  EXPECT_EQ(t.growth, 2.0);
  EXPECT_EQ(t.reject, 3.0);
}

TEST(StepControl, TheWorstIndicatorSetsTheNextIncrement) {
  const StepTargets t = step_targets(100, 0.05, 10e6, 100.0, 2.0, 2.0, 1.0, 0.0);
  StepIndicators quiet;  // nothing yields, the force hardly moves: grow by the cap
  quiet.force = 0.1 * t.target.force;
  StepDecision d = decide_step(t, quiet, 1.0, 0);
  EXPECT_TRUE(d.accept);
  EXPECT_EQ(d.limiting, 0);
  EXPECT_DOUBLE_EQ(d.ratio, 0.1);
  EXPECT_DOUBLE_EQ(d.next_increment, 2.0);

  StepIndicators flowing = quiet;  // dissipation 1.5 targets: kept, next one smaller
  flowing.dissipation = 1.5 * t.target.dissipation;
  flowing.implex_error = 0.5 * t.target.implex_error;
  d = decide_step(t, flowing, 1.0, 0);
  EXPECT_TRUE(d.accept);
  EXPECT_EQ(d.limiting, 1);
  EXPECT_DOUBLE_EQ(d.next_increment, std::exp2(-5.0 / 8.0));  // 1/1.5 = 2^(-0.585)

  StepIndicators cascade = quiet;  // 4 dissipation targets: above step_reject, redone at 1/4
  cascade.dissipation = 4.0 * t.target.dissipation;
  d = decide_step(t, cascade, 1.0, 0);
  EXPECT_FALSE(d.accept);
  EXPECT_EQ(d.limiting, 1);
  EXPECT_DOUBLE_EQ(d.next_increment, 0.25);
  // After max_rejects rejections in a row the step is kept (a cascade that no smaller step
  // avoids), and a huge ratio cuts by 16 at most.
  cascade.implex_error = 100.0 * t.target.implex_error;
  d = decide_step(t, cascade, 1.0, t.max_rejects);
  EXPECT_TRUE(d.accept);
  EXPECT_EQ(d.limiting, 2);
  EXPECT_DOUBLE_EQ(d.next_increment, 1.0 / 16.0);
}

struct StiffnessRun {
  double e_over_cn = 0.0;
  meshes::Result result;
};

StiffnessRun run_at(double e_over_cn) {
  meshes::Sample sample = testing::generated_sample(100, 1.0);
  sample.material.young = e_over_cn * sample.material.cn;
  const FemParameters p;  // the defaults: --steps-to-peak 320
  StiffnessRun r{e_over_cn, run_brazilian(sample, p, {}, "generated")};
  const auto& s = r.result.solver_statistics;
  std::printf(
      "E/Cn %.0e: %s (%s), Fc = %.6g N, sigma_c/Cn = %.4f at step %d of %d, %d rejected, %d "
      "cuts, wall %.1f s\n",
      e_over_cn, meshes::to_string(r.result.stop_reason),
      meshes::to_string(r.result.peak.criterion), r.result.peak.force,
      r.result.peak.sigma_c_over_cn, r.result.peak.step, s.at("load_steps").get<int>(),
      s.at("rejected_steps").get<int>(), s.at("step_cuts").get<int>(),
      r.result.timings.at("wall_seconds").get<double>());
  return r;
}

// The peak is reached (the failure criterion fires) in at most 1 500 load steps at E/Cn =
// 5e3 and 5e6 (the bench adds 5e4 and 5e5). With the increment sized on the elastic response
// the peak came at step 5 042 at E/Cn = 5e4 (--steps-to-peak 640) and no bond had broken at
// step 10 000 at 5e5.
TEST(StepControl, ReachesThePeakInStepsIndependentOfStiffness) {
  for (const double e_over_cn : {5e3, 5e6}) {
    const StiffnessRun r = run_at(e_over_cn);
    EXPECT_EQ(r.result.stop_reason, meshes::StopReason::kFailed) << e_over_cn;
    EXPECT_NE(r.result.peak.criterion, meshes::FailureCriterion::kNone) << e_over_cn;
    EXPECT_LE(r.result.solver_statistics.at("load_steps").get<int>(), 1500) << e_over_cn;
    if (e_over_cn == 5e3) {
      // Against the elastic-sized control at --steps-to-peak 640: 5.9564e5 N. Measured
      // 5.8956e5 N (-1.02 %); the peak sits on a sequence of ruptures, and this control's own
      // figures scatter by 1.4 % between 640 and 1280 steps (docs/measurements.md,
      // 2026-12-16 "FEM step control"), hence 1.5 % and not 1 %.
      EXPECT_NEAR(r.result.peak.force, 5.9564e5, 0.015 * 5.9564e5);
    }
  }
}

}  // namespace
}  // namespace cellbreak::fem
