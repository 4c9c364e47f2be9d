// The headline verdict of a campaign on hand-built runs (no files): the FEM/DEM strength
// ratio as E/Cn -> inf from the FEM's E/Cn sweep is what is judged, not the finite-E ratio;
// runs without failure and missing runs are left out of the sweep and counted; fewer than
// two E/Cn points give a verdict on what exists, labelled so; summary.json holds the limit,
// its fit and the headline, with no non-finite number.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include <nlohmann/json.hpp>

#include "cellbreak/compare/campaign_analysis.hpp"
#include "cellbreak/compare/summary_json.hpp"

namespace cellbreak::compare {
namespace {

using nlohmann::json;

constexpr double kDemStrength = 1.5;  // sigma_yy/Cn of every DEM run

CampaignSpec sweep_spec(std::vector<double> young_over_cn) {
  CampaignSpec spec;
  spec.eta = {1};
  spec.theta_deg = {0, 90};
  spec.configurations = 2;
  spec.methods = {"dem", "fem"};
  spec.fem_young_over_cn = std::move(young_over_cn);
  return spec;
}

LoadedRun failed_run(const Job& job, double sigma_yy_over_cn) {
  LoadedRun r;
  r.job = job;
  r.ok = true;
  r.analysis.peak_found = true;
  r.analysis.sigma_yy_over_cn = sigma_yy_over_cn;
  r.analysis.sigma_c_over_cn = 1.0;  // Hiramatsu passes: only the ratio is under test
  r.analysis.cn = 1e7;               // as every sample's (> 0)
  r.criterion = "split";
  return r;
}

// Every job of the spec: the DEM at kDemStrength, the FEM at kDemStrength r(E/Cn).
CampaignSummary summary_of(
    const CampaignSpec& spec, const std::function<double(double)>& ratio,
    const std::function<void(LoadedRun&)>& edit = [](LoadedRun&) {}) {
  CampaignSummary s;
  s.spec = spec;
  for (const Job& job : campaign_jobs(spec)) {
    LoadedRun r = failed_run(
        job, job.method == "dem" ? kDemStrength : kDemStrength * ratio(job.young_over_cn));
    edit(r);
    s.failed += r.ok ? 0 : 1;
    s.runs.push_back(r);
  }
  s.per_eta = eta_curves(spec, s.runs);
  s.fem_sweep = fem_sweep(spec, s.runs);
  s.fem_rigid = fem_rigid_points(spec, s.runs);
  add_cross_method_metrics(s);
  add_verdicts(s);
  return s;
}

std::vector<const Verdict*> verdicts_starting(const CampaignSummary& s, const std::string& start) {
  std::vector<const Verdict*> out;
  for (const Verdict& v : s.verdicts) {
    if (v.check.rfind(start, 0) == 0) out.push_back(&v);
  }
  return out;
}

// With fem_rigid the headline is on the rigid-grain FEM's ratio (here 1.02 and 0.8 at the two
// angles, judged against the tolerance 0.15), the sweep's limit (1 by construction) and its
// uncertainty are information, and summary.json says so.
TEST(StrengthRatioLimit, WithRigidGrainsTheVerdictIsOnTheirRatio) {
  CampaignSpec spec = sweep_spec({5e3, 5e4, 5e5});
  spec.fem_rigid = true;
  const CampaignSummary s = summary_of(
      spec, [](double v) { return 1.0 - 2000 / v; },
      [](LoadedRun& r) {
        if (r.job.rigid_grains)
          r.analysis.sigma_yy_over_cn = kDemStrength * (r.job.run.theta_deg == 0 ? 1.02 : 0.8);
      });
  ASSERT_EQ(s.fem_rigid.size(), 2u);
  EXPECT_NEAR(s.fem_rigid[0].ratio, 1.02, 1e-12);
  ASSERT_EQ(s.strength_ratio_limit.size(), 2u);
  EXPECT_EQ(s.strength_ratio_limit[0].basis, "rigid grains");
  EXPECT_NEAR(s.strength_ratio_limit[0].judged, 1.02, 1e-12);
  EXPECT_NEAR(s.strength_ratio_limit[0].fit.limit, 1.0, 1e-9);  // information
  EXPECT_NEAR(s.strength_ratio_limit[1].judged, 0.8, 1e-12);
  const auto headline = verdicts_starting(s, "FEM/DEM strength ratio, rigid grains");
  ASSERT_EQ(headline.size(), 2u);
  EXPECT_TRUE(headline[0]->passed);
  EXPECT_FALSE(headline[1]->passed);
  EXPECT_TRUE(verdicts_starting(s, "E/Cn -> inf limit uncertainty").empty());
  EXPECT_FALSE(s.headline_passed);
  const json j = summary_to_json(s);
  EXPECT_EQ(j["headline"]["basis"], "rigid grains");
  ASSERT_EQ(j["fem_rigid"].size(), 2u);
  EXPECT_NEAR(j["fem_rigid"][1]["ratio"].get<double>(), 0.8, 1e-12);
}

TEST(StrengthRatioLimit, VerdictIsOnTheLimitNotOnTheFiniteRatio) {
  // r = 1 - 2000 Cn/E: 0.6 at E/Cn 5e3 (the FEM compared with DEM), limit 1.
  const CampaignSummary pass =
      summary_of(sweep_spec({5e3, 5e4, 5e5}), [](double v) { return 1.0 - 2000 / v; });
  ASSERT_EQ(pass.strength_ratio.size(), 2u);
  EXPECT_NEAR(pass.strength_ratio[0].ratio, 0.6, 1e-12);  // information only
  ASSERT_EQ(pass.strength_ratio_limit.size(), 2u);
  for (const StrengthRatioLimit& l : pass.strength_ratio_limit) {
    EXPECT_EQ(l.basis, "limit");
    EXPECT_NEAR(l.fit.limit, 1.0, 1e-9);
    EXPECT_NEAR(l.fit.slope, -2000.0, 1e-6 * 2000);
    EXPECT_LT(l.fit.uncertainty, 1e-9);
    EXPECT_EQ(l.judged, l.fit.limit);
  }
  EXPECT_EQ(verdicts_starting(pass, "FEM/DEM strength ratio, E/Cn -> inf").size(), 2u);
  EXPECT_EQ(verdicts_starting(pass, "E/Cn -> inf limit uncertainty").size(), 2u);
  // No verdict on the finite-E ratio any more: every ratio verdict is on the limit.
  EXPECT_EQ(verdicts_starting(pass, "FEM/DEM strength ratio").size(), 2u);
  EXPECT_TRUE(pass.headline_passed);
  EXPECT_TRUE(pass.verdict_passed);
  EXPECT_TRUE(pass.all_passed);
  // The converse: 1.0 at 5e3, limit 0.6.
  const CampaignSummary fail =
      summary_of(sweep_spec({5e3, 5e4, 5e5}), [](double v) { return 0.6 + 2000 / v; });
  EXPECT_NEAR(fail.strength_ratio[1].ratio, 1.0, 1e-12);
  for (const StrengthRatioLimit& l : fail.strength_ratio_limit) EXPECT_NEAR(l.judged, 0.6, 1e-9);
  for (const Verdict* v : verdicts_starting(fail, "FEM/DEM strength ratio, E/Cn -> inf")) {
    EXPECT_FALSE(v->passed);
  }
  EXPECT_FALSE(fail.headline_passed);
  EXPECT_FALSE(fail.verdict_passed);
}

TEST(StrengthRatioLimit, ChecksBesideTheVerdictAreReportedButDoNotDecideIt) {
  // The FEM's Hiramatsu sigma_c/Cn at the first E/Cn is 0.6 (elastic cells): that check
  // fails, the verdict (the limit and the run checks) passes.
  const CampaignSummary s = summary_of(
      sweep_spec({5e3, 5e4, 5e5}), [](double v) { return 1.0 - 2000 / v; },
      [](LoadedRun& r) {
        if (r.job.method == "fem") r.analysis.sigma_c_over_cn = 0.6;
      });
  const auto hiramatsu = verdicts_starting(s, "Hiramatsu");
  ASSERT_EQ(hiramatsu.size(), 2u);
  EXPECT_FALSE(hiramatsu[1]->passed);
  EXPECT_FALSE(hiramatsu[1]->in_verdict);
  EXPECT_FALSE(s.all_passed);
  EXPECT_TRUE(s.headline_passed);
  EXPECT_TRUE(s.verdict_passed);
  // A run check does decide it.
  const CampaignSummary missing = summary_of(
      sweep_spec({5e3, 5e4, 5e5}), [](double v) { return 1.0 - 2000 / v; },
      [](LoadedRun& r) { r.ok = r.ok && !(r.job.method == "dem" && r.job.run.theta_deg == 90); });
  EXPECT_FALSE(missing.verdict_passed);
  EXPECT_TRUE(verdicts_starting(missing, "every run finished")[0]->in_verdict);
}

TEST(StrengthRatioLimit, UncertaintyAboveTheToleranceFailsTheHeadline) {
  // r = 1 + 0.12 (5e5 Cn/E)^0.5 (2.2, 1.38, 1.12 at 5e3, 5e4, 5e5): limit 1.091 within
  // 0.15, but the two pairs disagree by 0.197 > 0.15: the limit is not trusted.
  const CampaignSummary s = summary_of(sweep_spec({5e3, 5e4, 5e5}),
                                       [](double v) { return 1.0 + 0.12 * std::sqrt(5e5 / v); });
  const StrengthRatioLimit& l = s.strength_ratio_limit[0];
  EXPECT_LT(std::abs(l.fit.limit - 1.0), 0.15);
  EXPECT_GT(l.fit.uncertainty, 0.15);
  EXPECT_TRUE(verdicts_starting(s, "FEM/DEM strength ratio, E/Cn -> inf")[0]->passed);
  EXPECT_FALSE(verdicts_starting(s, "E/Cn -> inf limit uncertainty")[0]->passed);
  EXPECT_FALSE(s.headline_passed);
}

TEST(StrengthRatioLimit, RunsWithoutFailureAndMissingRunsAreLeftOutOfTheSweepAndCounted) {
  // Configuration 1 at E/Cn 5e5 and theta 0 never failed (its 99 is a lower bound only);
  // configuration 1 at 5e4 and theta 0 did not finish. The limit is unchanged.
  const CampaignSummary s = summary_of(
      sweep_spec({5e3, 5e4, 5e5}), [](double v) { return 1.0 - 2000 / v; },
      [](LoadedRun& r) {
        if (r.job.run.configuration != 1 || r.job.run.theta_deg != 0) return;
        if (r.job.young_over_cn == 5e5) {
          r.analysis.peak_found = false;
          r.criterion = "none";
          r.analysis.sigma_yy_over_cn = 99;
        } else if (r.job.young_over_cn == 5e4) {
          r.ok = false;
          r.error = "not run";
        }
      });
  ASSERT_EQ(s.fem_sweep.size(), 6u);  // 3 E/Cn x 2 theta, E/Cn outermost
  const SweepPoint& stiff = s.fem_sweep[4];
  ASSERT_EQ(stiff.young_over_cn, 5e5);
  ASSERT_EQ(stiff.theta_deg, 0);
  EXPECT_EQ(stiff.sigma_yy_over_cn.n, 1);
  EXPECT_EQ(stiff.runs_without_failure, 1);
  EXPECT_NEAR(stiff.ratio, 1.0 - 2000 / 5e5, 1e-12);
  const SweepPoint& middle = s.fem_sweep[2];
  EXPECT_EQ(middle.missing, 1);
  EXPECT_EQ(middle.sigma_yy_over_cn.n, 1);
  EXPECT_NEAR(s.strength_ratio_limit[0].fit.limit, 1.0, 1e-9);
  EXPECT_TRUE(s.headline_passed);
  // The other checks still see them: a missing job fails "every run finished".
  EXPECT_FALSE(s.all_passed);
}

TEST(StrengthRatioLimit, FewerThanTwoPointsJudgeWhatExistsLabelledSo) {
  // One E/Cn in the campaign: no limit, the verdict is on the 0.6 at 5e3, and says so.
  const CampaignSummary one =
      summary_of(sweep_spec({5e3}), [](double v) { return 1.0 - 2000 / v; });
  const StrengthRatioLimit& l = one.strength_ratio_limit[0];
  EXPECT_EQ(l.basis, "one E/Cn");
  EXPECT_NEAR(l.judged, 0.6, 1e-12);
  EXPECT_EQ(l.judged_young_over_cn, 5e3);
  const auto judged =
      verdicts_starting(one, "FEM/DEM strength ratio at E/Cn 5000 (one E/Cn: no limit)");
  ASSERT_EQ(judged.size(), 2u);
  EXPECT_FALSE(judged[0]->passed);
  EXPECT_TRUE(verdicts_starting(one, "E/Cn -> inf").empty());
  // Three in the campaign but only one with a strength (the others never failed).
  const CampaignSummary left = summary_of(
      sweep_spec({5e3, 5e4, 5e5}), [](double) { return 0.95; },
      [](LoadedRun& r) {
        if (r.job.method == "fem" && r.job.young_over_cn != 5e4) {
          r.analysis.peak_found = false;
          r.criterion = "none";
        }
      });
  EXPECT_EQ(left.strength_ratio_limit[1].basis, "one E/Cn");
  EXPECT_EQ(left.strength_ratio_limit[1].judged_young_over_cn, 5e4);
  EXPECT_NEAR(left.strength_ratio_limit[1].judged, 0.95, 1e-12);
  EXPECT_TRUE(left.headline_passed);
  // No sweep at all: the one FEM run at the sample's E.
  const CampaignSummary none = summary_of(sweep_spec({}), [](double) { return 1.05; });
  EXPECT_EQ(none.strength_ratio_limit[0].basis, "one E/Cn");
  EXPECT_EQ(none.strength_ratio_limit[0].judged_young_over_cn, 0.0);
  EXPECT_EQ(
      verdicts_starting(none, "FEM/DEM strength ratio at the sample's E (no E/Cn sweep").size(),
      2u);
  EXPECT_TRUE(none.headline_passed);
  // No FEM strength anywhere: nothing to judge, the verdict fails on a missing value.
  const CampaignSummary nothing = summary_of(
      sweep_spec({5e3, 5e4}), [](double) { return 1.0; },
      [](LoadedRun& r) {
        if (r.job.method == "fem") r.ok = false;
      });
  EXPECT_EQ(nothing.strength_ratio_limit[0].basis, "no E/Cn point");
  EXPECT_FALSE(nothing.headline_passed);
}

// Every number of `j` finite (NaN must have become null).
void expect_all_finite(const json& j, const std::string& where) {
  if (j.is_number()) {
    EXPECT_TRUE(std::isfinite(j.get<double>())) << where;
  } else if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it)
      expect_all_finite(it.value(), where + "." + it.key());
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i)
      expect_all_finite(j[i], where + "[" + std::to_string(i) + "]");
  }
}

TEST(StrengthRatioLimit, SummaryJsonHoldsTheLimitItsFitAndTheHeadline) {
  const CampaignSummary s = summary_of(
      sweep_spec({5e3, 5e4, 5e5}), [](double v) { return 1.0 - 2000 / v; },
      [](LoadedRun& r) {
        if (r.job.method == "fem" && r.job.young_over_cn == 5e5 && r.job.run.theta_deg == 90) {
          r.analysis.peak_found = false;  // theta 90: two points left, no uncertainty
          r.criterion = "none";
        }
      });
  const json j = summary_to_json(s);
  expect_all_finite(j, "summary");
  ASSERT_EQ(j["strength_ratio_limit"].size(), 2u);
  const json& l0 = j["strength_ratio_limit"][0];
  EXPECT_EQ(l0["eta"], 1.0);
  EXPECT_EQ(l0["theta_deg"], 0.0);
  EXPECT_EQ(l0["basis"], "limit");
  EXPECT_NEAR(l0["judged"].get<double>(), 1.0, 1e-9);
  EXPECT_TRUE(l0["judged_young_over_cn"].is_null());
  for (const char* key : {"points", "limit", "slope", "next_pair_limit", "uncertainty",
                          "observed_order", "stiffest_young_over_cn", "stiffest_ratio"}) {
    EXPECT_TRUE(l0["fit"].contains(key)) << key;
  }
  EXPECT_EQ(l0["fit"]["points"], 3);
  EXPECT_NEAR(l0["fit"]["limit"].get<double>(), 1.0, 1e-9);
  EXPECT_NEAR(l0["fit"]["observed_order"].get<double>(), 1.0, 1e-6);
  const json& l1 = j["strength_ratio_limit"][1];
  EXPECT_EQ(l1["fit"]["points"], 2);
  EXPECT_NEAR(l1["fit"]["limit"].get<double>(), 1.0, 1e-9);
  EXPECT_TRUE(l1["fit"]["uncertainty"].is_null());
  EXPECT_EQ(j["headline"]["basis"], "limit");
  EXPECT_EQ(j["headline"]["points_with_limit"], 2);
  EXPECT_TRUE(j["headline"]["passed"].get<bool>());
  EXPECT_FALSE(j["verdict_passed"].get<bool>());  // two runs without failure: budget check
  for (const auto& v : j["verdicts"]) EXPECT_TRUE(v.contains("in_verdict"));
  EXPECT_EQ(j["headline"]["tolerance"], s.spec.tolerances.strength_ratio);
  // The sweep points carry their ratio and what was left out of them.
  const json& p = j["fem_sweep"][5];
  EXPECT_EQ(p["young_over_cn"], 5e5);
  EXPECT_EQ(p["runs_without_failure"], 2);
  EXPECT_EQ(p["missing"], 0);
  EXPECT_TRUE(p["ratio"].is_null());
  EXPECT_NEAR(j["fem_sweep"][0]["ratio"].get<double>(), 0.6, 1e-12);
}

}  // namespace
}  // namespace cellbreak::compare
