// The results of a finished campaign in a form small enough to keep in a repository
// (`cellbreak report DIR --results-page OUT`, e.g. docs/results/paper/): OUT/summary.json
// (the report's, each run's analysis and limit loads moved into OUT/runs.csv:
// run_table_csv.hpp), OUT/reproduction.md, OUT/campaign.json (the spec, to re-run it), every figure
// of the report as CSV and SVG, and OUT/index.html, which shows the headline, the verdicts, the
// E/Cn sweep, the reproduction table and the figures (as images beside it), and lists
// every run with the one `cellbreak campaign ... --job NAME` command that regenerates it.
// No per-run file (VTK, force curves, crack thumbnails): those stay in the campaign
// directory. A function of the summary and the campaign directory's files only.
#pragma once

#include <filesystem>
#include <string>

#include "cellbreak/compare/campaign_summary.hpp"

namespace cellbreak::compare {

// The command that runs job `label` of the campaign into directory `output`: `--preset
// NAME` when the spec is that preset, else the campaign.json kept beside the page.
std::string regenerate_command(const CampaignSpec& spec, const std::string& label,
                               const std::string& output);

// `version` ("cellbreak 0.1.0 (git ...)") heads the page and reproduction.md.
void write_results_page(const CampaignSummary& summary, const std::filesystem::path& campaign_dir,
                        const std::filesystem::path& out, const std::string& version);

}  // namespace cellbreak::compare
