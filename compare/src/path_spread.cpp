#include "cellbreak/compare/path_spread.hpp"

#include <algorithm>
#include <cmath>

namespace cellbreak::compare {

namespace {

// The run a variant is measured against: the DEM's primary one, the rigid-grain FEM's.
bool is_default_of(const Job& job, const std::string& method) {
  if (!job.variant.empty() || job.method != method) return false;
  return method == "dem" ? job.primary : job.rigid_grains;
}

PathVariantSpread variant_spread(const std::vector<LoadedRun>& runs, const std::string& method,
                                 const std::string& name, double eta, double theta) {
  PathVariantSpread v;
  v.name = name;
  std::vector<double> ratios;
  for (const LoadedRun& r : runs) {
    if (r.job.method != method || r.job.variant != name || r.job.run.eta != eta ||
        r.job.run.theta_deg != theta) {
      continue;
    }
    const auto base = std::find_if(runs.begin(), runs.end(), [&](const LoadedRun& b) {
      return is_default_of(b.job, method) && same_sample(b.job.run, r.job.run);
    });
    if (!r.ok || base == runs.end() || !base->ok) {
      ++v.missing;
    } else if (!r.analysis.has_strength() || !base->analysis.has_strength()) {
      ++v.without_strength;
    } else {
      ratios.push_back(r.analysis.sigma_yy_over_cn / base->analysis.sigma_yy_over_cn);
    }
  }
  v.ratio = stats_of(ratios);
  for (double q : ratios) {
    if (!std::isfinite(q)) continue;
    const double d = std::abs(q - 1.0);
    v.max_deviation = std::isfinite(v.max_deviation) ? std::max(v.max_deviation, d) : d;
  }
  return v;
}

}  // namespace

std::vector<PathSpreadPoint> path_spread_points(const CampaignSpec& spec,
                                                const std::vector<LoadedRun>& runs) {
  std::vector<PathSpreadPoint> out;
  if (!spec.path_spread) return out;
  const PathSpreadSpec& p = *spec.path_spread;
  for (double eta : p.eta) {
    for (double theta : p.theta_deg) {
      for (const auto& [method, variants] :
           {std::pair{std::string("dem"), &p.dem}, std::pair{std::string("fem"), &p.fem_rigid}}) {
        const std::vector<double> re = fem_rigid_eta(spec), rt = fem_rigid_theta_deg(spec);
        const bool rigid_here = std::find(re.begin(), re.end(), eta) != re.end() &&
                                std::find(rt.begin(), rt.end(), theta) != rt.end();
        if (variants->empty() || (method == "fem" && !rigid_here)) continue;
        PathSpreadPoint point{eta, theta, method, {}, kMissing};
        for (const PathVariant& v : *variants) {
          point.variants.push_back(variant_spread(runs, method, v.name, eta, theta));
          const double d = point.variants.back().max_deviation;
          if (std::isfinite(d))
            point.spread = std::isfinite(point.spread) ? std::max(point.spread, d) : d;
        }
        out.push_back(std::move(point));
      }
    }
  }
  return out;
}

HeadlineTolerance headline_tolerance(const CampaignSummary& s, double eta, double theta_deg) {
  const double campaign = s.spec.tolerances.strength_ratio;
  double measured = 0.0;
  bool any = false;
  for (const PathSpreadPoint& p : s.path_spread) {
    if (p.eta == eta && p.theta_deg == theta_deg && std::isfinite(p.spread)) {
      measured += p.spread;
      any = true;
    }
  }
  if (any && measured > campaign) return {measured, "path spread"};
  return {campaign, "campaign"};
}

}  // namespace cellbreak::compare
