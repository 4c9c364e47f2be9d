// The validation report of a campaign: DIR/report/index.html (self-contained: inline SVG
// figures from gnuplot, a CSV and the SVG beside each, crack-pattern thumbnails of DEM and
// FEM side by side per (eta, theta) at the failure state, links to every run's .pvd and
// to each sample's force curves of both methods (report/curves/), the paper's observations
// beside ours, the verdict table), DIR/report/summary.json (summary_json.hpp) and
// DIR/report/reproduction.md (reproduction_table.hpp). A function of the summary and the
// campaign directory's files only, so `cellbreak report DIR` re-renders the same bytes.
// Returns the summary's verdict_passed (the headline and the run checks).
#pragma once

#include <filesystem>
#include <string>

#include "cellbreak/compare/campaign_summary.hpp"

namespace cellbreak::compare {

// `version` ("cellbreak 0.1.0 (git ...)") heads reproduction.md; empty: left out.
bool write_report(const CampaignSummary& summary, const std::filesystem::path& campaign_dir,
                  const std::string& version = "");

// Where write_report puts the per-sample force curves, relative to DIR/report.
inline constexpr const char* kForceCurveDir = "curves";

}  // namespace cellbreak::compare
