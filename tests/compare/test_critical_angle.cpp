// theta_c on synthetic U-curves with a known minimum, sampled like the paper's campaign
// (0 ... 90 deg by 5 deg), five configurations with seeded noise.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "cellbreak/compare/critical_angle.hpp"

namespace cellbreak::compare {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A U-curve: a cosine well at theta0 plus a steep rise towards 90 deg.
double u_curve(double theta, double theta0) {
  return 0.6 - 0.08 * std::cos(2.0 * (theta - theta0) * kPi / 180.0) +
         0.2 * std::exp((theta - 90.0) / 8.0);
}

double true_minimum(double theta0) {
  double best = 0, value = 1e9;
  for (int i = 0; i <= 900000; ++i) {
    const double t = i * 1e-4;
    if (u_curve(t, theta0) < value) value = u_curve(t, theta0), best = t;
  }
  return best;
}

std::vector<double> grid() {
  std::vector<double> t;
  for (int k = 0; k <= 18; ++k) t.push_back(5.0 * k);
  return t;
}

TEST(CriticalAngle, RefinedMinimumOfUCurveWithinOneDegree) {
  for (double theta0 : {12.0, 23.0, 31.5, 47.0}) {
    const double expected = true_minimum(theta0);
    std::vector<double> s;
    for (double t : grid()) s.push_back(u_curve(t, theta0));
    EXPECT_NEAR(critical_angle(grid(), s), expected, 1.0) << theta0;
  }
}

TEST(CriticalAngle, BootstrapOverNoisyConfigurations) {
  const double theta0 = 23.0, expected = true_minimum(theta0);
  std::mt19937_64 rng(42);
  // Noise well below the change of the curve over one 5 deg step near the minimum
  // (0.08 (1 - cos 10 deg) = 1.2e-3); at 2e-3 the minimum moves by ~3 deg.
  std::normal_distribution<double> noise(0.0, 2e-4);
  std::vector<std::vector<double>> s(5);
  for (auto& row : s) {
    for (double t : grid()) row.push_back(u_curve(t, theta0) + noise(rng));
  }
  const auto e = critical_angle_with_bootstrap(grid(), s, 500, 1);
  EXPECT_NEAR(e.theta_c, expected, 1.0);
  EXPECT_LE(e.low, e.theta_c);
  EXPECT_GE(e.high, e.theta_c);
  EXPECT_LE(e.low, expected);
  EXPECT_GE(e.high, expected);
  EXPECT_LT(e.high - e.low, 15.0);
  // Same seed, same interval.
  const auto again = critical_angle_with_bootstrap(grid(), s, 500, 1);
  EXPECT_EQ(e.low, again.low);
  EXPECT_EQ(e.high, again.high);
}

TEST(CriticalAngle, ParabolaVertexExactOnUnevenGrid) {
  const std::vector<double> t{0, 10, 25, 40};
  std::vector<double> s;
  for (double x : t) s.push_back(2.0 + 0.01 * (x - 17.0) * (x - 17.0));
  EXPECT_NEAR(critical_angle(t, s), 17.0, 1e-9);
}

TEST(CriticalAngle, MinimumAtAnEndStaysThere) {
  const std::vector<double> t{0, 30, 60, 90};
  EXPECT_EQ(critical_angle(t, {1.0, 1.2, 1.3, 1.5}), 0.0);
  EXPECT_EQ(critical_angle(t, {1.5, 1.2, 1.1, 1.0}), 90.0);
}

}  // namespace
}  // namespace cellbreak::compare
