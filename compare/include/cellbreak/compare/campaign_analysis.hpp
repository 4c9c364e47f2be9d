// Campaign analysis (docs/compare.md, "Campaign analysis"): reads every
// finished job's result.json, analyses each run (run_analysis.hpp) and aggregates: per
// eta and method the mean and spread of sigma_yy/Cn against theta, theta_c with its
// bootstrap interval, Weibull fits (least squares and MLE) per eta and pooled, Hiramatsu
// sigma_c/Cn; per (eta, theta) the FEM/DEM strength ratio; per eta the theta_c
// difference; the FEM E/Cn sweep; the paper's observations beside ours; and the verdict
// table against the campaign's tolerances. The result is one JSON document (summary.json)
// built from the files alone: no paths outside the campaign, no timings, so a resumed or
// differently parallelised campaign gives the same bytes.
#pragma once

#include <filesystem>

#include <nlohmann/json.hpp>

#include "cellbreak/compare/campaign_file.hpp"

namespace cellbreak::compare {

nlohmann::json analyse_campaign(const CampaignSpec& spec, const std::filesystem::path& root);

// Verdicts of one directory pair (`cellbreak compare DEMDIR FEMDIR`): the per-run
// analysis of both, the strength ratio and both Hiramatsu estimates.
nlohmann::json compare_pair(const std::filesystem::path& dem_dir,
                            const std::filesystem::path& fem_dir, const Tolerances& tolerances,
                            double bin_width_deg = 5.0);

inline constexpr const char* kSummaryFormat = "cellbreak-campaign-summary";

}  // namespace cellbreak::compare
