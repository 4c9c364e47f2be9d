// Campaign analysis: from the campaign directory to the typed CampaignSummary
// (campaign_summary.hpp), stage by stage: load every job's result.json and analyse the
// run (run_analysis.hpp); per eta and method the mean and spread of every per-run
// quantity against theta, theta_c with its bootstrap interval, Weibull fits (least squares
// and MLE, with bootstrap intervals) per eta and pooled, Hiramatsu sigma_c/Cn; the FEM
// E/Cn sweep; per (eta, theta) the FEM/DEM strength ratio and per eta the theta_c
// difference (where both methods ran); the verdicts against the campaign's tolerances;
// the paper's observations beside ours and the reproduction table. Built from the files
// alone (no paths outside the campaign, no timings), so a resumed or differently
// parallelised campaign gives the same summary.
#pragma once

#include <filesystem>
#include <vector>

#include "cellbreak/compare/campaign_summary.hpp"

namespace cellbreak::compare {

// Every stage in order.
CampaignSummary analyse_campaign(const CampaignSpec& spec, const std::filesystem::path& root);
// Every stage after loading: curves, Weibull, sweep, cross-method metrics, verdicts,
// observations, the reproduction table (analyse_campaign is load_runs then this).
CampaignSummary summarise_runs(const CampaignSpec& spec, std::vector<LoadedRun> runs);

// The stages, each reading only what the previous ones produced.
std::vector<LoadedRun> load_runs(const CampaignSpec& spec, const std::filesystem::path& root);
std::vector<EtaCurves> eta_curves(const CampaignSpec& spec, const std::vector<LoadedRun>& runs);
// by_configuration[c]: the strengths of configuration c (the fits use them all, the
// intervals resample the configurations).
WeibullSummary weibull_summary(const std::vector<std::vector<double>>& by_configuration);
// Per method, every eta together (configuration c of each eta in group c).
std::map<std::string, WeibullSummary> pooled_weibull(const CampaignSpec& spec,
                                                     const std::vector<EtaCurves>& per_eta);
std::vector<SweepPoint> fem_sweep(const CampaignSpec& spec, const std::vector<LoadedRun>& runs);
// With fem_rigid: one point per (eta, theta) of the rigid-grain FEM (young_over_cn 0).
std::vector<SweepPoint> fem_rigid_points(const CampaignSpec& spec,
                                         const std::vector<LoadedRun>& runs);
// Fills strength_ratio and theta_c_difference (both methods only).
void add_cross_method_metrics(CampaignSummary& summary);
// Fills verdicts and all_passed from the curves, the cross-method metrics and the runs.
void add_verdicts(CampaignSummary& summary);
std::vector<Observation> paper_observations(const CampaignSummary& summary);
// Mean axial distance (deg) of a per-theta direction (e.g. the contact anisotropy's) from the
// cells' long axis, which the sample rotation puts at 90 - theta; over eta > 1.
double distance_from_cell_axis(const CampaignSummary& summary, const std::string& method,
                               double ThetaPoint::*direction);

inline constexpr const char* kSummaryFormat = "cellbreak-campaign-summary";

}  // namespace cellbreak::compare
