// Reading curve.csv by column name and normalising a force curve by its failure time.
#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>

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
  const fs::path no_force = write_csv("a.csv", "step,time,top_force\n0,1,2\n");
  const std::string m = error_of(no_force, "dem", 0);
  EXPECT_NE(m.find(no_force.string() + ": column 'bottom_force' missing"), std::string::npos) << m;
  const fs::path nan = write_csv("b.csv", "time,force_top,step\n0,1,0\n1,nan,1\n");
  const std::string n = error_of(nan, "fem", 1);
  EXPECT_NE(n.find(": line 3: force_top: 'nan' is not a finite number"), std::string::npos) << n;
  EXPECT_NE(error_of(write_csv("c.csv", "time,force_top,step\n"), "fem", 0).find("no data row"),
            std::string::npos);
}

}  // namespace
}  // namespace cellbreak::compare
