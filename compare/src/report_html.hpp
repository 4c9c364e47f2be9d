// The HTML pieces of the report (private to compare/): escaping, number formatting and
// the tables, each built from the typed CampaignSummary.
#pragma once

#include <filesystem>
#include <string>

#include "cellbreak/compare/campaign_summary.hpp"

namespace cellbreak::compare::report_html {

// The pages' style sheet (the report and the results page).
inline constexpr const char* kStyle = R"(<style>
body { font-family: sans-serif; margin: 2em; color: #222; }
table { border-collapse: collapse; margin: 1em 0; font-size: 90%; }
td, th { border: 1px solid #bbb; padding: 3px 6px; text-align: left; }
tr.pass td:last-child { background: #d5f5d5; } tr.fail td { background: #f9d6d5; }
figure { display: inline-block; margin: 1em; vertical-align: top; }
figcaption { font-size: 85%; max-width: 600px; }
.banner { font-size: 130%; padding: 0.5em; }
.banner.pass { background: #d5f5d5; } .banner.fail { background: #f9d6d5; }
table.ratio td.in { background: #d5f5d5; } table.ratio td.out { background: #f9d6d5; }
</style>)";

std::string escape(const std::string& text);
// "&ndash;" when not finite; integers without a decimal point.
std::string number(double value, int digits = 3);
std::string link(const std::string& href, const std::string& text);
// "eta_2/config_0/theta_30/dem" -> "eta_2_config_0_theta_30_dem"
std::string flat_name(const std::string& label);

// The headline (the FEM/DEM ratio as E/Cn -> inf) and the verdict with the job counts.
std::string banner(const CampaignSummary& summary);
// The report's first screen in three sentences: the checks that passed, those that did not,
// and why (each failed check's value against its target and tolerance, with the figure that
// shows it, and how the first sample's runs failed, linked to its force curves and cracks).
std::string first_screen(const CampaignSummary& summary);
std::string verdict_table(const CampaignSummary& summary);
std::string observations_table(const CampaignSummary& summary);
// The reproduction rows (reproduction_table.hpp): ours per method with its uncertainty and
// the verdict by the row's rule.
std::string reproduction_table(const CampaignSummary& summary);
std::string ratio_map(const CampaignSummary& summary);
// The FEM strength at each E/Cn per (eta, theta), with the runs left out of each mean.
std::string sweep_table(const CampaignSummary& summary);
// The headline: per (eta, theta) the FEM/DEM ratio at each E/Cn, its E/Cn -> inf limit,
// the fit's slope, the next pair's limit, the uncertainty, the observed order, the value
// judged and the verdict.
std::string ratio_limit_table(const CampaignSummary& summary);
// The solver-path spread (path_spread) per (eta, theta) and method: each variant's strength
// over the default run's and the spread; "" without path_spread.
std::string path_spread_table(const CampaignSummary& summary);
// With rigid grains: how many samples pass the headline's tolerance, and every sample that does
// not (its ratio, both methods' Fc / F_limit, the method farther from its limit load).
std::string sample_headline_table(const CampaignSummary& summary);
// Per eta and method: what the initial platen contacts explain of the strength's scatter, and
// the DEM's first loss of equilibrium beside its held strength (strength_causes.hpp).
std::string strength_causes_table(const CampaignSummary& summary);
// The limit-load referee per (eta, theta): each method's Fc / F_limit with its own platen
// contacts and with the initial ones, the runs above their limit, the method farther from it.
std::string limit_referee_table(const CampaignSummary& summary);
// The referee's word on one (eta, theta): the method farther from its limit load, or "".
const LimitRefereePoint* find_limit_referee(const CampaignSummary& summary, double eta,
                                            double theta_deg);
// Thumbnails of configuration 0 at the failure state, DEM and FEM side by side.
std::string crack_patterns(const CampaignSummary& summary, const std::filesystem::path& root);
// Every run with its failure criterion, stop reason, numbers and links; a sample's force
// curves are linked when force_curve_dir/<sample>.svg exists (relative to the report).
std::string runs_table(const CampaignSummary& summary, const std::string& force_curve_dir,
                       const std::filesystem::path& report_dir);

}  // namespace cellbreak::compare::report_html
