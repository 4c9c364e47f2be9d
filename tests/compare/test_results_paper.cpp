// The stored result of the paper campaign (docs/results/paper/, docs/reproduction.md) read
// back: its summary.json passes check_summary_file (format and version, the campaign spec,
// every (eta, theta) of the spec in the DEM's curves and the FEM's (eta, theta) in the FEM's,
// the counts matching the runs listed, no number that is not finite), and it is the paper
// preset's whole campaign, every job accounted for.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cellbreak/compare/campaign_file.hpp"
#include "cellbreak/compare/campaign_layout.hpp"
#include "cellbreak/compare/summary_check.hpp"

namespace cellbreak::compare {
namespace {

const std::string kSummary = std::string(CELLBREAK_SOURCE_DIR) + "/docs/results/paper/summary.json";

TEST(ResultsPaper, StoredSummaryPassesTheCheck) {
  EXPECT_EQ(check_summary_file(kSummary), std::vector<std::string>{});
}

// The stored page must stay small enough to keep in the repository (docs/compare.md,
// *Why runs.csv*).
TEST(ResultsPaper, StoredSummaryIsUnderTwoMebibytes) {
  EXPECT_LT(std::filesystem::file_size(kSummary), 2u * 1024u * 1024u);
}

TEST(ResultsPaper, StoredSummaryIsThePaperPresetsWholeCampaign) {
  std::ifstream in(kSummary);
  ASSERT_TRUE(in) << kSummary;
  const nlohmann::json s = nlohmann::json::parse(in);
  const CampaignSpec spec = campaign_from_json(s["campaign"], kSummary);
  EXPECT_EQ(campaign_to_json(spec), campaign_to_json(campaign_preset("paper")));
  const std::size_t jobs = campaign_jobs(spec).size();
  EXPECT_EQ(jobs, 717u);
  EXPECT_EQ(s["counts"]["jobs"].get<std::size_t>(), jobs);
  EXPECT_EQ(s["counts"]["ok"].get<int>() + s["counts"]["failed"].get<int>(),
            static_cast<int>(jobs));
  // Every DEM run finished and was analysed (the FEM's failures are listed in the table).
  int dem = 0;
  for (const auto& r : s["runs"]) {
    if (r["method"] != "dem") continue;
    ++dem;
    EXPECT_TRUE(r["ok"].get<bool>()) << r["job"];
  }
  EXPECT_EQ(dem, 570);
}

}  // namespace
}  // namespace cellbreak::compare
