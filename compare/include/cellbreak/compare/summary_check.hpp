// A check of a stored summary.json (a campaign's report/summary.json, e.g. the one
// committed under docs/results/): its format and version, its campaign spec (read as
// strictly as a campaign file), every (eta, theta) of that spec present in the DEM's
// curves (and the FEM's (eta, theta) in the FEM's), the counts matching the runs listed,
// the sections the report is made from, and no number that is not finite; for a results
// page's summary (`runs_table`), also its runs.csv beside it (run_table_csv.hpp). Returns the
// problems found, one line each; empty when the summary passes.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace cellbreak::compare {

std::vector<std::string> check_summary(const nlohmann::json& summary);
// The file read as JSON first (a syntax error or a number beyond the double range is the
// one problem reported).
std::vector<std::string> check_summary_file(const std::filesystem::path& path);

}  // namespace cellbreak::compare
