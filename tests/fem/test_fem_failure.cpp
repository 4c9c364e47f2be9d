// The failure criterion in the FEM (meshes/failure_monitor.hpp): the quick campaign's
// eta = 3, theta = 90 sample, whose short vertical faces break while the long horizontal ones
// hold by friction, used to run to its step budget with the force still rising; it now
// fails when the cohesive graph has split the disk, and stops 20 load steps later.
#include <gtest/gtest.h>

#include <cstdio>

#include "cellbreak/fem/fem_runs.hpp"
#include "cellbreak/meshes/sample_generator.hpp"

namespace cellbreak::fem {
namespace {

TEST(FemFailure, EtaThreeThetaNinetySplitsAndStops) {
  meshes::GeneratorParameters g;
  g.eta = 3.0;
  g.theta_deg = 90.0;
  g.n_reference = 100;
  g.lloyd_iterations = 30;
  const meshes::Sample sample = meshes::generate_sample(g);
  FemParameters p;
  p.output_every = 0;
  const meshes::Result r = run_brazilian(sample, p, {}, "generated");
  const int steps = r.solver_statistics.at("load_steps").get<int>();
  std::printf(
      "[ figures  ] fem eta 3 theta 90: sigma_c/Cn = %.4f at step %d, %s at step %d, "
      "%d steps, post-failure max %.4g N, %d fragments\n",
      r.peak.sigma_c_over_cn, r.peak.step, meshes::to_string(r.peak.criterion), r.peak.failure_step,
      steps, r.peak.post_failure_max_force, r.peak.fragment_count);
  ASSERT_TRUE(r.peak.found);
  EXPECT_EQ(r.peak.criterion, meshes::FailureCriterion::kSplit);
  EXPECT_EQ(r.stop_reason, meshes::StopReason::kFailed);
  EXPECT_EQ(steps, r.peak.failure_step + p.steps_after_failure);
  EXPECT_LT(r.peak.step, r.peak.failure_step);
  // Two fragments of at least 10 % each at failure.
  ASSERT_GE(r.peak.fragment_area_fractions.size(), 2u);
  EXPECT_GE(r.peak.fragment_area_fractions[1], 0.1);
  EXPECT_LT(steps, p.max_steps);
}

}  // namespace
}  // namespace cellbreak::fem
