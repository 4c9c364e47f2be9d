// `cellbreak report DIR --results-page OUT` and `cellbreak campaign ... --job NAME` on a
// campaign of the fake solver (campaign_fixture.hpp): the page holds the report's
// summary.json with each run's detail moved, value for value, into runs.csv, reproduction.md,
// campaign.json and every figure, no per-run file, and for every job the one command that
// regenerates it; that command, run in a fresh directory from the page's campaign.json, runs that
// job alone and gives the same strength. A name that is not a job is one line, exit 2, nothing
// written.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "campaign_fixture.hpp"
#include "cellbreak/compare/campaign_analysis.hpp"
#include "cellbreak/compare/campaign_file.hpp"
#include "cellbreak/compare/report_figures.hpp"
#include "cellbreak/compare/results_page.hpp"
#include "cellbreak/compare/run_table_csv.hpp"
#include "cellbreak/compare/summary_check.hpp"

namespace cellbreak::compare {
namespace {

using namespace campaign_testing;
namespace fs = std::filesystem;
using nlohmann::json;

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

double sigma_c_of(const fs::path& job_dir) {
  return json::parse(read_text(job_dir / "result.json"))["peak"]["sigma_c_over_cn"].get<double>();
}

TEST_F(Campaign, ResultsPageListsEveryRunWithTheCommandThatRegeneratesIt) {
  const fs::path dir = fresh_dir("results_page");
  const fs::path file = write_campaign(dir / "in", tiny_campaign());
  const fs::path out = dir / "out";
  ASSERT_EQ(run_cellbreak({"campaign", file.string(), "-o", out.string()}, dir / "log").exit_code,
            0)
      << last_line_of(dir / "log" / "stderr.txt");
  const fs::path page = dir / "page";
  const auto report =
      run_cellbreak({"report", out.string(), "--results-page", page.string()}, dir / "log_report");
  ASSERT_EQ(report.exit_code, 0) << last_line_of(dir / "log_report" / "stderr.txt");

  // The report's summary, each run's detail moved into runs.csv: no value lost or changed.
  const json full = json::parse(read_text(out / "report" / "summary.json"));
  EXPECT_EQ(read_text(page / "summary.json"), page_summary(full).dump(1) + "\n");
  EXPECT_EQ(check_summary_file(page / "summary.json"), std::vector<std::string>{});
  const std::vector<std::string> table = lines_of(read_text(page / kRunsTableFile));
  ASSERT_EQ(table.size(), full["runs"].size() + 1);
  const std::vector<std::string> header = parse_csv_line(table[0], "runs.csv");
  int compared = 0;
  for (std::size_t row = 0; row < full["runs"].size(); ++row) {
    const std::vector<std::string> cells = parse_csv_line(table[row + 1], "runs.csv");
    ASSERT_EQ(cells.size(), header.size());
    for (std::size_t c = 0; c < header.size(); ++c) {
      std::string pointer = "/" + header[c];
      std::replace(pointer.begin(), pointer.end(), '.', '/');
      const json& run = full["runs"][row];
      const json::json_pointer at(pointer);
      if (!run.contains(at) || run[at].is_null()) {
        EXPECT_EQ(cells[c], "") << row << " " << header[c];
      } else if (run[at].is_number()) {
        EXPECT_EQ(json::parse(cells[c]), run[at]) << row << " " << header[c];  // exact
        ++compared;
      } else {
        EXPECT_EQ(cells[c], run[at].is_string() ? run[at].get<std::string>() : run[at].dump())
            << row << " " << header[c];
      }
    }
  }
  EXPECT_GT(compared, 12 * 20);  // the analyses' numbers are there, not only the labels
  EXPECT_EQ(read_text(page / "reproduction.md"), read_text(out / "report" / "reproduction.md"));
  const json summary = json::parse(read_text(page / "summary.json"));
  EXPECT_EQ(campaign_to_json(read_campaign_file(page / "campaign.json")),
            campaign_to_json(campaign_from_json(summary["campaign"], "summary")));
  const std::vector<std::string> figures =
      report_figure_names(analyse_campaign(read_campaign_file(page / "campaign.json"), out));
  ASSERT_FALSE(figures.empty());
  for (const std::string& name : figures) {
    EXPECT_TRUE(fs::is_regular_file(page / (name + ".svg"))) << name;
    EXPECT_TRUE(fs::is_regular_file(page / (name + ".csv"))) << name;
  }
  // Nothing per run: no directories, no VTK, no links into the campaign directory.
  for (const auto& e : fs::directory_iterator(page)) EXPECT_FALSE(e.is_directory()) << e.path();
  const std::string index = read_text(page / "index.html");
  EXPECT_EQ(index.find(".pvd"), std::string::npos);
  EXPECT_EQ(index.find("../"), std::string::npos);
  EXPECT_LT(index.size(), 200000u);
  ASSERT_EQ(summary["runs"].size(), 12u);
  for (const json& r : summary["runs"]) {
    const std::string label = r["run"].get<std::string>() + "/" + r["method"].get<std::string>();
    EXPECT_NE(
        index.find("<code>cellbreak campaign campaign.json -o tiny --job " + label + "</code>"),
        std::string::npos)
        << label;
  }

  // The page's command for one job, from the page's directory: that job alone, no report.
  const fs::path again = dir / "again";
  const std::string job = "eta_2/config_0/theta_45/dem";
  const auto one = run_cellbreak(
      {"campaign", (page / "campaign.json").string(), "-o", again.string(), "--job", job},
      dir / "log_one");
  ASSERT_EQ(one.exit_code, 0) << last_line_of(dir / "log_one" / "stderr.txt");
  EXPECT_EQ(count_done(again), 1);
  EXPECT_FALSE(fs::exists(again / "report"));
  EXPECT_EQ(sigma_c_of(again / job), sigma_c_of(out / job));
  EXPECT_NE(read_text(dir / "log_one" / "stdout.txt").find(job + ": ok"), std::string::npos);

  // Not a job of the campaign: one line naming it, exit 2, nothing written.
  const fs::path none = dir / "none";
  const auto bad = run_cellbreak(
      {"campaign", file.string(), "-o", none.string(), "--job", "eta_7/config_0/theta_0/dem"},
      dir / "log_bad");
  EXPECT_EQ(bad.exit_code, 2);
  const std::string err = read_text(dir / "log_bad" / "stderr.txt");
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_NE(err.find("--job eta_7/config_0/theta_0/dem"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(none));
}

TEST(ResultsPage, APresetIsRegeneratedFromItsName) {
  EXPECT_EQ(regenerate_command(campaign_preset("paper"), "eta_1/config_0/theta_0/dem", "paper"),
            "cellbreak campaign --preset paper -o paper --job eta_1/config_0/theta_0/dem");
  CampaignSpec changed = campaign_preset("paper");
  changed.configurations = 2;  // no longer the preset: its own file
  EXPECT_EQ(regenerate_command(changed, "eta_1/config_0/theta_0/dem", "paper"),
            "cellbreak campaign campaign.json -o paper --job eta_1/config_0/theta_0/dem");
}

}  // namespace
}  // namespace cellbreak::compare
