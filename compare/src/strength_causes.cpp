#include "cellbreak/compare/strength_causes.hpp"

#include <algorithm>
#include <cmath>

#include "cellbreak/compare/limit_referee.hpp"
#include "cellbreak/compare/weibull_fit.hpp"

namespace cellbreak::compare {

double correlation_squared(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = x.size();
  if (n < 3 || y.size() != n) return kMissing;
  double mx = 0.0, my = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    mx += x[i];
    my += y[i];
  }
  mx /= static_cast<double>(n);
  my /= static_cast<double>(n);
  double cxx = 0.0, cyy = 0.0, cxy = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    cxx += (x[i] - mx) * (x[i] - mx);
    cyy += (y[i] - my) * (y[i] - my);
    cxy += (x[i] - mx) * (y[i] - my);
  }
  if (!(cxx > 0.0) || !(cyy > 0.0)) return kMissing;
  return cxy * cxy / (cxx * cyy);
}

double weibull_modulus_or_missing(const std::vector<double>& strengths) {
  if (strengths.size() < 3) return kMissing;
  const auto [low, high] = std::minmax_element(strengths.begin(), strengths.end());
  // Equal to round-off (a strength that is a fixed multiple of its limit load): no scatter.
  if (!(*low > 0.0) || *high - *low <= 1e-12 * *high) return kMissing;
  const double m = weibull_least_squares(strengths).m;
  return std::isfinite(m) ? m : kMissing;
}

std::vector<StrengthCauses> strength_causes(const CampaignSpec& spec,
                                            const std::vector<LoadedRun>& runs) {
  std::vector<StrengthCauses> out;
  for (double eta : spec.eta) {
    for (const std::string& method : spec.methods) {
      std::vector<double> strength, first_loss, with_limit, limit, ratio;
      for (const LoadedRun& r : runs) {
        if (r.job.run.eta != eta || r.job.method != method || !refereed(r, spec)) continue;
        if (!r.analysis.has_strength()) continue;
        strength.push_back(r.analysis.sigma_c_over_cn);
        if (std::isfinite(r.first_loss_sigma_c_over_cn))
          first_loss.push_back(r.first_loss_sigma_c_over_cn);
        const double f_limit = r.limit.initial_sigma_yy_over_cn;
        if (!std::isfinite(f_limit) || !(f_limit > 0.0)) continue;
        with_limit.push_back(r.analysis.sigma_c_over_cn);
        limit.push_back(f_limit);
        ratio.push_back(r.analysis.sigma_yy_over_cn / f_limit);
      }
      if (strength.empty()) continue;
      StrengthCauses c;
      c.eta = eta;
      c.method = method;
      c.runs = static_cast<int>(strength.size());
      c.sigma_c_over_cn = stats_of(strength);
      c.first_loss_sigma_c_over_cn = stats_of(first_loss);
      c.runs_with_limit = static_cast<int>(with_limit.size());
      c.r_squared = correlation_squared(limit, with_limit);
      c.weibull_m = weibull_modulus_or_missing(with_limit);
      c.weibull_m_over_limit = weibull_modulus_or_missing(ratio);
      c.weibull_m_limit = weibull_modulus_or_missing(limit);
      c.weibull_m_first_loss = weibull_modulus_or_missing(first_loss);
      out.push_back(std::move(c));
    }
  }
  return out;
}

}  // namespace cellbreak::compare
