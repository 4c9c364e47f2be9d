// The FEM on the verification ladder (docs/verification-ladder.md) at E/Cn = 5e5, where the
// elastic grains are nearly rigid and the model solves the rigid-plastic problem of the DEM:
// the column of three grains in tension (Cn L) and in shear with clamped ends (Ct L), and
// the 4-gon disk on a vertex cut by an inclined chord through the Brazilian driver
// (Fc = 5/3 Ct d); each within 1 % of the hand value (the chord at 640 load steps to the
// estimated peak: at the default 320 IMPL-EX's transient at first yield adds 1.2 %).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "../support/ladder_fem.hpp"
#include "../support/ladder_samples.hpp"

namespace cellbreak::fem {
namespace {

constexpr double kRatio = 5e5;  // E / Cn
constexpr double kSide = 1e-3;  // m

meshes::Material stiff_material() {
  meshes::Material m;
  m.young = kRatio * m.cn;
  return m;
}

FemParameters column_parameters() {
  FemParameters p;
  p.integration = "implicit";  // the return mapping inside Newton: no IMPL-EX overshoot
  return p;
}

TEST(LadderFem, ColumnInTensionCarriesCnL) {
  const meshes::Material m = stiff_material();
  const auto f =
      testing::fem_column_limit(testing::FemColumnLoading::kTension, kSide, m, column_parameters());
  std::printf("[ figures  ] column tension: %.6f Cn L\n", f.limit / (m.cn * kSide));
  EXPECT_TRUE(f.converged);
  EXPECT_NEAR(f.limit / (m.cn * kSide), 1.0, 0.01);
}

TEST(LadderFem, ColumnInShearWithClampedEndsCarriesCtL) {
  meshes::Material m = stiff_material();
  m.ct = 0.5 * m.cn;
  const auto f =
      testing::fem_column_limit(testing::FemColumnLoading::kShear, kSide, m, column_parameters());
  std::printf("[ figures  ] column shear: %.6f Ct L\n", f.limit / (m.ct * kSide));
  EXPECT_TRUE(f.converged);
  EXPECT_NEAR(f.limit / (m.ct * kSide), 1.0, 0.01);
}

// --interface-points bond-ends puts each bond's whole length at the two ends of its edge
// (the DEM's two points): a uniform jump is integrated exactly by both rules, so both column
// limits are the same hand values within the same 1 %.
TEST(LadderFem, ColumnLimitsAreTheSameWithTheBondsTwoEndPoints) {
  meshes::Material m = stiff_material();
  m.ct = 0.5 * m.cn;
  FemParameters p = column_parameters();
  p.interface_points = "bond-ends";
  const auto tension = testing::fem_column_limit(testing::FemColumnLoading::kTension, kSide, m, p);
  const auto shear = testing::fem_column_limit(testing::FemColumnLoading::kShear, kSide, m, p);
  std::printf("[ figures  ] bond-ends: column tension %.6f Cn L, shear %.6f Ct L\n",
              tension.limit / (m.cn * kSide), shear.limit / (m.ct * kSide));
  EXPECT_TRUE(tension.converged);
  EXPECT_TRUE(shear.converged);
  EXPECT_NEAR(tension.limit / (m.cn * kSide), 1.0, 0.01);
  EXPECT_NEAR(shear.limit / (m.ct * kSide), 1.0, 0.01);
}

// The last row's top platen force of a run's curve.csv, N.
double last_force(const std::filesystem::path& curve) {
  std::ifstream in(curve);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  std::stringstream row(last);
  std::string cell;
  for (int column = 0; column < 3; ++column) std::getline(row, cell, ',');  // force_top
  return std::stod(cell);
}

// The plateau is the hand value; the peak comes with IMPL-EX's transient at first full
// yield. Under the interface-sized step control that transient grows with E/Cn (at
// E/Cn = 5e5 without an IMPL-EX bound: +5.7 % at 320 steps to the estimated peak, +3.6 % at
// 640), so this rung bounds IMPL-EX's error per step (--implex-tolerance 1): +1.24 % at 320,
// +0.62 % at 640, first order in the step (docs/verification-ladder.md).
TEST(LadderFem, DiamondCutByAChordFailsAtItsShearCap) {
  const meshes::Sample s = testing::diamond_chord_sample();
  const double hand = testing::diamond_chord_strength(s);  // 5/3 Ct d
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("cellbreak_ladder_fem_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  FemParameters p;
  p.steps_to_peak = 640;
  p.implex_tolerance = 1.0;
  p.max_steps = 3000;  // the plateau, well past the transient
  p.output_every = 0;
  meshes::Sample stiff = s;
  stiff.material.young = kRatio * s.material.cn;
  const meshes::Result r = run_brazilian(stiff, p, dir, "ladder");
  const double plateau = last_force(dir / "curve.csv");
  FemParameters p320 = p;
  p320.steps_to_peak = 320;
  const meshes::Result r320 = testing::fem_brazilian_rung(s, kRatio, p320);
  std::printf(
      "[ figures  ] diamond chord: plateau %.6f, Fc %.6f (640 steps to peak, %s), Fc %.6f "
      "(320, %s) x (5/3) Ct d\n",
      plateau / hand, r.peak.force / hand, meshes::to_string(r.stop_reason), r320.peak.force / hand,
      meshes::to_string(r320.stop_reason));
  // The force carried at the budget (step 3000): 0.9938 with the IMPL-EX bound (0.99988 at
  // step 1600 under the former elastic step sizing, which took smaller plastic steps).
  EXPECT_NEAR(plateau / hand, 1.0, 0.01);
  EXPECT_NEAR(r.peak.force / hand, 1.0, 0.01);
  EXPECT_NEAR(r320.peak.force / hand, 1.0, 0.015);
  EXPECT_GE(r320.peak.force, r.peak.force);  // the transient shrinks with the step
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace cellbreak::fem
