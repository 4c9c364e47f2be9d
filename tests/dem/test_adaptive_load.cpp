// The adaptive load increment: the controller's rules on hand-made step reports (growth
// after quiet steps, caps for rigid and plastic loading, a coarse step with a regime
// change redone finely), and on the eta = 1, N0 = 100 disk both laws give Fc within the
// solver-path sensitivity of the fixed-increment run (docs/dem.md).
#include <gtest/gtest.h>

#include <fmt/format.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "cellbreak/dem/adaptive_load.hpp"
#include "cellbreak/dem/brazilian_run.hpp"
#include "cellbreak/meshes/sample_generator.hpp"
#include "csv_rows.hpp"
#include "strength_pins.hpp"

namespace cellbreak::dem {
namespace {

namespace fs = std::filesystem;

LoadStepOutcome quiet_step() {
  LoadStepOutcome o;
  o.report.nlgs.converged = true;
  o.report.nlgs.iterations = 2;
  return o;
}

// Plastic flow: points at a cap, some changing regime, many iterations, but calm.
LoadStepOutcome calm_plastic_step() {
  LoadStepOutcome o = quiet_step();
  o.bond_points_off_stick = 3;
  o.report.regime_changes = 2;
  o.report.nlgs.iterations = 50;
  return o;
}

TEST(AdaptiveLoad, GrowsWhileRigidAndRedoesARigidIncrementInWhichAPointYields) {
  AdaptiveLoad c(1.0, 64.0, 4.0, 10);
  EXPECT_EQ(c.increment(), 1.0);
  double level = 0.0;
  for (int k = 0; k < 12; ++k) {
    level += c.increment();
    ASSERT_TRUE(c.accept(quiet_step()));
  }
  EXPECT_EQ(c.level(), level);
  EXPECT_EQ(c.increment(), 64.0);  // doubled after 4 quiet steps in a row, up to the cap
  // A point leaves stick inside the rigid increment: refused, the level does not move.
  const double before = c.level();
  EXPECT_FALSE(c.accept(calm_plastic_step()));
  EXPECT_EQ(c.level(), before);
  EXPECT_EQ(c.increment(), 1.0);
  EXPECT_EQ(c.redone_steps(), 1);
  // The same step redone with the fine increment is taken.
  EXPECT_TRUE(c.accept(calm_plastic_step()));
  EXPECT_EQ(c.level(), before + 1.0);
}

TEST(AdaptiveLoad, PlasticFlowGrowsToThePlasticCapWhileCalm) {
  AdaptiveLoad c(1.0, 64.0, 4.0, 10);
  for (int k = 0; k < 12; ++k) ASSERT_TRUE(c.accept(calm_plastic_step()));
  EXPECT_EQ(c.increment(), 4.0);  // regime changes do not stop it; the plastic cap does
  EXPECT_GT(c.coarse_steps(), 0);
  EXPECT_EQ(c.redone_steps(), 0);
  // Inside a plastic increment: a rupture, an unconverged step or a step out of equilibrium
  // is redone finely, and the increment grows again only after 4 calm steps in a row.
  LoadStepOutcome broke = calm_plastic_step();
  broke.report.broken_points_now = 1;
  LoadStepOutcome capped = calm_plastic_step();
  capped.report.nlgs.converged = false;
  LoadStepOutcome lost = calm_plastic_step();
  lost.in_equilibrium = false;
  for (const LoadStepOutcome& bad : {broke, capped, lost}) {
    EXPECT_FALSE(AdaptiveLoad::calm(bad));
    for (int k = 0; k < 12; ++k) ASSERT_TRUE(c.accept(calm_plastic_step()));
    ASSERT_EQ(c.increment(), 4.0);
    const double before = c.level();
    const std::int64_t redone = c.redone_steps();
    EXPECT_FALSE(c.accept(bad));
    EXPECT_EQ(c.level(), before);
    EXPECT_EQ(c.redone_steps(), redone + 1);
    EXPECT_TRUE(c.accept(bad));  // redone finely: taken
    EXPECT_EQ(c.level(), before + 1.0);
    for (int k = 0; k < 3; ++k) {
      ASSERT_TRUE(c.accept(calm_plastic_step()));
      EXPECT_EQ(c.increment(), 1.0);
    }
    ASSERT_TRUE(c.accept(calm_plastic_step()));
    EXPECT_EQ(c.increment(), 2.0);
  }
  // A slow NLGS is calm but not quiet: the plastic cap, never the rigid one.
  LoadStepOutcome slow = quiet_step();
  slow.report.nlgs.iterations = 11;
  EXPECT_TRUE(AdaptiveLoad::calm(slow));
  EXPECT_FALSE(c.quiet(slow));
}

TEST(AdaptiveLoad, FixedWhenTheCapIsTheFineIncrement) {
  AdaptiveLoad c(1.0, 1.0, 1.0, 10);
  for (int k = 0; k < 10; ++k) ASSERT_TRUE(c.accept(quiet_step()));
  EXPECT_EQ(c.increment(), 1.0);
  EXPECT_EQ(c.coarse_steps(), 0);
}

// A held load stays at its level whatever the steps, and loading resumes finely.
TEST(AdaptiveLoad, HeldLoadStaysAtItsLevelAndResumesWithTheFineIncrement) {
  AdaptiveLoad c(1.0, 8.0, 2.0, 10);
  for (int k = 0; k < 10; ++k) ASSERT_TRUE(c.accept(quiet_step()));
  ASSERT_GT(c.increment(), 1.0);
  const double level = c.level();
  c.hold(true);
  for (int k = 0; k < 5; ++k) {
    EXPECT_EQ(c.force_entering(0.5), level);
    ASSERT_TRUE(c.accept(quiet_step()));
    EXPECT_EQ(c.level(), level);
  }
  c.hold(false);
  EXPECT_EQ(c.increment(), 1.0);
  EXPECT_EQ(c.force_entering(0.5), level + 0.5);
}

// Fixed and adaptive increment on the test sample; relative tolerances: the solver-path
// spread of each law (docs/dem.md). The plateau law's is 3 % with the hold, which follows
// the mechanisms near the peak (the sweep order alone moves the test sample by 2.1 %;
// measured here -2.03 %); the brittle law moves with the solver path by ~10 % (warm start,
// sweep order; measured here -2.13 %). Each value is pinned too (strength_pins.hpp).
TEST(AdaptiveLoad, BrazilianStrengthWithinTheSolverPathSensitivity) {
  meshes::GeneratorParameters p;
  p.eta = 1.0;
  p.n_reference = 100;
  const meshes::Sample sample = meshes::generate_sample(p);
  for (const BondLaw law : {BondLaw::kPlateau, BondLaw::kMohrBrittle}) {
    BrazilianSettings s = settings_from_sample(sample);
    s.simulation.law = law;
    s.simulation.time_step = 1e-7;
    s.load_increment = 1e-4;
    s.write_files = false;
    BrazilianSettings fixed = s;
    fixed.max_load_increment = 0.0;  // a fixed increment
    s.max_load_increment = 1e-2;     // the default
    s.write_files = true;
    s.output_every = 0;
    const fs::path dir = fs::temp_directory_path() /
                         fmt::format("cellbreak_adaptive_{}_{}", to_string(law), ::getpid());
    fs::remove_all(dir);
    BrazilianRunInfo fi, ai;
    const meshes::Result f = run_brazilian_test(sample, "generated", fixed, "", &fi);
    const meshes::Result a = run_brazilian_test(sample, "generated", s, dir, &ai);
    ASSERT_TRUE(f.peak.found);
    ASSERT_TRUE(a.peak.found);
    EXPECT_EQ(fi.coarse_steps, 0);
    EXPECT_GT(ai.coarse_steps, 0);
    EXPECT_GT(ai.redone_steps, 0);  // regime changes inside coarse increments were caught
    const double shift = a.peak.force / f.peak.force - 1.0;
    std::printf(
        "[ figures  ] %s: sigma_c/Cn fixed %.4f (%lld steps), adaptive %.4f (%lld steps, %lld "
        "coarse, %lld redone): %+.2f %%\n",
        to_string(law), f.peak.sigma_c_over_cn, static_cast<long long>(fi.steps),
        a.peak.sigma_c_over_cn, static_cast<long long>(ai.steps),
        static_cast<long long>(ai.coarse_steps), static_cast<long long>(ai.redone_steps),
        100 * shift);
    EXPECT_LT(std::abs(shift), law == BondLaw::kPlateau ? 0.03 : 0.15);
    const bool plateau = law == BondLaw::kPlateau;
    pins::expect_pinned(f.peak.sigma_c_over_cn,
                        plateau ? pins::kPlateauEta1Fixed : pins::kMohrEta1Fixed);
    pins::expect_pinned(a.peak.sigma_c_over_cn, plateau ? pins::kPlateauEta1 : pins::kMohrEta1);
    // Every step in which a bond broke, and the failure step with the run of steps out of
    // equilibrium that led to it, were taken with the fine increment: the increment of step i is
    // recovered from the applied force F_i = L_(i-1) + theta dF_i, L_i = L_(i-1) + dF_i
    // (curve.csv).
    const double fine = s.load_increment * sample.material.cn * sample.diameter;
    const auto rows = testing::read_csv_rows(dir / "curve.csv");
    ASSERT_EQ(static_cast<std::int64_t>(rows.size()), ai.steps);
    double level = 0.0, broken = 0.0;
    int breaking_steps = 0, coarse_rows = 0;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const double increment = (rows[i][3] - level) / s.simulation.theta;
      level += increment;
      coarse_rows += increment > 1.5 * fine;
      const bool breaks = rows[i][6] > broken;
      broken = rows[i][6];
      const int first_failing = a.peak.criterion == meshes::FailureCriterion::kEquilibriumLost
                                    ? a.peak.failure_step - s.lost_equilibrium_steps + 1
                                    : a.peak.failure_step;
      const bool to_failure =
          static_cast<int>(i) >= first_failing && static_cast<int>(i) <= a.peak.failure_step;
      if (breaks || to_failure) {
        breaking_steps += breaks;
        // Fine, or held (no increment) after a loss of equilibrium.
        const double expected = std::abs(increment) < 1e-6 * fine ? 0.0 : fine;
        EXPECT_NEAR(increment, expected, 1e-6 * fine) << "step " << i;
      }
    }
    EXPECT_EQ(coarse_rows, ai.coarse_steps);
    if (law == BondLaw::kMohrBrittle) {
      EXPECT_GT(breaking_steps, 0);
    }
    fs::remove_all(dir);
  }
}

}  // namespace
}  // namespace cellbreak::dem
