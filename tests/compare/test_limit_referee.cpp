// The limit-load referee of a campaign (limit_referee.hpp): a run's limit files read from its
// job directory and its sample's, Fc over them, the per-(eta, theta) summary with the method
// farther from its limit, the runs above their limit beyond the method's measured tolerance,
// and summary.json's fields.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "cellbreak/compare/campaign_analysis.hpp"
#include "cellbreak/compare/limit_referee.hpp"
#include "cellbreak/compare/summary_json.hpp"
#include "cellbreak/meshes/limit_result.hpp"

namespace cellbreak::compare {
namespace {

namespace fs = std::filesystem;

fs::path fresh(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "cellbreak_limit_referee" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void write_limit(const fs::path& dir, const std::string& status, double sigma_yy_over_cn,
                 int contacts) {
  meshes::LimitResult r;
  r.law = "plateau";
  r.status = status;
  r.sample_path = "sample.json";
  r.fingerprint = "0123456789abcdef";
  r.diameter = 0.05;
  r.cn = 1e7;
  r.n_cells = 10;
  r.n_bonds = 20;
  r.force = status == "optimal" ? sigma_yy_over_cn * r.diameter * r.cn : 0.0;
  r.sigma_yy_over_cn = status == "optimal" ? sigma_yy_over_cn : 0.0;
  for (int k = 0; k < contacts; ++k) {
    r.contacts.push_back({k == 0 ? meshes::Platen::kBottom : meshes::Platen::kTop, k, k, {}, {}});
  }
  fs::create_directories(dir);
  meshes::write_limit_result(r, dir / "result.json");
}

TEST(LimitReferee, RunLimitsAreReadBesideTheRunAndTheSample) {
  const fs::path run_dir = fresh("read");
  const fs::path job_dir = run_dir / "dem";
  fs::create_directories(job_dir);
  std::ofstream(job_dir / "result.json") << "{}";
  write_limit(job_dir / kRunLimitDirectory, "optimal", 0.9, 3);
  write_limit(run_dir / kInitialLimitDirectory, "optimal", 0.75, 2);
  const RunLimit l = load_run_limit(job_dir, run_dir, 0.918, true);
  EXPECT_EQ(l.status, "optimal");
  EXPECT_EQ(l.contacts, 3);
  EXPECT_EQ(l.initial_contacts, 2);
  EXPECT_DOUBLE_EQ(l.fc_over_limit, 0.918 / 0.9);
  EXPECT_DOUBLE_EQ(l.fc_over_initial_limit, 0.918 / 0.75);
  // No failure: Fc is a lower bound, no ratio.
  EXPECT_TRUE(std::isnan(load_run_limit(job_dir, run_dir, 0.918, false).fc_over_limit));
}

TEST(LimitReferee, AMissingLimitSaysWhy) {
  const fs::path run_dir = fresh("missing");
  const fs::path job_dir = run_dir / "fem";
  fs::create_directories(job_dir);
  std::ofstream(job_dir / "result.json") << "{}";
  // The run recorded no contacts: no limit directory at all.
  RunLimit l = load_run_limit(job_dir, run_dir, 1.0, true);
  EXPECT_EQ(l.status, "no platen contacts");
  EXPECT_EQ(l.initial_status, "not computed");
  EXPECT_TRUE(std::isnan(l.fc_over_limit));
  // The limit failed: its last stderr line is the reason.
  fs::create_directories(job_dir / kRunLimitDirectory);
  std::ofstream(job_dir / kRunLimitDirectory / "stderr.log") << "\ncellbreak: bad contacts\n\n";
  write_limit(run_dir / kInitialLimitDirectory, "unbounded", 0.0, 4);
  l = load_run_limit(job_dir, run_dir, 1.0, true);
  EXPECT_EQ(l.status, "cellbreak: bad contacts");
  EXPECT_EQ(l.initial_status, "unbounded");
  EXPECT_TRUE(std::isnan(l.fc_over_initial_limit));
}

// `defect_broke`: bonds the 5 % run broke before its Fc.
CampaignSummary referee_summary(double dem_ratio, double fem_ratio, int defect_broke = 0) {
  CampaignSummary s;
  s.spec.eta = {1};
  s.spec.theta_deg = {0, 90};
  s.spec.configurations = 2;
  s.spec.methods = {"dem", "fem"};
  for (const Job& job : campaign_jobs(s.spec)) {
    LoadedRun r;
    r.job = job;
    r.label = job_label(job);
    r.ok = true;
    r.analysis.peak_found = true;
    r.limit.status = "optimal";
    // Configuration 1 of the DEM at theta 90 is 5 % above its limit: a defect beyond 3 %.
    const bool defect =
        job.method == "dem" && job.run.theta_deg == 90 && job.run.configuration == 1;
    r.limit.fc_over_limit = defect ? 1.05 : (job.method == "dem" ? dem_ratio : fem_ratio);
    if (defect) r.limit.bonds_broken_before_fc = defect_broke;
    r.limit.fc_over_initial_limit = 1.2;
    s.runs.push_back(r);
  }
  add_limit_referee(s);
  return s;
}

TEST(LimitReferee, NamesTheMethodFartherFromItsLimitAndCountsTheRunsAbove) {
  const CampaignSummary s = referee_summary(1.01, 0.9);
  ASSERT_EQ(s.limit_referee.size(), 2u);
  const LimitRefereePoint& p0 = s.limit_referee[0];
  EXPECT_EQ(p0.theta_deg, 0);
  EXPECT_EQ(p0.farther, "fem");
  EXPECT_DOUBLE_EQ(p0.fc_over_limit.at("dem").mean, 1.01);
  EXPECT_EQ(p0.fc_over_limit.at("dem").n, 2);
  EXPECT_DOUBLE_EQ(p0.fc_over_initial_limit.at("fem").mean, 1.2);
  EXPECT_EQ(p0.above.at("dem"), 0);
  const LimitRefereePoint& p90 = s.limit_referee[1];
  EXPECT_EQ(p90.above.at("dem"), 1);
  EXPECT_EQ(p90.above.at("fem"), 0);
  // One check per method, beside the verdict: the DEM's fails (one run above), the FEM's passes.
  int checks = 0;
  for (const Verdict& v : s.verdicts) {
    if (v.check.find("above their limit load") == std::string::npos) continue;
    ++checks;
    EXPECT_FALSE(v.in_verdict);
    EXPECT_EQ(v.passed, v.where == "fem") << v.where;
  }
  EXPECT_EQ(checks, 2);
  EXPECT_FALSE(s.all_passed);
  // summary.json: the points and the counts, no non-finite number.
  const nlohmann::json j = summary_to_json(s);
  EXPECT_EQ(j["limit_referee"].size(), 2u);
  EXPECT_EQ(j["limit_referee"][1]["dem"]["above"], 1);
  EXPECT_EQ(j["limit_referee"][0]["farther"], "fem");
  EXPECT_EQ(j["counts"]["limit"]["dem"]["runs_with_limit"], 4);
  EXPECT_EQ(j["counts"]["limit"]["dem"]["above_limit"], 1);
  EXPECT_DOUBLE_EQ(j["counts"]["limit"]["dem"]["tolerance"].get<double>(), 0.03);
}

// The limit is exact only for a run that breaks no bond first (a broken bond's friction can carry
// more than the caps): a run above it after bonds broke is listed apart and fails no check.
TEST(LimitReferee, ARunAboveItsLimitAfterBondsBrokeIsListedApart) {
  const CampaignSummary s = referee_summary(1.01, 0.9, 61);
  const LimitRefereePoint& p90 = s.limit_referee[1];
  EXPECT_EQ(p90.above.at("dem"), 0);
  EXPECT_EQ(p90.above_after_rupture.at("dem"), 1);
  EXPECT_EQ(p90.above_after_rupture.at("fem"), 0);
  for (const Verdict& v : s.verdicts) {
    if (v.check.find("above their limit load") != std::string::npos) {
      EXPECT_TRUE(v.passed);
    }
  }
  const nlohmann::json j = summary_to_json(s);
  EXPECT_EQ(j["limit_referee"][1]["dem"]["above_after_rupture"], 1);
  EXPECT_EQ(j["counts"]["limit"]["dem"]["above_limit"], 0);
  EXPECT_EQ(j["counts"]["limit"]["dem"]["above_limit_after_rupture"], 1);
  EXPECT_EQ(j["runs"].size(), s.runs.size());
}

TEST(LimitReferee, ADemCloserToItsLimitLeavesTheFemFarther) {
  const CampaignSummary s = referee_summary(0.95, 1.005);
  EXPECT_EQ(s.limit_referee[0].farther, "dem");
}

}  // namespace
}  // namespace cellbreak::compare
