// The adaptive load increment: the controller's rules on hand-made step reports (growth
// after quiet steps, caps for rigid and plastic loading, a coarse step with a regime
// change redone finely), and on the eta = 1, N0 = 100 disk both laws give Fc within the
// solver-path sensitivity of the fixed-increment run (docs/dem.md).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "cellbreak/dem/adaptive_load.hpp"
#include "cellbreak/dem/brazilian_test.hpp"
#include "cellbreak/meshes/sample_generator.hpp"

namespace cellbreak::dem {
namespace {

StepReport quiet_step() {
  StepReport r;
  r.nlgs.converged = true;
  r.nlgs.iterations = 2;
  return r;
}

TEST(AdaptiveLoad, GrowsWhileRigidAndRedoesACoarseStepThatChangesRegime) {
  AdaptiveLoad c(1.0, 64.0, 4.0, 10);
  EXPECT_EQ(c.increment(), 1.0);
  double level = 0.0;
  for (int k = 0; k < 12; ++k) {
    level += c.increment();
    ASSERT_TRUE(c.accept(quiet_step(), 0));
  }
  EXPECT_EQ(c.level(), level);
  EXPECT_EQ(c.increment(), 64.0);  // doubled after 4 quiet steps in a row, up to the cap
  // Points at a cap: the plastic cap applies.
  ASSERT_TRUE(c.accept(quiet_step(), 3));
  EXPECT_EQ(c.increment(), 4.0);
  // A coarse step in which a point changes regime is refused; the level does not move.
  StepReport changed = quiet_step();
  changed.regime_changes = 1;
  const double before = c.level();
  EXPECT_FALSE(c.accept(changed, 3));
  EXPECT_EQ(c.level(), before);
  EXPECT_EQ(c.increment(), 1.0);
  EXPECT_EQ(c.redone_steps(), 1);
  // The same step redone with the fine increment is taken.
  EXPECT_TRUE(c.accept(changed, 3));
  EXPECT_EQ(c.level(), before + 1.0);
  // A break or a step at the iteration cap is never quiet.
  StepReport broke = quiet_step();
  broke.broken_points_now = 1;
  EXPECT_FALSE(c.quiet(broke, 0));
  StepReport capped = quiet_step();
  capped.nlgs.converged = false;
  EXPECT_FALSE(c.quiet(capped, 0));
  StepReport slow = quiet_step();
  slow.nlgs.iterations = 11;
  EXPECT_FALSE(c.quiet(slow, 0));
}

TEST(AdaptiveLoad, FixedWhenTheCapIsTheFineIncrement) {
  AdaptiveLoad c(1.0, 1.0, 1.0, 10);
  for (int k = 0; k < 10; ++k) ASSERT_TRUE(c.accept(quiet_step(), 0));
  EXPECT_EQ(c.increment(), 1.0);
  EXPECT_EQ(c.coarse_steps(), 0);
}

// Fixed and adaptive increment on the test sample; relative tolerances: the plateau law is
// path-insensitive (0.02 % for a 4x increment), the brittle law moves with the solver
// path by ~10 % (warm start, sweep order: docs/dem.md).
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
    BrazilianSettings fixed = s;  // the default: a fixed increment
    s.max_load_increment = 1e-2;
    BrazilianRunInfo fi, ai;
    const meshes::Result f = run_brazilian_test(sample, "generated", fixed, "", &fi);
    const meshes::Result a = run_brazilian_test(sample, "generated", s, "", &ai);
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
    EXPECT_LT(std::abs(shift), law == BondLaw::kPlateau ? 0.005 : 0.15);
  }
}

}  // namespace
}  // namespace cellbreak::dem
