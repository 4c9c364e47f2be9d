// The strength causes a run can test (strength_causes.hpp) on hand-made runs: r^2 against
// closed forms (1 for a strength proportional to its limit load, 0 for an uncorrelated one,
// a three-point case by hand), the Weibull moduli (scale-free: sigma_c's equals the limit
// loads' when one is a multiple of the other), the DEM's first loss beside its held strength,
// and which runs count (the refereed ones with a strength).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "cellbreak/compare/campaign_summary.hpp"
#include "cellbreak/compare/strength_causes.hpp"

namespace cellbreak::compare {
namespace {

CampaignSpec spec_eta_one(bool rigid) {
  CampaignSpec s;
  s.eta = {1};
  s.theta_deg = {0, 30};
  s.methods = {"dem", "fem"};
  s.fem_rigid = rigid;
  return s;
}

LoadedRun run_of(const std::string& method, int configuration, double sigma_c, double limit) {
  LoadedRun r;
  r.ok = true;
  r.job.method = method;
  r.job.primary = true;
  r.job.run.eta = 1;
  r.job.run.configuration = configuration;
  r.analysis.peak_found = true;
  r.analysis.sigma_c_over_cn = sigma_c;
  r.analysis.sigma_yy_over_cn = 0.5 * std::numbers::pi * sigma_c;
  r.limit.initial_sigma_yy_over_cn = limit;
  return r;
}

TEST(StrengthCauses, CorrelationSquaredMatchesHandValues) {
  // x = 1, 2, 3; y = 2, 4, 7: cxy = 5, cxx = 2, cyy = 114 / 9, r^2 = 225 / 228.
  EXPECT_NEAR(correlation_squared({1, 2, 3}, {2, 4, 7}), 225.0 / 228.0, 1e-14);
  EXPECT_EQ(correlation_squared({1, 2, 2, 1}, {1, 2, 3, 4}), 0.0);
  EXPECT_TRUE(std::isnan(correlation_squared({1, 2}, {1, 2})));        // fewer than 3
  EXPECT_TRUE(std::isnan(correlation_squared({1, 1, 1}, {1, 2, 3})));  // no spread
  EXPECT_TRUE(std::isnan(weibull_modulus_or_missing({2, 2, 2})));
  EXPECT_TRUE(std::isnan(weibull_modulus_or_missing({1, 2})));
}

TEST(StrengthCauses, AStrengthProportionalToItsLimitLoadIsExplainedByIt) {
  std::vector<LoadedRun> runs;
  const double limits[5] = {1.10, 1.32, 0.95, 1.21, 1.47};
  for (int c = 0; c < 5; ++c) {
    // sigma_yy = 0.9 F_limit: sigma_c = 0.9 F_limit * 2 / pi.
    runs.push_back(run_of("dem", c, 0.9 * limits[c] * 2.0 / std::numbers::pi, limits[c]));
    runs.back().first_loss_sigma_c_over_cn = 0.8 * runs.back().analysis.sigma_c_over_cn;
  }
  const std::vector<StrengthCauses> causes = strength_causes(spec_eta_one(false), runs);
  ASSERT_EQ(causes.size(), 1u);
  const StrengthCauses& d = causes[0];
  EXPECT_EQ(d.method, "dem");
  EXPECT_EQ(d.runs, 5);
  EXPECT_EQ(d.runs_with_limit, 5);
  EXPECT_NEAR(d.r_squared, 1.0, 1e-12);
  EXPECT_TRUE(std::isnan(d.weibull_m_over_limit));  // every ratio 0.9: no scatter left
  EXPECT_NEAR(d.weibull_m / d.weibull_m_limit, 1.0, 1e-9);
  EXPECT_NEAR(d.weibull_m_first_loss / d.weibull_m, 1.0, 1e-9);
  EXPECT_NEAR(d.first_loss_sigma_c_over_cn.mean / d.sigma_c_over_cn.mean, 0.8, 1e-12);
  EXPECT_EQ(d.first_loss_sigma_c_over_cn.n, 5);
}

TEST(StrengthCauses, OnlyRefereedRunsWithAStrengthCount) {
  std::vector<LoadedRun> runs;
  const double strength[4] = {1, 2, 3, 4}, limit[4] = {1, 2, 2, 1};
  for (int c = 0; c < 4; ++c) runs.push_back(run_of("dem", c, strength[c], limit[c]));
  LoadedRun lower_bound = run_of("dem", 4, 9.0, 1.0);
  lower_bound.analysis.peak_found = false;  // no failure: not a strength
  runs.push_back(lower_bound);
  LoadedRun variant = run_of("dem", 0, 9.0, 1.0);
  variant.job.primary = false;  // a path-spread variant
  variant.job.variant = "sweep-order";
  runs.push_back(variant);
  LoadedRun no_limit = run_of("dem", 5, 2.5, kMissing);
  runs.push_back(no_limit);
  LoadedRun elastic = run_of("fem", 0, 1.0, 1.0);  // elastic FEM: not refereed with rigid grains
  runs.push_back(elastic);
  LoadedRun rigid = run_of("fem", 0, 1.5, 1.0);
  rigid.job.primary = false;
  rigid.job.rigid_grains = true;
  runs.push_back(rigid);
  const std::vector<StrengthCauses> causes = strength_causes(spec_eta_one(true), runs);
  ASSERT_EQ(causes.size(), 2u);
  EXPECT_EQ(causes[0].runs, 5);  // four with a limit, one without
  EXPECT_EQ(causes[0].runs_with_limit, 4);
  EXPECT_EQ(causes[0].r_squared, 0.0);
  EXPECT_EQ(causes[0].first_loss_sigma_c_over_cn.n, 0);
  EXPECT_EQ(causes[1].method, "fem");
  EXPECT_EQ(causes[1].runs, 1);
  EXPECT_EQ(causes[1].sigma_c_over_cn.mean, 1.5);
}

}  // namespace
}  // namespace cellbreak::compare
