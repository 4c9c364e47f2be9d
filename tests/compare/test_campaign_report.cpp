// `cellbreak report DIR` on a campaign of the fake solver (campaign_fixture.hpp): the report
// re-rendered from the directory alone is the one `campaign` wrote, byte for byte.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "campaign_fixture.hpp"
#include "cellbreak/compare/summary_check.hpp"

namespace cellbreak::compare {
namespace {

using namespace campaign_testing;
namespace fs = std::filesystem;
using nlohmann::json;

// Every file under dir, by its path relative to dir, with its bytes.
std::map<std::string, std::string> files_under(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file()) files[fs::relative(e.path(), dir).string()] = read_text(e.path());
  }
  return files;
}

// The FEM on a subset (eta 2 at theta 0 and 90; eta 1 DEM only), then `cellbreak report`:
// the report it renders from the directory alone is the one `campaign` wrote, byte for
// byte; a partly finished campaign is reported with its runs missing (exit 1); a bad
// directory is one line, exit 2. The summary passes check_summary_file; corrupted copies
// do not.
TEST_F(Campaign, ReportCommandReRendersTheCampaignsReportByteForByte) {
  const fs::path dir = fresh_dir("report");
  json j = tiny_campaign();
  j["fem_subset"] = {{"eta", {2}}, {"theta_deg", {0, 90}}};
  const fs::path file = write_campaign(dir / "in", j);
  const fs::path out = dir / "out";
  const auto campaign = run_cellbreak({"campaign", file.string(), "-o", out.string()}, dir / "log");
  ASSERT_EQ(campaign.exit_code, 0) << last_line_of(dir / "log" / "stderr.txt");
  const auto written = files_under(out / "report");
  ASSERT_TRUE(written.contains("index.html"));
  ASSERT_TRUE(written.contains("summary.json"));
  ASSERT_TRUE(written.contains("reproduction.md"));
  ASSERT_TRUE(written.contains("strength_vs_theta.svg"));
  fs::remove_all(out / "report");
  const auto report = run_cellbreak({"report", out.string()}, dir / "log_report");
  EXPECT_EQ(report.exit_code, 0) << last_line_of(dir / "log_report" / "stderr.txt");
  const auto rendered = files_under(out / "report");
  EXPECT_EQ(rendered.size(), written.size());
  for (const auto& [name, bytes] : written) {
    ASSERT_TRUE(rendered.contains(name)) << name << " not re-rendered";
    EXPECT_TRUE(rendered.at(name) == bytes) << name << " differs";
  }
  // 6 DEM + 2 FEM jobs: the FEM only where the subset says; the cross-method numbers too.
  const json s = json::parse(written.at("summary.json"));
  EXPECT_EQ(s["counts"]["jobs"], 8);
  EXPECT_EQ(s["strength_ratio"].size(), 2u);
  EXPECT_FALSE(s["per_eta"][0].contains("fem"));
  const std::string md = written.at("reproduction.md");
  EXPECT_NE(md.find("campaign tiny"), std::string::npos) << md;
  EXPECT_NE(md.find("8 jobs, 8 done, 0 failed, 0 missing"), std::string::npos) << md;
  EXPECT_NE(md.find("cellbreak "), std::string::npos) << md;
  EXPECT_NE(md.find("| theta_c (deg)"), std::string::npos) << md;

  // The stored summary passes the check; corrupted copies fail it, each naming the fault.
  const fs::path summary = out / "report" / "summary.json";
  EXPECT_EQ(check_summary_file(summary), std::vector<std::string>{});
  const auto problems_of = [&](const json& corrupted) {
    const fs::path copy = dir / "corrupted.json";
    std::ofstream(copy) << corrupted.dump();
    const auto p = check_summary_file(copy);
    return p.empty() ? std::string() : p.front();
  };
  json no_theta = s;
  no_theta["per_eta"][1]["dem"]["curve"].erase(1);
  EXPECT_NE(problems_of(no_theta).find("per_eta[1].dem.curve[1]: theta 45 missing"),
            std::string::npos);
  json no_eta = s;
  no_eta["per_eta"].erase(0);
  EXPECT_NE(problems_of(no_eta).find("per_eta"), std::string::npos);
  json format = s;
  format["format"] = "something-else";
  EXPECT_NE(problems_of(format).find("format"), std::string::npos);
  {
    std::string text = written.at("summary.json");
    const auto at = text.find("\"sigma_yy_over_cn\": {");
    ASSERT_NE(at, std::string::npos);
    const auto mean = text.find("\"mean\": ", at);
    text.replace(mean + 8, text.find(',', mean) - mean - 8, "1e999");
    const fs::path copy = dir / "overflow.json";
    std::ofstream(copy) << text;
    const auto p = check_summary_file(copy);
    ASSERT_EQ(p.size(), 1u);
    EXPECT_NE(p.front().find("1e999"), std::string::npos) << p.front();
  }

  // Partly finished: one job's record removed; the report says it is missing, exit 1.
  fs::remove(out / "eta_1/config_0/theta_45/dem" / kDoneMarker);
  const auto partial = run_cellbreak({"report", out.string()}, dir / "log_partial");
  EXPECT_EQ(partial.exit_code, 1);
  EXPECT_NE(
      read_text(out / "report" / "reproduction.md").find("8 jobs, 7 done, 0 failed, 1 missing"),
      std::string::npos);
  EXPECT_NE(read_text(dir / "log_partial" / "stdout.txt").find("1 missing"), std::string::npos);

  // Not a campaign directory: one line naming it, exit 2, nothing written.
  for (const fs::path& bad : {dir / "nonexistent", dir / "in"}) {
    const auto o = run_cellbreak({"report", bad.string()}, dir / "log_bad");
    EXPECT_EQ(o.exit_code, 2) << bad;
    const std::string err = read_text(dir / "log_bad" / "stderr.txt");
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
    EXPECT_NE(err.find("CAMPAIGN_DIR: " + bad.string()), std::string::npos) << err;
    EXPECT_FALSE(fs::exists(bad / "report"));
  }
}

}  // namespace
}  // namespace cellbreak::compare
