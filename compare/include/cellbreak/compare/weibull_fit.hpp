// Weibull survival fits of strengths (eq:weibull, Ps = exp(-(s/s0)^m)), as docs/design.md
// states them: least squares of ln(-ln Ps_i) on ln s_i with Ps_i = 1 - (i - 0.5)/N (the
// paper's method), and maximum likelihood in the ASTM C1239 form, with its unbiasing
// factor b(N) (Monte-Carlo table, interpolated linearly in 1/N; 1 - 1.4/N beyond N = 100).
#pragma once

#include <vector>

namespace cellbreak::compare {

struct WeibullFit {
  int n = 0;
  double m = 0;           // Weibull modulus (MLE: before unbiasing)
  double sigma0 = 0;      // scale
  double m_unbiased = 0;  // MLE only: m * b(N); NaN when N < 5
  double r_squared = 0;   // least squares only
};

// Both throw InputError on fewer than 2 strengths or a strength <= 0.
WeibullFit weibull_least_squares(std::vector<double> strengths);
WeibullFit weibull_maximum_likelihood(std::vector<double> strengths);

// b(N) of ASTM C1239 (NaN for N < 5).
double weibull_unbiasing_factor(int n);

// Ps_i = 1 - (i - 0.5)/N for the sorted strengths (the points of a Weibull plot).
std::vector<double> weibull_survival_estimates(int n);

}  // namespace cellbreak::compare
