// Anisotropy tensors on synthetic branch sets whose distributions are known in closed
// form (eq:P_c, eq:ell_n, eq:f_n): the estimators must return the generating a' and
// Theta' (tolerances of the compare issue: 0.02 on a', 1 deg on Theta').
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "cellbreak/compare/anisotropy_tensors.hpp"
#include "cellbreak/compare/micro_stress_model.hpp"
#include "cellbreak/meshes/error.hpp"
#include "synthetic_branches.hpp"

namespace cellbreak::compare {
namespace {

using testing::FourierForm;
using testing::modulation;

constexpr double kDeg = std::numbers::pi / 180.0;

// Difference of two axial directions, in degrees, in [0, 90].
double axial_difference_deg(double a, double b) {
  double d = std::fmod(std::abs(a - b), std::numbers::pi);
  return std::min(d, std::numbers::pi - d) / kDeg;
}

TEST(AnisotropyTensors, FabricTensorRecoversBranchOrientationAnisotropy) {
  const FourierForm pc{0.6, 30.0 * kDeg};
  std::vector<Branch> branches;
  for (double t : testing::random_directions(pc, 50000, 7)) {
    branches.push_back(testing::branch_at(t, 1e-3, 1.0, 0.0));
  }
  const auto d = bin_branches(branches, 5.0);
  const auto an = branch_frame_anisotropies(branches, d);
  EXPECT_NEAR(an.contacts.a, 0.6, 0.02);
  EXPECT_LT(axial_difference_deg(an.contacts.direction, pc.direction), 1.0);
  // Eigenvalues 1/2 +- a/4 (docs/design.md), trace 1.
  EXPECT_NEAR(an.fabric.xx + an.fabric.yy, 1.0, 1e-12);
  // The binned Pc integrates to 1/2 over [0, pi) (full-circle normalisation).
  double integral = 0;
  for (const auto& bin : d.bins) integral += bin.p_c * d.bin_width;
  EXPECT_NEAR(integral, 0.5, 1e-12);
}

TEST(AnisotropyTensors, IsotropicSetHasNoAnisotropy) {
  std::vector<Branch> branches;
  for (double t : testing::random_directions({0.0, 0.0}, 50000, 11)) {
    branches.push_back(testing::branch_at(t, 1e-3, 1.0, 0.0));
  }
  const auto an = branch_frame_anisotropies(branches, bin_branches(branches, 5.0));
  EXPECT_LT(an.contacts.a, 0.02);
  EXPECT_LT(an.length.a, 0.02);
}

TEST(AnisotropyTensors, BranchLengthTensorSeparatesLengthFromOrientation) {
  // Orientations anisotropic (a_c = 0.6 at 30 deg) and lengths anisotropic along another
  // direction: the tensor of the conditional mean must see only the length modulation.
  const FourierForm pc{0.6, 30.0 * kDeg}, ell{0.4, 70.0 * kDeg};
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> noise(0.8, 1.2);
  std::vector<Branch> branches;
  for (double t : testing::random_directions(pc, 50000, 5)) {
    branches.push_back(testing::branch_at(t, 2e-3 * modulation(ell, t) * noise(rng), 1.0, 0.0));
  }
  const auto an = branch_frame_anisotropies(branches, bin_branches(branches, 5.0));
  EXPECT_NEAR(an.length.a, 0.4, 0.02);
  EXPECT_LT(axial_difference_deg(an.length.direction, ell.direction), 1.0);
  EXPECT_NEAR(an.mean_length, 2e-3, 2e-5);
}

TEST(AnisotropyTensors, ForceTensorsRecoverRadialAndOrthoRadialAnisotropies) {
  const FourierForm pc{0.6, 30.0 * kDeg}, fn{0.8, 100.0 * kDeg}, ft{0.3, 45.0 * kDeg};
  const double mean_fn = 50.0;
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> noise(-0.2, 0.2);
  std::vector<Branch> branches;
  for (double t : testing::random_directions(pc, 50000, 13)) {
    const double f_n = mean_fn * modulation(fn, t) + mean_fn * noise(rng);
    const double f_t = -mean_fn * ft.a * std::sin(2.0 * (t - ft.direction)) + mean_fn * noise(rng);
    branches.push_back(testing::branch_at(t, 1e-3, f_n, f_t));
  }
  const auto an = branch_frame_anisotropies(branches, bin_branches(branches, 5.0));
  EXPECT_NEAR(an.normal_force.a, 0.8, 0.02);
  EXPECT_LT(axial_difference_deg(an.normal_force.direction, fn.direction), 1.0);
  EXPECT_NEAR(an.tangential_force.a, 0.3, 0.02);
  EXPECT_LT(axial_difference_deg(an.tangential_force.direction, ft.direction), 1.0);
  EXPECT_NEAR(an.mean_f_n, mean_fn, 0.01 * mean_fn);
}

TEST(AnisotropyTensors, MakeBranchSplitsForceInBranchFrame) {
  // Branch along +y, force on j pushing j further along +y (compression) and along -x.
  const Branch b = make_branch({0.0, 2.0}, {-3.0, 5.0});
  EXPECT_NEAR(b.theta, std::numbers::pi / 2, 1e-15);
  EXPECT_NEAR(b.length, 2.0, 1e-15);
  EXPECT_NEAR(b.f_n, 5.0, 1e-15);
  // t' = (-1, 0): f_ij . t' = 3 = -f'_t.
  EXPECT_NEAR(b.f_t, -3.0, 1e-15);
}

TEST(AnisotropyTensors, ResultBondForceIsTheForceOnCellJ) {
  // result.json v2: `force` is exerted on cell j by cell i. A bond whose j sits above i
  // (branch +y) pushed further up is in compression: f'_n > 0, and the granular stress
  // (1/V) sum f_i l_j is compressive-positive.
  meshes::Result r;
  meshes::BondResult bond;
  bond.branch = {0.0, 2.0};
  bond.force = {0.5, 3.0};
  r.bonds = {bond};
  const auto branches = cohesive_branches(r);
  ASSERT_EQ(branches.size(), 1u);
  EXPECT_EQ(branches[0].f_n, 3.0);
  EXPECT_EQ(branches[0].f_t, 0.5);  // f = f'_n n' - f'_t t' with t' = (-1, 0)
  EXPECT_EQ(granular_stress(branches, 1.0).yy, 6.0);
  EXPECT_EQ(granular_stress(branches, 1.0).xy, 0.5);
}

TEST(AnisotropyTensors, BinWidthMustDivideHalfTurn) {
  EXPECT_THROW(bin_branches({}, 7.0), InputError);
  EXPECT_THROW(bin_branches({}, 0.0), InputError);
  EXPECT_EQ(bin_branches({}, 10.0).bins.size(), 18u);
}

TEST(AnisotropyTensors, BinCountIsCappedWithAMessageNamingTheRange) {
  // 0.00018 deg would be 10^6 bins: refused, the message names the option and the range.
  try {
    check_bin_width("--bin-width", 0.00018);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("--bin-width: 0.00018 deg gives 1e+06 bins"), std::string::npos) << m;
    EXPECT_NE(m.find("4 to 1800 bins"), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  }
  EXPECT_THROW(check_bin_width("w", std::nan("")), InputError);
  EXPECT_THROW(check_bin_width("w", INFINITY), InputError);
  EXPECT_THROW(check_bin_width("w", -5.0), InputError);
  EXPECT_THROW(check_bin_width("w", 90.0), InputError);  // 2 bins
  EXPECT_NO_THROW(check_bin_width("w", 45.0));
  EXPECT_EQ(bin_branches({}, 0.1).bins.size(), 1800u);
}

TEST(AnisotropyTensors, SparseBinsAreInterpolatedAcrossTheWrapAround) {
  // Two branches at 30 and 120 deg with lengths 1 and 3, 1800 bins of 0.1 deg: the filled
  // <l>(Theta) is the periodic piecewise-linear function through both, whose mean over the
  // half turn is 2 (trapezoids), so tr H^l = 2. Between them (90 deg apart both ways) the
  // interpolation is symmetric: H^l is isotropic up to the bin discretisation.
  const std::vector<Branch> branches{testing::branch_at(30 * kDeg, 1.0, 1.0, 0.0),
                                     testing::branch_at(120 * kDeg, 3.0, 1.0, 0.0)};
  const auto an = branch_frame_anisotropies(branches, bin_branches(branches, 0.1));
  EXPECT_NEAR(an.mean_length, 2.0, 1e-3);
  // l = 2 + a triangle wave of amplitude 1 peaking at 120 deg; its cos 2(Theta - 120 deg)
  // component is 8/pi^2, so a'_l = (8/pi^2) / 2 (the nodes sit at bin centres, +0.05 deg).
  EXPECT_NEAR(an.length.a, 8.0 / (std::numbers::pi * std::numbers::pi) / 2, 2e-3);
  EXPECT_NEAR(an.length.direction, 120 * kDeg, 2e-3);
}

TEST(AnisotropyTensors, EmptyBinsAreInterpolated) {
  // Lengths l = 1 + 0.5 cos 2(Theta - 0) at every bin centre except a gap of empty bins:
  // interpolation keeps a'_l close to 0.5 (a gap of 3 bins of 10 deg costs < 0.02).
  const FourierForm ell{0.5, 0.0};
  std::vector<Branch> branches;
  for (int k = 0; k < 18; ++k) {
    if (k >= 4 && k <= 6) continue;
    const double t = (k + 0.5) * 10.0 * kDeg;
    branches.push_back(testing::branch_at(t, modulation(ell, t), 1.0, 0.0));
  }
  const auto an = branch_frame_anisotropies(branches, bin_branches(branches, 10.0));
  EXPECT_NEAR(an.length.a, 0.5, 0.02);
}

}  // namespace
}  // namespace cellbreak::compare
