// The E/Cn -> inf extrapolation of the FEM/DEM strength ratio (rigid_limit.hpp) on ratios
// given in closed form: exact for a first-order departure r_inf + a Cn/E, an uncertainty
// that bounds the error for the slower and faster departures x^0.5 and x^2, and the cases
// with fewer than three points.
#include <gtest/gtest.h>

#include <cmath>

#include "cellbreak/compare/rigid_limit.hpp"

namespace cellbreak::compare {
namespace {

// The quick preset's stiffnesses, softest first (the order must not matter).
const std::vector<double> kYoung{5e3, 5e4, 5e5};

std::vector<RatioSample> samples_of(double (*ratio)(double x)) {
  std::vector<RatioSample> s;
  for (double v : kYoung) s.push_back({v, ratio(1.0 / v)});
  return s;
}

TEST(RigidLimit, FirstOrderDepartureGivesTheLimitExactly) {
  // r = 0.97 + 1234.5 Cn/E: 0.72 at E/Cn 5e3, 0.995 at 5e4, 0.9725 at 5e5.
  const RigidLimit f = extrapolate_to_rigid(samples_of([](double x) { return 0.97 + 1234.5 * x; }));
  EXPECT_EQ(f.points, 3);
  ASSERT_TRUE(f.has_limit() && f.has_uncertainty());
  EXPECT_NEAR(f.limit, 0.97, 1e-9);
  EXPECT_NEAR(f.slope, 1234.5, 1e-6 * 1234.5);
  EXPECT_NEAR(f.next_pair_limit, 0.97, 1e-9);
  EXPECT_LT(f.uncertainty, 1e-9);
  EXPECT_NEAR(f.observed_order, 1.0, 1e-6);
  EXPECT_EQ(f.stiffest_young_over_cn, 5e5);
  EXPECT_NEAR(f.stiffest_ratio, 0.97 + 1234.5 / 5e5, 1e-15);
}

TEST(RigidLimit, SamplesInAnyOrderNonFiniteAndNonPositiveLeftOut) {
  std::vector<RatioSample> s{{5e5, 1.0 - 2000 / 5e5},
                             {1e4, std::nan("")},
                             {5e3, 1.0 - 2000 / 5e3},
                             {-3, 0.5},
                             {5e4, 1.0 - 2000 / 5e4}};
  const RigidLimit f = extrapolate_to_rigid(s);
  EXPECT_EQ(f.points, 3);
  EXPECT_NEAR(f.limit, 1.0, 1e-9);
  EXPECT_NEAR(f.slope, -2000.0, 1e-6 * 2000);
}

TEST(RigidLimit, UncertaintyBoundsTheErrorOfASlowerOrFasterDeparture) {
  // r = 1 - 0.4 sqrt(x / x_soft): order 1/2, where the first-order extrapolation is 0.030
  // short of 1; the next pair's is 0.096 short, so the uncertainty (0.066) covers the error.
  const RigidLimit slow =
      extrapolate_to_rigid(samples_of([](double x) { return 1.0 - 0.4 * std::sqrt(x * 5e3); }));
  EXPECT_NEAR(slow.observed_order, 0.5, 1e-6);
  EXPECT_GT(std::abs(slow.limit - 1.0), 0.02);  // not exact: the assumption does not hold
  EXPECT_LE(std::abs(slow.limit - 1.0), slow.uncertainty);
  EXPECT_NEAR(std::abs(slow.limit - 1.0), slow.uncertainty / (std::sqrt(10.0) - 1), 1e-9);
  // r = 1 - 0.4 (x / x_soft)^2: order 2, error 4e-4 and a much larger uncertainty.
  const RigidLimit fast =
      extrapolate_to_rigid(samples_of([](double x) { return 1.0 - 0.4 * std::pow(x * 5e3, 2); }));
  EXPECT_NEAR(fast.observed_order, 2.0, 1e-6);
  EXPECT_LE(std::abs(fast.limit - 1.0), fast.uncertainty);
  EXPECT_NEAR(std::abs(fast.limit - 1.0), fast.uncertainty / 99, 1e-12);
}

TEST(RigidLimit, NonMonotoneApproachHasNoObservedOrder) {
  const RigidLimit f = extrapolate_to_rigid({{5e3, 0.9}, {5e4, 1.02}, {5e5, 1.01}});
  EXPECT_TRUE(std::isnan(f.observed_order));
  // Still a limit and an uncertainty: the first-order estimates from both pairs.
  EXPECT_NEAR(f.limit, (10 * 1.01 - 1.02) / 9, 1e-12);
  EXPECT_NEAR(f.next_pair_limit, (10 * 1.02 - 0.9) / 9, 1e-12);
  EXPECT_NEAR(f.uncertainty, std::abs(f.limit - f.next_pair_limit), 1e-15);
}

TEST(RigidLimit, FewerThanThreePoints) {
  const RigidLimit two = extrapolate_to_rigid({{5e3, 0.6}, {5e4, 0.96}});
  EXPECT_TRUE(two.has_limit());
  EXPECT_FALSE(two.has_uncertainty());
  EXPECT_NEAR(two.limit, 1.0, 1e-12);
  EXPECT_TRUE(std::isnan(two.uncertainty));
  EXPECT_TRUE(std::isnan(two.observed_order));
  const RigidLimit one = extrapolate_to_rigid({{5e3, 0.6}, {5e4, std::nan("")}});
  EXPECT_EQ(one.points, 1);
  EXPECT_FALSE(one.has_limit());
  EXPECT_TRUE(std::isnan(one.limit));
  EXPECT_EQ(one.stiffest_young_over_cn, 5e3);
  EXPECT_EQ(one.stiffest_ratio, 0.6);
  const RigidLimit none = extrapolate_to_rigid({});
  EXPECT_EQ(none.points, 0);
  EXPECT_TRUE(std::isnan(none.stiffest_ratio));
}

}  // namespace
}  // namespace cellbreak::compare
