// Weibull fits (docs/design.md, "Weibull estimators") on strengths drawn by inverse
// transform from m = 2.5, sigma0 = 1 with a seeded generator.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "cellbreak/compare/weibull_bootstrap.hpp"
#include "cellbreak/compare/weibull_fit.hpp"
#include "cellbreak/meshes/error.hpp"

namespace cellbreak::compare {
namespace {

std::vector<double> draw(int n, double m, double sigma0, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> s(n);
  for (auto& v : s) v = sigma0 * std::pow(-std::log(1.0 - u(rng)), 1.0 / m);
  return s;
}

TEST(WeibullFit, TenThousandStrengthsBothFitsWithinTwoPercent) {
  std::mt19937_64 rng(2026);
  const auto s = draw(10000, 2.5, 1.0, rng);
  const auto ls = weibull_least_squares(s);
  const auto ml = weibull_maximum_likelihood(s);
  EXPECT_NEAR(ls.m / 2.5, 1.0, 0.02);
  EXPECT_NEAR(ls.sigma0, 1.0, 0.02);
  EXPECT_GT(ls.r_squared, 0.99);
  EXPECT_NEAR(ml.m / 2.5, 1.0, 0.02);
  EXPECT_NEAR(ml.m_unbiased / 2.5, 1.0, 0.02);
  EXPECT_NEAR(ml.sigma0, 1.0, 0.02);
}

TEST(WeibullFit, ScaleInvariance) {
  std::mt19937_64 rng(5);
  auto s = draw(200, 3.0, 1.0, rng);
  const auto a = weibull_maximum_likelihood(s);
  for (auto& v : s) v *= 1e7;
  const auto b = weibull_maximum_likelihood(s);
  EXPECT_NEAR(a.m, b.m, 1e-9 * a.m);
  EXPECT_NEAR(b.sigma0 / a.sigma0, 1e7, 1e-3);
}

TEST(WeibullFit, FiveSampleMaximumLikelihoodIsUnbiasedByTheTableFactor) {
  // Monte Carlo: 20000 sets of 5. The raw MLE overestimates m by 1/b(5) = 1.43; the
  // factor of the table must bring the mean back to m within 2 %, and the factor the
  // Monte Carlo measures must equal the table's within 2 %.
  std::mt19937_64 rng(77);
  const int sets = 20000;
  double sum_raw = 0, sum_unbiased = 0;
  for (int k = 0; k < sets; ++k) {
    const auto fit = weibull_maximum_likelihood(draw(5, 2.5, 1.0, rng));
    sum_raw += fit.m;
    sum_unbiased += fit.m_unbiased;
  }
  const double measured_factor = 2.5 / (sum_raw / sets);
  EXPECT_NEAR(measured_factor / weibull_unbiasing_factor(5), 1.0, 0.02);
  EXPECT_NEAR(sum_unbiased / sets / 2.5, 1.0, 0.02);
  EXPECT_GT(sum_raw / sets / 2.5, 1.3);  // the bias the factor removes is real
}

TEST(WeibullFit, UnbiasingFactorTable) {
  EXPECT_TRUE(std::isnan(weibull_unbiasing_factor(4)));
  EXPECT_DOUBLE_EQ(weibull_unbiasing_factor(10), 0.857);
  EXPECT_GT(weibull_unbiasing_factor(12), 0.857);
  EXPECT_LT(weibull_unbiasing_factor(12), 0.906);
  EXPECT_NEAR(weibull_unbiasing_factor(100), 0.986, 1e-12);
}

TEST(WeibullFit, SurvivalEstimatorIsHazen) {
  const auto ps = weibull_survival_estimates(4);
  EXPECT_DOUBLE_EQ(ps.front(), 1.0 - 0.5 / 4);
  EXPECT_DOUBLE_EQ(ps.back(), 1.0 - 3.5 / 4);
}

TEST(WeibullFit, BadInputThrows) {
  EXPECT_THROW(weibull_least_squares({1.0}), InputError);
  EXPECT_THROW(weibull_maximum_likelihood({1.0, -2.0, 3.0}), InputError);
}

// The bootstrap over configurations: 20 configurations of 20 strengths from m = 2.5. The
// 95 % interval holds the true m, is narrower than +-40 % (the standard error of m for
// N = 400 is about 4 %, the interval a few times that), is the same on a second call, and
// is not estimable from one configuration.
TEST(WeibullBootstrap, IntervalOverConfigurationsHoldsTheTrueModulus) {
  std::mt19937_64 rng(11);
  std::vector<std::vector<double>> groups;
  for (int c = 0; c < 20; ++c) groups.push_back(draw(20, 2.5, 1.0, rng));
  const WeibullModulusIntervals a = weibull_modulus_bootstrap(groups, 400);
  EXPECT_EQ(a.configurations, 20);
  for (const Interval& i : {a.least_squares, a.maximum_likelihood}) {
    EXPECT_LT(i.low, 2.5);
    EXPECT_GT(i.high, 2.5);
    EXPECT_GT(i.low, 2.5 * 0.6);
    EXPECT_LT(i.high, 2.5 * 1.4);
  }
  const WeibullModulusIntervals b = weibull_modulus_bootstrap(groups, 400);
  EXPECT_EQ(a.maximum_likelihood.low, b.maximum_likelihood.low);
  EXPECT_EQ(a.maximum_likelihood.high, b.maximum_likelihood.high);
  const WeibullModulusIntervals one = weibull_modulus_bootstrap({groups[0]}, 400);
  EXPECT_TRUE(std::isnan(one.least_squares.low));
  EXPECT_TRUE(std::isnan(one.maximum_likelihood.high));
}

}  // namespace
}  // namespace cellbreak::compare
