// The limit-load referee of a campaign (docs/limit.md, docs/compare.md "Limit loads"): each run's
// Fc against the rigid-plastic limit load of the platen contacts it recorded at Fc (the job's
// limit/ directory) and of its sample's initial contacts (limit_initial/ beside the sample), the
// per-(eta, theta) summary, and the checks: no method may carry more than its limit load beyond
// its measured tolerance. The limit files are read as written by `cellbreak limit`
// (meshes/limit_result.hpp); compare/ never solves an LP itself.
#pragma once

#include <filesystem>
#include <string>

#include "cellbreak/compare/campaign_summary.hpp"

namespace cellbreak::compare {

// How far above its own limit load a method's Fc may be before it is a defect, as a fraction:
// the DEM's Fc is the force carried by a step within its 2 % equilibrium window, where a flowing
// mechanism's inertia adds to the reaction: measured 0.5-2.65 % on the eta = 1, N0 = 100 test
// sample over seven solver paths (0.04 % with a 0.2 % window), so 3 %. The FEM has no window; its
// excess is the IMPL-EX overshoot of the plateau at the first full yield (the ladder's chord:
// 0.4-1.2 % at 320-640 steps to the peak, docs/verification-ladder.md), so 2 %.
double limit_excess_tolerance(const std::string& method);

// The runs the referee judges: the DEM's, and the FEM's closest to the LP's model, the
// rigid-grain runs when the campaign has them (the LP's cells are rigid), else the primary ones.
bool refereed(const LoadedRun& run, const CampaignSpec& spec);

// The run's limit loads from `job_dir`/limit/ and `run_dir`/limit_initial/, and Fc over them
// (`sigma_yy_over_cn` the run's, `has_failure` its peak.found).
RunLimit load_run_limit(const std::filesystem::path& job_dir, const std::filesystem::path& run_dir,
                        double sigma_yy_over_cn, bool has_failure);

// The referee's points (the DEM's runs; the FEM's rigid-grain runs when the campaign has them,
// else its primary ones) and its check per method, beside the verdict: "runs above
// their own limit load". A run without a limit load is counted (summary.json), not a failed
// check: the referee is missing, not the run wrong.
void add_limit_referee(CampaignSummary& summary);

}  // namespace cellbreak::compare
