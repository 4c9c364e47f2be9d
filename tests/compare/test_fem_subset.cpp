// The FEM on a subset of the campaign (`fem_subset`): the jobs it gives, the campaign-file
// checks of its fields, and an analysis on hand-built runs (no files) where the FEM runs
// at some (eta, theta) only and its E/Cn sweep on fewer configurations: cross-method
// numbers exist only where both methods ran, the DEM-only eta keeps its curve, and the
// sweep's ratios divide by the DEM over the sweep's own configurations.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <utility>

#include <nlohmann/json.hpp>

#include "cellbreak/compare/campaign_analysis.hpp"
#include "cellbreak/compare/campaign_layout.hpp"
#include "cellbreak/compare/summary_json.hpp"
#include "cellbreak/meshes/error.hpp"

namespace cellbreak::compare {
namespace {

using nlohmann::json;

TEST(FemSubset, PaperPresetRunsTheFemOnItsSubset) {
  const CampaignSpec paper = campaign_preset("paper");
  ASSERT_TRUE(paper.fem_subset.has_value());
  int dem = 0, fem_primary = 0, fem_sweep = 0;
  for (const Job& j : campaign_jobs(paper)) {
    if (j.method == "dem") {
      ++dem;
    } else if (j.primary) {
      ++fem_primary;
    } else {
      ++fem_sweep;
      EXPECT_EQ(j.run.configuration, 0);
    }
  }
  EXPECT_EQ(dem, 6 * 5 * 19);           // every (eta, configuration, theta)
  EXPECT_EQ(fem_primary, 3 * 7 * 5);    // eta 1, 3, 6 x theta 0, 15, ..., 90 x 5
  EXPECT_EQ(fem_sweep, 2 * 3 * 7 * 1);  // 5e4 and 5e5 on configuration 0
  // The subset round-trips through the file; a campaign without it has no such key.
  EXPECT_EQ(campaign_to_json(campaign_from_json(campaign_to_json(paper), "x")),
            campaign_to_json(paper));
  EXPECT_FALSE(campaign_to_json(campaign_preset("quick")).contains("fem_subset"));
}

json small_campaign() {
  return {{"format", "cellbreak-campaign"},
          {"version", 1},
          {"eta", {1, 2}},
          {"configurations", 3},
          {"theta_deg", {0, 45, 90}},
          {"n_reference", 24},
          {"methods", {"dem", "fem"}},
          {"fem_young_over_cn", {5e3, 5e4, 5e5}}};
}

TEST(FemSubset, BadValuesAreErrorsNamingTheField) {
  const auto message = [](const json& subset) {
    json j = small_campaign();
    j["fem_subset"] = subset;
    try {
      (void)campaign_from_json(j, "c.json");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message({{"eta", {3}}}),
            "c.json: fem_subset.eta[0]: 3 is not one of the campaign's eta (1, 2)");
  EXPECT_EQ(message({{"theta_deg", {0, 30}}}),
            "c.json: fem_subset.theta_deg[1]: 30 is not one of the campaign's theta_deg "
            "(0, 45, 90)");
  EXPECT_EQ(message({{"theta_deg", {90, 0}}}),
            "c.json: fem_subset.theta_deg: must increase strictly");
  EXPECT_EQ(message({{"eta", json::array()}}), "c.json: fem_subset.eta: must not be empty");
  EXPECT_EQ(message({{"configurations", 4}}),
            "c.json: fem_subset.configurations: 4 > the campaign's configurations (3)");
  EXPECT_EQ(message({{"configurations", 2}, {"sweep_configurations", 3}}),
            "c.json: fem_subset.sweep_configurations: 3 > fem_subset.configurations (2)");
  EXPECT_EQ(message({{"configuration", 2}}), "c.json: fem_subset.configuration: unknown key");
  EXPECT_NE(message({{"configurations", 0}}).find("fem_subset.configurations: must be"),
            std::string::npos);
  json dem_only = small_campaign();
  dem_only["methods"] = {"dem"};
  dem_only["fem_subset"] = json::object();
  EXPECT_THROW((void)campaign_from_json(dem_only, "c.json"), InputError);
  // Every key is optional: the whole campaign by default.
  json all = small_campaign();
  all["fem_subset"] = json::object();
  const CampaignSpec spec = campaign_from_json(all, "c.json");
  EXPECT_EQ(campaign_jobs(spec).size(), 18u * 4u);
}

// DEM strength 1 + 0.1 c of configuration c; FEM = DEM (same configuration) times
// r(E/Cn) = 1 - 2000 Cn/E, so the limit is 1 exactly when each sweep point is divided by
// the DEM of the same configurations, and not otherwise.
CampaignSummary subset_summary(const std::function<void(LoadedRun&)>& edit = [](LoadedRun&) {}) {
  json j = small_campaign();
  j["fem_subset"] = {
      {"eta", {2}}, {"theta_deg", {0, 90}}, {"configurations", 2}, {"sweep_configurations", 1}};
  CampaignSummary s;
  s.spec = campaign_from_json(j, "c.json");
  for (const Job& job : campaign_jobs(s.spec)) {
    LoadedRun r;
    r.job = job;
    r.ok = true;
    r.criterion = "split";
    r.analysis.peak_found = true;
    r.analysis.cn = 1e7;
    const double dem = 1.0 + 0.1 * job.run.configuration;
    r.analysis.sigma_yy_over_cn =
        job.method == "dem" ? dem : dem * (1.0 - 2000 / job.young_over_cn);
    r.analysis.sigma_c_over_cn = 1.0;
    edit(r);
    s.runs.push_back(r);
  }
  return summarise_runs(s.spec, std::move(s.runs));
}

TEST(FemSubset, CrossMethodNumbersOnlyWhereBothRan) {
  const CampaignSummary s = subset_summary();
  // 18 DEM + 2 (theta) x 2 (configurations) at 5e3 + 2 x 1 x 2 (5e4, 5e5).
  EXPECT_EQ(s.runs.size(), 26u);
  ASSERT_EQ(s.per_eta.size(), 2u);
  EXPECT_EQ(s.per_eta[0].find("fem"), nullptr);  // eta 1: DEM only
  ASSERT_NE(s.per_eta[0].find("dem"), nullptr);
  EXPECT_EQ(s.per_eta[0].find("dem")->curve.size(), 3u);
  const MethodCurve* fem = s.per_eta[1].find("fem");
  ASSERT_NE(fem, nullptr);
  ASSERT_EQ(fem->curve.size(), 2u);
  EXPECT_EQ(fem->curve[1].theta_deg, 90);
  EXPECT_EQ(fem->curve[0].sigma_yy_over_cn.n, 2);  // configurations 0 and 1
  ASSERT_EQ(s.strength_ratio.size(), 2u);          // (2, 0) and (2, 90)
  EXPECT_NEAR(s.strength_ratio[0].ratio, 0.6, 1e-12);
  ASSERT_EQ(s.strength_ratio_limit.size(), 2u);
  for (const StrengthRatioLimit& l : s.strength_ratio_limit) {
    EXPECT_EQ(l.basis, "limit");
    EXPECT_NEAR(l.fit.limit, 1.0, 1e-9);  // DEM of configuration 0 only in every ratio
    EXPECT_LT(l.fit.uncertainty, 1e-9);
  }
  for (const SweepPoint& p : s.fem_sweep) EXPECT_EQ(p.dem_sigma_yy_over_cn.n, 1);
  ASSERT_EQ(s.theta_c_difference.size(), 1u);  // eta 2 only
  // Hiramatsu of the FEM is not judged (it does not run at eta 1); the DEM's is.
  int hiramatsu = 0;
  for (const Verdict& v : s.verdicts) hiramatsu += v.check.rfind("Hiramatsu", 0) == 0;
  EXPECT_EQ(hiramatsu, 1);
  EXPECT_TRUE(s.verdict_passed);
  // summary.json: the DEM-only eta has no "fem" entry and no number is null where it exists.
  const json j = summary_to_json(s);
  EXPECT_FALSE(j["per_eta"][0].contains("fem"));
  EXPECT_TRUE(j["per_eta"][1].contains("fem"));
  EXPECT_EQ(j["campaign"]["fem_subset"]["sweep_configurations"], 1);
}

// A FEM run without failure outside the sweep's configurations (configuration 1 at the
// first E/Cn) and one of the sweep (configuration 0 at 5e5): both counted by the budget
// verdict, which fails the campaign.
TEST(FemSubset, RunsWithoutFailureAreCountedOnEveryConfigurationOfTheFem) {
  const CampaignSummary s = subset_summary([](LoadedRun& r) {
    const bool outside_sweep = r.job.method == "fem" && r.job.primary &&
                               r.job.run.configuration == 1 && r.job.run.theta_deg == 0;
    const bool in_sweep = r.job.method == "fem" && r.job.young_over_cn == 5e5;
    if (outside_sweep || (in_sweep && r.job.run.theta_deg == 90)) {
      r.analysis.peak_found = false;
      r.criterion = "none";
    }
  });
  const Verdict* budget = nullptr;
  for (const Verdict& v : s.verdicts) {
    if (v.check == "every run failed within its budget" && v.where == "fem") budget = &v;
  }
  ASSERT_NE(budget, nullptr);
  EXPECT_EQ(budget->value, 2.0);
  EXPECT_FALSE(s.verdict_passed);
}

}  // namespace
}  // namespace cellbreak::compare
