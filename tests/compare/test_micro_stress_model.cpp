// eq:micro_model against the exact granular stress (1/V) sum f l on deterministic
// branch sets whose distributions are exactly the Fourier forms of eq:P_c, eq:ell_n and
// eq:f_n (directions at the quantiles of Pc, no noise). The decomposition is exact up to
// the neglected third-order terms, bounded by (3/8) a'_l a'_c (a'_fn + a'_ft) in units of
// the prefactor; binning (5 deg) and quantile placement add < 2e-3.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "cellbreak/compare/micro_stress_model.hpp"
#include "synthetic_branches.hpp"

namespace cellbreak::compare {
namespace {

using testing::FourierForm;
using testing::modulation;

constexpr double kDeg = std::numbers::pi / 180.0;

struct SyntheticSet {
  std::vector<Branch> branches;
  double volume = 0;
  double coordination = 0;
  double cell_diameter = 0;
};

SyntheticSet make_set(FourierForm pc, FourierForm ell, FourierForm fn, FourierForm ft) {
  SyntheticSet s;
  const int n = 36000;
  const double mean_l = 1e-3, mean_fn = 20.0;
  for (double t : testing::quantile_directions(pc, n)) {
    s.branches.push_back(testing::branch_at(t, mean_l * modulation(ell, t),
                                            mean_fn * modulation(fn, t),
                                            -mean_fn * ft.a * std::sin(2.0 * (t - ft.direction))));
  }
  const int n_cells = n / 2;
  s.volume = n_cells * mean_l * mean_l;
  s.coordination = 2.0 * n / n_cells;
  s.cell_diameter = std::sqrt(4.0 * s.volume / (std::numbers::pi * n_cells));
  return s;
}

struct Comparison {
  MicroStressModel model;
  double exact = 0;
};

Comparison compare(const SyntheticSet& s) {
  const auto an = branch_frame_anisotropies(s.branches, bin_branches(s.branches, 5.0));
  return {micro_stress_model(s.coordination, s.cell_diameter, an),
          granular_stress(s.branches, s.volume).yy};
}

TEST(MicroStressModel, IsotropicSetGivesThePrefactor) {
  const auto s = make_set({0, 0}, {0, 0}, {0, 0}, {0, 0});
  const auto c = compare(s);
  EXPECT_NEAR(c.model.anisotropy_term, 1.0, 1e-9);
  EXPECT_NEAR(c.model.sigma_yy / c.exact, 1.0, 1e-6);
}

TEST(MicroStressModel, EachSingleAnisotropyTermHasTheRightSign) {
  // One anisotropy at a time: no products, no third order, so model == exact to the
  // binning error. The ortho-radial term enters with + (see micro_stress_model.hpp).
  const FourierForm none{0, 0};
  const FourierForm one{0.3, 20.0 * kDeg};
  for (int k = 0; k < 4; ++k) {
    const auto s = make_set(k == 0 ? one : none, k == 1 ? one : none, k == 2 ? one : none,
                            k == 3 ? one : none);
    const auto c = compare(s);
    EXPECT_NEAR((c.model.sigma_yy - c.exact) / c.model.prefactor, 0.0, 2e-3) << "term " << k;
    EXPECT_GT(std::abs(c.model.anisotropy_term - 1.0), 0.1) << "term " << k;
  }
}

TEST(MicroStressModel, SmallAnisotropiesAgreeWithinThirdOrderBound) {
  const auto s =
      make_set({0.2, 80.0 * kDeg}, {0.15, 70.0 * kDeg}, {0.3, 100.0 * kDeg}, {0.1, 40.0 * kDeg});
  const auto c = compare(s);
  const double bound = 0.375 * 0.15 * 0.2 * (0.3 + 0.1);  // 4.5e-3
  EXPECT_NEAR(c.model.third_order_bound, bound, 2e-3);
  const double error = std::abs(c.model.sigma_yy - c.exact) / c.model.prefactor;
  EXPECT_LT(error, bound + 2e-3);
  // The double products matter: dropping them misses by far more than the bound.
  const double doubles = c.model.double_fn_l + c.model.double_fn_c + c.model.double_l_c;
  EXPECT_GT(std::abs(c.model.sigma_yy - c.model.prefactor * doubles - c.exact) / c.model.prefactor,
            3.0 * (bound + 2e-3));
}

TEST(MicroStressModel, LargeAnisotropiesStayWithinThirdOrderBound) {
  // Paper-like levels (a'_c 1.0, a'_l 0.6, a'_fn 1.2, a'_ft 0.4): the bound is 0.36.
  const auto s =
      make_set({1.0, 90.0 * kDeg}, {0.6, 85.0 * kDeg}, {0.9, 10.0 * kDeg}, {0.4, 50.0 * kDeg});
  const auto c = compare(s);
  const double error = std::abs(c.model.sigma_yy - c.exact) / c.model.prefactor;
  EXPECT_LT(error, c.model.third_order_bound + 2e-3);
}

}  // namespace
}  // namespace cellbreak::compare
