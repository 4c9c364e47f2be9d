// Synthetic branch sets for the analysis tests: directions drawn from
// Pc(Theta) = (1 + a cos 2(Theta - Theta_c)) / (2 pi) by rejection (seeded), or placed
// deterministically at the quantiles of Pc, with lengths and forces following
// eq:ell_n and eq:f_n.
#pragma once

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "cellbreak/compare/branch_frame.hpp"

namespace cellbreak::compare::testing {

struct FourierForm {
  double a = 0;
  double direction = 0;  // rad
};

inline double modulation(const FourierForm& f, double theta) {
  return 1.0 + f.a * std::cos(2.0 * (theta - f.direction));
}

// A branch at angle theta with length l and forces f'_n, f'_t (f_ij = fn n - ft t).
inline Branch branch_at(double theta, double length, double fn, double ft) {
  const meshes::Vec2 n{std::cos(theta), std::sin(theta)};
  const meshes::Vec2 t{-n.y, n.x};
  return make_branch({length * n.x, length * n.y}, {fn * n.x - ft * t.x, fn * n.y - ft * t.y});
}

inline std::vector<double> random_directions(const FourierForm& pc, int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> angle(0.0, std::numbers::pi);
  std::uniform_real_distribution<double> accept(0.0, 1.0 + pc.a);
  std::vector<double> out;
  while (static_cast<int>(out.size()) < n) {
    const double t = angle(rng);
    if (accept(rng) < modulation(pc, t)) out.push_back(t);
  }
  return out;
}

// Quantiles of Pc on [0, pi): the inverse of the CDF theta + (a/2) sin 2(theta - tc) + C.
inline std::vector<double> quantile_directions(const FourierForm& pc, int n) {
  const auto cdf = [&](double t) {
    return (t + 0.5 * pc.a * (std::sin(2.0 * (t - pc.direction)) + std::sin(2.0 * pc.direction))) /
           std::numbers::pi;
  };
  std::vector<double> out(n);
  for (int i = 0; i < n; ++i) {
    const double target = (i + 0.5) / n;
    double lo = 0, hi = std::numbers::pi;
    for (int it = 0; it < 60; ++it) {
      const double mid = 0.5 * (lo + hi);
      (cdf(mid) < target ? lo : hi) = mid;
    }
    out[i] = 0.5 * (lo + hi);
  }
  return out;
}

}  // namespace cellbreak::compare::testing
