// The failure monitor on hand-fed steps: Fc is the largest strength force before the
// failure step (never the failure step's own, nor what jammed fragments carry later), the
// first criterion to fire is kept, and the run stops steps_after_failure steps later.
#include <gtest/gtest.h>

#include "../support/hand_made_samples.hpp"
#include "cellbreak/meshes/error.hpp"
#include "cellbreak/meshes/failure_monitor.hpp"

namespace cellbreak::meshes {
namespace {

StepObservation step(int k, const std::vector<char>& cohesive, double force, bool lost = false,
                     bool counts = true) {
  return {.step = k,
          .cohesive = &cohesive,
          .equilibrium_lost = lost,
          .counts_for_strength = counts,
          .strength_force = force,
          .carried_force = force};
}

TEST(FailureMonitor, SplitEndsTheStrengthAndJammedHalvesAreReportedApart) {
  const Sample s = testing::two_by_two_sample();
  FailureMonitor m(s, {.split_fraction = 0.1, .steps_after_failure = 2});
  const std::vector<char> intact{1, 1, 1, 1}, halves{0, 1, 1, 0};
  EXPECT_TRUE(m.observe(step(0, intact, 10.0)).new_peak);
  EXPECT_TRUE(m.observe(step(1, intact, 20.0)).new_peak);
  EXPECT_FALSE(m.observe(step(2, intact, 15.0, false, false)).new_peak);  // out of equilibrium
  const StepVerdict v = m.observe(step(3, halves, 30.0));  // split at this step: not Fc
  EXPECT_TRUE(v.failed_now);
  EXPECT_FALSE(v.new_peak);
  EXPECT_FALSE(v.stop);
  EXPECT_FALSE(m.observe(step(4, halves, 500.0)).stop);  // the halves jam and carry more
  EXPECT_TRUE(m.observe(step(5, halves, 400.0)).stop);
  PeakResult p;
  m.fill(p);
  EXPECT_TRUE(p.found);
  EXPECT_EQ(p.criterion, FailureCriterion::kSplit);
  EXPECT_EQ(p.failure_step, 3);
  EXPECT_EQ(p.force, 20.0);
  EXPECT_EQ(p.step, 1);
  EXPECT_EQ(p.post_failure_max_force, 500.0);
  EXPECT_EQ(p.fragment_count, 2);
  ASSERT_EQ(p.fragment_area_fractions.size(), 2u);
  EXPECT_DOUBLE_EQ(p.fragment_area_fractions[0], 0.5);
  EXPECT_DOUBLE_EQ(p.fragment_area_fractions[1], 0.5);
  EXPECT_EQ(m.fragment_of_cell_at_failure(), (std::vector<int>{0, 1, 0, 1}));
}

TEST(FailureMonitor, FirstLossOfEquilibriumIsKeptThoughTheLoadRisesAgain) {
  const Sample s = testing::two_by_two_sample();
  FailureMonitor m(s, {.split_fraction = 0.1, .steps_after_failure = 0});
  const std::vector<char> intact{1, 1, 1, 1};
  m.observe(step(0, intact, 5.0));
  EXPECT_TRUE(m.observe(step(1, intact, 6.0, true)).stop);
  m.observe(step(2, intact, 60.0));  // re-jammed: never the strength
  PeakResult p;
  m.fill(p);
  EXPECT_EQ(p.criterion, FailureCriterion::kEquilibriumLost);
  EXPECT_EQ(p.force, 5.0);
  EXPECT_EQ(p.failure_step, 1);
  EXPECT_EQ(p.post_failure_max_force, 60.0);
}

TEST(FailureMonitor, NoFailureIsFoundFalseWithALowerBound) {
  const Sample s = testing::two_by_two_sample();
  FailureMonitor m(s, {.split_fraction = 0.1, .steps_after_failure = 5});
  const std::vector<char> one_broken{0, 1, 1, 1};  // a cycle: still one fragment
  m.observe(step(0, one_broken, 7.0));
  PeakResult p;
  m.fill(p);
  EXPECT_FALSE(p.found);
  EXPECT_EQ(p.criterion, FailureCriterion::kNone);
  EXPECT_EQ(p.failure_step, -1);
  EXPECT_EQ(p.force, 7.0);
}

TEST(FailureMonitor, SettingsOutOfRangeAreInputErrors) {
  const Sample s = testing::two_by_two_sample();
  for (double f : {0.0, -0.1, 0.6, std::nan("")}) {
    EXPECT_THROW(FailureMonitor(s, {.split_fraction = f}), InputError) << f;
  }
  EXPECT_THROW(FailureMonitor(s, {.split_fraction = 0.1, .steps_after_failure = -1}), InputError);
}

}  // namespace
}  // namespace cellbreak::meshes
