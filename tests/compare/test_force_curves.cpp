// Reading curve.csv by column name and normalising a force curve by its failure time.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <fstream>

#include <fmt/format.h>

#include "cellbreak/compare/force_curves.hpp"
#include "cellbreak/meshes/error.hpp"
#include "synthetic_result.hpp"

namespace cellbreak::compare {
namespace {

namespace fs = std::filesystem;

fs::path write_csv(const std::string& name, const std::string& text) {
  const fs::path dir =
      fs::temp_directory_path() / ("cellbreak_force_curve_test_" + std::to_string(getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / name) << text;
  return dir / name;
}

std::string error_of(const fs::path& csv, const std::string& method, int failure_step) {
  try {
    (void)normalised_force_curve(csv, method, failure_step, 1.0, 1.0);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ForceCurves, DemUsesTimeAndTheReactionFemUsesTheStepNumber) {
  const double peak = 2.0e5, cn = 1e7, d = 0.05;
  const auto dem = normalised_force_curve(
      write_csv("dem.csv", testing::synthetic_curve_csv("dem", peak)), "dem", 2, cn, d);
  EXPECT_TRUE(dem.tc_at_failure);
  EXPECT_NEAR(dem.tc, 3e-5, 1e-12);
  ASSERT_EQ(dem.t_over_tc.size(), 5u);
  EXPECT_NEAR(dem.t_over_tc[0], 1.0 / 3.0, 1e-9);
  EXPECT_NEAR(dem.t_over_tc[4], 5.0 / 3.0, 1e-9);
  EXPECT_NEAR(dem.failure_force_over_cn_d, peak / (cn * d), 1e-9);
  EXPECT_NEAR(dem.force_over_cn_d[3], 0.4 * peak / (cn * d), 1e-9);  // bottom_force, not top
  const auto fem = normalised_force_curve(
      write_csv("fem.csv", testing::synthetic_curve_csv("fem", peak)), "fem", 2, cn, d);
  EXPECT_NEAR(fem.tc, 2.0, 0);
  // Past the peak the load parameter falls (0.9, 0.8); the step number keeps growing.
  EXPECT_NEAR(fem.t_over_tc[3], 1.5, 1e-12);
  EXPECT_NEAR(fem.t_over_tc[4], 2.0, 1e-12);
  EXPECT_NEAR(fem.force_over_cn_d[4], 0.3 * peak / (cn * d), 1e-9);  // force_top
}

TEST(ForceCurves, WithoutFailureTheLastRowIsTc) {
  const fs::path csv = write_csv("fem_nofail.csv", testing::synthetic_curve_csv("fem", 1.0));
  const auto c = normalised_force_curve(csv, "fem", -1, 1.0, 1.0);
  EXPECT_FALSE(c.tc_at_failure);
  EXPECT_EQ(c.tc, 4.0);
  EXPECT_EQ(c.t_over_tc.back(), 1.0);
  EXPECT_FALSE(std::isfinite(c.failure_force_over_cn_d));
  // A failure step the curve does not hold is treated the same way.
  EXPECT_FALSE(normalised_force_curve(csv, "fem", 17, 1.0, 1.0).tc_at_failure);
}

TEST(ForceCurves, MissingColumnsAndBadNumbersNameTheFileAndColumn) {
  const fs::path no_force =
      write_csv("a.csv", "step,time,platen_displacement,top_force\n0,1,0,2\n");
  const std::string m = error_of(no_force, "dem", 0);
  EXPECT_NE(m.find(no_force.string() + ": column 'bottom_force' missing"), std::string::npos) << m;
  const fs::path nan =
      write_csv("b.csv", "time,force_top,step,platen_displacement\n0,1,0,0\n1,nan,1,0\n");
  const std::string n = error_of(nan, "fem", 1);
  EXPECT_NE(n.find(": line 3: force_top: 'nan' is not a finite number"), std::string::npos) << n;
  EXPECT_NE(error_of(write_csv("c.csv", "time,force_top,step,platen_displacement\n"), "fem", 0)
                .find("no data row"),
            std::string::npos);
}

// A DEM curve shaped like the first sample: the applied force ramps to Fc, the
// per-step reaction has impact spikes of 10 x before failure (step 6) and 50 x after, and
// during a hold out of equilibrium (step 5) the applied force runs 5 % past Fc.
std::string spiky_dem_csv() {
  std::string csv = "step,time,platen_displacement,applied_force,top_force,bottom_force\n";
  const double load[9] = {0.2, 0.4, 0.6, 0.8, 1.0, 1.05, 1.05, 0.9, 0.8};
  const double reaction[9] = {0.2, 10.0, 0.6, 0.8, 0.995, 5.0, 0.3, 50.0, 0.1};
  for (int k = 0; k < 9; ++k) {
    csv += fmt::format("{},{},{},{},{},{}\n", k, 1e-5 * (k + 1), 1e-6 * k, load[k], reaction[k],
                       reaction[k]);
  }
  return csv;
}

TEST(ForceCurves, TheDemCurveIsTheCarriedForceOfTheStepsInEquilibrium) {
  const fs::path csv = write_csv("spiky.csv", spiky_dem_csv());
  const double tolerance = 0.01;
  const auto c = normalised_force_curve(csv, "dem", 6, 1.0, 1.0, tolerance);
  ASSERT_EQ(c.failure_row, 6u);
  // Fc of this run: the largest min(applied, reaction) of a step in equilibrium before
  // failure: step 4, 0.995. The curve (rows in equilibrium before failure) never exceeds it
  // by more than the tolerance; the impact (step 1) and the hold (step 5, min = the applied
  // 1.05) are flagged out of equilibrium and drawn apart.
  const double fc = 0.995;
  EXPECT_EQ(c.in_equilibrium, (std::vector<char>{1, 0, 1, 1, 1, 0, 0, 0, 0}));
  for (std::size_t k = 0; k < c.failure_row; ++k) {
    if (c.in_equilibrium[k]) {
      EXPECT_LE(c.force_over_cn_d[k], fc * (1 + tolerance)) << "row " << k;
    }
  }
  EXPECT_NEAR(c.force_over_cn_d[1], 0.4, 1e-12);   // min(applied, reaction): not the 10 x
  EXPECT_NEAR(c.force_over_cn_d[5], 1.05, 1e-12);  // the applied force during the hold
  EXPECT_NEAR(pre_failure_max(c), fc, 1e-12);
  EXPECT_NEAR(c.displacement_over_d[3], 3e-6, 1e-15);
  // Without a tolerance every row counts (the FEM's case).
  EXPECT_NEAR(pre_failure_max(normalised_force_curve(csv, "dem", 6, 1.0, 1.0)), 1.05, 1e-12);
}

TEST(ForceCurves, TheAxisIsSetByThePreFailureRangeNotAPostFailureSpike) {
  // The reaction alone would spike to 50 x Fc after failure; with the FEM beside it (peak
  // 1.2 x the DEM's) the axis is 1.3 x the larger pre-failure force.
  const auto dem =
      normalised_force_curve(write_csv("spiky2.csv", spiky_dem_csv()), "dem", 6, 1, 1, 0.01);
  const std::string fem_csv =
      "time,platen_displacement,force_top,force_bottom,step\n"
      "0,0,0,0,0\n0.5,1e-6,0.6,0.6,1\n1,2e-6,1.2,1.2,2\n"
      "0.9,3e-6,60,60,3\n";
  const auto fem = normalised_force_curve(write_csv("fem_spike.csv", fem_csv), "fem", 3, 1, 1);
  const double top = force_axis_top({dem, fem}, {0.995, 1.2});
  EXPECT_NEAR(top, 1.3 * 1.2, 1e-12);
  EXPECT_LT(top, 2 * 1.2);
  // A 50 x spike right at failure, a run alone: still under 2 x Fc.
  const std::string post =
      "step,time,platen_displacement,applied_force,top_force,bottom_force\n"
      "0,1,0,0.5,0.5,0.5\n1,2,0,1,1,1\n2,3,0,1,50,50\n3,4,0,1,50,50\n";
  const auto spike = normalised_force_curve(write_csv("post.csv", post), "dem", 2, 1, 1);
  EXPECT_LT(force_axis_top({spike}, {1.0}), 2.0);
  EXPECT_TRUE(std::isnan(force_axis_top({}, {})));
}

}  // namespace
}  // namespace cellbreak::compare
