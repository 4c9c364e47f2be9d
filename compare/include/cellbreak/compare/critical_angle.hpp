// The critical loading angle theta_c: the minimum of the mean strength curve sigma(theta)
// over configurations, taken at the discrete minimum and refined by the parabola through
// it and its two neighbours (vertex clamped to the neighbours' interval; an end point
// stays where it is), with a bootstrap interval over configurations (resampling
// configurations with replacement, deterministic seed).
#pragma once

#include <cstdint>
#include <vector>

namespace cellbreak::compare {

// theta_deg sorted ascending, mean strength per angle.
double critical_angle(const std::vector<double>& theta_deg, const std::vector<double>& strength);

struct CriticalAngleEstimate {
  double theta_c = 0;  // deg
  double low = 0;      // 2.5 % bootstrap quantile, deg
  double high = 0;     // 97.5 %
  int configurations = 0;
};

// strengths[c][k]: configuration c at angle theta_deg[k] (NaN = missing, skipped in means).
CriticalAngleEstimate critical_angle_with_bootstrap(
    const std::vector<double>& theta_deg, const std::vector<std::vector<double>>& strengths,
    int resamples = 1000, std::uint64_t seed = 20261214);

}  // namespace cellbreak::compare
