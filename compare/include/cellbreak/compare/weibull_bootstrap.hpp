// The 95 % bootstrap interval of the Weibull modulus over configurations: the strengths
// of one configuration (every loading angle of it) are resampled together, with
// replacement, since the strengths of one configuration are not independent draws (they
// share its cells). Each resample is refitted (least squares, and maximum likelihood
// unbiased by b(N) of its own N); the interval is the 2.5 % and 97.5 % quantiles.
// Deterministic (fixed seed); not estimable (NaN) with fewer than two configurations
// holding strengths, or when fewer than half of the resamples give a finite estimate.
#pragma once

#include <cstdint>
#include <vector>

namespace cellbreak::compare {

struct Interval {
  double low = 0;
  double high = 0;
};

struct WeibullModulusIntervals {
  Interval least_squares;       // of m (least squares)
  Interval maximum_likelihood;  // of m_unbiased (ASTM C1239 MLE times b(N))
  int configurations = 0;       // holding at least one strength
};

// by_configuration[c]: the strengths of configuration c (NaN and values <= 0 skipped).
WeibullModulusIntervals weibull_modulus_bootstrap(
    const std::vector<std::vector<double>>& by_configuration, int resamples = 1000,
    std::uint64_t seed = 20261216);

}  // namespace cellbreak::compare
