// The headline per sample (sample_headline.hpp) on hand-made runs: a sample passes within the
// campaign's tolerance, a failing one names the method farther from its own limit load, a
// sample without a strength in one method is counted and not judged, and without rigid grains
// there is none.
#include <gtest/gtest.h>

#include "cellbreak/compare/sample_headline.hpp"

namespace cellbreak::compare {
namespace {

LoadedRun run_of(const std::string& method, int configuration, double sigma_yy, double over_limit) {
  LoadedRun r;
  r.ok = true;
  r.job.method = method;
  r.job.primary = method == "dem";
  r.job.rigid_grains = method == "fem";
  r.job.run.eta = 1;
  r.job.run.configuration = configuration;
  r.analysis.peak_found = true;
  r.analysis.sigma_yy_over_cn = sigma_yy;
  r.limit.fc_over_limit = over_limit;
  return r;
}

CampaignSummary summary_of(std::vector<LoadedRun> runs, bool rigid) {
  CampaignSummary s;
  s.spec.eta = {1};
  s.spec.theta_deg = {0};
  s.spec.methods = {"dem", "fem"};
  s.spec.fem_rigid = rigid;
  s.spec.tolerances.strength_ratio = 0.04;
  s.runs = std::move(runs);
  return s;
}

TEST(SampleHeadline, CountsThePassingSamplesAndNamesTheMethodOffItsLimit) {
  std::vector<LoadedRun> runs = {run_of("dem", 0, 2.0, 0.99), run_of("fem", 0, 2.06, 1.01),
                                 run_of("dem", 1, 2.0, 0.99), run_of("fem", 1, 1.6, 0.80),
                                 run_of("dem", 2, 2.0, 1.00), run_of("fem", 2, 1.0, 1.00)};
  runs.back().analysis.peak_found = false;  // a lower bound: not judged
  const CampaignSummary s = summary_of(runs, true);
  const SampleHeadline h = sample_headline(s);
  EXPECT_EQ(h.samples, 3);
  EXPECT_EQ(h.judged, 2);
  EXPECT_EQ(h.passed, 1);
  ASSERT_EQ(h.points.size(), 3u);
  EXPECT_NEAR(h.points[0].ratio, 1.03, 1e-12);
  EXPECT_TRUE(h.points[0].passed);
  EXPECT_EQ(h.points[0].tolerance, 0.04);
  EXPECT_NEAR(h.points[1].ratio, 0.8, 1e-12);
  EXPECT_FALSE(h.points[1].passed);
  EXPECT_EQ(h.points[1].farther, "fem");
  EXPECT_FALSE(h.points[2].judged);
  EXPECT_TRUE(std::isnan(h.points[2].ratio));
  EXPECT_EQ(h.points[2].dem_over_limit, 1.0);  // shown, though not judged
  EXPECT_EQ(h.points[2].farther, "");
}

// A FEM run stopped without failure at its limit load is compared with the DEM's first loss
// (both methods' first mechanism), as a lower bound.
TEST(SampleHeadline, ALowerBoundIsSetAgainstTheDemsFirstLoss) {
  std::vector<LoadedRun> runs = {run_of("dem", 0, 2.0, 0.99), run_of("fem", 0, 1.6, kMissing)};
  runs[0].analysis.sigma_c_over_cn = 1.3;
  runs[0].first_loss_sigma_c_over_cn = 1.0;
  runs[1].analysis.peak_found = false;
  runs[1].analysis.sigma_c_over_cn = 0.99;
  runs[1].limit.lower_bound_over_initial_limit = 1.004;
  const SampleHeadline h = sample_headline(summary_of(runs, true));
  ASSERT_EQ(h.points.size(), 1u);
  EXPECT_FALSE(h.points[0].judged);
  EXPECT_TRUE(h.points[0].fem_lower_bound);
  EXPECT_EQ(h.points[0].fem_lower_bound_over_initial_limit, 1.004);
  EXPECT_NEAR(h.points[0].first_loss_ratio, 0.99, 1e-12);
  // A DEM without a first-loss record leaves the ratio missing.
  runs[0].first_loss_sigma_c_over_cn = kMissing;
  EXPECT_TRUE(std::isnan(sample_headline(summary_of(runs, true)).points[0].first_loss_ratio));
}

TEST(SampleHeadline, NoneWithoutRigidGrains) {
  const CampaignSummary s =
      summary_of({run_of("dem", 0, 2.0, 0.99), run_of("fem", 0, 2.0, 1.0)}, false);
  EXPECT_EQ(sample_headline(s).samples, 0);
  EXPECT_TRUE(sample_headline(s).points.empty());
}

}  // namespace
}  // namespace cellbreak::compare
