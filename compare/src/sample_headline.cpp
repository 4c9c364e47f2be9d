#include "cellbreak/compare/sample_headline.hpp"

#include <cmath>
#include <map>
#include <tuple>

#include "cellbreak/compare/path_spread.hpp"

namespace cellbreak::compare {

namespace {

using Key = std::tuple<double, int, double>;  // eta, configuration, theta

Key key_of(const RunKey& r) {
  return {r.eta, r.configuration, r.theta_deg};
}

}  // namespace

SampleHeadline sample_headline(const CampaignSummary& s) {
  SampleHeadline h;
  if (!s.spec.fem_rigid) return h;
  std::map<Key, const LoadedRun*> rigid;
  for (const LoadedRun& r : s.runs) {
    if (rigid_primary(r.job)) rigid[key_of(r.job.run)] = &r;
  }
  for (const LoadedRun& dem : s.runs) {
    if (dem.job.method != "dem" || !dem.job.primary) continue;
    const auto found = rigid.find(key_of(dem.job.run));
    if (found == rigid.end()) continue;
    const LoadedRun& fem = *found->second;
    ++h.samples;
    SampleRatio p;
    p.run = dem.job.run;
    p.tolerance = headline_tolerance(s, p.run.eta, p.run.theta_deg).tolerance;
    if (dem.ok) p.dem_over_limit = dem.limit.fc_over_limit;
    if (fem.ok) p.fem_over_limit = fem.limit.fc_over_limit;
    if (fem.ok && !fem.analysis.peak_found) {
      p.fem_lower_bound = true;
      p.fem_lower_bound_over_initial_limit = fem.limit.lower_bound_over_initial_limit;
    }
    const bool fem_load = fem.ok && (fem.analysis.has_strength() || p.fem_lower_bound);
    if (dem.ok && fem_load && dem.first_loss_sigma_c_over_cn > 0.0)
      p.first_loss_ratio = fem.analysis.sigma_c_over_cn / dem.first_loss_sigma_c_over_cn;
    p.judged = dem.ok && fem.ok && dem.analysis.has_strength() && fem.analysis.has_strength();
    if (p.judged) {
      ++h.judged;
      p.ratio = fem.analysis.sigma_yy_over_cn / dem.analysis.sigma_yy_over_cn;
      p.passed = std::abs(p.ratio - 1.0) <= p.tolerance;
      h.passed += p.passed ? 1 : 0;
      if (std::isfinite(p.dem_over_limit) && std::isfinite(p.fem_over_limit))
        p.farther =
            std::abs(p.fem_over_limit - 1.0) > std::abs(p.dem_over_limit - 1.0) ? "fem" : "dem";
    }
    h.points.push_back(p);
  }
  return h;
}

}  // namespace cellbreak::compare
