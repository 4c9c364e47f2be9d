// The solver-path spread of each method (the campaign file's `path_spread`): every variant
// run's strength over its default run's on the same sample, gathered per (eta, theta) and
// method, and the headline tolerance it gives. A strength that moves by s when only the
// method's numerical path changes cannot be judged against the other method to better
// than s, so where the two methods' spreads add up to more than the campaign's tolerance the
// headline at that (eta, theta) is judged within their sum (docs/compare.md, "The
// solver-path spread").
#pragma once

#include <string>
#include <vector>

#include "cellbreak/compare/campaign_summary.hpp"

namespace cellbreak::compare {

// Per (eta, theta) of the path_spread's subset and method with variants: empty without
// path_spread. The default run is the DEM's primary run, the FEM's rigid-grain run.
std::vector<PathSpreadPoint> path_spread_points(const CampaignSpec& spec,
                                                const std::vector<LoadedRun>& runs);

struct HeadlineTolerance {
  double tolerance = 0;
  std::string basis;  // "campaign" or "path spread"
};

// The campaign's strength_ratio tolerance, or the sum of the DEM's and the FEM's spreads at
// (eta, theta) when it is larger (a method without a measured spread adds 0).
HeadlineTolerance headline_tolerance(const CampaignSummary& s, double eta, double theta_deg);

}  // namespace cellbreak::compare
