// Fragments by union-find over the cohesive bonds: hand-made samples whose fragment areas
// are known exactly.
#include <gtest/gtest.h>

#include "../support/hand_made_samples.hpp"
#include "cellbreak/meshes/fragments.hpp"

namespace cellbreak::meshes {
namespace {

TEST(Fragments, IntactSampleIsOneFragment) {
  const Sample s = testing::two_by_two_sample();
  FragmentFinder finder(s);
  ASSERT_EQ(finder.fragments().size(), 1u);
  EXPECT_EQ(finder.fragments()[0].cells, 4);
  EXPECT_NEAR(finder.fragments()[0].area, finder.total_area(), 1e-15);
  EXPECT_NEAR(finder.total_area(), 0.5 * 0.05 * 0.05, 1e-15);  // square inscribed in d
  EXPECT_EQ(finder.fragments_at_least(0.1), 1);
}

TEST(Fragments, TwoCellsPulledApartAreTwoHalves) {
  const Sample s = testing::strip_sample({0.01, 0.01}, 0.01);
  FragmentFinder finder(s);
  finder.update({0});
  ASSERT_EQ(finder.fragments().size(), 2u);
  EXPECT_DOUBLE_EQ(finder.fragments()[0].area / finder.total_area(), 0.5);
  EXPECT_DOUBLE_EQ(finder.fragments()[1].area / finder.total_area(), 0.5);
  EXPECT_EQ(finder.fragments_at_least(0.1), 2);
  EXPECT_EQ(finder.fragment_of_cell(), (std::vector<int>{0, 1}));
}

TEST(Fragments, SmallPieceOffAStripIsNoSplit) {
  // 5 % + 47.5 % + 47.5 %: losing the small end cell leaves one fragment above 10 %.
  const Sample s = testing::strip_sample({0.001, 0.0095, 0.0095}, 0.01);
  FragmentFinder finder(s);
  finder.update({0, 1});
  EXPECT_EQ(finder.fragments().size(), 2u);
  EXPECT_NEAR(finder.fragments()[1].area / finder.total_area(), 0.05, 1e-12);
  EXPECT_EQ(finder.fragments_at_least(0.1), 1);
  finder.update({1, 0});  // the other bond: 52.5 % and 47.5 %
  EXPECT_EQ(finder.fragments_at_least(0.1), 2);
  EXPECT_NEAR(finder.fragments()[0].area / finder.total_area(), 0.525, 1e-12);
  EXPECT_EQ(finder.fragment_of_cell(), (std::vector<int>{0, 0, 2}));
}

TEST(Fragments, OneBrokenBondOfACycleKeepsOneFragment) {
  const Sample s = testing::two_by_two_sample();
  FragmentFinder finder(s);
  finder.update({0, 1, 1, 1});
  EXPECT_EQ(finder.fragments().size(), 1u);
  // Bonds 0 (0-1) and 3 (2-3) broken: left and right columns, ids 0 and 1.
  finder.update({0, 1, 1, 0});
  ASSERT_EQ(finder.fragments().size(), 2u);
  EXPECT_EQ(finder.fragments()[0].id, 0);
  EXPECT_EQ(finder.fragments()[1].id, 1);
  EXPECT_EQ(finder.fragment_of_cell(), (std::vector<int>{0, 1, 0, 1}));
}

TEST(Fragments, WrongFlagCountIsRejected) {
  FragmentFinder finder(testing::two_by_two_sample());
  EXPECT_THROW(finder.update({1, 1}), std::invalid_argument);
}

}  // namespace
}  // namespace cellbreak::meshes
