// The validation report of a campaign: DIR/report/index.html (self-contained: inline SVG
// figures from gnuplot, a CSV and the SVG beside each, crack-pattern thumbnails of DEM and
// FEM side by side per (eta, theta) at the failure state, links to every run's .pvd and
// to each sample's force curves of both methods (report/curves/), the paper's observations
// beside ours, the verdict table) and DIR/report/summary.json (summary_json.hpp). Returns
// the summary's verdict_passed (the headline and the run checks).
#pragma once

#include <filesystem>

#include "cellbreak/compare/campaign_summary.hpp"

namespace cellbreak::compare {

bool write_report(const CampaignSummary& summary, const std::filesystem::path& campaign_dir);

// Where write_report puts the per-sample force curves, relative to DIR/report.
inline constexpr const char* kForceCurveDir = "curves";

}  // namespace cellbreak::compare
