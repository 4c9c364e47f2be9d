// The campaign file's path_spread: read strictly, its jobs and their arguments (a variant's
// options replace the step's own), and through the real `cellbreak campaign` with the fake
// solver, the spread per (eta, theta) and the headline tolerance it widens.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "campaign_fixture.hpp"

#include "cellbreak/compare/campaign_file.hpp"
#include "cellbreak/compare/campaign_layout.hpp"
#include "cellbreak/meshes/error.hpp"

namespace cellbreak::compare {
namespace {

using namespace campaign_testing;
using nlohmann::json;

json with_rigid_and_spread() {
  json j = tiny_rigid_campaign();
  j["path_spread"] = {{"theta_deg", {90}},
                      {"dem", {{{"name", "sweep-order"}, {"args", {"--strength-factor", "1.3"}}}}},
                      {"fem_rigid", {{{"name", "n-320"}, {"args", {"--sleep", "0"}}}}}};
  return j;
}

TEST(PathSpread, IsReadStrictlyNamingTheField) {
  const json good = with_rigid_and_spread();
  const CampaignSpec spec = campaign_from_json(good, "good.json");
  ASSERT_TRUE(spec.path_spread.has_value());
  EXPECT_EQ(spec.path_spread->eta, (std::vector<double>{2}));  // default: the campaign's
  EXPECT_EQ(spec.path_spread->theta_deg, (std::vector<double>{90}));
  EXPECT_EQ(spec.path_spread->configurations, 1);
  EXPECT_EQ(spec.path_spread->dem.at(0).name, "sweep-order");
  EXPECT_EQ(campaign_to_json(campaign_from_json(campaign_to_json(spec), "x")),
            campaign_to_json(spec));
  json bad = good;
  bad["path_spread"]["dem"][0]["name"] = "Sweep order";
  expect_input_error(bad, "path_spread.dem[0].name");
  bad = good;
  bad["path_spread"]["dem"].push_back(good["path_spread"]["dem"][0]);
  expect_input_error(bad, "path_spread.dem[1].name");  // repeats
  bad = good;
  bad["path_spread"]["dem"][0]["args"] = json::array();
  expect_input_error(bad, "path_spread.dem[0].args");
  bad = good;
  bad["path_spread"]["dem"][0]["colour"] = 1;
  expect_input_error(bad, "path_spread.dem[0].colour");
  bad = good;
  bad["path_spread"]["theta_deg"] = {45};
  expect_input_error(bad, "path_spread.theta_deg[0]");
  bad = good;
  bad["path_spread"]["configurations"] = 2;
  expect_input_error(bad, "path_spread.configurations");
  bad = good;
  bad.erase("fem_rigid");
  expect_input_error(bad, "path_spread.fem_rigid");
  bad = good;
  bad["path_spread"].erase("dem");
  bad["path_spread"].erase("fem_rigid");
  expect_input_error(bad, "path_spread");
  // Without path_spread the campaign and its record are as before the key existed.
  json none = good;
  none.erase("path_spread");
  EXPECT_FALSE(campaign_to_json(campaign_from_json(none, "x")).contains("path_spread"));
}

TEST(PathSpread, VariantJobsFollowTheirRunAndReplaceTheStepsOptions) {
  const CampaignSpec spec = campaign_from_json(with_rigid_and_spread(), "good.json");
  std::vector<std::string> labels;
  for (const Job& job : campaign_jobs(spec)) labels.push_back(job_label(job));
  EXPECT_EQ(labels, (std::vector<std::string>{
                        "eta_2/config_0/theta_0/dem", "eta_2/config_0/theta_0/fem",
                        "eta_2/config_0/theta_0/fem_rigid", "eta_2/config_0/theta_90/dem",
                        "eta_2/config_0/theta_90/fem", "eta_2/config_0/theta_90/fem_rigid",
                        "eta_2/config_0/theta_90/dem_path_sweep-order",
                        "eta_2/config_0/theta_90/fem_rigid_path_n-320"}));
  const std::vector<Job> jobs = campaign_jobs(spec);
  const Job& dem_variant = jobs[6];
  EXPECT_FALSE(dem_variant.primary);
  EXPECT_EQ(dem_variant.variant, "sweep-order");
  EXPECT_EQ(job_arguments(spec.dem, dem_variant),
            (std::vector<std::string>{"--sleep", "0.000000", "--strength-factor", "1.3"}));
  EXPECT_EQ(
      job_arguments(spec.fem, jobs[7]),
      (std::vector<std::string>{"--strength-factor", "1.05", "--sleep", "0", "--grains", "rigid"}));
  // An option with two values and a flag: every value of a replaced option goes with it.
  StepCommand step;
  step.args = {"--pair", "1", "2", "--flag", "--tolerance", "1e-5"};
  Job v;
  v.variant = "tight";
  v.variant_args = {"--pair", "3", "4"};
  EXPECT_EQ(job_arguments(step, v),
            (std::vector<std::string>{"--flag", "--tolerance", "1e-5", "--pair", "3", "4"}));
  EXPECT_EQ(job_arguments(step, Job{}), step.args);
}

// The DEM's variant carries 1.3 of its default strength at theta 90 (a spread of 0.3): the
// headline there is judged within 0.3 and passes with FEM/DEM = 1.2; at theta 0, without a
// measured spread, the campaign's 0.15 holds and it fails.
TEST_F(Campaign, PathSpreadWidensTheHeadlineToleranceWhereItExceedsIt) {
  const fs::path dir = fresh_dir("path_spread");
  json j = with_rigid_and_spread();
  j["commands"]["fem"]["args"] = {"--strength-factor", "1.2"};
  const fs::path file = write_campaign(dir / "in", j);
  const fs::path out = dir / "out";
  const auto o = run_cellbreak({"campaign", file.string(), "-o", out.string()}, dir / "log");
  EXPECT_EQ(o.exit_code, 1);
  const json s = json::parse(read_text(out / "report" / "summary.json"));
  ASSERT_EQ(s["path_spread"].size(), 2u);
  const json& dem = s["path_spread"][0];
  EXPECT_EQ(dem["method"], "dem");
  EXPECT_EQ(dem["theta_deg"], 90);
  EXPECT_NEAR(dem["spread"].get<double>(), 0.3, 1e-12);
  EXPECT_NEAR(dem["variants"][0]["ratio"]["mean"].get<double>(), 1.3, 1e-12);
  const json& fem = s["path_spread"][1];
  EXPECT_EQ(fem["method"], "fem");
  EXPECT_NEAR(fem["spread"].get<double>(), 0.0, 1e-12);
  const json& at0 = s["strength_ratio_limit"][0];
  const json& at90 = s["strength_ratio_limit"][1];
  EXPECT_EQ(at0["tolerance_basis"], "campaign");
  EXPECT_NEAR(at0["tolerance"].get<double>(), 0.15, 1e-12);
  EXPECT_EQ(at90["tolerance_basis"], "path spread");
  EXPECT_NEAR(at90["tolerance"].get<double>(), 0.3, 1e-12);
  // The ratios are of the default runs only: the variant enters no mean.
  EXPECT_NEAR(at90["judged"].get<double>(), 1.2, 1e-9);
  std::vector<bool> passed;
  for (const json& v : s["verdicts"]) {
    if (v["check"] == "FEM/DEM strength ratio, rigid grains (E/Cn = inf)")
      passed.push_back(v["passed"].get<bool>());
  }
  EXPECT_EQ(passed, (std::vector<bool>{false, true}));
  int variants = 0;
  for (const json& r : s["runs"]) variants += r.contains("variant") ? 1 : 0;
  EXPECT_EQ(variants, 2);
  const std::string html = read_text(out / "report" / "index.html");
  EXPECT_NE(html.find("id=\"path-spread\""), std::string::npos);
  EXPECT_NE(html.find("0.3 (path spread)"), std::string::npos);
}

}  // namespace
}  // namespace cellbreak::compare
