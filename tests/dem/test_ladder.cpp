// The DEM on the verification ladder (docs/verification-ladder.md): rigid-plastic limit
// loads derived by hand, each within 1 %. Column of three cells in tension (Cn L) and in
// shear with end moments (Ct L); the 4-gon disk on a vertex cut by an inclined chord,
// between frictionless platens (Fc = 5/3 Ct d), through the Brazilian driver (platens, force
// control, failure monitor).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "../support/ladder_dem.hpp"
#include "../support/ladder_samples.hpp"
#include "cellbreak/meshes/sample_validation.hpp"

namespace cellbreak::dem {
namespace {

constexpr double kSide = 5e-3;  // m

TEST(LadderDem, ColumnInTensionCarriesCnL) {
  const meshes::Material m;
  const double hand = m.cn * kSide;
  const double limit =
      testing::dem_column_limit(testing::ColumnLoading::kTension, kSide, m, 0.5 * hand, 5e7);
  std::printf("[ figures  ] column tension: %.6f Cn L\n", limit / hand);
  EXPECT_NEAR(limit / hand, 1.0, 0.01);
}

TEST(LadderDem, ColumnInShearWithEndMomentsCarriesCtL) {
  meshes::Material m;
  m.ct = 0.5 * m.cn;  // the bonds' moment Ct L^2 / 2 then stays inside Cn L^2 / 2
  const double hand = m.ct * kSide;
  const double limit =
      testing::dem_column_limit(testing::ColumnLoading::kShear, kSide, m, 0.5 * hand, 2.5e7);
  std::printf("[ figures  ] column shear: %.6f Ct L\n", limit / hand);
  EXPECT_NEAR(limit / hand, 1.0, 0.01);
}

TEST(LadderDem, DiamondCutByAChordFailsAtItsShearCap) {
  const meshes::Sample s = testing::diamond_chord_sample();
  meshes::validate_sample(s, "ladder");
  const double hand = testing::diamond_chord_strength(s);  // 5/3 Ct d
  const meshes::Result r = testing::dem_brazilian_rung(s);
  std::printf("[ figures  ] diamond chord: Fc = %.6f (5/3) Ct d (%s, %s)\n", r.peak.force / hand,
              meshes::to_string(r.stop_reason), meshes::to_string(r.peak.criterion));
  ASSERT_TRUE(r.peak.found);
  EXPECT_NEAR(r.peak.force / hand, 1.0, 0.01);
  // What is left is the flowing mechanism inside the equilibrium window (its inertia raises
  // the reaction): it vanishes with the window, within the tolerance itself.
  for (double tol : {2e-3, 2e-4}) {
    const meshes::Result t = testing::dem_brazilian_rung(s, tol);
    std::printf("[ figures  ] diamond chord, equilibrium tolerance %g: Fc = %.6f (5/3) Ct d\n", tol,
                t.peak.force / hand);
    EXPECT_NEAR(t.peak.force / hand, 1.0, tol);
  }
}

}  // namespace
}  // namespace cellbreak::dem
