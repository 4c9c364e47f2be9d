#include "cellbreak/compare/critical_angle.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "cellbreak/meshes/error.hpp"

namespace cellbreak::compare {

double critical_angle(const std::vector<double>& theta, const std::vector<double>& strength) {
  if (theta.size() != strength.size() || theta.empty()) {
    throw InputError("critical angle: need one strength per angle");
  }
  std::size_t k = 0;
  bool any = false;
  for (std::size_t i = 0; i < strength.size(); ++i) {
    if (!std::isfinite(strength[i])) continue;
    if (!any || strength[i] < strength[k]) k = i;
    any = true;
  }
  if (!any) return std::numeric_limits<double>::quiet_NaN();
  if (k == 0 || k + 1 == theta.size() || !std::isfinite(strength[k - 1]) ||
      !std::isfinite(strength[k + 1])) {
    return theta[k];
  }
  // Parabola through three points (possibly unevenly spaced): vertex of the divided
  // differences form.
  const double x0 = theta[k - 1], x1 = theta[k], x2 = theta[k + 1];
  const double y0 = strength[k - 1], y1 = strength[k], y2 = strength[k + 1];
  const double d01 = (y1 - y0) / (x1 - x0), d12 = (y2 - y1) / (x2 - x1);
  const double curvature = (d12 - d01) / (x2 - x0);
  if (!(curvature > 0)) return x1;
  const double vertex = 0.5 * (x0 + x1) - d01 / (2.0 * curvature);
  return std::clamp(vertex, x0, x2);
}

namespace {

std::vector<double> mean_curve(const std::vector<std::vector<double>>& s,
                               const std::vector<int>& pick, std::size_t n_theta) {
  std::vector<double> mean(n_theta, 0.0);
  for (std::size_t k = 0; k < n_theta; ++k) {
    double sum = 0;
    int count = 0;
    for (int c : pick) {
      if (std::isfinite(s[c][k])) {
        sum += s[c][k];
        ++count;
      }
    }
    mean[k] = count > 0 ? sum / count : std::numeric_limits<double>::quiet_NaN();
  }
  return mean;
}

}  // namespace

CriticalAngleEstimate critical_angle_with_bootstrap(const std::vector<double>& theta,
                                                    const std::vector<std::vector<double>>& s,
                                                    int resamples, std::uint64_t seed) {
  CriticalAngleEstimate out;
  out.configurations = static_cast<int>(s.size());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (s.empty()) return {nan, nan, nan, 0};
  for (const auto& row : s) {
    if (row.size() != theta.size()) throw InputError("critical angle: ragged strength table");
  }
  std::vector<int> all(s.size());
  for (std::size_t c = 0; c < s.size(); ++c) all[c] = static_cast<int>(c);
  out.theta_c = critical_angle(theta, mean_curve(s, all, theta.size()));
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> pick_one(0, static_cast<int>(s.size()) - 1);
  std::vector<double> estimates;
  std::vector<int> pick(s.size());
  for (int r = 0; r < resamples; ++r) {
    for (auto& p : pick) p = pick_one(rng);
    const double t = critical_angle(theta, mean_curve(s, pick, theta.size()));
    if (std::isfinite(t)) estimates.push_back(t);
  }
  if (estimates.empty()) {
    out.low = out.high = nan;
    return out;
  }
  std::sort(estimates.begin(), estimates.end());
  const auto quantile = [&](double q) {
    const double pos = q * (estimates.size() - 1);
    const std::size_t i = static_cast<std::size_t>(pos);
    const std::size_t j = std::min(i + 1, estimates.size() - 1);
    return estimates[i] + (pos - i) * (estimates[j] - estimates[i]);
  };
  out.low = quantile(0.025);
  out.high = quantile(0.975);
  return out;
}

}  // namespace cellbreak::compare
