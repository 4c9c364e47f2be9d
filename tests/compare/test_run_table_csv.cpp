// The results page's run table (run_table_csv.hpp) on hand-made summaries: nested fields
// become dotted columns in first-appearance order, a missing field is an empty cell, a
// string that needs it is quoted and reads back the same, and the check finds a short
// table, a run out of order, a ragged row and a non-finite number, each named.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cellbreak/compare/run_table_csv.hpp"
#include "cellbreak/meshes/error.hpp"

namespace cellbreak::compare {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json two_runs() {
  json s;
  s["runs"] = json::array();
  s["runs"].push_back(
      {{"job", "eta_1/config_0/theta_0/dem"},
       {"ok", true},
       {"analysis", {{"sigma_c_over_cn", 1.1769370963917773}, {"model", {{"a_c", 0.25}}}}},
       {"limit", {{"status", "optimal"}, {"fc_over_limit", nullptr}}}});
  s["runs"].push_back({{"job", "eta_1/config_0/theta_0/fem"}, {"ok", false}, {"pvd", "a,\"b\""}});
  return s;
}

fs::path write(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / ("cellbreak_run_table_" + name + ".csv");
  std::ofstream(p) << text;
  return p;
}

TEST(RunTableCsv, NestedFieldsAreDottedColumnsAndMissingOnesEmpty) {
  EXPECT_EQ(
      runs_csv(two_runs()),
      "analysis.model.a_c,analysis.sigma_c_over_cn,job,limit.fc_over_limit,limit.status,ok,pvd\n"
      "0.25,1.1769370963917773,eta_1/config_0/theta_0/dem,,optimal,true,\n"
      ",,eta_1/config_0/theta_0/fem,,,false,\"a,\"\"b\"\"\"\n");
}

TEST(RunTableCsv, AQuotedFieldReadsBackAndAMalformedLineIsNamed) {
  EXPECT_EQ(parse_csv_line(",,x,\"a,\"\"b\"\"\",", "t"),
            (std::vector<std::string>{"", "", "x", "a,\"b\"", ""}));
  EXPECT_THROW(parse_csv_line("a,\"b", "runs.csv:3"), InputError);
  try {
    parse_csv_line("\"b\"c", "runs.csv:3");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "runs.csv:3: text after a closing quote");
  }
}

TEST(RunTableCsv, ThePageSummaryKeepsIdentificationAndNamesTheTable) {
  const json page = page_summary(two_runs());
  EXPECT_EQ(page["runs_table"], "runs.csv");
  EXPECT_FALSE(page["runs"][0].contains("analysis"));
  EXPECT_FALSE(page["runs"][0].contains("limit"));
  EXPECT_EQ(page["runs"][0]["job"], "eta_1/config_0/theta_0/dem");
  EXPECT_EQ(page["runs"][1]["pvd"], "a,\"b\"");
}

TEST(RunTableCsv, TheCheckFindsEachKindOfDamage) {
  const json s = two_runs();
  EXPECT_EQ(check_runs_table(s, write("sound", runs_csv(s))), std::vector<std::string>{});
  const std::string header = "job,x\n";
  const fs::path shorter = write("short", header + "eta_1/config_0/theta_0/dem,1\n");
  EXPECT_EQ(check_runs_table(s, shorter),
            std::vector<std::string>{shorter.string() + ": 1 rows, the summary lists 2 runs"});
  const fs::path swapped =
      write("swapped", header + "eta_1/config_0/theta_0/fem,1\neta_1/config_0/theta_0/dem,1\n");
  EXPECT_EQ(check_runs_table(s, swapped).size(), 2u);
  EXPECT_NE(check_runs_table(s, swapped)[0].find("is not runs[0]"), std::string::npos);
  const fs::path ragged =
      write("ragged", header + "eta_1/config_0/theta_0/dem\neta_1/config_0/theta_0/fem,1\n");
  EXPECT_EQ(check_runs_table(s, ragged),
            std::vector<std::string>{ragged.string() + ":2: 1 fields, the header has 2"});
  const fs::path nan =
      write("nan", header + "eta_1/config_0/theta_0/dem,nan\neta_1/config_0/theta_0/fem,1\n");
  EXPECT_EQ(check_runs_table(s, nan),
            std::vector<std::string>{nan.string() + ":2: x is not finite"});
  EXPECT_EQ(check_runs_table(s, write("nojob", "x\n1\n2\n")).size(), 1u);
  EXPECT_EQ(check_runs_table(s, fs::temp_directory_path() / "cellbreak_no_such_table.csv").size(),
            1u);
}

}  // namespace
}  // namespace cellbreak::compare
