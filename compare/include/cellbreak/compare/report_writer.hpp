// The validation report of a campaign: DIR/report/index.html (self-contained: inline SVG
// figures from gnuplot, a CSV and the SVG beside each, crack-pattern thumbnails of DEM and
// FEM side by side per (eta, theta), links to every run's .pvd, the paper's observations
// beside ours, the verdict table) and DIR/report/summary.json (every number of the
// report, deterministic). Returns the summary's all_passed.
#pragma once

#include <filesystem>

#include <nlohmann/json.hpp>

#include "cellbreak/compare/campaign_file.hpp"

namespace cellbreak::compare {

bool write_report(const CampaignSpec& spec, const nlohmann::json& summary,
                  const std::filesystem::path& campaign_dir);

// The figure ids write_report produces for a campaign (for tests and the HTML's index).
std::vector<std::string> report_figure_names(const CampaignSpec& spec);

}  // namespace cellbreak::compare
