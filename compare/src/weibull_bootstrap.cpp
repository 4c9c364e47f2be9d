#include "cellbreak/compare/weibull_bootstrap.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "cellbreak/compare/weibull_fit.hpp"

namespace cellbreak::compare {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The 2.5 % and 97.5 % quantiles (nearest rank); NaN when fewer than half are finite.
Interval quantiles(std::vector<double> estimates, int resamples) {
  if (2 * static_cast<int>(estimates.size()) < resamples || estimates.empty()) return {kNaN, kNaN};
  std::sort(estimates.begin(), estimates.end());
  const auto at = [&](double q) {
    const auto i = static_cast<std::size_t>(std::floor(q * (estimates.size() - 1) + 0.5));
    return estimates[i];
  };
  return {at(0.025), at(0.975)};
}

}  // namespace

WeibullModulusIntervals weibull_modulus_bootstrap(
    const std::vector<std::vector<double>>& by_configuration, int resamples, std::uint64_t seed) {
  std::vector<std::vector<double>> groups;
  for (const auto& g : by_configuration) {
    std::vector<double> kept;
    for (double v : g) {
      if (std::isfinite(v) && v > 0) kept.push_back(v);
    }
    if (!kept.empty()) groups.push_back(std::move(kept));
  }
  WeibullModulusIntervals out{{kNaN, kNaN}, {kNaN, kNaN}, static_cast<int>(groups.size())};
  if (groups.size() < 2) return out;
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<std::size_t> pick(0, groups.size() - 1);
  std::vector<double> ls, ml, sample;
  for (int r = 0; r < resamples; ++r) {
    sample.clear();
    for (std::size_t k = 0; k < groups.size(); ++k) {
      const auto& g = groups[pick(rng)];
      sample.insert(sample.end(), g.begin(), g.end());
    }
    // A resample of identical strengths has no spread to fit.
    const auto [lo, hi] = std::minmax_element(sample.begin(), sample.end());
    if (sample.size() < 2 || *lo == *hi) continue;
    const double m_ls = weibull_least_squares(sample).m;
    const double m_ml = weibull_maximum_likelihood(sample).m_unbiased;
    if (std::isfinite(m_ls)) ls.push_back(m_ls);
    if (std::isfinite(m_ml)) ml.push_back(m_ml);
  }
  out.least_squares = quantiles(std::move(ls), resamples);
  out.maximum_likelihood = quantiles(std::move(ml), resamples);
  return out;
}

}  // namespace cellbreak::compare
