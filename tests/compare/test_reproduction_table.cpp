// The reproduction table on hand-built runs (no files): a DEM-only campaign whose eta = 2
// curve is the paper's U (weaker than eta = 1 up to 70 deg, strongest at 90, minimum at
// 30) agrees on those rows, differs where the synthetic numbers are not the paper's, says
// "not run" for the FEM, "not estimable" where a quantity is 0 throughout; the Markdown has one
// line per row and no cell broken by a '|'.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include <nlohmann/json.hpp>

#include "cellbreak/compare/campaign_analysis.hpp"
#include "cellbreak/compare/reproduction_table.hpp"
#include "cellbreak/compare/summary_json.hpp"

namespace cellbreak::compare {
namespace {

CampaignSummary u_shaped_campaign() {
  CampaignSummary s;
  s.spec.name = "u";
  s.spec.eta = {1, 2};
  s.spec.theta_deg = {0, 15, 30, 45, 60, 75, 90};
  s.spec.configurations = 3;
  s.spec.methods = {"dem"};
  for (const Job& job : campaign_jobs(s.spec)) {
    LoadedRun r;
    r.job = job;
    r.ok = true;
    r.criterion = "split";
    r.analysis.peak_found = true;
    r.analysis.cn = 1e7;
    const double t = job.run.theta_deg, c = job.run.configuration;
    const double u = (t - 30) / 60;
    r.analysis.sigma_yy_over_cn = job.run.eta == 1 ? 1.0 + 0.02 * c : 0.6 + 0.4 * u * u + 0.01 * c;
    r.analysis.sigma_c_over_cn = job.run.eta == 1 ? 0.95 : 0.5;
    r.analysis.model.anisotropy_term = job.run.eta == 1 ? 1.0 : 1.3;
    s.runs.push_back(r);
  }
  return summarise_runs(s.spec, std::move(s.runs));
}

const ReproductionRow& row(const CampaignSummary& s, const std::string& start,
                           const std::string& where) {
  for (const ReproductionRow& r : s.reproduction) {
    if (r.observation.rfind(start, 0) == 0 && r.where == where) return r;
  }
  ADD_FAILURE() << "no row " << start << " at " << where;
  return s.reproduction.front();
}

TEST(ReproductionTable, VerdictsFollowTheStatedRules) {
  const CampaignSummary s = u_shaped_campaign();
  const ReproductionRow& hiramatsu = row(s, "Hiramatsu", "eta 1");
  EXPECT_NEAR(hiramatsu.dem.value, 0.95, 1e-12);
  EXPECT_EQ(hiramatsu.dem.verdict, "agrees");  // |0.95 - 1| <= 0.2
  EXPECT_TRUE(hiramatsu.dem.has_spread);
  EXPECT_EQ(hiramatsu.fem.verdict, "not run");
  const ReproductionRow& below = row(s, "strength below eta = 1", "eta 2");
  EXPECT_NEAR(below.dem.value, (0.6 + 0.4 * 1.0 / 4 + 0.01) / 1.02, 1e-12);  // theta 0 and 60
  EXPECT_EQ(below.dem.verdict, "agrees");
  const ReproductionRow& maximum = row(s, "theta of maximal", "eta 2");
  EXPECT_EQ(maximum.dem.value, 90);
  EXPECT_EQ(maximum.dem.verdict, "agrees");
  const ReproductionRow& theta_c = row(s, "theta_c", "eta 2");
  EXPECT_NEAR(theta_c.dem.value, 30, 1e-9);  // the parabola through 15, 30, 45 is exact
  EXPECT_TRUE(theta_c.dem.has_interval);
  EXPECT_LE(theta_c.dem.low, 30);
  EXPECT_GE(theta_c.dem.high, 30);
  EXPECT_EQ(theta_c.dem.verdict, "agrees");
  // sigma_yy 1.00, 1.02, 1.04 at eta 1: a very large m, far from the paper's 2.5.
  const ReproductionRow& weibull = row(s, "Weibull m, least squares (the paper", "eta 1");
  EXPECT_GT(weibull.dem.value, 20);
  EXPECT_EQ(weibull.dem.verdict, "differs");
  EXPECT_TRUE(weibull.dem.has_interval);
  // A 30 % above its eta = 1 value at eta 2: beyond the 15 % of the rule.
  const ReproductionRow& a = row(s, "anisotropy term A", "every eta");
  EXPECT_NEAR(a.dem.value, 0.3, 1e-12);
  EXPECT_EQ(a.dem.verdict, "differs");
  // Z*, <f'n>, <l> are 0 in these runs: their variation is not estimable.
  EXPECT_EQ(row(s, "Z*, <f'n>, <l>", "every eta").dem.verdict, "not estimable");

  // summary.json holds the rows with no non-finite number; the Markdown one line per row.
  const nlohmann::json j = summary_to_json(s);
  ASSERT_EQ(j["reproduction"].size(), s.reproduction.size());
  EXPECT_EQ(j["reproduction"][0]["fem"]["status"], "not run");
  EXPECT_FALSE(j["reproduction"][0]["dem"]["interval"].is_null() &&
               j["reproduction"][0]["dem"]["std"].is_null());
  const std::string md = reproduction_markdown(s, "cellbreak test");
  EXPECT_EQ(md.rfind("# Reproduction of the paper's observations: campaign u\n", 0), 0u);
  EXPECT_NE(md.find("cellbreak test. Runs: 42 jobs, 42 done, 0 failed, 0 missing"),
            std::string::npos);
  std::size_t table_lines = 0;
  std::size_t start = 0;
  while (start < md.size()) {
    const std::size_t end = md.find('\n', start);
    const std::string line = md.substr(start, end - start);
    start = end + 1;
    if (line.rfind("|", 0) != 0) continue;
    ++table_lines;
    int cells = 0;
    for (std::size_t k = 0; k < line.size(); ++k) {
      cells += line[k] == '|' && (k == 0 || line[k - 1] != '\\') ? 1 : 0;
    }
    EXPECT_EQ(cells, 9) << line;
  }
  EXPECT_EQ(table_lines, s.reproduction.size() + 2);
}

}  // namespace
}  // namespace cellbreak::compare
