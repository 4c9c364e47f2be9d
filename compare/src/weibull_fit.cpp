#include "cellbreak/compare/weibull_fit.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

#include <fmt/format.h>

#include "cellbreak/meshes/error.hpp"

namespace cellbreak::compare {

namespace {

void check_strengths(const std::vector<double>& s, const char* what) {
  if (s.size() < 2) throw InputError(fmt::format("{}: need at least 2 strengths", what));
  for (double v : s) {
    if (!(v > 0) || !std::isfinite(v)) {
      throw InputError(fmt::format("{}: strength {} is not positive and finite", what, v));
    }
  }
}

}  // namespace

std::vector<double> weibull_survival_estimates(int n) {
  std::vector<double> ps(n);
  for (int i = 1; i <= n; ++i) ps[i - 1] = 1.0 - (i - 0.5) / n;
  return ps;
}

WeibullFit weibull_least_squares(std::vector<double> s) {
  check_strengths(s, "Weibull least squares");
  std::sort(s.begin(), s.end());
  const int n = static_cast<int>(s.size());
  const std::vector<double> ps = weibull_survival_estimates(n);
  double sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
  for (int i = 0; i < n; ++i) {
    const double x = std::log(s[i]);
    const double y = std::log(-std::log(ps[i]));
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
    syy += y * y;
  }
  const double cxx = sxx - sx * sx / n, cxy = sxy - sx * sy / n, cyy = syy - sy * sy / n;
  WeibullFit fit;
  fit.n = n;
  fit.m = cxy / cxx;
  const double intercept = (sy - fit.m * sx) / n;
  fit.sigma0 = std::exp(-intercept / fit.m);
  fit.r_squared = cxy * cxy / (cxx * cyy);
  fit.m_unbiased = std::numeric_limits<double>::quiet_NaN();
  return fit;
}

double weibull_unbiasing_factor(int n) {
  // docs/design.md, "Weibull estimators": Monte-Carlo values of the ASTM C1239 table.
  static constexpr std::array<std::pair<int, double>, 7> table{
      {{5, 0.697}, {10, 0.857}, {15, 0.906}, {20, 0.929}, {30, 0.951}, {50, 0.972}, {100, 0.986}}};
  if (n < 5) return std::numeric_limits<double>::quiet_NaN();
  if (n >= 100) return 1.0 - 1.4 / n;
  for (std::size_t k = 1; k < table.size(); ++k) {
    if (n <= table[k].first) {
      const auto [n0, b0] = table[k - 1];
      const auto [n1, b1] = table[k];
      const double u = (1.0 / n - 1.0 / n0) / (1.0 / n1 - 1.0 / n0);
      return b0 + u * (b1 - b0);
    }
  }
  return table.back().second;
}

WeibullFit weibull_maximum_likelihood(std::vector<double> s) {
  check_strengths(s, "Weibull maximum likelihood");
  const int n = static_cast<int>(s.size());
  // Work on s / max(s) so that s^m cannot overflow; m is scale-free.
  const double scale = *std::max_element(s.begin(), s.end());
  std::vector<double> x(n), lx(n);
  double mean_log = 0;
  for (int i = 0; i < n; ++i) {
    x[i] = s[i] / scale;
    lx[i] = std::log(x[i]);
    mean_log += lx[i] / n;
  }
  // g(m) = sum x^m ln x / sum x^m - mean ln x - 1/m is increasing in m: bisection.
  const auto g = [&](double m) {
    double a = 0, b = 0;
    for (int i = 0; i < n; ++i) {
      const double w = std::exp(m * lx[i]);
      a += w * lx[i];
      b += w;
    }
    return a / b - mean_log - 1.0 / m;
  };
  double lo = 1e-3, hi = 1.0;
  while (g(hi) < 0 && hi < 1e6) hi *= 2.0;
  for (int it = 0; it < 200 && hi - lo > 1e-12 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    (g(mid) < 0 ? lo : hi) = mid;
  }
  WeibullFit fit;
  fit.n = n;
  fit.m = 0.5 * (lo + hi);
  double mean_pow = 0;
  for (int i = 0; i < n; ++i) mean_pow += std::exp(fit.m * lx[i]) / n;
  fit.sigma0 = scale * std::pow(mean_pow, 1.0 / fit.m);
  fit.m_unbiased = fit.m * weibull_unbiasing_factor(n);
  fit.r_squared = std::numeric_limits<double>::quiet_NaN();
  return fit;
}

}  // namespace cellbreak::compare
